#include "rigid_body_dynamics.hpp"

namespace sot::dynamics {

using spatial::crossForce;
using spatial::crossMotion;
using spatial::forceToParent;
using spatial::motionToChild;
using spatial::RigidInertia;

namespace {

template <class Joint>
constexpr int nvOf = std::decay_t<Joint>::kNv;

/// The joint's motion for velocities v: S v.
Vector6d jointMotion(const Body& b, const Eigen::VectorXd& v) {
  return robotics::visitJoint(b.motion,
                              [&](const auto& joint) { return joint.motion(v.data() + b.idx); });
}

/// Gravity as an upward acceleration of the world frame.
Vector6d worldAcceleration(double g) {
  Vector6d a = Vector6d::Zero();
  a(2) = g;
  return a;
}

RigidInertia rigid(const Inertia& in) {
  return RigidInertia::fromCentral(in.mass, in.com, in.rotational);
}

}  // namespace

DynamicsData::DynamicsData(const RobotModel& model)
    : kin(model),
      inertia(model.bodies.size()),
      physical(model.bodies.size()),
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
    inertia[i] = rigid(model.bodies[i].inertia);
    physical[i] = rigid(model.bodies[i].physical);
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
    const Vector6d vj = jointMotion(b, v);
    const Vector6d aj = jointMotion(b, a);
    if (b.parent == kNone) {
      data.v[i] = vj;
      data.a[i] = motionToChild(x, worldAcc) + aj;
    } else {
      data.v[i] = motionToChild(x, data.v[b.parent]) + vj;
      data.a[i] = motionToChild(x, data.a[b.parent]) + aj + crossMotion(data.v[i], vj);
    }
    data.f[i] = data.inertia[i] * data.a[i] + crossForce(data.v[i], data.inertia[i] * data.v[i]);
  }
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    robotics::visitJoint(b.motion, [&](const auto& joint) {
      constexpr int n = nvOf<decltype(joint)>;
      if constexpr (n > 0)
        tau.segment<n>(b.idx).noalias() = joint.subspace().transpose() * data.f[i];
    });
    if (b.parent != kNone) data.f[b.parent] += forceToParent(data.kin.relative[i], data.f[i]);
  }
}

namespace {

/// ABA's first pass: velocities, velocity-product accelerations and bias forces.
void abaVelocities(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Vector6d vj = jointMotion(b, v);
    data.X[i] = spatial::motionMatrix(data.kin.relative[i]);
    data.v[i] = b.parent == kNone ? vj : Vector6d(data.X[i] * data.v[b.parent] + vj);
    data.c[i] = crossMotion(data.v[i], vj);
    data.articulated[i] = data.physical[i].matrix();
    data.bias[i] = crossForce(data.v[i], data.physical[i] * data.v[i]);
  }
}

/// ABA's second pass for one body: its articulated inertia and bias force as its parent sees
/// them through its joint (ia, pa), keeping U = I^A S, D^-1 and u for the third pass.
template <class JointModel>
void abaProject(const JointModel& joint, const Body& b, std::size_t i, DynamicsData& data,
                const Eigen::VectorXd& tau, Matrix6d& ia, Vector6d& pa) {
  constexpr int n = JointModel::kNv;
  if constexpr (n > 0) {
    const auto& S = joint.subspace();
    const Eigen::Matrix<double, 6, n> Ui = data.articulated[i] * S;
    const Eigen::Matrix<double, n, n> dinv = (S.transpose() * Ui).inverse();
    const Eigen::Matrix<double, n, 1> ui = tau.segment<n>(b.idx) - S.transpose() * data.bias[i];
    data.U[i].leftCols<n>() = Ui;
    data.Dinv[i].topLeftCorner<n, n>() = dinv;
    data.u[i].head<n>() = ui;
    ia.noalias() -= Ui * dinv * Ui.transpose();
    pa.noalias() += ia * data.c[i] + Ui * (dinv * ui);
  } else {
    pa.noalias() += ia * data.c[i];
  }
}

