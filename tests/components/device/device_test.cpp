// Device through its plugin and a scheduler: joint and free-flyer integration against closed
// forms, limits, acceleration mode, the fault latch, params and commands.
#include <limits>

#include "device_fixture.hpp"

namespace sot::test {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();

TEST_F(DeviceTest, JointsIntegrateTheVelocityOverEachPeriod) {
  const Eigen::Vector4d q0(0.1, -0.2, 0.3, 0.0), u(0.5, -1.0, 0.25, 2.0);
  device(params(4, false, q0));
  pool_.signal("robot.control").setValue(Value(Vector(u)));
  scheduler_.compile();
  const double dt = 1e-3;
  ASSERT_TRUE(run(0, 250, dt)) << fault_;
  EXPECT_LT((state() - (q0 + 250 * dt * u)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(velocity(), Vector(u));
  EXPECT_EQ(pool_.signal("robot.state").time(), 249);
  // The `period` param overrides the loop's.
  Params p = params(4, false, q0);
  p.set("period", 0.01);
  Entity& slow = pool_.create(factory_, "Device", "slow");
  slow.applyParams(p);
  slow.signal("control").setValue(Value(Vector(u)));
  scheduler_.compile();
  ASSERT_TRUE(run(250, 260, dt)) << fault_;
  EXPECT_LT((slow.signal("state").peek().asVector() - (q0 + 10 * 0.01 * u)).norm(), 1e-14);
}

TEST_F(DeviceTest, AFreeFlyerTurningAboutAnAxisStaysInPlace) {
  Eigen::VectorXd q0(8);
  q0 << 0.5, -1.0, 0.8, 0.2, -0.4, 1.0, 0.3, -0.3;
  device(params(8, true, q0));
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const double rate = 1.7, dt = 2e-3;
  Vector u = Vector::Zero(8);
  u.segment<3>(3) = rate * axis;
  pool_.signal("robot.control").setValue(Value(u));
  scheduler_.compile();
  ASSERT_TRUE(run(0, 1500, dt)) << fault_;  // 3 s, past several turns of roll-pitch-yaw
  const Vector q = state();
  EXPECT_LT((q.head<3>() - q0.head<3>()).norm(), 1e-13);
  const Eigen::Matrix3d expected = rotationFromRpy(q0[3], q0[4], q0[5]) *
                                   Eigen::AngleAxisd(rate * 1500 * dt, axis).toRotationMatrix();
  EXPECT_LT((rotationFromRpy(q[3], q[4], q[5]) - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(q.tail<2>(), q0.tail<2>());
}

TEST_F(DeviceTest, AScrewMotionFollowsItsHelix) {
  // Body velocity (vx, 0, vz) turning at w about the body z: in the start frame the base runs
  // on the helix (vx/w sin wt, vx/w (1 - cos wt), vz t) and has turned by Rz(wt).
  Eigen::VectorXd q0(6);
  q0 << 1.0, 2.0, 0.5, 0.1, 0.2, -0.3;
  device(params(6, true, q0));
  const double vx = 0.8, vz = 0.1, w = 2.5, dt = 1e-3;
  Vector u(6);
  u << vx, 0, vz, 0, 0, w;
  pool_.signal("robot.control").setValue(Value(u));
  scheduler_.compile();
  ASSERT_TRUE(run(0, 2000, dt)) << fault_;
  const double t = 2000 * dt;
  const Eigen::Matrix3d R0 = rotationFromRpy(q0[3], q0[4], q0[5]);
  const Eigen::Vector3d p =
      q0.head<3>() +
      R0 * Eigen::Vector3d(vx / w * std::sin(w * t), vx / w * (1 - std::cos(w * t)), vz * t);
  const Vector q = state();
  EXPECT_LT((q.head<3>() - p).norm(), 1e-12);
  const Eigen::Matrix3d R = R0 * Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitZ());
  EXPECT_LT((rotationFromRpy(q[3], q[4], q[5]) - R).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(DeviceTest, AnyConstantBodyTwistIsTheExponentialOverManyTicks) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd q0(6);
  q0 << n(rng_), n(rng_), n(rng_), 0.4, 1.2, -2.0;
  device(params(6, true, q0));
  const Eigen::Vector3d v(n(rng_), n(rng_), n(rng_)), w(n(rng_), n(rng_), n(rng_));
  Vector u(6);
  u << v, w;
  pool_.signal("robot.control").setValue(Value(u));
  scheduler_.compile();
  const double dt = 5e-3;
  ASSERT_TRUE(run(0, 400, dt)) << fault_;
  const Eigen::Matrix4d expected = poseOf(q0) * expm(twistMatrix(v, w) * (400 * dt));
  EXPECT_LT((poseOf(state()) - expected).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_EQ(velocity(), u) << "the body twist, in the base frame";
}

TEST_F(DeviceTest, JointsStopAtTheirBoundsAndVelocitiesAreSaturated) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(9);
  device(params(9, true, q0));
  Vector u(9);
  u << 1, 0, 0, 0, 0, 0.5, 3.0, -3.0, 0.2;
  Vector lower(9), upper(9), vmax(9);
  // The free flyer's entries are skipped, whatever they hold.
  lower << -kMax, -kMax, -kMax, -kMax, -kMax, -kMax, -1.0, -0.1, -1.0;
  upper << 0.01, kMax, kMax, kMax, kMax, 0.01, 0.05, 1.0, 1.0;
  vmax << 0.0, kMax, kMax, kMax, kMax, 0.0, 2.0, 1.0, 1.0;
  for (auto [name, v] : {std::pair{"lowerJl", &lower}, {"upperJl", &upper}, {"upperVl", &vmax}}) {
    pool_.signal(std::string("robot.") + name).setValue(Value(*v));
  }
  pool_.signal("robot.control").setValue(Value(u));
  scheduler_.compile();
  const double dt = 0.01;
  ASSERT_TRUE(run(0, 1, dt)) << fault_;
  EXPECT_EQ(velocity().tail<3>(), Eigen::Vector3d(2.0, -1.0, 0.2)) << "velocity bounds";
  EXPECT_NEAR(state()[6], 0.02, 1e-16);
  ASSERT_TRUE(run(1, 100, dt)) << fault_;
  const Vector q = state();
  EXPECT_EQ(q[6], 0.05) << "stopped at upperJl";
  EXPECT_EQ(q[7], -0.1) << "stopped at lowerJl";
  EXPECT_NEAR(q[8], 0.2, 1e-14) << "free";
  EXPECT_EQ(velocity().tail<3>(), Eigen::Vector3d(0.0, 0.0, 0.2)) << "stopped joints rest";
  // The free flyer ignores the bounds: 1 m/s forward while turning at 0.5 rad/s for 1 s.
  EXPECT_EQ(velocity().head<6>(), u.head<6>());
  EXPECT_NEAR(q[0], 2.0 * std::sin(0.5), 1e-13);
  EXPECT_NEAR(q[1], 2.0 * (1.0 - std::cos(0.5)), 1e-13);
  EXPECT_NEAR(q[5], 0.5, 1e-13);
}

TEST_F(DeviceTest, AccelerationModeIntegratesTwice) {
  // Semi-implicit Euler: v_k = v0 + k a dt, q_N = q0 + N dt v0 + a dt^2 N (N + 1) / 2, which
  // is the continuous q0 + v0 t + a t^2 / 2 plus a dt t / 2.
  const Eigen::Vector3d q0(0.1, 0.2, 0.3), v0(1.0, 0.0, -1.0), a(2.0, -4.0, 0.5);
  Params p = params(3, false, q0);
  p.set("control_type", std::string("acceleration"));
  p.set("velocity", Vector(v0));
  device(p);
  pool_.signal("robot.control").setValue(Value(Vector(a)));
  scheduler_.compile();
  const double dt = 1e-3;
  const int N = 800;
  ASSERT_TRUE(run(0, N, dt)) << fault_;
  const double t = N * dt;
  EXPECT_LT((velocity() - (v0 + a * t)).norm(), 1e-13);
  const Eigen::Vector3d discrete = q0 + N * dt * v0 + a * (dt * dt * N * (N + 1) / 2.0);
  EXPECT_LT((state() - discrete).norm(), 1e-13);
  const Eigen::Vector3d continuous = q0 + v0 * t + a * (t * t / 2);
  EXPECT_LT((state() - continuous - a * (dt * t / 2)).norm(), 1e-13);
}

TEST_F(DeviceTest, ANonFiniteControlLatchesAFaultAndTheDeviceHolds) {
  device(params(3, false, Eigen::Vector3d(1, 2, 3)));
  auto& control = static_cast<Input<Vector>&>(pool_.signal("robot.control"));
  control.setConstant(Eigen::Vector3d(0.5, 0.5, 0.5));  // setValue refuses NaN: bypass it
  scheduler_.compile();
  ASSERT_TRUE(run(0, 2, 0.1)) << fault_;
  const Vector before = state();
  EXPECT_EQ(velocity(), Vector(Eigen::Vector3d::Constant(0.5)));
  control.setConstant(Eigen::Vector3d(0.5, std::nan(""), 0.5));
  EXPECT_FALSE(run(2, 3, 0.1));
  EXPECT_EQ(fault_,
            "signal robot.control: control[1] = nan is not finite; the robot holds its state "
            "until the fault is cleared");
  const Fault& f = scheduler_.lastFault();
  EXPECT_STREQ(f.entity.data(), "robot");
  EXPECT_STREQ(f.signal.data(), "control");
  EXPECT_EQ(f.tick, 2);
  // The safe action: q holds, v = 0, stamped with the tick.
  EXPECT_EQ(state(), before);
  EXPECT_EQ(velocity(), Vector(Vector::Zero(3)));
  EXPECT_EQ(pool_.signal("robot.velocity").time(), 2);
  EXPECT_FALSE(run(3, 4, 0.1)) << "latched";
  EXPECT_EQ(state(), before);
  EXPECT_EQ(pool_.signal("robot.state").time(), 3);
  control.setConstant(Eigen::Vector3d(0.5, 0.5, 0.5));
  scheduler_.clearFault();
  ASSERT_TRUE(run(4, 5, 0.1)) << fault_;
  EXPECT_LT((state() - (before + Eigen::Vector3d::Constant(0.05))).norm(), 1e-15);
}

TEST_F(DeviceTest, WrongSizesAreRefusedAtCompileAndFaultWhenSetAfter) {
  device(params(3, false));
  pool_.signal("robot.control").setValue(Value(Vector(Vector::Zero(2))));
  EXPECT_EQ(messageOf([&] { scheduler_.compile(); }),
            "signal robot.control: has size 2, expected 3 (nv)");
  pool_.signal("robot.control").setValue(Value(Vector(Vector::Zero(3))));
  scheduler_.compile();
  pool_.signal("robot.upperVl").setValue(Value(Vector(Vector::Zero(4))));
  EXPECT_FALSE(run(0, 1, 0.1));
  EXPECT_EQ(fault_, "signal robot.upperVl: size 4, expected 3 (nv) or 0 (no limit)");
}

TEST_F(DeviceTest, ResetGoesBackToTheConfiguredState) {
  device(params(3, false, Eigen::Vector3d(1, 2, 3)));
  pool_.signal("robot.control").setValue(Value(Vector(Eigen::Vector3d(1, 0, -1))));
  scheduler_.compile();
  ASSERT_TRUE(run(0, 10, 0.1)) << fault_;
  EXPECT_NE(state(), Vector(Eigen::Vector3d(1, 2, 3)));
  pool_.entity("robot").call("setControlInputType", {Value(std::string("acceleration"))});
  pool_.entity("robot").reset();
  EXPECT_EQ(state(), Vector(Eigen::Vector3d(1, 2, 3)));
  EXPECT_EQ(velocity(), Vector(Vector::Zero(3)));
  EXPECT_EQ(pool_.entity("robot").call("getControlInputType", {}).asString(), "velocity");
  EXPECT_EQ(pool_.signal("robot.control").peek().asVector(), Vector(Eigen::Vector3d(1, 0, -1)))
      << "inputs are the graph's";
  ASSERT_TRUE(run(10, 11, 0.1)) << fault_;
  EXPECT_LT((state() - Eigen::Vector3d(1.1, 2, 2.9)).norm(), 1e-15);
}

}  // namespace
}  // namespace sot::test
