#include "rigid_body_dynamics.hpp"

namespace sot::dynamics {

using spatial::crossForce;
using spatial::crossMotion;
using spatial::forceToParent;
using spatial::motionToChild;
using spatial::RigidInertia;

namespace {

bool isFreeFlyer(const RobotModel& model, const Body& b) {
  return b.joint >= 0 &&
         model.joints[static_cast<std::size_t>(b.joint)].type == JointType::FreeFlyer;
}

int dofs(const RobotModel& model, const Body& b) {
  return b.joint < 0 ? 0 : model.joints[static_cast<std::size_t>(b.joint)].nq;
}

int firstCoordinate(const RobotModel& model, const Body& b) {
  return model.joints[static_cast<std::size_t>(b.joint)].q;
}

/// The free flyer's spatial motion [angular; linear] for v's base part (linear, angular).
Vector6d freeFlyerMotion(const Eigen::Ref<const Eigen::VectorXd>& v, int q) {
  Vector6d m;
  m << v.segment<3>(q + 3), v.segment<3>(q);
  return m;
}

/// S^T f for the free flyer: (force, moment), in v's order.
Eigen::Matrix<double, 6, 1> freeFlyerForce(const Vector6d& f) {
  Eigen::Matrix<double, 6, 1> out;
  out << f.tail<3>(), f.head<3>();
  return out;
}

/// The joint's motion for velocities v: S v.
Vector6d jointMotion(const RobotModel& model, const DynamicsData& data, std::size_t i,
                     const Eigen::VectorXd& v) {
  const Body& b = model.bodies[i];
  if (b.joint < 0) return Vector6d::Zero();
  const int q = firstCoordinate(model, b);
  return isFreeFlyer(model, b) ? freeFlyerMotion(v, q) : Vector6d(data.S[i] * v(q));
}

/// Gravity as an upward acceleration of the world frame.
Vector6d worldAcceleration(double g) {
  Vector6d a = Vector6d::Zero();
  a(5) = g;
  return a;
}

}  // namespace

DynamicsData::DynamicsData(const RobotModel& model)
    : kin(model),
      S(model.bodies.size(), Vector6d::Zero()),
      inertia(model.bodies.size()),
      composite(model.bodies.size()),
      v(model.bodies.size()),
      a(model.bodies.size()),
      f(model.bodies.size()),
      X(model.bodies.size()),
      articulated(model.bodies.size()),
      U(model.bodies.size()),
      Dinv(model.bodies.size()),
      bias(model.bodies.size()),
      c(model.bodies.size()),
      u(model.bodies.size()) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    inertia[i] = RigidInertia::fromInertia(b.inertia);
    if (b.joint < 0 || isFreeFlyer(model, b)) continue;
    const Joint& j = model.joints[static_cast<std::size_t>(b.joint)];
    if (j.type == JointType::Prismatic) {
      S[i].tail<3>() = j.axis;
    } else {
      S[i].head<3>() = j.axis;
    }
  }
}

void updateTransforms(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data.kin, q);
}

void rnea(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v,
          const Eigen::VectorXd& a, Eigen::Ref<Eigen::VectorXd> tau, double g) {
  const Vector6d worldAcc = worldAcceleration(g);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Eigen::Isometry3d& x = data.kin.relative[i];
    const Vector6d vj = jointMotion(model, data, i, v);
    const Vector6d aj = jointMotion(model, data, i, a);
    if (b.parent < 0) {
      data.v[i] = vj;
      data.a[i] = motionToChild(x, worldAcc) + aj;
    } else {
      const auto p = static_cast<std::size_t>(b.parent);
      data.v[i] = motionToChild(x, data.v[p]) + vj;
      data.a[i] = motionToChild(x, data.a[p]) + aj + crossMotion(data.v[i], vj);
    }
    data.f[i] = data.inertia[i] * data.a[i] + crossForce(data.v[i], data.inertia[i] * data.v[i]);
  }
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    if (b.joint >= 0) {
      const int q = firstCoordinate(model, b);
      if (isFreeFlyer(model, b)) {
        tau.segment<6>(q) = freeFlyerForce(data.f[i]);
      } else {
        tau(q) = data.S[i].dot(data.f[i]);
      }
    }
    if (b.parent >= 0) {
      data.f[static_cast<std::size_t>(b.parent)] += forceToParent(data.kin.relative[i], data.f[i]);
    }
  }
}

