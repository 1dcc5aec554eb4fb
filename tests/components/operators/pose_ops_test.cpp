// The pose and rotation conversion entities: each against an independent construction, chained
// in round trips through plugged entities, and refusing malformed inputs by name.
#include <pose_ops.hpp>
#include <sot/scheduler.hpp>

#include "operators_test_support.hpp"

namespace sot::test {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;
using Eigen::Vector4d;

Homogeneous homo(const Eigen::Matrix3d& r, const Vector3d& p) {
  Homogeneous m = Homogeneous::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = p;
  return m;
}

Vector pose(const Vector3d& p, const Vector& rotation) {
  Vector v(3 + rotation.size());
  v << p, rotation;
  return v;
}

TEST(PoseConversions, ToVectorsAgainstIndependentConstructions) {
  std::mt19937 rng(21);
  OperatorBench b;
  Entity& rpy = b.create("MatrixHomoToPoseRollPitchYaw", "rpy");
  Entity& quat = b.create("MatrixHomoToPoseQuaternion", "quat");
  Entity& ut = b.create("MatrixHomoToPoseUTheta", "ut");
  Entity& tr = b.create("MatrixHomoToPose", "tr");
  Entity& rot = b.create("HomoToRotation", "rot");
  for (int i = 0; i < 100; ++i) {
    const Homogeneous m = randomPose(rng);
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    const Vector3d p = m.topRightCorner<3, 1>();
    for (Entity* e : {&rpy, &quat, &ut, &tr, &rot}) b.set(*e, "sin", Value(m));
    const Vector v = b.read(rpy).asVector();
    EXPECT_EQ(v.head<3>(), p);
    EXPECT_LT((rpyByAxes(v.tail<3>()) - r).norm(), 1e-14);
    const Vector q = b.read(quat).asVector();
    ASSERT_EQ(q.size(), 7);
    EXPECT_LT((textbookQuaternion(q.tail<4>()) - r).norm(), 1e-14);
    const Vector u = b.read(ut).asVector();
    const AngleAxisd aa(r);
    EXPECT_LT((u.tail<3>() - aa.angle() * aa.axis()).norm(), 1e-12);
    EXPECT_EQ(b.read(tr).asVector(), Vector(p));
    EXPECT_EQ(b.read(rot).asMatrix(), Matrix(r));
  }
  // The order of the quaternion: (qw, qx, qy, qz).
  const double a = 0.8;
  b.set(quat, "sin", Value(homo(AngleAxisd(a, Vector3d::UnitZ()).matrix(), Vector3d::Zero())));
  const Vector q = b.read(quat).asVector();
  EXPECT_NEAR(q(3), std::cos(a / 2), 1e-15);
  EXPECT_NEAR(q(6), std::sin(a / 2), 1e-15);
  EXPECT_NEAR(q(4), 0.0, 1e-15);
  EXPECT_NEAR(q(5), 0.0, 1e-15);
}

TEST(PoseConversions, FromVectorsAgainstIndependentConstructions) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  OperatorBench b;
  Entity& rpy = b.create("PoseRollPitchYawToMatrixHomo", "rpy");
  Entity& quat = b.create("PoseQuaternionToMatrixHomo", "quat");
  Entity& ut = b.create("PoseUThetaToMatrixHomo", "ut");
  Entity& rpyUt = b.create("PoseRollPitchYawToPoseUTheta", "rpyUt");
  for (int i = 0; i < 100; ++i) {
    const Vector3d p(u(rng), u(rng), u(rng)), angles(u(rng), u(rng), u(rng));
    b.set(rpy, "sin", Value(pose(p, angles)));
    EXPECT_LT((b.read(rpy).asHomogeneous() - homo(rpyByAxes(angles), p)).norm(), 1e-14);
    const Vector4d q(u(rng), u(rng), u(rng), u(rng));
    b.set(quat, "sin", Value(pose(p, q)));
    EXPECT_LT((b.read(quat).asHomogeneous() - homo(textbookQuaternion(q.normalized()), p)).norm(),
              1e-14);
    const Vector3d axis = randomUnit(rng);
    b.set(ut, "sin", Value(pose(p, 2.0 * axis)));
    EXPECT_LT((b.read(ut).asHomogeneous() - homo(AngleAxisd(2.0, axis).matrix(), p)).norm(), 1e-14);
    b.set(rpyUt, "sin", Value(pose(p, angles)));
    const Vector out = b.read(rpyUt).asVector();
    EXPECT_EQ(out.head<3>(), p);
    EXPECT_LT(
        (AngleAxisd(out.tail<3>().norm(), out.tail<3>().normalized()).matrix() - rpyByAxes(angles))
            .norm(),
        1e-13);
  }
}

