// The robots we ship (robots/adult_humanoid, robots/small_humanoid, robots/arm7): each URDF
// loads with the strict default options, matches what its README and robot.json say, and its
// posture makes physical sense (a humanoid's half-sitting stands on both soles with its centre
// of mass over the support polygon); left and right sides are mirror images. A deployment that
// names the adult humanoid runs at the robot's period.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <kinematics.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <robot_model.hpp>
#include <sot/deployment.hpp>
#include <sot/entity.hpp>
#include <sot/factory.hpp>
#include <sot/graph.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>
#include <sstream>
#include <string>
#include <vector>

SOT_PLUGIN_DECLARE(dynamics);
SOT_PLUGIN_DECLARE(device);

namespace sot::dynamics {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// What the README and the URDF of each robot promise, restated so that the files are checked
/// against them.
struct Shipped {
  const char* folder;
  bool floatingBase;
  int dof;                 ///< movable joints, as the README lists them
  double period;           ///< s
  Eigen::Vector2d sole;    ///< sole rectangle (length along x, width along y): the foot box
  double comLow, comHigh;  ///< plausible CoM height at half-sitting (m)
  const char* leftHand;    ///< op-points compared for mirror symmetry
  const char* rightHand;
};

const Shipped kShipped[] = {
    {"adult_humanoid", true, 30, 0.005, {0.24, 0.13}, 0.6, 0.9, "left-wrist", "right-wrist"},
    {"small_humanoid", true, 26, 0.01, {0.16, 0.09}, 0.2, 0.35, "left-wrist", "right-wrist"},
    {"arm7", false, 7, 0.001, {0.0, 0.0}, 0.0, 0.0, nullptr, nullptr},
};

void PrintTo(const Shipped& r, std::ostream* os) { *os << r.folder; }

fs::path robotDir(const Shipped& r) { return fs::path(SOT_ROBOTS_DIR) / r.folder; }

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json robotFile(const Shipped& r) { return json::parse(readText(robotDir(r) / "robot.json")); }

/// The "Total mass: N kg" line of the robot's README.
double readmeMass(const Shipped& r) {
  static const std::regex line(R"(Total mass:\**\s*([0-9]+(\.[0-9]+)?) kg)");
  const std::string text = readText(robotDir(r) / "README.md");
  std::smatch m;
  if (!std::regex_search(text, m, line)) return -1.0;
  return std::stod(m[1].str());
}

RobotModel loadShipped(const Shipped& r) {
  const json j = robotFile(r);
  ModelOptions options;
  options.floatingBase = r.floatingBase;
  return loadUrdfFile((robotDir(r) / j.at("model").get<std::string>()).string(), options);
}

Eigen::VectorXd postureOf(const Shipped& r) {
  const std::vector<double> p = robotFile(r).at("posture").get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
}

/// The size and centre of a link's collision box, read from the URDF text.
struct UrdfBox {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

UrdfBox collisionBox(const Shipped& r, const std::string& link) {
  const std::string text = readText(robotDir(r) / (std::string(r.folder) + ".urdf"));
  const std::regex box("<link name=\"" + link +
                       "\">[\\s\\S]*?<collision>\\s*<origin xyz=\"([^\"]*)\"[^>]*>\\s*"
                       "<geometry><box size=\"([^\"]*)\"/>");
  std::smatch m;
  UrdfBox out;
  if (!std::regex_search(text, m, box)) return out;
  std::istringstream centre(m[1].str()), size(m[2].str());
  centre >> out.centre.x() >> out.centre.y() >> out.centre.z();
  size >> out.size.x() >> out.size.y() >> out.size.z();
  return out;
}

const Frame& frameOf(const RobotModel& m, const json& robot, const std::string& opPoint) {
  const Frame* f = m.findFrame(robot.at("op_points").at(opPoint).get<std::string>());
  if (f == nullptr) throw std::runtime_error("no frame for op-point " + opPoint);
  return *f;
}

class ShippedRobot : public ::testing::TestWithParam<Shipped> {};

TEST_P(ShippedRobot, LoadsStrictlyWithTheDocumentedJointsAndMass) {
  const Shipped& r = GetParam();
  const json j = robotFile(r);
  EXPECT_EQ(j.at("name"), r.folder);
  EXPECT_EQ(j.at("floating_base"), r.floatingBase);
  EXPECT_EQ(j.at("model"), std::string(r.folder) + ".urdf");
  RobotModel m;
  ASSERT_NO_THROW(m = loadShipped(r));  // default options: no regularising, no tolerance
  EXPECT_EQ(m.nv, r.dof + (r.floatingBase ? 6 : 0));
  EXPECT_EQ(static_cast<int>(m.jointNames().size()), r.dof);
  for (const Joint& joint : m.joints) {
    EXPECT_TRUE(joint.mimics.empty()) << joint.name << " mimics " << joint.mimics;
    if (joint.type == JointType::FreeFlyer) continue;
    EXPECT_EQ(joint.type, JointType::Revolute) << joint.name;
    EXPECT_LT(joint.lower, joint.upper) << joint.name;
    EXPECT_GT(joint.velocity, 0.0) << joint.name;
    EXPECT_GT(joint.effort, 0.0) << joint.name;
  }
  const double mass = readmeMass(r);
  ASSERT_GT(mass, 0.0) << "no \"Total mass: N kg\" in " << (robotDir(r) / "README.md");
  EXPECT_NEAR(m.totalMass, mass, 0.01 * mass);
  // Every moving body has a mass and an inertia that a solid can have, strictly.
  for (const Body& b : m.bodies) {
    if (b.joint == kNone || m.joints[b.joint].type == JointType::FreeFlyer) {
      continue;
    }
    EXPECT_GT(b.inertia.mass, 0.0) << b.name;
    const Eigen::Vector3d moments =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.inertia.rotational).eigenvalues();
    EXPECT_GT(moments(0), 0.0) << b.name;
    EXPECT_LT(moments(2), moments(0) + moments(1)) << b.name;
  }
}

TEST_P(ShippedRobot, OpPointsPostureVelocityLimitsAndPeriodFitTheModel) {
  const Shipped& r = GetParam();
  const json j = robotFile(r);
  const RobotModel m = loadShipped(r);
  ASSERT_FALSE(j.at("op_points").empty());
  for (const auto& [name, frame] : j.at("op_points").items()) {
    EXPECT_NE(m.findFrame(frame.get<std::string>()), nullptr) << name << " -> " << frame;
  }
  if (r.floatingBase) {
    for (const char* name :
         {"left-wrist", "right-wrist", "left-ankle", "right-ankle", "gaze", "waist", "chest"}) {
      EXPECT_TRUE(j.at("op_points").contains(name)) << name;
    }
  } else {
    EXPECT_TRUE(j.at("op_points").contains("end-effector"));
  }
  const Eigen::VectorXd q = postureOf(r);
  ASSERT_EQ(q.size(), m.nv);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    EXPECT_GE(q(i), m.lowerJl(i)) << "posture coordinate " << i;
    EXPECT_LE(q(i), m.upperJl(i)) << "posture coordinate " << i;
  }
  ASSERT_TRUE(j.contains("velocity_limits"));
  for (const auto& [name, limit] : j.at("velocity_limits").items()) {
    const auto joint = std::find_if(m.joints.begin(), m.joints.end(),
                                    [&](const Joint& x) { return x.name == name; });
    ASSERT_NE(joint, m.joints.end()) << name << " is not a joint of the model";
    EXPECT_NE(joint->type, JointType::FreeFlyer);
    EXPECT_GT(limit.get<double>(), 0.0) << name;
    EXPECT_LE(limit.get<double>(), joint->velocity) << name;
  }
  EXPECT_EQ(j.at("period").get<double>(), r.period);
  EXPECT_EQ(j.at("plugins"), json::array({"dynamics", "device"}));
  // The device that holds the state, then the model that reads it.
  EXPECT_EQ(j.at("entities").at(0).at("type"), "Device");
  const json& dyn = j.at("entities").at(1);
  EXPECT_EQ(dyn.at("type"), "Dynamic");
  EXPECT_EQ(dyn.at("params").at("urdf"), "${robot.model}");
}

