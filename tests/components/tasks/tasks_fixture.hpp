// A pool with the tasks plugin linked in, and helpers to build features and read signals.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <sot/error.hpp>
#include <sot/plugin.hpp>
#include <sot/pool.hpp>
#include <sot/scheduler.hpp>
#include <string>

#include "test_features.hpp"

SOT_PLUGIN_DECLARE(tasks);

namespace sot::test {

class TasksTest : public ::testing::Test {
 protected:
  TasksTest() { registerPlugin(factory_, "tasks", &sot_plugin_register_tasks); }

  ConstantFeature& constant(const std::string& name, const Vector& e, const Matrix& j,
                            const Vector& edot, bool withErrordot = true) {
    auto f = std::make_unique<ConstantFeature>(name, withErrordot);
    f->set(e, j, edot);
    return static_cast<ConstantFeature&>(pool_.add(std::move(f)));
  }

  Entity& create(const std::string& type, const std::string& name) {
    return pool_.create(factory_, type, name);
  }

  Vector vec(const std::string& path, Time t) { return pool_.signal(path).read(t).asVector(); }
  Matrix mat(const std::string& path, Time t) { return pool_.signal(path).read(t).asMatrix(); }
  double num(const std::string& path, Time t) { return pool_.signal(path).read(t).asDouble(); }

  Factory factory_;
  Pool pool_;
  std::mt19937 rng_{20240611};
};

/// The error code of what f throws, and its message in `message`.
template <class F>
ErrorCode codeOf(F&& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  ADD_FAILURE() << "nothing thrown";
  return ErrorCode::Internal;
}

}  // namespace sot::test