TEST(RotationConversions, EachAgainstIndependentConstructions) {
  std::mt19937 rng(23);
  OperatorBench b;
  Entity& toRpy = b.create("MatrixToRPY", "toRpy");
  Entity& fromRpy = b.create("RPYToMatrix", "fromRpy");
  Entity& toQuat = b.create("MatrixToQuaternion", "toQuat");
  Entity& fromQuat = b.create("QuaternionToMatrix", "fromQuat");
  Entity& toUt = b.create("MatrixToUTheta", "toUt");
  Entity& utQuat = b.create("UThetaToQuaternion", "utQuat");
  Entity& rpyQuat = b.create("RPYToQuaternion", "rpyQuat");
  Entity& quatRpy = b.create("QuaternionToRPY", "quatRpy");
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d r = randomRotation(rng);
    const AngleAxisd aa(r);
    const Vector3d ut = aa.angle() * aa.axis();
    for (Entity* e : {&toRpy, &toQuat, &toUt}) b.set(*e, "sin", Value(Matrix(r)));
    const Vector rpy = b.read(toRpy).asVector();
    EXPECT_LT((rpyByAxes(rpy) - r).norm(), 1e-14);
    b.set(fromRpy, "sin", Value(rpy));
    EXPECT_LT((b.read(fromRpy).asMatrix() - r).norm(), 1e-14);
    const Vector q = b.read(toQuat).asVector();
    EXPECT_LT((textbookQuaternion(q) - r).norm(), 1e-14);
    b.set(fromQuat, "sin", Value(q));
    EXPECT_LT((b.read(fromQuat).asMatrix() - r).norm(), 1e-14);
    EXPECT_LT((b.read(toUt).asVector() - ut).norm(), 1e-12);
    b.set(utQuat, "sin", Value(Vector(ut)));
    EXPECT_LT((b.read(utQuat).asVector() - q).norm(), 1e-14);
    b.set(rpyQuat, "sin", Value(rpy));
    EXPECT_LT((b.read(rpyQuat).asVector() - q).norm(), 1e-14);
    b.set(quatRpy, "sin", Value(q));
    EXPECT_LT((b.read(quatRpy).asVector() - rpy).norm(), 1e-12);
  }
}

TEST(PoseConversions, RoundTripThroughPluggedEntitiesNearSingularities) {
  std::mt19937 rng(24);
  OperatorBench b;
  // Homo -> RPY pose -> Homo -> quaternion pose -> Homo -> theta-u pose -> Homo.
  const char* chain[] = {"MatrixHomoToPoseRollPitchYaw", "PoseRollPitchYawToMatrixHomo",
                         "MatrixHomoToPoseQuaternion",   "PoseQuaternionToMatrixHomo",
                         "MatrixHomoToPoseUTheta",       "PoseUThetaToMatrixHomo"};
  for (int i = 0; i < 6; ++i) {
    b.create(chain[i], "e" + std::to_string(i));
    if (i > 0) {
      b.pool.plug("e" + std::to_string(i - 1) + ".sout", "e" + std::to_string(i) + ".sin");
    }
  }
  Entity& first = b.pool.entity("e0");
  Entity& last = b.pool.entity("e5");
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < 300; ++i) {
    Homogeneous m = randomPose(rng);
    if (i % 3 == 1) {  // pitch at or within 1e-9 of +-pi/2
      const Vector3d rpy(angle(rng), (i % 2 ? 1 : -1) * (M_PI / 2 - (i % 4 < 2 ? 0.0 : 1e-9)),
                         angle(rng));
      m.topLeftCorner<3, 3>() = rpyByAxes(rpy);
    } else if (i % 3 == 2) {  // theta within 1e-8 of pi
      m.topLeftCorner<3, 3>() =
          AngleAxisd(M_PI - (i % 4 < 2 ? 0.0 : 1e-8), randomUnit(rng)).matrix();
    }
    b.set(first, "sin", Value(m));
    EXPECT_LT((b.read(last).asHomogeneous() - m).norm(), 1e-13) << i;
  }
}