namespace {

/// ABA's first pass: velocities, velocity-product accelerations and bias forces.
void abaVelocities(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Vector6d vj = jointMotion(model, data, i, v);
    data.X[i] = spatial::motionMatrix(data.kin.relative[i]);
    data.v[i] =
        b.parent < 0 ? vj : Vector6d(data.X[i] * data.v[static_cast<std::size_t>(b.parent)] + vj);
    data.c[i] = crossMotion(data.v[i], vj);
    data.articulated[i] = data.inertia[i].matrix();
    data.bias[i] = crossForce(data.v[i], data.inertia[i] * data.v[i]);
  }
}

/// The free flyer's S as a matrix: v's (linear, angular) onto [angular; linear].
Matrix6d freeFlyerSubspace() {
  Matrix6d s = Matrix6d::Zero();
  s.topRightCorner<3, 3>().setIdentity();
  s.bottomLeftCorner<3, 3>().setIdentity();
  return s;
}

/// ABA's second pass: articulated inertias and bias forces, leaves to root.
void abaInertias(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& tau) {
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    Matrix6d ia = data.articulated[i];
    Vector6d pa = data.bias[i];
    if (n == 1) {
      // One degree of freedom: D is a scalar.
      const Vector6d& S = data.S[i];
      const Vector6d Ui = data.articulated[i] * S;
      const double dinv = 1.0 / S.dot(Ui);
      const double ui = tau(firstCoordinate(model, b)) - S.dot(data.bias[i]);
      data.U[i].col(0) = Ui;
      data.Dinv[i](0, 0) = dinv;
      data.u[i](0) = ui;
      ia.noalias() -= dinv * Ui * Ui.transpose();
      pa.noalias() += ia * data.c[i] + (dinv * ui) * Ui;
    } else if (n == 6) {
      // The free flyer: S is a permutation, D is the whole articulated inertia.
      const Matrix6d S = freeFlyerSubspace();
      data.U[i].noalias() = data.articulated[i] * S;
      data.Dinv[i] = (S.transpose() * data.U[i]).inverse();
      data.u[i] = tau.segment<6>(firstCoordinate(model, b)) - S.transpose() * data.bias[i];
      ia.noalias() -= data.U[i] * data.Dinv[i] * data.U[i].transpose();
      pa.noalias() += ia * data.c[i] + data.U[i] * (data.Dinv[i] * data.u[i]);
    } else {
      pa.noalias() += ia * data.c[i];
    }
    if (b.parent < 0) continue;
    const auto p = static_cast<std::size_t>(b.parent);
    data.articulated[p].noalias() += data.X[i].transpose() * ia * data.X[i];
    data.bias[p].noalias() += data.X[i].transpose() * pa;
  }
}

}  // namespace

void aba(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v,
         const Eigen::VectorXd& tau, Eigen::Ref<Eigen::VectorXd> a, double g) {
  abaVelocities(model, data, v);
  abaInertias(model, data, tau);
  const Vector6d worldAcc = worldAcceleration(g);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    const Vector6d ap = b.parent < 0 ? worldAcc : data.a[static_cast<std::size_t>(b.parent)];
    data.a[i] = data.X[i] * ap + data.c[i];
    if (n == 0) continue;
    const int q = firstCoordinate(model, b);
    if (n == 1) {
      a(q) = data.Dinv[i](0, 0) * (data.u[i](0) - data.U[i].col(0).dot(data.a[i]));
      data.a[i] += data.S[i] * a(q);
    } else {
      a.segment<6>(q) = data.Dinv[i] * (data.u[i] - data.U[i].transpose() * data.a[i]);
      data.a[i] += freeFlyerMotion(a, q);
    }
  }
}

