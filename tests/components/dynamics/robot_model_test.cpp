#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <robot_model.hpp>
#include <sot/error.hpp>
#include <sstream>

#include "test_models.hpp"

namespace sot::dynamics {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();

std::string link(const std::string& name, double mass = 1.0, const std::string& extra = "") {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"0 0 0\"/><mass value=\"" +
         std::to_string(mass) + "\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" " +
         "ixz=\"0\" iyz=\"0\"/></inertial>" + extra + "</link>";
}

std::string joint(
    const std::string& name, const std::string& type, const std::string& parent,
    const std::string& child,
    const std::string& limit = "<limit lower=\"-1\" upper=\"1\" velocity=\"2\" effort=\"3\"/>") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 0.5\"/><axis xyz=\"0 1 0\"/>" +
         limit + "</joint>";
}

std::string robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

ModelOptions strictOptions() {
  ModelOptions o;
  o.strict = true;
  return o;
}

/// The message of the error a model raises (strict: what only warns otherwise is refused too).
std::string refusal(const std::string& xml, const ModelOptions& o = strictOptions()) {
  try {
    parseUrdf(xml, "r.urdf", o);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(RobotModel, JointsFollowDepthFirstPreOrderWithChildrenByName) {
  // base has children b_joint (written first) and a_joint; a_joint's child has c_joint.
  const auto m = parseUrdf(robot(link("base") + link("lb") + link("la") + link("lc") +
                                 joint("b_joint", "revolute", "base", "lb") +
                                 joint("a_joint", "revolute", "base", "la") +
                                 joint("c_joint", "continuous", "la", "lc")),
                           "r.urdf");
  EXPECT_EQ(m.jointNames(), (std::vector<std::string>{"a_joint", "c_joint", "b_joint"}));
  EXPECT_EQ(m.nq, 3);
  EXPECT_EQ(m.bodies.size(), 4u);
  EXPECT_EQ(m.bodies[2].parent, 1u);  // lc hangs from la
}

TEST(RobotModel, FixedJointsMergeIntoTheParentBodyWithTheParallelAxisRule) {
  const std::string fixedJoint =
      "<joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
      "<origin xyz=\"2 0 0\"/></joint>";
  const auto m = parseUrdf(robot(link("a") + link("b") + fixedJoint), "r.urdf");
  ASSERT_EQ(m.bodies.size(), 1u);
  const Inertia& i = m.bodies[0].inertia;
  EXPECT_DOUBLE_EQ(i.mass, 2.0);
  EXPECT_TRUE(i.com.isApprox(Eigen::Vector3d(1, 0, 0)));
  // Two unit masses 1 m either side of the common centre along x: + 2 about y and z.
  EXPECT_NEAR(i.rotational(0, 0), 0.2, 1e-12);
  EXPECT_NEAR(i.rotational(1, 1), 2.2, 1e-12);
  EXPECT_NEAR(i.rotational(2, 2), 2.2, 1e-12);
  ASSERT_NE(m.findFrame("b"), nullptr);
  EXPECT_TRUE(m.findFrame("b")->placement.translation().isApprox(Eigen::Vector3d(2, 0, 0)));
  EXPECT_NE(m.findFrame("f"), nullptr);
  EXPECT_EQ(m.nq, 0);
}

TEST(RobotModel, LimitsFollowTheContract) {
  const auto fixed = parseUrdf(
      robot(link("base") + link("l1") + link("l2") + joint("j1", "revolute", "base", "l1") +
            joint("j2", "continuous", "l1", "l2", "<limit velocity=\"4\" effort=\"5\"/>")),
      "r.urdf");
  EXPECT_EQ(fixed.lowerJl, Eigen::Vector2d(-1, -kMax));
  EXPECT_EQ(fixed.upperJl, Eigen::Vector2d(1, kMax));
  EXPECT_EQ(fixed.upperVl, Eigen::Vector2d(2, 4));
  EXPECT_EQ(fixed.upperTl, Eigen::Vector2d(3, 5));
  ModelOptions o;
  o.floatingBase = true;
  const auto floating = parseUrdf(
      robot(link("base") + link("l1") + joint("j1", "revolute", "base", "l1")), "r.urdf", o);
  EXPECT_EQ(floating.nq, 7);
  EXPECT_EQ(floating.nv, 7);
  EXPECT_EQ(floating.jointNames(), std::vector<std::string>{"j1"});
  EXPECT_EQ(floating.lowerJl.head(6), Eigen::VectorXd::Constant(6, -kMax));
  EXPECT_EQ(floating.upperTl.head(6), Eigen::VectorXd::Zero(6));
  EXPECT_EQ(floating.lowerJl(6), -1);
}

TEST(RobotModel, PhysicallyMeaninglessModelsAreRefusedNamingTheElement) {
  const std::string base = link("base");
  const std::string ok = joint("j", "revolute", "base", "l");
  auto badInertia = [](const char* ixx, const char* iyy, const char* izz) {
    return std::string("<link name=\"l\"><inertial><mass value=\"1\"/><inertia ixx=\"") + ixx +
           "\" iyy=\"" + iyy + "\" izz=\"" + izz +
           "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {robot(base + link("l", -2) + ok), "link \"l\": mass must be finite and >= 0, got -2"},
      {robot(base + badInertia("-1", "1", "1") + ok),
       "link \"l\": inertia is not positive semi-definite"},
      {robot(base + badInertia("1", "1", "5") + ok),
       "link \"l\": inertia breaks the triangle inequality"},
      {robot(base + link("l") +
             joint("j", "revolute", "base", "l",
                   "<limit lower=\"1\" upper=\"-1\" velocity=\"1\" effort=\"1\"/>")),
       "joint \"j\": lower limit 1 is above upper limit -1"},
      {robot(base + link("l") +
             joint("j", "revolute", "base", "l",
                   "<limit lower=\"-1\" upper=\"1\" velocity=\"-3\" effort=\"1\"/>")),
       "joint \"j\": velocity limit must be >= 0, got -3"},
      {robot(base + link("l") +
             joint("j", "revolute", "base", "l",
                   "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"-4\"/>")),
       "joint \"j\": effort limit must be >= 0, got -4"},
      {robot(base + "<link name=\"l\"/>" + ok),
       "link \"l\": it and every link it carries have no mass"},
      {robot(
           base + link("l") +
           "<joint name=\"p\" type=\"planar\"><parent link=\"base\"/><child link=\"l\"/></joint>"),
       "joint \"p\": type planar is not supported"},
  };
  for (const auto& [xml, expected] : cases) {
    EXPECT_NE(refusal(xml).find(expected), std::string::npos) << refusal(xml);
  }
  const std::string zeroAxis = robot(
      base + link("l") +
      "<joint name=\"z\" type=\"revolute\"><parent link=\"base\"/><child link=\"l\"/>"
      "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>");
  EXPECT_NE(refusal(zeroAxis).find("joint \"z\": axis must be a finite, non-zero vector"),
            std::string::npos)
      << refusal(zeroAxis);
  EXPECT_NE(refusal("<robot name=\"x\">").find("r.urdf: not a valid URDF"), std::string::npos);
}

TEST(RobotModel, ALinkNamedInfIsNotANumber) {
  EXPECT_NO_THROW(
      parseUrdf(robot(link("inf") + link("nan") + joint("j", "revolute", "inf", "nan")), "r.urdf"));
}

TEST(RobotModel, EveryProblemIsListedAtOnce) {
  const std::string two =
      refusal(robot(link("base", -1) + link("l", -2) + joint("j", "revolute", "base", "l")));
  EXPECT_NE(two.find("link \"base\""), std::string::npos) << two;
  EXPECT_NE(two.find("link \"l\""), std::string::npos) << two;
  // Negative numbers are refused even without strict.
  EXPECT_NE(refusal(robot(link("base", -1)), ModelOptions{}).find("mass must be finite"),
            std::string::npos);
}

TEST(RobotModel, MasslessBodiesLoadWithAWarningAndArePhysicalOnlyWhereNeeded) {
  const auto m = parseUrdf(
      robot(link("base") + "<link name=\"l\"/>" + joint("j", "revolute", "base", "l")), "r.urdf");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("link \"l\": it and every link it carries have no mass"),
            std::string::npos)
      << m.warnings[0];
  EXPECT_EQ(m.bodies[1].inertia.mass, 0.0);
  EXPECT_DOUBLE_EQ(m.bodies[1].physical.mass, ModelOptions{}.regularisingMass);
  EXPECT_EQ(m.totalMass, 1.0);
}

