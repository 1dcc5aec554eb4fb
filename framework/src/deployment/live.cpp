#include <algorithm>
#include <nlohmann/json.hpp>

#include "sot/live_deployment.hpp"

namespace sot {

std::size_t carryOverState(const Graph& from, Graph& to, const std::vector<std::string>& replaced) {
  std::size_t n = 0;
  for (Entity* e : to.pool.entities()) {
    if (std::find(replaced.begin(), replaced.end(), e->name()) != replaced.end()) continue;
    const Entity* old = from.pool.find(e->name());
    if (old == nullptr || old->className() != e->className()) continue;
    for (SignalBase* s : e->signals()) {
      const SignalBase* o = old->findSignal(s->name());
      if (o != nullptr && s->takeStored(*o)) ++n;
    }
  }
  return n;
}

std::string LiveDeployment::exportDescriptor() {
  // Only the copy happens at the boundary; plugin constructors and JSON stay off the loop.
  return writeDescriptor(runtime_.execute([](Graph& g) { return captureGraph(g); }), factory_);
}

void LiveDeployment::load(const std::string& descriptor, const std::string& label,
                          const std::string& baseDir) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto fresh = loader_.loadText(descriptor, label, baseDir);
  auto old = runtime_.replaceGraph(std::move(fresh));
  old.reset();  // destroyed here, off the loop thread
}

namespace {

std::vector<std::string> namedEntities(const std::string& patch) {
  std::vector<std::string> names;
  const nlohmann::json j = nlohmann::json::parse(patch, nullptr, false);
  if (!j.is_object()) return names;
  for (const auto& e : j.value("entities", nlohmann::json::array())) {
    if (e.is_object() && e.contains("name") && e["name"].is_string()) {
      names.push_back(e["name"].get<std::string>());
    }
  }
  return names;
}

}  // namespace

void LiveDeployment::apply(const std::string& patch, const std::string& label,
                           const std::string& baseDir) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::string merged = mergeDescriptors(exportDescriptor(), patch, label);
  auto fresh = loader_.loadText(merged, label + " (merged into the running deployment)", baseDir);
  const std::vector<std::string> replaced = namedEntities(patch);
  auto old = runtime_.replaceGraph(std::move(fresh), [&replaced](const Graph& from, Graph& to) {
    carryOverState(from, to, replaced);
  });
  old.reset();
}

}  // namespace sot