// --- the support polygon ----------------------------------------------------------------------

using Point = Eigen::Vector2d;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear points.
std::vector<Point> convexHull(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Point> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// Signed distance from a point to the boundary of a counter-clockwise convex polygon:
/// positive inside.
double insideMargin(const std::vector<Point>& hull, const Point& x) {
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point& a = hull[i];
    const Point& b = hull[(i + 1) % hull.size()];
    margin = std::min(margin, cross(a, b, x) / (b - a).norm());
  }
  return margin;
}

TEST(SupportPolygon, HullAndMarginOfASquare) {
  const std::vector<Point> hull =
      convexHull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_DOUBLE_EQ(insideMargin(hull, {0.5, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(insideMargin(hull, {0.9, 0.5}), 0.1);
  EXPECT_DOUBLE_EQ(insideMargin(hull, {1.2, 0.5}), -0.2);
}

class ShippedHumanoid : public ShippedRobot {};

TEST_P(ShippedHumanoid, HalfSittingStandsLevelOnBothSolesOverItsCentreOfMass) {
  const Shipped& r = GetParam();
  const json j = robotFile(r);
  const RobotModel m = loadShipped(r);
  // The sole rectangle is the bottom face of the foot's box, and the sole frame its centre.
  for (const char* side : {"l", "r"}) {
    const std::string prefix = std::string(side) + "_";
    const UrdfBox foot = collisionBox(r, prefix + "foot");
    EXPECT_EQ(Eigen::Vector2d(foot.size.head<2>()), r.sole) << prefix << "foot";
    const Frame* footFrame = m.findFrame(prefix + "foot");
    const Frame* soleFrame = m.findFrame(prefix + "sole");
    ASSERT_TRUE(footFrame != nullptr && soleFrame != nullptr) << prefix;
    ASSERT_EQ(footFrame->body, soleFrame->body);
    const Eigen::Isometry3d inFoot = footFrame->placement.inverse() * soleFrame->placement;
    const Eigen::Vector3d bottom = foot.centre - Eigen::Vector3d(0, 0, foot.size.z() / 2);
    EXPECT_LT((inFoot.translation() - bottom).norm(), 1e-12) << prefix << "sole";
    EXPECT_LT((inFoot.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12) << prefix << "sole";
  }
  KinematicsData kin(m);
  forwardKinematics(m, kin, postureOf(r));
  std::vector<Point> corners;
  for (const char* side : {"left-ankle", "right-ankle"}) {
    const Eigen::Isometry3d sole = framePose(kin, frameOf(m, j, side));
    EXPECT_NEAR(sole.translation().z(), 0.0, 1e-9) << side;
    EXPECT_LT((sole.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-9) << side;
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d c = sole * Eigen::Vector3d(sx * r.sole.x(), sy * r.sole.y(), 0.0);
        EXPECT_NEAR(c.z(), 0.0, 1e-9);
        corners.emplace_back(c.x(), c.y());
      }
    }
  }
  const std::vector<Point> hull = convexHull(corners);
  ASSERT_GE(hull.size(), 4u);
  const Eigen::Vector3d com = centerOfMass(m, kin);
  const double margin = insideMargin(hull, com.head<2>());
  EXPECT_GE(margin, 0.01) << "CoM (" << com.transpose() << ") is " << margin
                          << " m inside the support polygon";
  EXPECT_GT(com.z(), r.comLow);
  EXPECT_LT(com.z(), r.comHigh);
}

/// y -> -y.
const Eigen::Matrix3d kMirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();

TEST_P(ShippedHumanoid, LeftAndRightAreMirrorImages) {
  const Shipped& r = GetParam();
  const json j = robotFile(r);
  const RobotModel m = loadShipped(r);
  KinematicsData kin(m);
  forwardKinematics(m, kin, Eigen::VectorXd::Zero(m.nq));
  for (const auto& [left, right] :
       {std::pair<std::string, std::string>{"left-ankle", "right-ankle"},
        {r.leftHand, r.rightHand}}) {
    const Eigen::Isometry3d l = framePose(kin, frameOf(m, j, left));
    const Eigen::Isometry3d rr = framePose(kin, frameOf(m, j, right));
    EXPECT_GT(l.translation().y(), 0.0) << left << " is on the left";
    EXPECT_LT((rr.translation() - kMirror * l.translation()).norm(), 1e-12) << left;
    EXPECT_LT((rr.linear() - kMirror * l.linear() * kMirror).norm(), 1e-12) << left;
  }
  // Every l_ body has an r_ twin of the same mass and mirrored placement, inertia and limits.
  int pairs = 0;
  for (const Body& b : m.bodies) {
    if (b.name.rfind("l_", 0) != 0) continue;
    const std::string twin = "r_" + b.name.substr(2);
    const auto t = std::find_if(m.bodies.begin(), m.bodies.end(),
                                [&](const Body& x) { return x.name == twin; });
    ASSERT_NE(t, m.bodies.end()) << b.name << " has no twin";
    ++pairs;
    EXPECT_EQ(b.inertia.mass, t->inertia.mass) << b.name;
    EXPECT_LT((t->inertia.com - kMirror * b.inertia.com).norm(), 1e-12) << b.name;
    EXPECT_LT((t->inertia.rotational - kMirror * b.inertia.rotational * kMirror).norm(), 1e-12)
        << b.name;
    EXPECT_LT((t->placement.translation() - kMirror * b.placement.translation()).norm(), 1e-12)
        << b.name;
    const Joint& jl = m.joints[b.joint];
    const Joint& jr = m.joints[t->joint];
    // The mirror of a rotation about a is a rotation about -M a: written with the same axis,
    // the limits are negated and swapped.
    const Eigen::Vector3d mirrored = -(kMirror * jl.axis);
    if ((jr.axis - mirrored).norm() < 1e-12) {
      EXPECT_EQ(jr.lower, jl.lower) << b.name;
      EXPECT_EQ(jr.upper, jl.upper) << b.name;
    } else {
      EXPECT_LT((jr.axis + mirrored).norm(), 1e-12) << b.name;
      EXPECT_EQ(jr.lower, -jl.upper) << b.name;
      EXPECT_EQ(jr.upper, -jl.lower) << b.name;
    }
    EXPECT_EQ(jr.velocity, jl.velocity) << b.name;
    EXPECT_EQ(jr.effort, jl.effort) << b.name;
  }
  const auto rights = std::count_if(m.bodies.begin(), m.bodies.end(),
                                    [](const Body& x) { return x.name.rfind("r_", 0) == 0; });
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(rights, pairs) << "right bodies without a left twin";
}

TEST(ShippedArm, ThePostureIsFarFromSingularWithTheFlangeDown) {
  const Shipped& r = kShipped[2];
  const json j = robotFile(r);
  const RobotModel m = loadShipped(r);
  KinematicsData kin(m);
  forwardKinematics(m, kin, postureOf(r));
  Eigen::MatrixXd J(6, m.nv);
  frameJacobian(m, kin, frameOf(m, j, "end-effector"), J);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  EXPECT_GT(svd.singularValues()(5), 0.1) << svd.singularValues().transpose();
  // The flange points down and stays well inside the reach.
  const Eigen::Isometry3d flange = framePose(kin, frameOf(m, j, "end-effector"));
  EXPECT_LT(flange.linear().col(2).z(), -0.99);
  EXPECT_GT(flange.translation().z(), 0.2);
}

std::string folderName(const ::testing::TestParamInfo<Shipped>& info) { return info.param.folder; }

INSTANTIATE_TEST_SUITE_P(Robots, ShippedRobot, ::testing::ValuesIn(kShipped), folderName);
INSTANTIATE_TEST_SUITE_P(Robots, ShippedHumanoid, ::testing::Values(kShipped[0], kShipped[1]),
                         folderName);

// --- a deployment that names the robot ----------------------------------------------------

/// Records the period it is given.
class PeriodProbe : public Entity {
 public:
  using Entity::Entity;
  double dt = 0.0;

 protected:
  void configure(const Params& p) override { dt = p.getDouble("dt"); }
};

class ShippedDeployment : public ::testing::Test {
 protected:
  void SetUp() override {
    plugins_.addStatic("dynamics", &sot_plugin_register_dynamics);
    plugins_.addStatic("device", &sot_plugin_register_device);
    ParamSchema schema;
    schema.add("dt", ParamType::Double, "a period").mandatory();
    factory_.add(
        "PeriodProbe", "test", "records dt",
        [](const std::string& name) { return std::make_unique<PeriodProbe>(name); }, schema);
  }
  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_,
                           DeploymentOptions{fs::path(SOT_ROBOTS_DIR).parent_path().string()}};
};

TEST_F(ShippedDeployment, TheAdultHumanoidRunsAtItsPeriodAndStandsOnItsSoles) {
  const std::string descriptor = R"({"name": "humanoid",
    "robot": "robots/adult_humanoid/robot.json",
    "entities": [{"name": "probe", "type": "PeriodProbe", "params": {"dt": "${robot.period}"}}],
    "evaluate": ["dynamic.com", "dynamic.left-ankle", "dynamic.right-ankle"]})";
  auto g = loader_.loadText(descriptor, "humanoid.json", "");
  const double period = robotFile(kShipped[0]).at("period").get<double>();
  EXPECT_EQ(g->period, period);
  EXPECT_EQ(dynamic_cast<PeriodProbe&>(g->pool.entity("probe")).dt, g->period);
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  for (const char* sole : {"dynamic.left-ankle", "dynamic.right-ankle"}) {
    EXPECT_NEAR(g->pool.signal(sole).peek().asHomogeneous()(2, 3), 0.0, 1e-9) << sole;
  }
  const RobotModel m = loadShipped(kShipped[0]);
  KinematicsData kin(m);
  forwardKinematics(m, kin, postureOf(kShipped[0]));
  EXPECT_LT((g->pool.signal("dynamic.com").peek().asVector() - centerOfMass(m, kin)).norm(), 1e-12);
}

