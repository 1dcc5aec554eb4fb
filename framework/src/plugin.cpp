#include "sot/plugin.hpp"

#include <set>

#include "sot/error.hpp"

namespace sot {

void PluginRegistrar::add(const std::string& type, const std::string& doc, Factory::Creator creator,
                          ParamSchema params) {
  pending_.push_back({type, doc, std::move(creator), std::move(params)});
}

void commitRegistrations(Factory& factory, PluginRegistrar& registrar) {
  std::set<std::string> seen;
  for (const auto& p : registrar.pending_) {
    if (p.type.empty()) {
      throw Error(ErrorCode::PluginError,
                  "plugin '" + registrar.plugin() + "' registers a type with an empty name");
    }
    if (!seen.insert(p.type).second) {
      throw Error(ErrorCode::PluginError,
                  "plugin '" + registrar.plugin() + "' registers type '" + p.type + "' twice");
    }
    if (factory.has(p.type)) {
      std::string owner;
      for (const auto& e : factory.list()) {
        if (e.type == p.type) owner = e.plugin;
      }
      throw Error(ErrorCode::PluginError, "plugin '" + registrar.plugin() + "' registers type '" +
                                              p.type + "', already registered by plugin '" + owner +
                                              "'");
    }
  }
  for (auto& p : registrar.pending_) {
    factory.add(p.type, registrar.plugin(), p.doc, std::move(p.creator), std::move(p.params));
  }
  registrar.pending_.clear();
}

void registerPlugin(Factory& factory, const std::string& plugin, PluginRegisterFn fn) {
  PluginRegistrar registrar(plugin);
  try {
    fn(registrar);
  } catch (const std::exception& e) {
    throw Error(ErrorCode::PluginError,
                "plugin '" + plugin + "': registration failed: " + e.what());
  } catch (...) {
    throw Error(ErrorCode::PluginError,
                "plugin '" + plugin + "': registration failed with a non-standard exception");
  }
  commitRegistrations(factory, registrar);
}

}  // namespace sot
