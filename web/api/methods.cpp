// The methods. Whatever touches the graph runs as a request between two ticks and copies out
// only what it needs; JSON is built on the caller's thread, off the loop.
#include "methods.hpp"

#include <sot/error.hpp>
#include <sot/graph.hpp>
#include <sot/json.hpp>
#include <sot/live_deployment.hpp>
#include <sot/runtime.hpp>

namespace sot::api {

namespace {

/// The tick a write applied between two ticks takes effect at: the next one computed.
Json tickResult(Runtime& rt) { return {{"tick", rt.status().tick}}; }

Json durations(const rt::DurationSummary& d) {
  return {{"p50", d.p50_us}, {"p99", d.p99_us}, {"max", d.max_us}, {"count", d.count}};
}

Json runtimeInfo(Runtime& rt) {
  const RuntimeStatus st = rt.status();
  const std::string name = rt.execute([](Graph& g) { return g.name; });
  Json out = {{"version", kProtocolVersion},
              {"state", runStateName(st.state)},
              {"tick", st.tick},
              {"time", st.time},
              {"period", st.period},
              {"deployment", name},
              {"faulted", st.faulted}};
  if (st.faulted) out["fault"] = faultText(st.fault);
  return out;
}

Json runtimeStats(Runtime& rt) {
  const rt::TickStatsSummary s = rt.stats();
  const RuntimeStatus st = rt.status();
  return {{"ticks", s.ticks},
          {"overruns", s.overruns},
          {"skipped", s.skipped},
          {"requests", s.requests},
          {"rejected", s.rejected},
          {"compute_us", durations(s.wall)},
          {"cpu_us", durations(s.cpu)},
          {"publish_us", durations(s.publish)},
          {"fault", st.faulted ? toJson(st.fault) : Json()}};
}

Json start(Runtime& rt) {
  const RuntimeStatus st = rt.status();
  // Starting again after a fault clears it: the loop then retries from where it stopped.
  if (st.faulted && !rt.clearFault()) {
    throw Error(ErrorCode::Busy, "the request queue is full: try again");
  }
  if (st.state == RunState::Stopped) {
    rt.start(false);
  } else if (st.state == RunState::Paused && !rt.resume()) {
    throw Error(ErrorCode::Busy, "the request queue is full: try again");
  }
  return tickResult(rt);
}

Json pause(Runtime& rt) {
  if (rt.status().state == RunState::Stopped) {
    throw Error(ErrorCode::Busy, "the loop is not running: runtime.start first");
  }
  if (!rt.pause()) throw Error(ErrorCode::Busy, "the request queue is full: try again");
  return tickResult(rt);
}

Json reset(Runtime& rt) {
  if (rt.status().state == RunState::Running) {
    throw Error(ErrorCode::Busy, "runtime.reset: the loop is running: runtime.pause first");
  }
  rt.reset();
  return tickResult(rt);
}

constexpr std::int64_t kMaxStep = 10000;

Json step(Runtime& rt, const Json& params) {
  const Json& n = requiredParam(params, "ticks");
  if (!n.is_number_integer() || n.get<std::int64_t>() < 1 || n.get<std::int64_t>() > kMaxStep) {
    throw RpcError(kInvalidParams,
                   "params.ticks must be an integer from 1 to " + std::to_string(kMaxStep));
  }
  return {{"tick", rt.step(n.get<std::int64_t>())}};
}

Json entityList(Runtime& rt) {
  const auto entities = rt.execute([](Graph& g) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Entity* e : g.pool.entities()) out.emplace_back(e->name(), e->className());
    return out;
  });
  Json list = Json::array();
  for (const auto& [name, type] : entities) list.push_back({{"name", name}, {"type", type}});
  return list;
}

Json entityDescribe(Runtime& rt, const Json& params) {
  const std::string name = stringParam(params, "name");
  return toJson(rt.execute([&](Graph& g) { return g.pool.entity(name).describe(); }));
}

bool exists(Runtime& rt, const std::string& name) {
  return rt.execute([&](Graph& g) { return g.pool.find(name) != nullptr; });
}

Json entityCreate(Runtime& rt, LiveDeployment& live, const Json& params,
                  const ApiOptions& options) {
  const std::string name = stringParam(params, "name");
  const std::string type = stringParam(params, "type");
  if (exists(rt, name)) throw Error(ErrorCode::AlreadyExists, "entity " + name + " exists");
  Json entity = {{"name", name}, {"type", type}};
  if (params.contains("params")) entity["params"] = params["params"];
  live.apply(Json{{"entities", Json::array({entity})}}.dump(), "entity.create", options.baseDir);
  return tickResult(rt);
}