TEST_F(ShippedDeployment, ADescriptorsOwnPeriodWinsOverTheRobots) {
  const std::string descriptor = R"({"name": "humanoid", "period": 0.002,
    "robot": "robots/adult_humanoid/robot.json",
    "entities": [{"name": "probe", "type": "PeriodProbe", "params": {"dt": "${robot.period}"}}]})";
  auto g = loader_.loadText(descriptor, "humanoid.json", "");
  EXPECT_EQ(g->period, 0.002);
  EXPECT_EQ(dynamic_cast<PeriodProbe&>(g->pool.entity("probe")).dt, 0.005);
}

TEST_F(ShippedDeployment, EveryShippedRobotFileLoadsAndGivesItsVelocityLimits) {
  for (const Shipped& r : kShipped) {
    const std::string descriptor =
        R"({"name": "d", "robot": "robots/)" + std::string(r.folder) + R"(/robot.json"})";
    std::unique_ptr<Graph> g;
    ASSERT_NO_THROW(g = loader_.loadText(descriptor, "d.json", "")) << r.folder;
    EXPECT_EQ(g->period, r.period) << r.folder;
    EXPECT_EQ(g->pool.entity("dynamic").call("getDimension", {}).asInt(),
              r.dof + (r.floatingBase ? 6 : 0));
  }
  // ${robot.velocity_limits} is the object of the robot file.
  const std::string bad = R"({"name": "d", "robot": "robots/arm7/robot.json",
    "entities": [{"name": "probe", "type": "PeriodProbe", "params": {"dt": "${robot.velocity_limits}"}}]})";
  try {
    loader_.loadText(bad, "d.json", "");
    ADD_FAILURE() << "an object was accepted as a number";
  } catch (const DeploymentError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].pointer, "/entities/0/params/dt");
    EXPECT_NE(e.diagnostics()[0].message.find("expected a number"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sot::dynamics