TEST(InverseOfMatrixHomo, RigidAndAffineInverses) {
  std::mt19937 rng(25);
  OperatorBench b;
  Entity& inv = b.create("Inverse_of_matrixHomo", "inv");
  for (int i = 0; i < 50; ++i) {
    const Homogeneous m = randomPose(rng);
    b.set(inv, "sin", Value(m));
    const Homogeneous got = b.read(inv).asHomogeneous();
    const Eigen::Matrix3d rt = m.topLeftCorner<3, 3>().transpose();
    EXPECT_LT((got - homo(rt, -rt * m.topRightCorner<3, 1>())).norm(), 1e-14);
  }
  Homogeneous affine = randomPose(rng);
  affine.topLeftCorner<3, 3>() *= Eigen::Vector3d(2.0, 0.5, 3.0).asDiagonal();
  b.set(inv, "sin", Value(affine));
  EXPECT_LT((affine * b.read(inv).asHomogeneous() - Homogeneous::Identity()).norm(), 1e-14);
  Homogeneous flat = Homogeneous::Identity();
  flat(2, 2) = 0.0;
  b.set(inv, "sin", Value(flat));
  EXPECT_NE(errorOf([&] { b.read(inv); }).find("signal inv.sin: not invertible"),
            std::string::npos);
  // A signal refuses such a constant; the op refuses it from any other source too.
  Homogeneous projective = Homogeneous::Identity();
  projective(3, 0) = 1.0;
  Homogeneous out;
  EXPECT_NE(errorOf([&] { operators::InverseOfMatrixHomo()(projective, out); }).find("last row"),
            std::string::npos);
}

TEST(PoseConversions, WrongSizesAreRefusedNamingTheSignal) {
  OperatorBench b;
  Entity& rpy = b.create("PoseRollPitchYawToMatrixHomo", "rpy");
  // A constant is checked against the declared size when it is set...
  EXPECT_NE(
      errorOf([&] { b.set(rpy, "sin", Value(Vector(Vector::Zero(5)))); }).find("signal rpy.sin"),
      std::string::npos);
  Entity& toRpy = b.create("MatrixToRPY", "toRpy");
  EXPECT_NE(errorOf([&] {
              b.set(toRpy, "sin", Value(Matrix(Matrix::Zero(3, 4))));
            }).find("signal toRpy.sin"),
            std::string::npos);
  Entity& quat = b.create("QuaternionToMatrix", "quat");
  b.set(quat, "sin", Value(Vector(Vector::Zero(4))));
  EXPECT_EQ(errorOf([&] { b.read(quat); }),
            "signal quat.sin: the quaternion (qw, qx, qy, qz) is zero, expected a unit quaternion");
  // ...and a plugged source when the operator runs: the scheduler's fault names it.
  Entity& sel = b.create("Selec_of_vector", "sel");
  sel.call("selec", {Value(0), Value(5)});
  b.set(sel, "sin", Value(Vector(Vector::Zero(8))));
  b.pool.plug("sel.sout", "rpy.sin");
  Scheduler scheduler(b.pool);
  scheduler.addSignal("rpy.sout");
  scheduler.compile();
  EXPECT_FALSE(scheduler.tick(0, 0.001));
  EXPECT_EQ(std::string(scheduler.fault()),
            "signal rpy.sin: size 5, expected 6 (x, y, z, roll, pitch, yaw)");
}

}  // namespace
}  // namespace sot::test