Json entityDelete(Runtime& rt, LiveDeployment& live, const Json& params,
                  const ApiOptions& options) {
  const std::string name = stringParam(params, "name");
  if (!exists(rt, name)) throw Error(ErrorCode::NotFound, "no entity " + name);
  live.apply(Json{{"remove", Json::array({name})}}.dump(), "entity.delete", options.baseDir);
  return tickResult(rt);
}

Json signalGet(Runtime& rt, const Json& params) {
  const std::string path = stringParam(params, "signal");
  const bool recompute = boolParam(params, "recompute", false);
  struct Read {
    Value value;
    Time time;
    ValueType type;
  };
  const Read r = rt.execute([&](Graph& g) {
    SignalBase& s = g.pool.signal(path);
    // Computed ahead of the next tick, provisionally: a write before it still counts.
    const ProvisionalScope provisional;
    Value v = recompute ? s.read(rt.status().tick) : s.peek();
    return Read{std::move(v), s.time(), s.type()};
  });
  // The signal's stamp is a tick index; `time` is in seconds, as everywhere in the protocol.
  const double period = rt.status().period;
  return {{"value", valueToJson(r.value)},
          {"tick", r.time == kNever ? Json() : Json(r.time)},
          {"time", r.time == kNever ? Json() : Json(static_cast<double>(r.time) * period)},
          {"type", typeName(r.type)}};
}

/// Computes now what the next tick will read: a change that would make a component throw is
/// undone and reported, instead of latching a fault at the next tick. The values computed here
/// are those the tick would compute, from the same inputs; it reuses them.
template <class Undo>
void rehearse(Graph& g, Time t, Undo&& undo) {
  // Provisional: a second change before the tick is still seen by it.
  const ProvisionalScope provisional;
  try {
    g.scheduler.evaluate(t);
  } catch (const Error& e) {
    undo();
    throw Error(
        e.code(),
        std::string("refused, the graph is unchanged: the next tick would fail at ") + e.what());
  }
}

/// What a write may change of a signal, to put it back: an input's plug or constant, an
/// output's callback or stored value.
struct SignalState {
  explicit SignalState(SignalBase& s)
      : signal(s),
        source(s.source() != nullptr ? s.source()->fullName() : std::string()),
        status(s.status()),
        value(s.status() == SignalStatus::Constant || s.status() == SignalStatus::Stored
                  ? s.peek()
                  : Value()) {}
  void restore(Pool& pool) const {
    if (signal.direction() == Direction::Out) {
      if (status == SignalStatus::Computed) signal.restoreCallback();
      if (!value.isNone()) signal.setValue(value);
      return;
    }
    if (!source.empty()) {
      pool.plug(source, signal.fullName());
      return;
    }
    signal.unplug();
    if (!value.isNone()) signal.setValue(value);
  }
  SignalBase& signal;
  std::string source;
  SignalStatus status;
  Value value;
};

Json signalSet(Runtime& rt, const Json& params, GraphVersion& graph) {
  const std::string path = stringParam(params, "signal");
  const Json& value = requiredParam(params, "value");
  bool reshaped = false;
  Json result = rt.execute([&](Graph& g) {
    SignalBase& s = g.pool.signal(path);
    const SignalState before(s);
    s.setValue(valueFromJson(value, s.type(), s.shape(), "signal " + path));
    rehearse(g, rt.status().tick, [&] {
      before.restore(g.pool);
      g.scheduler.compile();
    });
    // A plugged input turned constant (or a computed output): the graph changed, not a value.
    reshaped = s.status() != before.status;
    return tickResult(rt);
  });
  if (reshaped) graph.bump();
  return result;
}

/// Runs `change` on the graph and compiles it; when that fails, `undo` restores the graph and
/// the compile error is thrown: a graph that does not compile is never left running.
template <class Change, class Undo>
void changeAndCompile(Graph& g, Change&& change, Undo&& undo) {
  change();
  try {
    g.scheduler.compile();
  } catch (...) {
    undo();
    g.scheduler.compile();
    throw;
  }
}

Json signalPlug(Runtime& rt, const Json& params) {
  const std::string from = stringParam(params, "from");
  const std::string to = stringParam(params, "to");
  return rt.execute([&](Graph& g) {
    const SignalState before(g.pool.signal(to));
    const auto undo = [&] { before.restore(g.pool); };
    changeAndCompile(
        g, [&] { g.pool.plug(from, to); }, undo);
    rehearse(g, rt.status().tick, [&] {
      undo();
      g.scheduler.compile();
    });
    return tickResult(rt);
  });
}

