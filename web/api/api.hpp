#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

// The remote API's method table (docs/protocol.md), independent of any transport: the server
// hands it each JSON-RPC message of a client and sends back what it returns. Only the
// framework's public API is used; nlohmann stays in this library's sources.

namespace sot {
class Factory;
class LiveDeployment;
class Runtime;
class SignalWatch;
}  // namespace sot

namespace sot::api {

/// The protocol's version, reported by runtime.info. The major number changes when a method
/// or a result changes incompatibly.
inline constexpr const char* kProtocolVersion = "1.1";

struct ApiOptions {
  /// Bound to a loopback address: reads need no token. Otherwise every call needs it.
  bool loopback = true;
  std::string token;
  /// Deepest JSON nesting accepted in a message.
  int maxDepth = 64;
  /// Subscriptions: the highest rate a client may ask for (the loop rate is the other cap).
  double maxRateHz = 1000.0;
  std::size_t maxSubscriptionsPerClient = 16;
  std::size_t maxSignalsPerSubscription = 256;
  /// The write rate limit the transport applies per client (reported in its error).
  double writesPerSecond = 200.0;
  double writeBurst = 400.0;
  /// Where relative paths of a deployment.load descriptor resolve.
  std::string baseDir;
};

/// Counts the changes of the graph made through the API (entities, signals, plugs, an input
/// turned constant, a deployment loaded): the methods bump it once a change is done, and each
/// WebSocket client's Subscriptions compares it on the streaming timer to send graph.changed.
/// The API is the only way to change a running graph, so nothing else needs counting.
class GraphVersion {
 public:
  std::uint64_t value() const { return value_.load(std::memory_order_acquire); }
  void bump() { value_.fetch_add(1, std::memory_order_acq_rel); }

 private:
  std::atomic<std::uint64_t> value_{0};
};

/// Runtime watches shared by every subscription to the same signals, in the same order: the
/// loop copies each set of values once per tick however many clients stream it.
class WatchPool {
 public:
  explicit WatchPool(Runtime& runtime) : runtime_(runtime) {}
  /// A watch of `signals`, shared; the last holder to let go stops it. Throws what
  /// Runtime::watch throws.
  std::shared_ptr<const SignalWatch> acquire(const std::vector<std::string>& signals);

 private:
  struct Shared;
  Runtime& runtime_;
  std::mutex mutex_;
  std::vector<std::pair<std::vector<std::string>, std::weak_ptr<Shared>>> entries_;
};

/// A WebSocket client's notifications: snapshots of its subscriptions' signals turned into
/// signal.update at each one's rate, graph.changed after a change of the graph, and
/// runtime.fault whenever a fault is latched or cleared. Owned by the transport, one per
/// connection.
class Subscriptions {
 public:
  /// The key poll() gives graph.changed (subscriptions count from 1): the transport keeps the
  /// newest notification per key, so that changes in a burst make one.
  static constexpr std::int64_t kGraphChanged = 0;

  Subscriptions(Runtime& runtime, const ApiOptions& options, WatchPool& pool,
                const GraphVersion& graph);
  Subscriptions(const Subscriptions&) = delete;
  Subscriptions& operator=(const Subscriptions&) = delete;
  /// Stops every watch.
  ~Subscriptions();

  /// A new subscription; throws sot::Error naming the signal at fault or the limit reached.
  std::int64_t add(const std::vector<std::string>& signals, double rateHz);
  bool remove(std::int64_t id);
  bool empty() const;

  /// Appends the notifications due at `nowNs` (steady clock), each as (key, JSON text):
  /// graph.changed (key kGraphChanged) when the graph's version moved since the last poll,
  /// runtime.fault (key kFaultNotification) when the runtime's fault changed, then one
  /// signal.update per subscription (key: its id) whose period has elapsed and whose signals
  /// have a newer tick. Call it for every client, subscribed or not.
  void poll(std::int64_t nowNs, std::vector<std::pair<std::int64_t, std::string>>& out);
  /// The key of the runtime.fault notification in poll's output (subscriptions count from 1,
  /// graph.changed is 0): sent before the others.
  static constexpr std::int64_t kFaultNotification = -1;

 private:
  struct Entry;
  void pollFault(std::vector<std::pair<std::int64_t, std::string>>& out);
  Runtime& runtime_;
  const ApiOptions& options_;
  WatchPool& pool_;
  const GraphVersion& graph_;
  std::uint64_t graphSeen_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::int64_t next_ = 1;
  std::uint64_t faultsSeen_ = 0;  ///< the runtime's fault count at the last notification
  bool faultShown_ = false;       ///< the last notification told of a fault
};

/// What the transport knows of the caller of one message.
struct Client {
  /// The token was given (HTTP header for this request; WebSocket query or `auth`).
  bool authenticated = false;
  /// The connection's subscriptions; null over HTTP (subscriptions need a WebSocket).
  Subscriptions* subscriptions = nullptr;
  /// Asked before each write method; false refuses it (rate limit). Null: no limit.
  std::function<bool()> writeAllowed;
};

class Dispatcher {
 public:
  Dispatcher(Runtime& runtime, LiveDeployment& live, const Factory& factory, ApiOptions options);
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  /// One message: a request, a notification or a batch. Returns the reply text, empty when
  /// none is due (notifications only). Never throws: every failure is a JSON-RPC error.
  std::string handle(const std::string& text, Client& client);

  /// Compares in time independent of where the strings differ.
  bool tokenMatches(const std::string& token) const;
  const ApiOptions& options() const { return options_; }
  Runtime& runtime() { return runtime_; }
  const GraphVersion& graphVersion() const { return graphVersion_; }
  /// A new client's (empty) subscriptions, sharing this dispatcher's watches.
  std::unique_ptr<Subscriptions> newSubscriptions();

 private:
  struct Methods;
  Runtime& runtime_;
  ApiOptions options_;
  WatchPool watches_;
  GraphVersion graphVersion_;
  std::unique_ptr<Methods> methods_;
};

/// The JSON nesting depth of `text` (arrays and objects, strings skipped), stopping early once
/// it exceeds `limit`: a cheap check before a parser recurses into hostile input.
int jsonDepth(const std::string& text, int limit);

}  // namespace sot::api
