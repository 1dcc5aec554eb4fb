// Device params (nv from dimension, state or a robot file; errors naming the param and the size
// expected), the params an export writes, and the commands.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "device_fixture.hpp"

namespace sot::test {
namespace {

const std::string kHumanoid =
    std::string(SOT_TEST_SOURCE_DIR) + "/robots/adult_humanoid/robot.json";

TEST_F(DeviceTest, NvComesFromDimensionStateOrTheRobotFile) {
  Params p;
  p.set("dimension", std::int64_t{5});
  p.set("control_type", std::string("velocity"));
  Entity& a = device(p);
  EXPECT_EQ(a.call("getDimension", {}).asInt(), 5);
  EXPECT_EQ(state(), Vector(Vector::Zero(5)));
  EXPECT_EQ(velocity(), Vector(Vector::Zero(5)));

  Params q;
  q.set("state", Vector(Eigen::Vector3d(1, 2, 3)));
  q.set("control_type", std::string("velocity"));
  Entity& b = pool_.create(factory_, "Device", "b");
  b.applyParams(q);
  EXPECT_EQ(b.call("getDimension", {}).asInt(), 3);

  Params r;
  r.set("robot", kHumanoid);
  r.set("control_type", std::string("velocity"));
  Entity& c = pool_.create(factory_, "Device", "c");
  c.applyParams(r);
  // Read the file here too, with another parser.
  std::ifstream in(kHumanoid);
  const nlohmann::json robot = nlohmann::json::parse(in);
  const auto posture = robot["posture"].get<std::vector<double>>();
  ASSERT_EQ(c.call("getDimension", {}).asInt(), static_cast<std::int64_t>(posture.size()));
  const Vector s = c.signal("state").peek().asVector();
  for (std::size_t i = 0; i < posture.size(); ++i)
    EXPECT_EQ(s[static_cast<Eigen::Index>(i)], posture[i]);
  EXPECT_TRUE(c.currentParams().getBool("floating_base"));
}

TEST_F(DeviceTest, BadParamsNameWhatIsWrong) {
  Entity& d = pool_.create(factory_, "Device", "d");
  Params p;
  p.set("control_type", std::string("velocity"));
  EXPECT_EQ(messageOf([&] { d.applyParams(p); }),
            "give param dimension (nv), state (initial q) or robot (a robot file)");
  p.set("dimension", std::int64_t{5});
  p.set("state", Vector(Vector::Zero(4)));
  EXPECT_EQ(messageOf([&] { d.applyParams(p); }),
            "param state has size 4, expected 5 (nv, from param dimension)");
  Params f = params(3, true);
  EXPECT_EQ(messageOf([&] { d.applyParams(f); }),
            "a floating base needs nv >= 6, got nv = 3 (param dimension)");
  char dir[] = "/tmp/sot-device-XXXXXX";
  const std::string file = std::string(::mkdtemp(dir)) + "/robot.json";
  std::ofstream(file) << "{\n  \"name\": \"r\",\n  \"posture\": [0.0, \"one\"]\n}\n";
  Params r;
  r.set("robot", file);
  r.set("control_type", std::string("velocity"));
  EXPECT_EQ(messageOf([&] { d.applyParams(r); }),
            file + ":3:20: /posture/1: param robot: expected a number");
  std::filesystem::remove_all(std::filesystem::path(file).parent_path());
}

TEST_F(DeviceTest, CurrentParamsRecreateTheDeviceWhereItIs) {
  Params p = params(7, true);
  p.set("control_type", std::string("acceleration"));
  device(p);
  Vector a = Vector::Constant(7, 0.3);
  pool_.signal("robot.control").setValue(Value(a));
  scheduler_.compile();
  ASSERT_TRUE(run(0, 10, 0.01)) << fault_;
  const Params now = pool_.entity("robot").currentParams();
  EXPECT_EQ(now.getVector("state"), state());
  EXPECT_EQ(now.getVector("velocity"), velocity());
  EXPECT_EQ(now.getString("control_type"), "acceleration");
  Entity& copy = pool_.create(factory_, "Device", "copy");
  copy.applyParams(now);
  EXPECT_EQ(copy.signal("state").peek(), pool_.signal("robot.state").peek());
  EXPECT_EQ(copy.currentParams().values(), now.values());
}

TEST_F(DeviceTest, CommandsSetTheStateAndStepOutsideTheLoop) {
  Entity& d = device(params(7, true));
  EXPECT_EQ(messageOf([&] { d.call("setState", {Value(Vector(Vector::Zero(3)))}); }),
            "command robot.setState: state has size 3, expected 7 (nv)");
  Vector q(7);
  q << 1, 2, 3, 0.1, 0.2, 0.3, 0.4;
  d.call("set", {Value(q)});
  EXPECT_EQ(state(), q);
  Homogeneous pose = Homogeneous::Identity();
  pose.topLeftCorner<3, 3>() = rotationFromRpy(-0.5, 0.25, 2.0);
  pose.topRightCorner<3, 1>() = Eigen::Vector3d(4, 5, 6);
  d.call("setRoot", {Value(pose)});
  EXPECT_LT((poseOf(state()) - pose).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(state()[6], 0.4);
  pose(0, 0) = 2.0;
  EXPECT_NE(messageOf([&] { d.call("setRoot", {Value(pose)}); }).find("a rigid transform"),
            std::string::npos);
  d.call("setControlInputType", {Value("acceleration")});
  EXPECT_EQ(d.call("getControlInputType", {}).asString(), "acceleration");
  EXPECT_EQ(messageOf([&] { d.call("setControlInputType", {Value("torque")}); }),
            "command robot.setControlInputType: control type must be \"velocity\" or "
            "\"acceleration\", got \"torque\"");
  d.call("setControlInputType", {Value("velocity")});
  Vector u = Vector::Zero(7);
  u[6] = 2.0;
  d.signal("control").setValue(Value(u));
  const Vector before = state();
  d.call("increment", {Value(0.25)});
  EXPECT_DOUBLE_EQ(state()[6], 0.9);
  EXPECT_EQ(state().head<6>(), before.head<6>());
  EXPECT_EQ(pool_.signal("robot.state").time(), 0);
  Entity& fixed = pool_.create(factory_, "Device", "fixed");
  fixed.applyParams(params(2, false));
  EXPECT_NE(messageOf([&] { fixed.call("setRoot", {Value(pose)}); }).find("needs a floating base"),
            std::string::npos);
}

}  // namespace
}  // namespace sot::test
