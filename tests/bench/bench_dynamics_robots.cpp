// The robots of the dynamics benchmark: their op-points and seeded configurations.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <test_models.hpp>

#include "bench_dynamics.hpp"

namespace sot::bench {

const char* const kOpPointNames[4] = {"left wrist", "right wrist", "left ankle", "right ankle"};

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int depth(const dyn::RobotModel& m, dyn::BodyIndex body) {
  int d = 0;
  for (dyn::BodyIndex b = body; b != dyn::kNone; b = m.bodies[b].parent) ++d;
  return d;
}

/// The limbs' op-points a robot file (robot.json beside the URDF) declares, "" where it does not.
std::array<std::string, 4> declaredOpPoints(const std::filesystem::path& urdf) {
  std::array<std::string, 4> names;
  const std::filesystem::path file = urdf.parent_path() / "robot.json";
  if (!std::filesystem::exists(file)) return names;
  const char* const keys[4] = {"left-wrist", "right-wrist", "left-ankle", "right-ankle"};
  try {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& ops = j.at("op_points");
    for (std::size_t k = 0; k < 4; ++k) {
      if (ops.contains(keys[k]) && ops[keys[k]].is_string()) names[k] = ops[keys[k]];
    }
  } catch (const std::exception& e) {
    std::printf("%s: %s, op-points guessed from frame names\n", file.string().c_str(), e.what());
  }
  return names;
}

/// The op-point frame of one limb: the one the robot file declares, else a known name (TALOS's
/// as sot-talos names them), else the deepest frame whose name says the side and the limb.
const dyn::Frame* pickOpPoint(const dyn::RobotModel& m, int which, const std::string& declared) {
  if (const dyn::Frame* f = declared.empty() ? nullptr : m.findFrame(declared)) return f;
  static const std::vector<std::vector<std::string>> known = {
      {"arm_left_7_joint", "left_wrist", "l_wrist", "left_wrist_joint", "l_wrist_joint",
       "left_hand", "l_hand"},
      {"arm_right_7_joint", "right_wrist", "r_wrist", "right_wrist_joint", "r_wrist_joint",
       "right_hand", "r_hand"},
      {"leg_left_6_joint", "left_ankle", "l_ankle", "left_ankle_joint", "l_ankle_joint",
       "left_sole", "l_sole", "left_foot", "l_foot"},
      {"leg_right_6_joint", "right_ankle", "r_ankle", "right_ankle_joint", "r_ankle_joint",
       "right_sole", "r_sole", "right_foot", "r_foot"}};
  for (const std::string& name : known[static_cast<std::size_t>(which)]) {
    if (const dyn::Frame* f = m.findFrame(name)) return f;
  }
  const bool left = which % 2 == 0;
  const std::vector<std::string> limbs = which < 2
                                             ? std::vector<std::string>{"wrist", "hand"}
                                             : std::vector<std::string>{"ankle", "sole", "foot"};
  const dyn::Frame* best = nullptr;
  int bestDepth = -1;
  for (const dyn::Frame& f : m.frames) {
    const std::string n = lower(f.name);
    const bool side = n.find(left ? "left" : "right") != std::string::npos ||
                      n.rfind(left ? "l_" : "r_", 0) == 0 ||
                      n.find(left ? "_l_" : "_r_") != std::string::npos;
    const bool limb = std::any_of(limbs.begin(), limbs.end(), [&](const std::string& l) {
      return n.find(l) != std::string::npos;
    });
    if (!side || !limb) continue;
    const int d = depth(m, f.body);
    if (d > bestDepth) {
      best = &f;
      bestDepth = d;
    }
  }
  return best;
}

}  // namespace

std::optional<Robot> loadRobot(const std::string& label, const std::filesystem::path& urdf,
                               const dyn::ModelOptions& options) {
  if (!std::filesystem::exists(urdf)) {
    std::printf("%s: %s absent, skipped\n", label.c_str(), urdf.string().c_str());
    return std::nullopt;
  }
  Robot r;
  r.label = label;
  r.urdf = urdf.string();
  try {
    r.model = std::make_shared<const dyn::RobotModel>(dyn::loadUrdfFile(r.urdf, options));
  } catch (const std::exception& e) {
    std::printf("%s: %s does not load, skipped:\n%s\n", label.c_str(), r.urdf.c_str(), e.what());
    return std::nullopt;
  }
  const std::array<std::string, 4> declared = declaredOpPoints(urdf);
  for (int k = 0; k < 4; ++k) {
    r.opPoints[static_cast<std::size_t>(k)] =
        pickOpPoint(*r.model, k, declared[static_cast<std::size_t>(k)]);
    if (r.opPoints[static_cast<std::size_t>(k)] == nullptr) {
      std::printf("%s: no frame for the %s, skipped\n", label.c_str(), kOpPointNames[k]);
      return std::nullopt;
    }
  }
  unsigned seed = 20240601;
  for (int i = 0; i < kConfigs; ++i) {
    r.q.push_back(dyn::robots::randomConfiguration(*r.model, seed));
    r.v.push_back(dyn::robots::randomVelocity(*r.model, seed));
  }
  std::printf("%s: %s, nv %d, %zu bodies, op-points", label.c_str(), r.urdf.c_str(), r.model->nv,
              r.model->bodies.size());
  for (const dyn::Frame* f : r.opPoints) std::printf(" %s", f->name.c_str());
  std::printf("\n");
  return r;
}

const char* partName(Part p) {
  switch (p) {
    case Part::Fk:
      return "fk";
    case Part::FkSolver:
      return "fk_solver";
    case Part::OpPoints:
      return "oppoints";
    case Part::Com:
      return "com";
    case Part::Mass:
      return "mass";
    case Part::Nle:
      return "nle";
    case Part::Update:
      return "update";
  }
  return "?";
}

}  // namespace sot::bench