/// ABA's second pass: articulated inertias and bias forces, leaves to root.
void abaInertias(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& tau) {
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    Matrix6d ia = data.articulated[i];
    Vector6d pa = data.bias[i];
    robotics::visitJoint(b.motion,
                         [&](const auto& joint) { abaProject(joint, b, i, data, tau, ia, pa); });
    if (b.parent == kNone) continue;
    data.articulated[b.parent].noalias() += data.X[i].transpose() * ia * data.X[i];
    data.bias[b.parent].noalias() += data.X[i].transpose() * pa;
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
    const Vector6d& ap = b.parent == kNone ? worldAcc : data.a[b.parent];
    data.a[i] = data.X[i] * ap + data.c[i];
    robotics::visitJoint(b.motion, [&](const auto& joint) {
      constexpr int n = nvOf<decltype(joint)>;
      if constexpr (n > 0) {
        a.segment<n>(b.idx) =
            data.Dinv[i].topLeftCorner<n, n>() *
            (data.u[i].head<n>() - data.U[i].leftCols<n>().transpose() * data.a[i]);
        data.a[i] += joint.subspace() * a.segment<n>(b.idx);
      }
    });
  }
}

namespace {

/// Each body's velocity (its own frame) for joint velocities v, into data.v.
void bodyVelocities(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const BodyIndex p = model.bodies[i].parent;
    const Vector6d vj = jointMotion(model.bodies[i], v);
    data.v[i] = p == kNone ? vj : Vector6d(motionToChild(data.kin.relative[i], data.v[p]) + vj);
  }
}

/// The inertia of each body's subtree, in the body's frame, into data.composite.
void compositeInertias(const RobotModel& model, DynamicsData& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) data.composite[i] = data.inertia[i];
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const BodyIndex p = model.bodies[i].parent;
    if (p != kNone) data.composite[p] += data.composite[i].toParent(data.kin.relative[i]);
  }
}

/// A spatial force [force; moment] in the frame of a body at `pose`, as (force; moment about
/// `point`) in world axes.
Vector6d worldWrench(const Eigen::Isometry3d& pose, const Vector6d& f,
                     const Eigen::Vector3d& point) {
  Vector6d out;
  out.head<3>() = pose.linear() * f.head<3>();
  out.tail<3>() =
      pose.linear() * f.tail<3>() + (pose.translation() - point).cross(out.head<3>().eval());
  return out;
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
    robotics::visitJoint(b.motion, [&](const auto& joint) {
      constexpr int n = nvOf<decltype(joint)>;
      if constexpr (n > 0) {
        const auto& S = joint.subspace();
        for (int k = 0; k < n; ++k) {
          A.col(b.idx + k) = worldWrench(data.kin.bodyPose[i], data.composite[i] * S.col(k), c);
        }
      }
    });
  }
}

namespace {

/// The entries of body j's joint against the force F of another coordinate's unit motion, seen
/// in j: rows of M at j's coordinates in `column`, and their mirror.
void massEntries(const Body& b, const Vector6d& F, Eigen::Index column,
                 Eigen::Ref<Eigen::MatrixXd> M) {
  robotics::visitJoint(b.motion, [&](const auto& joint) {
    constexpr int n = nvOf<decltype(joint)>;
    if constexpr (n > 0) {
      M.block<n, 1>(b.idx, column).noalias() = joint.subspace().transpose() * F;
      M.block<1, n>(column, b.idx) = M.block<n, 1>(b.idx, column).transpose();
    }
  });
}

}  // namespace

void crba(const RobotModel& model, DynamicsData& data, Eigen::Ref<Eigen::MatrixXd> M) {
  M.setZero();
  compositeInertias(model, data);
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    robotics::visitJoint(b.motion, [&](const auto& joint) {
      constexpr int n = nvOf<decltype(joint)>;
      if constexpr (n > 0) {
        const auto& S = joint.subspace();
        for (int k = 0; k < n; ++k) {
          // F: the subtree's force for unit motion of this coordinate, carried up the chain.
          Vector6d F = data.composite[i] * S.col(k);
          const Eigen::Index column = b.idx + k;
          M.block<n, 1>(b.idx, column).noalias() = S.transpose() * F;
          for (std::size_t j = i; model.bodies[j].parent != kNone;) {
            F = forceToParent(data.kin.relative[j], F);
            j = model.bodies[j].parent;
            massEntries(model.bodies[j], F, column, M);
          }
        }
      }
    });
  }
}

}  // namespace sot::dynamics
