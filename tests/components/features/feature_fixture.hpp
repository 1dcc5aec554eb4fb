#pragma once

#include <gtest/gtest.h>

#include <sot/error.hpp>
#include <sot/plugin.hpp>
#include <sot/pool.hpp>
#include <string>

#include "chain.hpp"

SOT_PLUGIN_DECLARE(features);

namespace sot::features::test {

/// A factory with the features plugin linked in, and a pool to create features in. Outputs are
/// read at a new time on every call, so each read sees the values set just before.
class FeatureTest : public ::testing::Test {
 protected:
  FeatureTest() { registerPlugin(factory_, "features", &sot_plugin_register_features); }

  Entity& make(const std::string& type, const std::string& name, const Params& params = {}) {
    Entity& e = pool_.create(factory_, type, name);
    e.applyParams(params);
    return e;
  }
  static void set(Entity& e, const std::string& signal, const Value& v) {
    e.signal(signal).setValue(v);
  }
  Vector vec(Entity& e, const std::string& signal) {
    return e.signal(signal).read(++t_).asVector();
  }
  Matrix mat(Entity& e, const std::string& signal) {
    return e.signal(signal).read(++t_).asMatrix();
  }
  /// d(error)/dv at q by central differences along each coordinate of v, `setAt(q)` feeding the
  /// feature its inputs at q.
  template <class SetAt>
  Matrix errorJacobianFd(Entity& f, const Chain& chain, const Vector& q, SetAt&& setAt,
                         double h = 1e-6) {
    Matrix fd;
    for (int k = 0; k < chain.nv(); ++k) {
      const Vector d = centralDifference(
          [&](double s) {
            setAt(chain.move(q, k, s));
            return vec(f, "error");
          },
          h);
      if (k == 0) fd.resize(d.size(), chain.nv());
      fd.col(k) = d;
    }
    setAt(q);
    return fd;
  }

  Factory factory_;
  Pool pool_;
  Time t_ = 0;
};

/// The message of the sot::Error that `f` throws, or "" if it throws none.
template <class F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace sot::features::test
