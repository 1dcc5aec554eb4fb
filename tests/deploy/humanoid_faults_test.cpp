// A fault injected into each kind of entity of the default deployment (deploy/humanoid.json), run
// in batch: the clock goes on, the fault is latched naming the entity and the signal, the device
// holds, reporting allocates nothing, and clearing the fault once its cause is gone resumes.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>
#include <string>
#include <vector>

#include "../rt/alloc_counter.hpp"

namespace sot::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Injection {
  const char* what;
  const char* entity;
  const char* signal;
  const char* message;  ///< a fragment of the fault's message
  std::function<void(Graph&)> inject;
  std::function<void(Graph&)> restore;
};

/// Sets a constant on an input without the value checks (setValue refuses non-finite numbers).
template <class T>
void force(Graph& g, const std::string& path, const T& value) {
  static_cast<Input<T>&>(g.pool.signal(path)).setConstant(value);
}

std::vector<Injection> injections() {
  return {
      {"a feature fed a wrong-size input", "posture_feature", "posture", "expected size",
       [](Graph& g) { g.pool.signal("posture_feature.posture").setValue(Value(Vector(3))); },
       [](Graph& g) {
         g.pool.signal("posture_feature.posture")
             .setValue(g.pool.signal("dynamic.position").peek());
       }},
      {"a task whose feature's jacobian has the wrong rows", "right_hand",
       "jacobian_right_hand_feature", "feature right_hand_feature: jacobian has 5 rows",
       [](Graph& g) {
         const Matrix j = g.pool.signal("right_hand_feature.jacobian").peek().asMatrix();
         force(g, "right_hand.jacobian_right_hand_feature", Matrix(j.topRows(5)));
       },
       [](Graph& g) {
         g.pool.plug("right_hand_feature.jacobian", "right_hand.jacobian_right_hand_feature");
       }},
      {"the SOT with a non-finite Jacobian", "sot", "control", "task com: jacobian is not finite",
       [](Graph& g) {
         // Upstream of the solver: the com task stacks it into the Jacobian the SOT reads.
         Matrix j = g.pool.signal("com_feature.jacobian").peek().asMatrix();
         j(0, 0) = kNaN;
         force(g, "com.jacobian_com_feature", j);
       },
       [](Graph& g) { g.pool.plug("com_feature.jacobian", "com.jacobian_com_feature"); }},
      {"the device with a non-finite control", "device", "control", "is not finite",
       [](Graph& g) {
         Vector u = g.pool.signal("sot.control").peek().asVector();
         u[7] = kNaN;
         force(g, "device.control", u);
       },
       [](Graph& g) { g.pool.plug("sot.control", "device.control"); }},
      {"an operator fed a short input", "hand_position", "sin", "the selection [0, 3) needs 3",
       [](Graph& g) { force(g, "hand_position.sin", Vector(Vector::Zero(2))); },
       [](Graph& g) { g.pool.plug("hand_pose.sout", "hand_position.sin"); }},
      {"the dynamic with a wrong-size position", "dynamic", "position", "expected",
       [](Graph& g) {
         const Eigen::Index nv = g.pool.signal("device.state").peek().asVector().size();
         force(g, "dynamic.position", Vector(Vector::Zero(nv - 1)));
       },
       [](Graph& g) { g.pool.plug("device.state", "dynamic.position"); }},
  };
}

class HumanoidFaults : public ::testing::Test {
 protected:
  std::unique_ptr<Graph> load() {
    return loader_.loadFile(std::string(SOT_TEST_SOURCE_DIR) + "/deploy/humanoid.json");
  }
  static Vector vectorOf(Runtime& rt, const char* path) {
    return rt.execute([&](Graph& g) { return g.pool.signal(path).peek().asVector(); });
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_, DeploymentOptions{SOT_TEST_SOURCE_DIR}};
};

TEST_F(HumanoidFaults, EachKindOfEntityLatchesItsFaultWhileTheDeviceHoldsAndTheClockGoesOn) {
  for (const Injection& c : injections()) {
    SCOPED_TRACE(c.what);
    Runtime rt(load());
    ASSERT_TRUE(rt.runBatch(20)) << faultText(rt.status().fault);
    const Vector held = vectorOf(rt, "device.state");
    rt.execute([&](Graph& g) { c.inject(g); });
    const AllocWindow window;
    EXPECT_FALSE(rt.runBatch(10));
    EXPECT_EQ(window.delta().total(), 0u) << "reporting and holding allocate nothing";
    const RuntimeStatus s = rt.status();
    EXPECT_EQ(s.tick, 30) << "the clock goes on";
    ASSERT_TRUE(s.faulted);
    EXPECT_EQ(s.fault.tick, 20);
    EXPECT_STREQ(s.fault.entity.data(), c.entity);
    EXPECT_STREQ(s.fault.signal.data(), c.signal);
    EXPECT_NE(std::string(s.fault.message.data()).find(c.message), std::string::npos)
        << s.fault.message.data();
    EXPECT_EQ(vectorOf(rt, "device.state"), held) << "the device holds its state";
    EXPECT_EQ(vectorOf(rt, "device.velocity"), Vector(Vector::Zero(held.size())));
    const Fault described =
        rt.execute([&](Graph& g) { return g.pool.entity(c.entity).describe().fault; });
    EXPECT_STREQ(described.signal.data(), c.signal) << "entity.describe names it";
    rt.execute([&](Graph& g) { c.restore(g); });
    EXPECT_FALSE(rt.runBatch(1)) << "latched until cleared";
    ASSERT_TRUE(rt.clearFault());
    EXPECT_TRUE(rt.runBatch(10)) << faultText(rt.status().fault);
    EXPECT_EQ(rt.status().tick, 41);
    EXPECT_FALSE(rt.execute([&](Graph& g) { return g.pool.entity(c.entity).faulted(); }));
  }
}

}  // namespace
}  // namespace sot::test
