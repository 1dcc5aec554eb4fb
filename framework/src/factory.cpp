#include "sot/factory.hpp"

#include "sot/error.hpp"

namespace sot {

void Factory::add(const std::string& type, const std::string& plugin, const std::string& doc,
                  Creator creator, ParamSchema params) {
  auto it = entries_.find(type);
  if (it != entries_.end()) {
    throw Error(ErrorCode::AlreadyExists, "entity type '" + type +
                                              "' is already registered by plugin '" +
                                              it->second.entry.plugin + "'");
  }
  entries_.emplace(type, Item{{type, plugin, doc, std::move(params)}, std::move(creator)});
}

void Factory::throwUnknown(const std::string& type) const {
  std::string known;
  for (const auto& [key, item] : entries_) known += (known.empty() ? "" : ", ") + key;
  throw Error(ErrorCode::NotFound, "unknown entity type '" + type + "' (known types: " +
                                       (known.empty() ? "none, load a plugin first" : known) + ")");
}

const FactoryEntry& Factory::entry(const std::string& type) const {
  auto it = entries_.find(type);
  if (it == entries_.end()) throwUnknown(type);
  return it->second.entry;
}

std::unique_ptr<Entity> Factory::create(const std::string& type, const std::string& name) const {
  auto it = entries_.find(type);
  if (it == entries_.end()) throwUnknown(type);
  std::unique_ptr<Entity> entity;
  try {
    entity = it->second.creator(name);
  } catch (const Error& e) {
    throw Error(e.code(), "creating " + type + " '" + name + "': " + e.what());
  } catch (const std::exception& e) {
    throw Error(ErrorCode::Internal, "creating " + type + " '" + name + "': " + e.what());
  }
  if (!entity) {
    throw Error(ErrorCode::Internal,
                "creating " + type + " '" + name + "': the type's creator returned nothing");
  }
  entity->type_ = type;
  if (entity->doc_.empty()) entity->doc_ = it->second.entry.doc;
  return entity;
}

std::vector<FactoryEntry> Factory::list() const {
  std::vector<FactoryEntry> out;
  out.reserve(entries_.size());
  for (const auto& [key, item] : entries_) out.push_back(item.entry);
  return out;
}

}  // namespace sot
