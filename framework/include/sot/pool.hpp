#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sot/entity.hpp"
#include "sot/factory.hpp"

namespace sot {

/// Every entity of a graph, by name. Owns the entities; deleting one unplugs the inputs that
/// read from it (they fall back to their constants or report "unplugged").
class Pool {
 public:
  Pool() = default;
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool();

  /// Takes ownership. Throws sot::Error on an invalid or duplicate name.
  Entity& add(std::unique_ptr<Entity> entity);
  Entity& create(const Factory& factory, const std::string& type, const std::string& name);
  /// Throws sot::Error (NotFound) on an unknown name.
  void remove(const std::string& name);
  void clear();

  Entity* find(const std::string& name) const;
  /// Throws sot::Error (NotFound) naming the entity.
  Entity& entity(const std::string& name) const;
  /// "entity.signal"; throws sot::Error naming what is missing.
  SignalBase& signal(const std::string& path) const;
  /// Plugs output `from` into input `to`, both as "entity.signal".
  void plug(const std::string& from, const std::string& to);

  /// Incremented by every change made through the pool (add, remove, clear, plug), so that a
  /// compiled schedule can tell it is stale.
  std::uint64_t generation() const { return generation_; }
  /// Incremented whenever an entity of the pool adds or removes a signal after its creation (a
  /// SOT's push and remove do), so that whoever holds signal pointers can look them up again.
  std::uint64_t signalChanges() const { return signalChanges_; }

  /// In creation order.
  const std::vector<Entity*>& entities() const { return order_; }
  std::size_t size() const { return order_.size(); }

  /// Checks an entity name: non-empty, letters, digits, '_' and '-' only.
  static void checkName(const std::string& name);

 private:
  // Declared first so that it outlives the entities, whose signals count their removal here.
  std::uint64_t signalChanges_ = 0;
  std::map<std::string, std::unique_ptr<Entity>> byName_;
  std::vector<Entity*> order_;
  std::uint64_t generation_ = 0;
  friend class Entity;
};

}  // namespace sot