namespace {

/// Each body's velocity (its own frame) for joint velocities v, into data.v.
void bodyVelocities(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const int p = model.bodies[i].parent;
    const Vector6d vj = jointMotion(model, data, i, v);
    data.v[i] =
        p < 0 ? vj
              : Vector6d(motionToChild(data.kin.relative[i], data.v[static_cast<std::size_t>(p)]) +
                         vj);
  }
}

/// The inertia of each body's subtree, in the body's frame, into data.composite.
void compositeInertias(const RobotModel& model, DynamicsData& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) data.composite[i] = data.inertia[i];
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const int p = model.bodies[i].parent;
    if (p < 0) continue;
    data.composite[static_cast<std::size_t>(p)] += data.composite[i].toParent(data.kin.relative[i]);
  }
}

/// A spatial force [moment; force] in the frame of a body at `pose`, as (force; moment about
/// `point`) in world axes.
Vector6d worldWrench(const Eigen::Isometry3d& pose, const Vector6d& f,
                     const Eigen::Vector3d& point) {
  Vector6d out;
  out.head<3>() = pose.linear() * f.tail<3>();
  out.tail<3>() =
      pose.linear() * f.head<3>() + (pose.translation() - point).cross(out.head<3>().eval());
  return out;
}

/// The free flyer's unit motions, v's order: linear x, y, z then angular x, y, z.
Vector6d freeFlyerUnit(int k) {
  Vector6d m = Vector6d::Zero();
  m(k < 3 ? k + 3 : k - 3) = 1.0;
  return m;
}

}  // namespace

Vector6d centroidalMomentum(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  bodyVelocities(model, data, v);
  const Eigen::Vector3d c = centerOfMass(model, data.kin);
  Vector6d h = Vector6d::Zero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    h += worldWrench(data.kin.bodyPose[i], data.inertia[i] * data.v[i], c);
  }
  return h;
}

void centroidalMatrix(const RobotModel& model, DynamicsData& data, Eigen::Ref<Eigen::MatrixXd> A) {
  compositeInertias(model, data);
  const Eigen::Vector3d c = centerOfMass(model, data.kin);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    if (b.joint < 0) continue;
    const int q = firstCoordinate(model, b);
    const Eigen::Isometry3d& pose = data.kin.bodyPose[i];
    if (isFreeFlyer(model, b)) {
      for (int k = 0; k < 6; ++k) {
        A.col(q + k) = worldWrench(pose, data.composite[i] * freeFlyerUnit(k), c);
      }
    } else {
      A.col(q) = worldWrench(pose, data.composite[i] * data.S[i], c);
    }
  }
}

namespace {

/// M's rows of body j's joint against the force F of another joint's unit motion, seen in j.
void massEntries(const RobotModel& model, const DynamicsData& data, std::size_t j,
                 const Vector6d& F, int column, Eigen::Ref<Eigen::MatrixXd> M) {
  const Body& b = model.bodies[j];
  if (b.joint < 0) return;
  const int q = firstCoordinate(model, b);
  if (isFreeFlyer(model, b)) {
    M.block<6, 1>(q, column) = freeFlyerForce(F);
    M.block<1, 6>(column, q) = M.block<6, 1>(q, column).transpose();
  } else {
    M(q, column) = M(column, q) = data.S[j].dot(F);
  }
}

}  // namespace

void crba(const RobotModel& model, DynamicsData& data, Eigen::Ref<Eigen::MatrixXd> M) {
  M.setZero();
  compositeInertias(model, data);
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    if (n == 0) continue;
    const int qi = firstCoordinate(model, b);
    for (int k = 0; k < n; ++k) {
      // F: the subtree's force for unit motion of this coordinate, carried up the chain.
      const Vector6d s = n == 6 ? freeFlyerUnit(k) : data.S[i];
      Vector6d F = data.composite[i] * s;
      const int column = qi + k;
      if (n == 6) {
        M.block<6, 1>(qi, column) = freeFlyerForce(F);
      } else {
        M(qi, qi) = s.dot(F);
      }
      for (std::size_t j = i; model.bodies[j].parent >= 0;) {
        F = forceToParent(data.kin.relative[j], F);
        j = static_cast<std::size_t>(model.bodies[j].parent);
        massEntries(model, data, j, F, column, M);
      }
    }
  }
}

}  // namespace sot::dynamics
