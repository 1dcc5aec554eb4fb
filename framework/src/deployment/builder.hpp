#pragma once

#include "descriptor.hpp"
#include "sot/factory.hpp"
#include "sot/plugin_loader.hpp"

namespace sot::deployment {

/// Turns an expanded descriptor into a compiled Graph, reporting every problem it finds. The
/// graph is meaningful only when no problem was reported.
class Builder {
 public:
  Builder(Factory& factory, PluginLoader& plugins, const std::string& root, Diagnostics& diags)
      : factory_(factory), plugins_(plugins), root_(root), diags_(diags) {}

  std::unique_ptr<Graph> build(const Descriptor& d);

 private:
  void loadPlugins(const Descriptor& d);
  void createEntities(const Descriptor& d, Graph& g);
  /// Lets each entity connect to those its parameters name (Entity::resolve).
  void resolveEntities(const Descriptor& d, Graph& g);
  bool readParams(const EntityDecl& e, const FactoryEntry& type, Params& out);
  void plug(const PlugDecl& p, Graph& g);
  void set(const SetDecl& s, Graph& g);
  /// Resolves a command and converts its arguments, reporting what is wrong.
  bool checkCommand(const CommandDecl& c, Graph& g, ValueList& args);
  void runCommand(const CommandDecl& c, Graph& g, const ValueList& args);
  void evaluate(const SignalDecl& s, Graph& g);
  void compile(const Descriptor& d, Graph& g);
  /// Entity::validate on the graph built so far, each issue placed where the signal at fault
  /// was set or plugged, else at its entity's declaration.
  void validate(const Descriptor& d, Graph& g);
  /// The signal at `path` ("entity.signal"), or null after reporting why.
  SignalBase* find(const Graph& g, const Origin& at, const std::string& sub,
                   const std::string& path);
  Entity* findEntity(const Graph& g, const Origin& at, const std::string& sub,
                     const std::string& name);

  Factory& factory_;
  PluginLoader& plugins_;
  const std::string& root_;
  Diagnostics& diags_;
  /// Entities declared but not created (already reported): plugs to them are not reported again.
  std::set<std::string> failed_;
  std::map<std::string, const EntityDecl*> declared_;
  std::map<std::string, const PlugDecl*> pluggedInputs_;
  std::map<std::string, const SetDecl*> setSignals_;
  /// Signals whose set was refused (already reported): not reported again by validate().
  std::set<std::string> failedSets_;
};

}  // namespace sot::deployment
