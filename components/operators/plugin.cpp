#include <sot/plugin.hpp>

#include "arithmetic_ops.hpp"
#include "integration.hpp"
#include "joint_limitator.hpp"
#include "oscillator.hpp"
#include "pose_ops.hpp"
#include "selection_ops.hpp"
#include "variadic_operator.hpp"

namespace {

using namespace sot::operators;

/// Registers the entity E built around operator E::Op under the op's name and doc.
template <template <class> class E, class... Ops>
void addAll(sot::PluginRegistrar& registry) {
  (registry.add<E<Ops>>(Ops::kType, Ops::kDoc, E<Ops>::paramSchema()), ...);
}

}  // namespace

SOT_PLUGIN(operators) {
  addAll<UnaryOperator, SelecOfVector, SelecOfMatrix, SelecColumnOfMatrix, ComponentOfVector>(
      registry);
  addAll<VariadicOperator, StackOfVector, AddOfVector, AddOfDouble, MultiplyOfMatrix,
         MultiplyOfMatrixHomo>(registry);
  addAll<BinaryOperator, MultiplyDoubleVector, MultiplyMatrixVector, SubstractOfVector>(registry);
  addAll<UnaryOperator, MatrixHomoToPoseRollPitchYaw, PoseRollPitchYawToMatrixHomo,
         MatrixHomoToPoseQuaternion, PoseQuaternionToMatrixHomo, MatrixHomoToPoseUTheta,
         PoseUThetaToMatrixHomo, PoseRollPitchYawToPoseUTheta, RPYToMatrix, MatrixToRPY,
         QuaternionToMatrix, MatrixToQuaternion, MatrixToUTheta, UThetaToQuaternion,
         RPYToQuaternion, QuaternionToRPY, MatrixHomoToPose, HomoToRotation, InverseOfMatrixHomo>(
      registry);
  registry.add<JointLimitator>("JointLimitator", JointLimitator::kDoc,
                               JointLimitator::paramSchema());
  registry.add<Integrator>("Integrator", Integrator::kDoc, Integrator::paramSchema());
  registry.add<Derivator>("Derivator", Derivator::kDoc);
  registry.add<Oscillator>("Oscillator", Oscillator::kDoc, Oscillator::paramSchema());
}
