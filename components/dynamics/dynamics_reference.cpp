#include "dynamics_reference.hpp"

namespace sot::dynamics {

void massMatrixReference(const RobotModel& model, const KinematicsData& kin, ReferenceData& ref,
                         Eigen::Ref<Eigen::MatrixXd> M) {
  M.setZero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Inertia& in = model.bodies[i].inertia;
    if (in.mass == 0 && in.rotational.isZero()) continue;
    bodyComJacobian(model, kin, i, ref.J);
    const Eigen::Matrix3d r = kin.bodyPose[i].linear();
    const Eigen::Matrix3d world = r * in.rotational * r.transpose();
    const auto jv = ref.J.topRows<3>();
    const auto jw = ref.J.bottomRows<3>();
    M.noalias() += in.mass * jv.transpose() * jv;
    M.noalias() += jw.transpose() * world * jw;
  }
}

void gravityTorqueReference(const RobotModel& model, const KinematicsData& kin, ReferenceData& ref,
                            Eigen::Ref<Eigen::VectorXd> tau, double g) {
  tau.setZero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const double m = model.bodies[i].inertia.mass;
    if (m == 0) continue;
    bodyComJacobian(model, kin, i, ref.J);
    // Holding a weight m g pointing down takes, at each joint, the torque J^T (0, 0, m g).
    tau.noalias() += ref.J.topRows<3>().transpose() * Eigen::Vector3d(0, 0, m * g);
  }
}

}  // namespace sot::dynamics
