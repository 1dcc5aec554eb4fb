#pragma once

#include <sot/entity.hpp>

namespace sot::test {

/// The smallest entity a broken plugin can register: only its type name matters to the tests.
class BrokenEntity : public Entity {
 public:
  using Entity::Entity;
};

}  // namespace sot::test