Json signalUnplug(Runtime& rt, const Json& params) {
  const std::string path = stringParam(params, "signal");
  return rt.execute([&](Graph& g) {
    SignalBase& input = g.pool.signal(path);
    if (input.source() == nullptr)
      throw Error(ErrorCode::InvalidArgument, path + " is not plugged");
    const SignalState before(input);
    const auto undo = [&] { before.restore(g.pool); };
    changeAndCompile(
        g, [&] { input.unplug(); }, undo);
    rehearse(g, rt.status().tick, [&] {
      undo();
      g.scheduler.compile();
    });
    return tickResult(rt);
  });
}

/// Bumps the graph's version when, during its lifetime, the pool's counters of entities, plugs
/// and signals moved (a command that created an op-point, pushed a task), returned or thrown.
class ShapeWatch {
 public:
  ShapeWatch(const Pool& pool, GraphVersion& graph)
      : pool_(pool), graph_(graph), before_(counters(pool)) {}
  ShapeWatch(const ShapeWatch&) = delete;
  ShapeWatch& operator=(const ShapeWatch&) = delete;
  ~ShapeWatch() {
    if (counters(pool_) != before_) graph_.bump();
  }

 private:
  static std::pair<std::uint64_t, std::uint64_t> counters(const Pool& p) {
    return {p.generation(), p.signalChanges()};
  }
  const Pool& pool_;
  GraphVersion& graph_;
  std::pair<std::uint64_t, std::uint64_t> before_;
};

Json commandCall(Runtime& rt, const Json& params, const Client& client, GraphVersion& graph) {
  const std::string entity = stringParam(params, "entity");
  const std::string command = stringParam(params, "command");
  const Json args = params.value("args", Json::array());
  if (!args.is_array()) throw RpcError(kInvalidParams, "params.args must be an array");
  const Value result = rt.execute([&](Graph& g) {
    Entity& e = g.pool.entity(entity);
    const auto it = e.commands().find(command);
    if (it == e.commands().end()) {
      throw Error(ErrorCode::NotFound, "entity " + entity + " has no command " + command);
    }
    // Checked on the command itself, in the same request that runs it.
    if (!client.authenticated && !it->second.readOnly()) {
      throw RpcError(kUnauthorized,
                     "command " + entity + "." + command + " is not read-only: it needs the token");
    }
    const std::vector<ValueType>& types = it->second.argTypes();
    if (args.size() != types.size()) {
      throw Error(ErrorCode::InvalidArgument,
                  "command " + entity + "." + command + " takes " + std::to_string(types.size()) +
                      " argument(s), got " + std::to_string(args.size()));
    }
    ValueList values;
    for (std::size_t i = 0; i < types.size(); ++i) {
      values.push_back(
          valueFromJson(args[i], types[i], Shape{}, "params.args[" + std::to_string(i) + "]"));
    }
    const ShapeWatch watch(g.pool, graph);
    return e.call(command, values);
  });
  return {{"result", valueToJson(result)}};
}

Json graphGet(Runtime& rt, const GraphVersion& graph) {
  // Read first: every change counted up to it is done, so the graph is at least this version.
  const std::uint64_t version = graph.value();
  struct Node {
    std::string name, type;
    std::vector<std::string> roles;
  };
  struct Capture {
    std::vector<Node> entities;
    std::vector<GraphEdge> edges;
  };
  const Capture c = rt.execute([](Graph& g) {
    Capture out;
    for (const Entity* e : g.pool.entities()) {
      out.entities.push_back({e->name(), e->className(), e->metadata().roles});
    }
    out.edges = graphEdges(g.pool);
    return out;
  });
  Json entities = Json::array(), edges = Json::array();
  for (const Node& n : c.entities) {
    entities.push_back({{"name", n.name}, {"type", n.type}, {"roles", n.roles}});
  }
  for (const GraphEdge& e : c.edges) edges.push_back({{"from", e.from}, {"to", e.to}});
  return {{"entities", entities}, {"edges", edges}, {"version", version}};
}

Json subscribe(const Json& params, Client& client) {
  if (client.subscriptions == nullptr) {
    throw RpcError(kWrongTransport, "signal.subscribe needs a WebSocket connection (/api)");
  }
  const Json& signals = requiredParam(params, "signals");
  if (!signals.is_array() || signals.empty()) {
    throw RpcError(kInvalidParams, "params.signals must be a non-empty array of \"entity.signal\"");
  }
  std::vector<std::string> names;
  for (const Json& s : signals) {
    if (!s.is_string()) throw RpcError(kInvalidParams, "params.signals must hold strings");
    names.push_back(s.get<std::string>());
  }
  const Json& rate = requiredParam(params, "rate_hz");
  if (!rate.is_number() || !(rate.get<double>() > 0.0)) {
    throw RpcError(kInvalidParams, "params.rate_hz must be a positive number");
  }
  return {{"subscription", client.subscriptions->add(names, rate.get<double>())}};
}

