#include <nlohmann/json.hpp>
#include <set>

#include "sot/deployment.hpp"
#include "sot/factory.hpp"
#include "sot/graph.hpp"
#include "sot/json.hpp"

namespace sot {

namespace {

using Json = nlohmann::ordered_json;

Json ordered(const nlohmann::json& j) { return Json(j); }

/// A constant worth writing: one that a freshly built entity of the same type would not have.
bool differsFromDefault(const std::string& signal, const Value& v, const Entity* fresh) {
  if (fresh == nullptr) return true;
  const SignalBase* d = fresh->findSignal(signal);
  return d == nullptr || d->status() != SignalStatus::Constant || !(d->peek() == v);
}

/// Defaults come from a fresh entity of each type, built here, off the loop.
void writeConstants(const GraphCapture::EntityState& e, const Factory& factory, Json& set) {
  std::unique_ptr<Entity> fresh;
  try {
    fresh = factory.create(e.type, e.name);
  } catch (const std::exception&) {
    fresh.reset();
  }
  for (const auto& [signal, value] : e.constants) {
    if (differsFromDefault(signal, value, fresh.get())) {
      set[e.name + "." + signal] = ordered(valueToJson(value));
    }
  }
}

bool flat(const Json& j) {
  for (const auto& item : j) {
    if (item.is_structured()) return false;
  }
  return true;
}

/// One line: [1.0, 2.0] or {"from": "a.b", "to": "c.d"}.
std::string inline_(const Json& j) {
  if (!j.is_structured()) return j.dump();
  std::string out = j.is_object() ? "{" : "[";
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) out += ", ";
    if (j.is_object()) out += Json(it.key()).dump() + ": ";
    out += it->dump();
  }
  return out + (j.is_object() ? "}" : "]");
}

/// Two-space indentation; flat arrays (vectors, matrix rows) and short flat objects (plugs)
/// stay on one line.
void print(const Json& j, int indent, std::string& out) {
  constexpr std::size_t kLine = 100;
  if (!j.is_structured() || j.empty() ||
      (flat(j) && (j.is_array() || inline_(j).size() + static_cast<std::size_t>(indent) < kLine))) {
    out += inline_(j);
    return;
  }
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += pad;
    if (object) out += Json(it.key()).dump() + ": ";
    print(*it, indent + 2, out);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += std::string(static_cast<std::size_t>(indent), ' ') + (object ? "}" : "]");
}

}  // namespace

GraphCapture captureGraph(const Graph& graph) {
  GraphCapture c;
  c.name = graph.name;
  c.period = graph.period;
  for (const Entity* e : graph.pool.entities()) {
    GraphCapture::EntityState state{e->name(), e->className(), e->currentParams(), {}};
    for (const SignalBase* s : e->signals()) {
      if (s->status() == SignalStatus::Constant) state.constants.emplace_back(s->name(), s->peek());
    }
    c.entities.push_back(std::move(state));
  }
  for (const auto& edge : graphEdges(graph.pool)) {
    if (!graph.pool.signal(edge.to).managed()) c.plugs.emplace_back(edge.from, edge.to);
  }
  c.evaluate = graph.scheduler.extraSignals();
  return c;
}

std::string writeDescriptor(const GraphCapture& graph, const Factory& factory) {
  std::set<std::string> plugins;
  Json entities = Json::array();
  Json set = Json::object();
  for (const auto& e : graph.entities) {
    if (factory.has(e.type)) plugins.insert(factory.entry(e.type).plugin);
    Json item = {{"name", e.name}, {"type", e.type}};
    if (!e.params.empty()) item["params"] = ordered(paramsToJson(e.params));
    entities.push_back(std::move(item));
    writeConstants(e, factory, set);
  }
  Json plugs = Json::array();
  for (const auto& [from, to] : graph.plugs) plugs.push_back({{"from", from}, {"to", to}});
  Json out;
  out["name"] = graph.name;
  out["period"] = graph.period;
  out["plugins"] = std::vector<std::string>(plugins.begin(), plugins.end());
  out["entities"] = entities;
  if (!plugs.empty()) out["plugs"] = plugs;
  if (!set.empty()) out["set"] = set;
  if (!graph.evaluate.empty()) out["evaluate"] = graph.evaluate;
  std::string text;
  print(out, 0, text);
  return text + "\n";
}

std::string exportDescriptor(const Graph& graph, const Factory& factory) {
  return writeDescriptor(captureGraph(graph), factory);
}

}  // namespace sot