TEST(RobotModel, TriangleBreakingInertiasLoadWithAWarningAndAPhysicalTwin) {
  const std::string l =
      "<link name=\"l\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"2\" izz=\"5\" "
      "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
  const auto m = parseUrdf(robot(link("base") + l + joint("j", "revolute", "base", "l")), "r.urdf");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("link \"l\": inertia breaks the triangle inequality"),
            std::string::npos);
  // Raised by the excess 5 - (1 + 2) = 2: moments 3, 4, 5, which a + b >= c again.
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.bodies[1].physical.rotational).eigenvalues();
  EXPECT_LT((moments - Eigen::Vector3d(3, 4, 5)).norm(), 1e-12);
  EXPECT_EQ(m.bodies[1].inertia.rotational(2, 2), 5.0);
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Counted from the text, independently of urdfdom: movable joints and the sum of the masses.
std::pair<int, double> countFromText(const std::string& text) {
  const std::regex jointRe(R"re(<joint[^>]*type\s*=\s*"(revolute|continuous|prismatic)")re");
  const std::regex massRe(R"re(<mass\s+value\s*=\s*"([^"]+)")re");
  int joints = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), jointRe);
       it != std::sregex_iterator(); ++it)
    ++joints;
  double mass = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), massRe);
       it != std::sregex_iterator(); ++it) {
    mass += std::stod((*it)[1]);
  }
  return {joints, mass};
}

