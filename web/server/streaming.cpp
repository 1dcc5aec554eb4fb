#include "streaming.hpp"

#include <chrono>

namespace sot::web {

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void Peer::open(api::Dispatcher& dispatcher) {
  subscriptions = dispatcher.newSubscriptions();
  client.subscriptions = subscriptions.get();
  const api::ApiOptions& o = dispatcher.options();
  budget = WriteBudget(o.writesPerSecond, o.writeBurst);
  client.writeAllowed = [this] { return budget.take(steadyNowNs()); };
}

bool Streamer::collect(Peer& peer, std::int64_t nowNs) {
  if (!peer.subscriptions) return false;
  // Every client is polled: graph.changed goes to the unsubscribed too.
  updates_.clear();
  peer.subscriptions->poll(nowNs, updates_);
  for (auto& [id, text] : updates_) offer(peer, id, std::move(text));
  return !peer.subscriptions->empty();
}

void Streamer::offer(Peer& peer, std::int64_t subscription, std::string text) {
  std::string& slot = peer.pending[subscription];
  if (!slot.empty()) ++dropped_;
  slot = std::move(text);
}

bool Streamer::flush(Peer& peer, std::size_t buffered, std::int64_t nowNs,
                     const std::function<void(const std::string&)>& send) {
  if (buffered > limits_.sendBufferBytes) {
    if (peer.fullSinceNs == 0) peer.fullSinceNs = nowNs;
    if (static_cast<double>(nowNs - peer.fullSinceNs) * 1e-9 <= limits_.stuckSeconds) {
      return false;
    }
    // A close frame would queue behind the full buffer: the caller drops the connection at once.
    ++stuck_;
    peer.pending.clear();
    peer.dropping = true;
    return true;
  }
  peer.fullSinceNs = 0;
  for (const auto& [id, text] : peer.pending) send(text);
  peer.pending.clear();
  return false;
}

}  // namespace sot::web
