#pragma once

#include "operator_entity.hpp"
#include "rotation.hpp"

// Conversions between homogeneous matrices, rotation matrices (3x3 matrix signals: the value
// set has no fixed 3x3 type) and vector poses: x, y, z followed by roll-pitch-yaw, a quaternion
// (qw, qx, qy, qz) or theta-u. Each conversion is one of a few templates over a rotation
// "code" (how a rotation is written as a vector).

namespace sot::operators {

template <int N>
using Fixed = Eigen::Matrix<double, N, 1>;

struct RpyCode {
  static constexpr int kSize = 3;
  static constexpr const char* kLayout = "roll, pitch, yaw";
  static constexpr const char* kPoseLayout = "x, y, z, roll, pitch, yaw";
  static Fixed<3> encode(const Rotation& r) { return rotationToRpy(r); }
  static Rotation decode(const Fixed<3>& v, const char*) { return rpyToRotation(v); }
};

struct QuaternionCode {
  static constexpr int kSize = 4;
  static constexpr const char* kLayout = "qw, qx, qy, qz";
  static constexpr const char* kPoseLayout = "x, y, z, qw, qx, qy, qz";
  static Fixed<4> encode(const Rotation& r) { return rotationToQuaternion(r); }
  /// Normalises; refuses a quaternion too close to zero to have a direction.
  static Rotation decode(const Fixed<4>& q, const char* signal);
};

struct UThetaCode {
  static constexpr int kSize = 3;
  static constexpr const char* kLayout = "theta u";
  static constexpr const char* kPoseLayout = "x, y, z, theta u";
  static Fixed<3> encode(const Rotation& r) { return rotationToUTheta(r); }
  static Rotation decode(const Fixed<3>& v, const char*) { return uThetaToRotation(v); }
};

/// Homogeneous matrix to (x, y, z, rotation code).
template <class Code>
struct HomoToPose : OpBase {
  using In = Homogeneous;
  using Out = Vector;
  void operator()(const Homogeneous& m, Vector& y) const {
    y.resize(3 + Code::kSize);
    y.head<3>() = m.topRightCorner<3, 1>();
    y.tail<Code::kSize>() = Code::encode(m.topLeftCorner<3, 3>());
  }
};

/// (x, y, z, rotation code) to homogeneous matrix.
template <class Code>
struct PoseToHomo : OpBase {
  using In = Vector;
  using Out = Homogeneous;
  static constexpr Shape kIn{3 + Code::kSize};
  void operator()(const Vector& x, Homogeneous& m) const {
    if (!requireSize("sin", x, 3 + Code::kSize, Code::kPoseLayout)) return;
    m.setIdentity();
    m.topLeftCorner<3, 3>() = Code::decode(x.tail<Code::kSize>(), "sin");
    m.topRightCorner<3, 1>() = x.head<3>();
  }
};

/// 3x3 rotation matrix to its code.
template <class Code>
struct RotationToCode : OpBase {
  using In = Matrix;
  using Out = Vector;
  static constexpr Shape kIn{3, 3};
  void operator()(const Matrix& x, Vector& y) const {
    if (!requireShape("sin", x, 3, 3)) return;
    y = Code::encode(Rotation(x));
  }
};

/// A code to the 3x3 rotation matrix.
template <class Code>
struct CodeToRotation : OpBase {
  using In = Vector;
  using Out = Matrix;
  static constexpr Shape kIn{Code::kSize};
  void operator()(const Vector& x, Matrix& y) const {
    if (!requireSize("sin", x, Code::kSize, Code::kLayout)) return;
    y = Code::decode(x, "sin");
  }
};

/// One code to another.
template <class From, class To>
struct Recode : OpBase {
  using In = Vector;
  using Out = Vector;
  static constexpr Shape kIn{From::kSize};
  void operator()(const Vector& x, Vector& y) const {
    if (!requireSize("sin", x, From::kSize, From::kLayout)) return;
    y = To::encode(From::decode(x, "sin"));
  }
};

/// A pose with one code to a pose with another.
template <class From, class To>
struct PoseRecode : OpBase {
  using In = Vector;
  using Out = Vector;
  static constexpr Shape kIn{3 + From::kSize};
  void operator()(const Vector& x, Vector& y) const {
    if (!requireSize("sin", x, 3 + From::kSize, From::kPoseLayout)) return;
    y.resize(3 + To::kSize);
    y.head<3>() = x.head<3>();
    y.tail<To::kSize>() = To::encode(From::decode(x.tail<From::kSize>(), "sin"));
  }
};

struct MatrixHomoToPoseRollPitchYaw : HomoToPose<RpyCode> {
  static constexpr const char* kType = "MatrixHomoToPoseRollPitchYaw";
  static constexpr const char* kDoc =
      "Homogeneous matrix to pose (x, y, z, roll, pitch, yaw), R = Rz(yaw) Ry(pitch) Rx(roll), "
      "pitch in [-pi/2, pi/2]";
};
struct PoseRollPitchYawToMatrixHomo : PoseToHomo<RpyCode> {
  static constexpr const char* kType = "PoseRollPitchYawToMatrixHomo";
  static constexpr const char* kDoc =
      "Pose (x, y, z, roll, pitch, yaw) to homogeneous matrix, R = Rz(yaw) Ry(pitch) Rx(roll)";
};
struct MatrixHomoToPoseQuaternion : HomoToPose<QuaternionCode> {
  static constexpr const char* kType = "MatrixHomoToPoseQuaternion";
  static constexpr const char* kDoc =
      "Homogeneous matrix to pose (x, y, z, qw, qx, qy, qz), unit quaternion with qw >= 0";
};
struct PoseQuaternionToMatrixHomo : PoseToHomo<QuaternionCode> {
  static constexpr const char* kType = "PoseQuaternionToMatrixHomo";
  static constexpr const char* kDoc =
      "Pose (x, y, z, qw, qx, qy, qz) to homogeneous matrix; the quaternion is normalised";
};
struct MatrixHomoToPoseUTheta : HomoToPose<UThetaCode> {
  static constexpr const char* kType = "MatrixHomoToPoseUTheta";
  static constexpr const char* kDoc =
      "Homogeneous matrix to pose (x, y, z, theta u), theta in [0, pi]";
};
struct PoseUThetaToMatrixHomo : PoseToHomo<UThetaCode> {
  static constexpr const char* kType = "PoseUThetaToMatrixHomo";
  static constexpr const char* kDoc = "Pose (x, y, z, theta u) to homogeneous matrix";
};
struct PoseRollPitchYawToPoseUTheta : PoseRecode<RpyCode, UThetaCode> {
  static constexpr const char* kType = "PoseRollPitchYawToPoseUTheta";
  static constexpr const char* kDoc = "Pose (x, y, z, roll, pitch, yaw) to pose (x, y, z, theta u)";
};
struct RPYToMatrix : CodeToRotation<RpyCode> {
  static constexpr const char* kType = "RPYToMatrix";
  static constexpr const char* kDoc =
      "(roll, pitch, yaw) to the 3x3 rotation Rz(yaw) Ry(pitch) Rx(roll)";
};
struct MatrixToRPY : RotationToCode<RpyCode> {
  static constexpr const char* kType = "MatrixToRPY";
  static constexpr const char* kDoc =
      "3x3 rotation to (roll, pitch, yaw), R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2]";
};
struct QuaternionToMatrix : CodeToRotation<QuaternionCode> {
  static constexpr const char* kType = "QuaternionToMatrix";
  static constexpr const char* kDoc = "Quaternion (qw, qx, qy, qz), normalised, to 3x3 rotation";
};
struct MatrixToQuaternion : RotationToCode<QuaternionCode> {
  static constexpr const char* kType = "MatrixToQuaternion";
  static constexpr const char* kDoc = "3x3 rotation to unit quaternion (qw, qx, qy, qz), qw >= 0";
};
struct MatrixToUTheta : RotationToCode<UThetaCode> {
  static constexpr const char* kType = "MatrixToUTheta";
  static constexpr const char* kDoc = "3x3 rotation to theta u, theta in [0, pi]";
};
struct UThetaToQuaternion : Recode<UThetaCode, QuaternionCode> {
  static constexpr const char* kType = "UThetaToQuaternion";
  static constexpr const char* kDoc = "theta u to unit quaternion (qw, qx, qy, qz), qw >= 0";
};
struct RPYToQuaternion : Recode<RpyCode, QuaternionCode> {
  static constexpr const char* kType = "RPYToQuaternion";
  static constexpr const char* kDoc = "(roll, pitch, yaw) to unit quaternion (qw, qx, qy, qz)";
};
struct QuaternionToRPY : Recode<QuaternionCode, RpyCode> {
  static constexpr const char* kType = "QuaternionToRPY";
  static constexpr const char* kDoc = "Quaternion (qw, qx, qy, qz) to (roll, pitch, yaw)";
};

/// Translation part.
struct MatrixHomoToPose : OpBase {
  using In = Homogeneous;
  using Out = Vector;
  static constexpr const char* kType = "MatrixHomoToPose";
  static constexpr const char* kDoc = "Translation (x, y, z) of a homogeneous matrix";
  void operator()(const Homogeneous& m, Vector& y) const { y = m.topRightCorner<3, 1>(); }
};

/// Rotation part.
struct HomoToRotation : OpBase {
  using In = Homogeneous;
  using Out = Matrix;
  static constexpr const char* kType = "HomoToRotation";
  static constexpr const char* kDoc = "Rotation part (3x3) of a homogeneous matrix";
  void operator()(const Homogeneous& m, Matrix& y) const { y = m.topLeftCorner<3, 3>(); }
};

/// [A p; 0 1]^-1 = [A^-1, -A^-1 p; 0 1].
struct InverseOfMatrixHomo : OpBase {
  using In = Homogeneous;
  using Out = Homogeneous;
  static constexpr const char* kType = "Inverse_of_matrixHomo";
  static constexpr const char* kDoc =
      "Inverse of a homogeneous matrix (affine: the 3x3 part is inverted, not transposed)";
  void operator()(const Homogeneous& m, Homogeneous& y) const;
};

}  // namespace sot::operators