TEST(RobotModel, EveryRobotOfTheCorpusLoads) {
  const std::filesystem::path corpus = SOT_ROBOTS_CORPUS;
  if (!std::filesystem::exists(corpus)) GTEST_SKIP() << "no robots corpus beside the project";
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(corpus)) {
    if (entry.path().extension() != ".urdf") continue;
    SCOPED_TRACE(entry.path().string());
    const auto [joints, mass] = countFromText(readText(entry.path()));
    ModelOptions o;
    o.floatingBase = true;
    // Published as they are: some break the triangle inequality, some carry massless links on
    // joints; they load with warnings (see the next test).
    const RobotModel m = loadUrdfFile(entry.path().string(), o);
    EXPECT_EQ(m.nq, joints + 6);
    EXPECT_EQ(static_cast<int>(m.jointNames().size()), joints);
    EXPECT_NEAR(m.totalMass, mass,
                1e-9 * std::max(1.0, mass) + 1e-6 * static_cast<double>(m.bodies.size()));
    EXPECT_TRUE((m.lowerJl.array() <= m.upperJl.array()).all());
    ++loaded;
  }
  EXPECT_GE(loaded, 7);
}

TEST(RobotModel, ThePublishedModelsWithImpossibleInertiasLoadWithWarningsUnlessStrict) {
  const std::filesystem::path corpus = SOT_ROBOTS_CORPUS;
  if (!std::filesystem::exists(corpus)) GTEST_SKIP() << "no robots corpus beside the project";
  const std::string romeo = (corpus / "romeo_description/romeo.urdf").string();
  const RobotModel m = loadUrdfFile(romeo);
  EXPECT_TRUE(robots::anyContains(
      m.warnings, "link \"RElbowYawLink\": inertia breaks the triangle inequality"));
  EXPECT_TRUE(robots::anyContains(m.warnings, "link \"RShoulderYawLink\""));
  try {
    loadUrdfFile(romeo, strictOptions());
    FAIL() << "accepted under strict";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("link \"RElbowYawLink\": inertia breaks the triangle inequality"),
              std::string::npos)
        << what;
  }
  const RobotModel talos = loadUrdfFile((corpus / "talos_data/talos_reduced.urdf").string());
  EXPECT_FALSE(talos.warnings.empty());
}

}  // namespace
}  // namespace sot::dynamics
