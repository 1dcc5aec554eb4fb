#pragma once

#include <api.hpp>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "http_rules.hpp"

// The WebSocket clients and the streaming of their subscriptions, free of the transport: the
// newest update per subscription waits for the client's send buffer to drain; a client whose
// buffer stays full too long is dropped (docs/protocol.md, "Slow clients").

namespace sot::web {

/// The steady clock in nanoseconds: the time of the write budgets and the streams.
std::int64_t steadyNowNs();

/// One WebSocket client. Its stream state is the network thread's alone.
struct Peer {
  api::Client client;
  std::unique_ptr<api::Subscriptions> subscriptions;
  WriteBudget budget{0.0, 0.0};                 ///< set by open() from the API options
  std::atomic<int> calls{0};                    ///< queued or running on the call thread
  std::map<std::int64_t, std::string> pending;  ///< the newest update per subscription, unsent
  std::int64_t fullSinceNs = 0;                 ///< when its send buffer was found full; 0: not
  bool dropping = false;  ///< disconnected for being stuck: no more work for it

  /// Once the handshake is done: its subscriptions and write budget, from the dispatcher.
  /// The peer must not move afterwards (its client's write check points at it).
  void open(api::Dispatcher& dispatcher);
};

struct StreamLimits {
  std::size_t sendBufferBytes = 0;  ///< beyond, nothing more is sent to the client
  double stuckSeconds = 0.0;        ///< full this long, the client is dropped
};

/// Turns subscriptions into messages for each client, and counts what it drops.
class Streamer {
 public:
  explicit Streamer(StreamLimits limits) : limits_(limits) {}

  /// Polls the peer's subscriptions due at `nowNs` (and graph.changed, which every client gets)
  /// into its pending updates. Returns whether it has any subscription.
  bool collect(Peer& peer, std::int64_t nowNs);
  /// Keeps `text` as the newest update of `subscription`, counting the unsent one it replaces.
  void offer(Peer& peer, std::int64_t subscription, std::string text);
  /// Sends the pending updates, in subscription order, unless `buffered` bytes (replies
  /// included) already wait for the client. Returns true when its buffer has been full longer
  /// than the limit: the peer is then dropping, its updates cleared, and must be disconnected.
  bool flush(Peer& peer, std::size_t buffered, std::int64_t nowNs,
             const std::function<void(const std::string&)>& send);

  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t stuck() const { return stuck_; }

 private:
  StreamLimits limits_;
  std::vector<std::pair<std::int64_t, std::string>> updates_;  ///< scratch for collect()
  std::atomic<std::uint64_t> dropped_{0}, stuck_{0};           ///< read by /health and stats
};

}  // namespace sot::web
