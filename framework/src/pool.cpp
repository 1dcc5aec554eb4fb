#include "sot/pool.hpp"

#include <algorithm>

#include "sot/error.hpp"

namespace sot {

Pool::~Pool() { clear(); }

void Pool::checkName(const std::string& name) {
  auto ok = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  };
  if (name.empty() || !std::all_of(name.begin(), name.end(), ok)) {
    throw Error(ErrorCode::InvalidArgument,
                "invalid entity name '" + name +
                    "': use letters, digits, '_' and '-' only (a '.' separates entity and signal)");
  }
}

Entity& Pool::add(std::unique_ptr<Entity> entity) {
  if (!entity) throw Error(ErrorCode::InvalidArgument, "cannot add a null entity");
  checkName(entity->name());
  if (byName_.count(entity->name()) != 0) {
    throw Error(ErrorCode::AlreadyExists,
                "an entity named '" + entity->name() + "' already exists");
  }
  Entity* raw = entity.get();
  raw->pool_ = this;
  byName_.emplace(raw->name(), std::move(entity));
  order_.push_back(raw);
  ++generation_;
  return *raw;
}

Entity& Pool::create(const Factory& factory, const std::string& type, const std::string& name) {
  checkName(name);
  if (byName_.count(name) != 0) {
    throw Error(ErrorCode::AlreadyExists, "an entity named '" + name + "' already exists");
  }
  return add(factory.create(type, name));
}

void Pool::remove(const std::string& name) {
  auto it = byName_.find(name);
  if (it == byName_.end()) throw Error(ErrorCode::NotFound, "no entity named '" + name + "'");
  order_.erase(std::remove(order_.begin(), order_.end(), it->second.get()), order_.end());
  byName_.erase(it);
  ++generation_;
}

void Pool::clear() {
  // Newest first, so that entities built on older ones go before them.
  while (!order_.empty()) {
    Entity* last = order_.back();
    order_.pop_back();
    byName_.erase(last->name());
  }
  ++generation_;
}

Entity* Pool::find(const std::string& name) const {
  auto it = byName_.find(name);
  return it == byName_.end() ? nullptr : it->second.get();
}

Entity& Pool::entity(const std::string& name) const {
  if (Entity* e = find(name)) return *e;
  throw Error(ErrorCode::NotFound, "no entity named '" + name + "'");
}

SignalBase& Pool::signal(const std::string& path) const {
  std::size_t dot = path.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == path.size()) {
    throw Error(ErrorCode::InvalidArgument,
                "invalid signal name '" + path + "': expected 'entity.signal'");
  }
  return entity(path.substr(0, dot)).signal(path.substr(dot + 1));
}

void Pool::plug(const std::string& from, const std::string& to) {
  SignalBase& src = signal(from);
  signal(to).plug(src);
  ++generation_;
}

}  // namespace sot
