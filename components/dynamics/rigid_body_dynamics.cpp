#include "rigid_body_dynamics.hpp"

namespace sot::dynamics {

namespace {

/// Motion transform from frame A to frame B, where B sits at `pose` in A.
Matrix6d motionTransform(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d rt = pose.linear().transpose();
  Matrix6d x = Matrix6d::Zero();
  x.topLeftCorner<3, 3>() = rt;
  x.bottomRightCorner<3, 3>() = rt;
  x.bottomLeftCorner<3, 3>() = -rt * crossMatrix(pose.translation());
  return x;
}

/// [I_o, m c^; m c^T, m 1]: the body's inertia about its frame's origin.
Matrix6d spatialInertia(const Inertia& in) {
  const Eigen::Matrix3d c = crossMatrix(in.com);
  Matrix6d i;
  i.topLeftCorner<3, 3>() = in.rotational - in.mass * c * c;
  i.topRightCorner<3, 3>() = in.mass * c;
  i.bottomLeftCorner<3, 3>() = in.mass * c.transpose();
  i.bottomRightCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
  return i;
}

Vector6d crossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

Vector6d crossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

int dofs(const RobotModel& model, const Body& b) {
  return b.joint < 0 ? 0 : model.joints[static_cast<std::size_t>(b.joint)].nq;
}

}  // namespace

DynamicsData::DynamicsData(const RobotModel& model)
    : kin(model),
      X(model.bodies.size(), Matrix6d::Identity()),
      S(model.bodies.size(), Matrix6d::Zero()),
      inertia(model.bodies.size()),
      composite(model.bodies.size()),
      v(model.bodies.size()),
      a(model.bodies.size()),
      f(model.bodies.size()),
      articulated(model.bodies.size()),
      U(model.bodies.size()),
      Dinv(model.bodies.size()),
      bias(model.bodies.size()),
      c(model.bodies.size()),
      u(model.bodies.size()) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    inertia[i] = spatialInertia(model.bodies[i].inertia);
    const Body& b = model.bodies[i];
    if (b.joint < 0) continue;
    const Joint& j = model.joints[static_cast<std::size_t>(b.joint)];
    if (j.type == JointType::FreeFlyer) {
      // v = (linear, angular) while spatial vectors are (angular, linear).
      S[i].topRightCorner<3, 3>().setIdentity();
      S[i].bottomLeftCorner<3, 3>().setIdentity();
    } else if (j.type == JointType::Prismatic) {
      S[i].block<3, 1>(3, 0) = j.axis;
    } else {
      S[i].block<3, 1>(0, 0) = j.axis;
    }
  }
}

void updateTransforms(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data.kin, q);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const int p = model.bodies[i].parent;
    const Eigen::Isometry3d relative =
        p < 0 ? data.kin.bodyPose[i]
              : data.kin.bodyPose[static_cast<std::size_t>(p)].inverse() * data.kin.bodyPose[i];
    data.X[i] = motionTransform(relative);
  }
}

void rnea(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v,
          const Eigen::VectorXd& a, Eigen::Ref<Eigen::VectorXd> tau, double g) {
  // Gravity as an upward acceleration of the world frame.
  Vector6d worldAcc = Vector6d::Zero();
  worldAcc(5) = g;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    const int p = b.parent;
    const Vector6d vp = p < 0 ? Vector6d::Zero() : data.v[static_cast<std::size_t>(p)];
    const Vector6d ap = p < 0 ? worldAcc : data.a[static_cast<std::size_t>(p)];
    Vector6d vj = Vector6d::Zero();
    Vector6d aj = Vector6d::Zero();
    if (n > 0) {
      const int q = model.joints[static_cast<std::size_t>(b.joint)].q;
      vj = data.S[i].leftCols(n) * v.segment(q, n);
      aj = data.S[i].leftCols(n) * a.segment(q, n);
    }
    data.v[i] = data.X[i] * vp + vj;
    data.a[i] = data.X[i] * ap + aj + crossMotion(data.v[i], vj);
    data.f[i] = data.inertia[i] * data.a[i] + crossForce(data.v[i], data.inertia[i] * data.v[i]);
  }
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    if (n > 0) {
      const int q = model.joints[static_cast<std::size_t>(b.joint)].q;
      tau.segment(q, n) = data.S[i].leftCols(n).transpose() * data.f[i];
    }
    if (b.parent >= 0)
      data.f[static_cast<std::size_t>(b.parent)] += data.X[i].transpose() * data.f[i];
  }
}