Json unsubscribe(const Json& params, Client& client) {
  const Json& id = requiredParam(params, "subscription");
  if (!id.is_number_integer()) throw RpcError(kInvalidParams, "params.subscription: an integer");
  const bool removed =
      client.subscriptions != nullptr && client.subscriptions->remove(id.get<std::int64_t>());
  if (!removed) throw Error(ErrorCode::NotFound, "no subscription " + id.dump());
  return {{"removed", true}};
}

Json deploymentLoad(Runtime& rt, LiveDeployment& live, const Json& params,
                    const ApiOptions& options) {
  const Json& d = requiredParam(params, "descriptor");
  if (!d.is_object() && !d.is_string()) {
    throw RpcError(kInvalidParams, "params.descriptor must be a descriptor object or its text");
  }
  const std::string text = d.is_string() ? d.get<std::string>() : d.dump();
  if (boolParam(params, "partial", false)) {
    live.apply(text, "deployment.load", options.baseDir);
  } else {
    live.load(text, "deployment.load", options.baseDir);
  }
  return tickResult(rt);
}

/// A write that always changes the graph: its version moves once it succeeded.
Method reshaping(std::function<Json(const Json&, Client&)> fn, GraphVersion& graph) {
  return Method{[fn = std::move(fn), &graph](const Json& p, Client& c) {
                  Json result = fn(p, c);
                  graph.bump();
                  return result;
                },
                true};
}

}  // namespace

MethodTable makeMethods(Runtime& rt, LiveDeployment& live, const Factory& factory,
                        const ApiOptions& options, const Dispatcher& dispatcher,
                        GraphVersion& graph) {
  MethodTable t;
  using Run = std::function<Json(const Json&, Client&)>;
  const auto read = [&t](const char* name, Run fn) { t[name] = Method{std::move(fn), false}; };
  const auto write = [&t](const char* name, Run fn) { t[name] = Method{std::move(fn), true}; };
  const auto reshape = [&t, &graph](const char* name, Run fn) {
    t[name] = reshaping(std::move(fn), graph);
  };
  read("auth", [&dispatcher](const Json& p, Client& c) {
    if (!dispatcher.tokenMatches(stringParam(p, "token"))) {
      throw RpcError(kUnauthorized, "wrong token");
    }
    c.authenticated = true;
    return Json{{"authenticated", true}};
  });
  read("runtime.info", [&rt](const Json&, Client&) { return runtimeInfo(rt); });
  read("runtime.stats", [&rt](const Json&, Client&) { return runtimeStats(rt); });
  write("runtime.start", [&rt](const Json&, Client&) { return start(rt); });
  write("runtime.pause", [&rt](const Json&, Client&) { return pause(rt); });
  write("runtime.step", [&rt](const Json& p, Client&) { return step(rt, p); });
  write("runtime.reset", [&rt](const Json&, Client&) { return reset(rt); });
  read("factory.list", [&factory](const Json&, Client&) { return factoryToJson(factory); });
  read("entity.list", [&rt](const Json&, Client&) { return entityList(rt); });
  read("entity.describe", [&rt](const Json& p, Client&) { return entityDescribe(rt, p); });
  reshape("entity.create", [&rt, &live, &options](const Json& p, Client&) {
    return entityCreate(rt, live, p, options);
  });
  reshape("entity.delete", [&rt, &live, &options](const Json& p, Client&) {
    return entityDelete(rt, live, p, options);
  });
  read("signal.get", [&rt](const Json& p, Client&) { return signalGet(rt, p); });
  write("signal.set", [&rt, &graph](const Json& p, Client&) { return signalSet(rt, p, graph); });
  reshape("signal.plug", [&rt](const Json& p, Client&) { return signalPlug(rt, p); });
  reshape("signal.unplug", [&rt](const Json& p, Client&) { return signalUnplug(rt, p); });
  write("command.call",
        [&rt, &graph](const Json& p, Client& c) { return commandCall(rt, p, c, graph); });
  t["command.call"].mayRead = true;  // read-only commands (Command::readOnly)
  read("graph.get", [&rt, &graph](const Json&, Client&) { return graphGet(rt, graph); });
  read("graph.dot", [&rt](const Json&, Client&) {
    return Json{{"dot", rt.execute([](Graph& g) { return graphToDot(g.pool); })}};
  });
  read("signal.subscribe", subscribe);
  read("signal.unsubscribe", unsubscribe);
  reshape("deployment.load", [&rt, &live, &options](const Json& p, Client&) {
    return deploymentLoad(rt, live, p, options);
  });
  read("deployment.export",
       [&live](const Json&, Client&) { return Json::parse(live.exportDescriptor()); });
  return t;
}

}  // namespace sot::api
