#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sot/entity.hpp"

namespace sot {

struct FactoryEntry {
  std::string type;
  std::string plugin;
  std::string doc;
  ParamSchema params;
};

/// Builds entities from their type name. Types come from plugins (see plugin.hpp).
class Factory {
 public:
  using Creator = std::function<std::unique_ptr<Entity>(const std::string& name)>;

  /// Throws sot::Error (AlreadyExists) when the type is already registered.
  void add(const std::string& type, const std::string& plugin, const std::string& doc,
           Creator creator, ParamSchema params = {});
  bool has(const std::string& type) const { return entries_.count(type) != 0; }
  /// Throws sot::Error (NotFound) listing the known types.
  std::unique_ptr<Entity> create(const std::string& type, const std::string& name) const;
  /// Throws sot::Error (NotFound) listing the known types.
  const FactoryEntry& entry(const std::string& type) const;
  /// Sorted by type name.
  std::vector<FactoryEntry> list() const;

 private:
  [[noreturn]] void throwUnknown(const std::string& type) const;
  struct Item {
    FactoryEntry entry;
    Creator creator;
  };
  std::map<std::string, Item> entries_;
};

}  // namespace sot
