#include "device_config.hpp"

#include <fstream>
#include <sot/error.hpp>
#include <sot/json_document.hpp>
#include <sstream>

namespace sot::device {

namespace {

/// What a Device takes from a robot file (docs/deployment.md#robot-files).
struct RobotFacts {
  Vector posture;
  bool floatingBase = false;
};

[[noreturn]] void fail(const std::string& message) {
  throw Error(ErrorCode::InvalidArgument, message);
}

RobotFacts readRobotFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("param robot: cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  JsonDocument doc;
  try {
    doc = parseJsonDocument(text.str(), path);
  } catch (const JsonSyntaxError& e) {
    fail(std::string("param robot: ") + e.what());
  }
  const nlohmann::json& j = doc.value;
  RobotFacts facts;
  const auto posture = j.find("posture");
  if (posture == j.end() || !posture->is_array()) {
    fail(doc.format("/posture", "param robot: expected the robot's posture, an array of numbers"));
  }
  facts.posture.resize(static_cast<Eigen::Index>(posture->size()));
  for (std::size_t i = 0; i < posture->size(); ++i) {
    const nlohmann::json& x = (*posture)[i];
    if (!x.is_number()) {
      fail(doc.format("/posture/" + std::to_string(i), "param robot: expected a number"));
    }
    facts.posture[static_cast<Eigen::Index>(i)] = x.get<double>();
  }
  const auto floating = j.find("floating_base");
  if (floating != j.end()) {
    if (!floating->is_boolean()) {
      fail(doc.format("/floating_base", "param robot: expected true or false"));
    }
    facts.floatingBase = floating->get<bool>();
  }
  return facts;
}

void checkSize(const char* what, const Vector& v, int nv, const std::string& from) {
  if (v.size() != nv) {
    fail(std::string("param ") + what + " has size " + std::to_string(v.size()) + ", expected " +
         std::to_string(nv) + " (nv, from " + from + ")");
  }
}

}  // namespace

const char* controlTypeName(ControlType type) {
  return type == ControlType::Velocity ? "velocity" : "acceleration";
}

ControlType controlTypeFromName(const std::string& name) {
  if (name == "velocity") return ControlType::Velocity;
  if (name == "acceleration") return ControlType::Acceleration;
  fail("control type must be \"velocity\" or \"acceleration\", got \"" + name + "\"");
}

ParamSchema deviceParamSchema() {
  ParamSchema s;
  s.add("dimension", ParamType::Int, "nv: size of q and v (else the size of state or posture)")
      .atLeast(1);
  s.add("robot", ParamType::Path, "A robot file: its posture and floating_base");
  s.add("floating_base", ParamType::Bool,
        "The first six entries are a free flyer (default: the robot file's, else false)");
  s.add("state", ParamType::Vector, "Initial q (default: the robot's posture, else zeros)");
  s.add("velocity", ParamType::Vector, "Initial v (default zeros)");
  s.add("control_type", ParamType::String, "What `control` is: joint velocities or accelerations")
      .byDefault(std::string("velocity"))
      .oneOf({"velocity", "acceleration"});
  s.add("period", ParamType::Double, "Integration step, s (default: the loop's period)").above(0);
  return s;
}

DeviceConfig deviceConfigFrom(const Params& params) {
  RobotFacts robot;
  const bool hasRobot = params.has("robot");
  if (hasRobot) robot = readRobotFile(params.getString("robot"));
  DeviceConfig c;
  std::string from;
  if (params.has("dimension")) {
    c.nv = static_cast<int>(params.getInt("dimension"));
    from = "param dimension";
  } else if (params.has("state")) {
    c.nv = static_cast<int>(params.getVector("state").size());
    from = "the size of param state";
  } else if (hasRobot) {
    c.nv = static_cast<int>(robot.posture.size());
    from = "the robot's posture";
  } else {
    fail("give param dimension (nv), state (initial q) or robot (a robot file)");
  }
  c.floatingBase = params.has("floating_base") ? params.getBool("floating_base")
                                               : hasRobot && robot.floatingBase;
  if (c.floatingBase && c.nv < 6) {
    fail("a floating base needs nv >= 6, got nv = " + std::to_string(c.nv) + " (" + from + ")");
  }
  c.state = params.has("state") ? params.getVector("state")
            : hasRobot          ? robot.posture
                                : Vector(Vector::Zero(c.nv));
  checkSize(params.has("state") ? "state" : "robot (posture)", c.state, c.nv, from);
  c.velocity = params.has("velocity") ? params.getVector("velocity") : Vector(Vector::Zero(c.nv));
  checkSize("velocity", c.velocity, c.nv, from);
  c.control = controlTypeFromName(params.getString("control_type"));
  c.period = params.has("period") ? params.getDouble("period") : 0.0;
  return c;
}

Params deviceParams(const DeviceConfig& config) {
  Params p;
  p.set("dimension", static_cast<std::int64_t>(config.nv));
  p.set("floating_base", config.floatingBase);
  p.set("state", config.state);
  p.set("velocity", config.velocity);
  p.set("control_type", std::string(controlTypeName(config.control)));
  if (config.period > 0.0) p.set("period", config.period);
  return p;
}

}  // namespace sot::device