namespace {

/// ABA's first pass: velocities, velocity-product accelerations and bias forces.
void abaVelocities(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    const Vector6d vp =
        b.parent < 0 ? Vector6d::Zero() : data.v[static_cast<std::size_t>(b.parent)];
    Vector6d vj = Vector6d::Zero();
    if (n > 0) {
      vj = data.S[i].leftCols(n) * v.segment(model.joints[static_cast<std::size_t>(b.joint)].q, n);
    }
    data.v[i] = data.X[i] * vp + vj;
    data.c[i] = crossMotion(data.v[i], vj);
    data.articulated[i] = data.inertia[i];
    data.bias[i] = crossForce(data.v[i], data.inertia[i] * data.v[i]);
  }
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
      const Vector6d S = data.S[i].col(0);
      const Vector6d Ui = data.articulated[i] * S;
      const double dinv = 1.0 / S.dot(Ui);
      const double ui =
          tau(model.joints[static_cast<std::size_t>(b.joint)].q) - S.dot(data.bias[i]);
      data.U[i].col(0) = Ui;
      data.Dinv[i](0, 0) = dinv;
      data.u[i](0) = ui;
      ia.noalias() -= dinv * Ui * Ui.transpose();
      pa.noalias() += ia * data.c[i] + (dinv * ui) * Ui;
    } else if (n == 6) {
      // The free flyer: S is a permutation, D is the whole articulated inertia.
      const Matrix6d& S = data.S[i];
      data.U[i].noalias() = data.articulated[i] * S;
      data.Dinv[i] = (S.transpose() * data.U[i]).inverse();
      data.u[i] = tau.segment<6>(model.joints[static_cast<std::size_t>(b.joint)].q) -
                  S.transpose() * data.bias[i];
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
  Vector6d worldAcc = Vector6d::Zero();
  worldAcc(5) = g;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    const Vector6d ap = b.parent < 0 ? worldAcc : data.a[static_cast<std::size_t>(b.parent)];
    data.a[i] = data.X[i] * ap + data.c[i];
    if (n == 0) continue;
    const int q = model.joints[static_cast<std::size_t>(b.joint)].q;
    if (n == 1) {
      a(q) = data.Dinv[i](0, 0) * (data.u[i](0) - data.U[i].col(0).dot(data.a[i]));
      data.a[i] += data.S[i].col(0) * a(q);
    } else {
      a.segment<6>(q) = data.Dinv[i] * (data.u[i] - data.U[i].transpose() * data.a[i]);
      data.a[i] += data.S[i] * a.segment<6>(q);
    }
  }
}

namespace {

/// Each body's velocity (its own frame) for joint velocities v, into data.v.
void bodyVelocities(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    data.v[i] = b.parent < 0 ? Vector6d::Zero().eval()
                             : (data.X[i] * data.v[static_cast<std::size_t>(b.parent)]).eval();
    if (n > 0) {
      const int q = model.joints[static_cast<std::size_t>(b.joint)].q;
      data.v[i].noalias() += data.S[i].leftCols(n) * v.segment(q, n);
    }
  }
}

/// The inertia of each body's subtree, in the body's frame, into data.composite.
void compositeInertias(const RobotModel& model, DynamicsData& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) data.composite[i] = data.inertia[i];
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const int p = model.bodies[i].parent;
    if (p < 0) continue;
    data.composite[static_cast<std::size_t>(p)].noalias() +=
        data.X[i].transpose() * data.composite[i] * data.X[i];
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
    const int n = dofs(model, b);
    if (n == 0) continue;
    const int q = model.joints[static_cast<std::size_t>(b.joint)].q;
    for (int k = 0; k < n; ++k) {
      A.col(q + k) = worldWrench(data.kin.bodyPose[i], data.composite[i] * data.S[i].col(k), c);
    }
  }
}

void crba(const RobotModel& model, DynamicsData& data, Eigen::Ref<Eigen::MatrixXd> M) {
  M.setZero();
  compositeInertias(model, data);
  for (std::size_t i = model.bodies.size(); i-- > 0;) {
    const Body& b = model.bodies[i];
    const int n = dofs(model, b);
    if (n == 0) continue;
    const int qi = model.joints[static_cast<std::size_t>(b.joint)].q;
    // F: the composite's force for unit motion of joint i, carried up the chain.
    Matrix6d F = Matrix6d::Zero();
    F.leftCols(n) = data.composite[i] * data.S[i].leftCols(n);
    M.block(qi, qi, n, n) = data.S[i].leftCols(n).transpose() * F.leftCols(n);
    for (std::size_t j = i; model.bodies[j].parent >= 0;) {
      F.leftCols(n) = data.X[j].transpose() * F.leftCols(n);
      j = static_cast<std::size_t>(model.bodies[j].parent);
      const int nj = dofs(model, model.bodies[j]);
      if (nj == 0) continue;
      const int qj = model.joints[static_cast<std::size_t>(model.bodies[j].joint)].q;
      M.block(qj, qi, nj, n) = data.S[j].leftCols(nj).transpose() * F.leftCols(n);
      M.block(qi, qj, n, nj) = M.block(qj, qi, nj, n).transpose();
    }
  }
}

}  // namespace sot::dynamics
