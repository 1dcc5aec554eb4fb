// signal.subscribe: one Runtime watch per subscription, read by the server's streaming thread.
#include <algorithm>
#include <cmath>
#include <sot/error.hpp>
#include <sot/json.hpp>
#include <sot/runtime.hpp>
#include <sot/runtime_watch.hpp>

#include "rpc.hpp"

namespace sot::api {

/// Holds a runtime watch; stops it when the last subscription using it goes.
struct WatchPool::Shared {
  Shared(Runtime& rt, std::shared_ptr<const SignalWatch> w) : runtime(rt), watch(std::move(w)) {}
  Shared(const Shared&) = delete;
  Shared& operator=(const Shared&) = delete;
  ~Shared() {
    try {
      runtime.unwatch(watch);
    } catch (const std::exception&) {
      // The queue is full: the dropped handle is pruned by the next watch() or unwatch().
    }
  }
  Runtime& runtime;
  std::shared_ptr<const SignalWatch> watch;
};

std::shared_ptr<const SignalWatch> WatchPool::acquire(const std::vector<std::string>& signals) {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [](const auto& e) { return e.second.expired(); }),
                 entries_.end());
  for (const auto& [names, weak] : entries_) {
    if (names != signals) continue;
    if (auto shared = weak.lock()) return {shared, shared->watch.get()};
  }
  auto shared = std::make_shared<Shared>(runtime_, runtime_.watch(signals));
  entries_.emplace_back(signals, shared);
  return {shared, shared->watch.get()};
}

struct Subscriptions::Entry {
  std::int64_t id = 0;
  std::shared_ptr<const SignalWatch> watch;  ///< aliases the pool's holder
  std::int64_t periodNs = 0;
  std::int64_t dueNs = 0;
  std::int64_t lastTick = -1;
  double loopPeriod = 0.0;
  SignalSnapshot snapshot;
};

Subscriptions::Subscriptions(Runtime& runtime, const ApiOptions& options, WatchPool& pool,
                             const GraphVersion& graph)
    : runtime_(runtime), options_(options), pool_(pool), graph_(graph), graphSeen_(graph.value()) {
  // A client that connects during a fault is told at its first poll; one cleared before, never.
  const RuntimeStatus st = runtime_.status();
  faultsSeen_ = st.faulted ? st.faults - 1 : st.faults;
}

void Subscriptions::pollFault(std::vector<std::pair<std::int64_t, std::string>>& out) {
  const RuntimeStatus st = runtime_.status();
  if (st.faults == faultsSeen_ && st.faulted == faultShown_) return;
  faultsSeen_ = st.faults;
  faultShown_ = st.faulted;
  const Json n = {
      {"jsonrpc", "2.0"},
      {"method", "runtime.fault"},
      {"params",
       {{"fault", st.faulted ? toJson(st.fault) : Json()}, {"tick", st.tick}, {"time", st.time}}}};
  out.emplace_back(kFaultNotification, toText(n));
}

Subscriptions::~Subscriptions() = default;

std::int64_t Subscriptions::add(const std::vector<std::string>& signals, double rateHz) {
  if (signals.size() > options_.maxSignalsPerSubscription) {
    throw Error(ErrorCode::InvalidArgument, "a subscription takes at most " +
                                                std::to_string(options_.maxSignalsPerSubscription) +
                                                " signals");
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() >= options_.maxSubscriptionsPerClient) {
      throw Error(ErrorCode::Busy, "a client has at most " +
                                       std::to_string(options_.maxSubscriptionsPerClient) +
                                       " subscriptions");
    }
  }
  auto e = std::make_unique<Entry>();
  e->loopPeriod = runtime_.status().period;
  // Up to the loop rate: faster would repeat ticks.
  const double rate = std::min({rateHz, options_.maxRateHz, 1.0 / e->loopPeriod});
  e->periodNs = static_cast<std::int64_t>(std::llround(1e9 / rate));
  e->watch = pool_.acquire(signals);
  const std::lock_guard<std::mutex> lock(mutex_);
  e->id = next_++;
  entries_.push_back(std::move(e));
  return entries_.back()->id;
}

bool Subscriptions::remove(std::int64_t id) {
  std::unique_ptr<Entry> gone;  // released after the lock: the last holder stops the watch
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [id](const std::unique_ptr<Entry>& e) { return e->id == id; });
  if (it == entries_.end()) return false;
  gone = std::move(*it);
  entries_.erase(it);
  return true;
}

bool Subscriptions::empty() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.empty();
}

void Subscriptions::poll(std::int64_t nowNs,
                         std::vector<std::pair<std::int64_t, std::string>>& out) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::uint64_t version = graph_.value();
  if (version != graphSeen_) {
    graphSeen_ = version;
    const Json n = {
        {"jsonrpc", "2.0"}, {"method", "graph.changed"}, {"params", {{"version", version}}}};
    out.emplace_back(kGraphChanged, toText(n));
  }
  pollFault(out);
  // Read now: a deployment.load may have changed it since the subscription was made.
  const double period = runtime_.status().period;
  for (const auto& e : entries_) {
    if (e->dueNs == 0) e->dueNs = nowNs;
    if (nowNs < e->dueNs) continue;
    // One period later; after a stall, one period from now instead of a burst.
    e->dueNs = nowNs - e->dueNs >= e->periodNs ? nowNs + e->periodNs : e->dueNs + e->periodNs;
    // Nothing before the first tick, nor twice the same tick.
    if (e->watch->latestTick() <= 0 || e->watch->latestTick() == e->lastTick) continue;
    e->watch->read(e->snapshot);
    e->lastTick = e->snapshot.tick;
    const std::int64_t tick = e->snapshot.tick - 1;  // the last tick computed
    Json values = Json::object();
    const auto& paths = e->watch->signals();
    for (std::size_t i = 0; i < paths.size(); ++i) {
      values[paths[i]] = e->snapshot.present[i] ? valueToJson(e->snapshot.values[i]) : Json();
    }
    const Json n = {{"jsonrpc", "2.0"},
                    {"method", "signal.update"},
                    {"params",
                     {{"subscription", e->id},
                      {"tick", tick},
                      {"time", static_cast<double>(tick) * period},
                      {"values", std::move(values)}}}};
    out.emplace_back(e->id, toText(n));
  }
}

}  // namespace sot::api
