#pragma once

// What the dynamics benchmark's files share: the robots timed, the parts of the update, and the
// runners (one per engine) that compute them into the same buffers.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <robot_model.hpp>
#include <string>
#include <vector>

namespace sot::bench {

namespace dyn = sot::dynamics;

constexpr int kConfigs = 64;  ///< seeded configurations, cycled through by every benchmark
constexpr double kTolerance = 1e-9;

// ---------------------------------------------------------------------------------------------
// Robots

struct Robot {
  std::string label;
  std::string urdf;
  std::shared_ptr<const dyn::RobotModel> model;
  std::array<const dyn::Frame*, 4> opPoints{};  ///< left wrist, right wrist, left, right ankle
  std::vector<Eigen::VectorXd> q, v;
};

extern const char* const kOpPointNames[4];

/// The robot in `urdf` with its four limb op-points and seeded configurations; nothing (with a
/// message) when the file or an op-point is missing.
std::optional<Robot> loadRobot(const std::string& label, const std::filesystem::path& urdf,
                               const dyn::ModelOptions& options);

// ---------------------------------------------------------------------------------------------
// What every engine computes, into the same buffers

struct Outputs {
  explicit Outputs(int nv) : Jcom(3, nv), M(nv, nv), nle(nv), zero(Eigen::VectorXd::Zero(nv)) {
    for (Eigen::MatrixXd& j : J) j.resize(6, nv);
  }
  std::array<Eigen::Isometry3d, 4> pose;
  std::array<Eigen::MatrixXd, 4> J;
  Eigen::Vector3d com;
  Eigen::MatrixXd Jcom;
  Eigen::MatrixXd M;
  Eigen::VectorXd nle;
  Eigen::VectorXd zero;
};

enum class Part { Fk, FkSolver, OpPoints, Com, Mass, Nle, Update };
constexpr std::array<Part, 7> kParts = {Part::Fk,   Part::FkSolver, Part::OpPoints, Part::Com,
                                        Part::Mass, Part::Nle,      Part::Update};

const char* partName(Part p);

/// A way of computing the parts (`can` says which), into out().
class Runner {
 public:
  virtual ~Runner() = default;
  virtual bool can(Part part) const = 0;
  virtual void run(Part part, const Eigen::VectorXd& q, const Eigen::VectorXd& v) = 0;
  virtual const Outputs& out() const = 0;
};

struct EngineKind {
  std::string name;
  std::function<std::unique_ptr<Runner>(const Robot&)> make;
};

/// The engines timed, the first being the reference of every ratio.
std::vector<EngineKind> engineKinds();

}  // namespace sot::bench
