#include "engine.hpp"
#include "rigid_body_dynamics.hpp"

namespace sot::dynamics {

namespace {

class NativeEngine final : public Engine {
 public:
  explicit NativeEngine(std::shared_ptr<const RobotModel> model)
      : model_(std::move(model)), data_(*model_) {}

  const RobotModel& model() const override { return *model_; }

  void setPosition(const Eigen::VectorXd& q) override { updateTransforms(*model_, data_, q); }

  Eigen::Isometry3d framePose(const Frame& frame) override {
    return dynamics::framePose(data_.kin, frame);
  }

  void frameJacobian(const Frame& frame, JacobianFrame reference,
                     Eigen::Ref<Eigen::MatrixXd> J) override {
    dynamics::frameJacobian(*model_, data_.kin, frame, J, reference == JacobianFrame::Local);
  }

  Eigen::Vector3d centerOfMass() override { return dynamics::centerOfMass(*model_, data_.kin); }

  void comJacobian(Eigen::Ref<Eigen::MatrixXd> J) override {
    dynamics::comJacobian(*model_, data_.kin, J);
  }

  void massMatrix(Eigen::Ref<Eigen::MatrixXd> M) override { crba(*model_, data_, M); }

  void inverseDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Eigen::Ref<Eigen::VectorXd> tau) override {
    rnea(*model_, data_, v, a, tau);
  }

  void forwardDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                       Eigen::Ref<Eigen::VectorXd> a) override {
    aba(*model_, data_, v, tau, a);
  }

  Vector6d centroidalMomentum(const Eigen::VectorXd& v) override {
    return dynamics::centroidalMomentum(*model_, data_, v);
  }

  void centroidalMatrix(Eigen::Ref<Eigen::MatrixXd> A) override {
    dynamics::centroidalMatrix(*model_, data_, A);
  }

 private:
  std::shared_ptr<const RobotModel> model_;
  DynamicsData data_;
};

}  // namespace

std::unique_ptr<Engine> makeNativeEngine(std::shared_ptr<const RobotModel> model) {
  return std::make_unique<NativeEngine>(std::move(model));
}

}  // namespace sot::dynamics
