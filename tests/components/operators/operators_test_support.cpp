#include "operators_test_support.hpp"

#include <cmath>
#include <memory>

namespace sot::test {

const Factory& operatorsFactory() {
  static const std::unique_ptr<Factory> factory = [] {
    auto f = std::make_unique<Factory>();
    registerPlugin(*f, "operators", &sot_plugin_register_operators);
    registerPlugin(*f, "optest", &sot_plugin_register_optest);
    return f;
  }();
  return *factory;
}

void addTestPlugins(PluginLoader& plugins) {
  plugins.addStatic("operators", &sot_plugin_register_operators);
  plugins.addStatic("optest", &sot_plugin_register_optest);
}

Params withDefaults(const std::string& type, Params params) {
  for (const ParamSpec& s : operatorsFactory().entry(type).params.specs()) {
    if (s.defaultValue && !params.has(s.name)) params.set(s.name, *s.defaultValue);
  }
  return params;
}

Entity& OperatorBench::create(const std::string& type, const std::string& name,
                              const Params& params) {
  Entity& e = pool.create(operatorsFactory(), type, name);
  e.applyParams(withDefaults(type, params));
  return e;
}

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.0, M_PI);
  return Eigen::AngleAxisd(angle(rng), randomUnit(rng)).toRotationMatrix();
}

Homogeneous randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Homogeneous m = Homogeneous::Identity();
  m.topLeftCorner<3, 3>() = randomRotation(rng);
  m.topRightCorner<3, 1>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return m;
}

Eigen::Matrix3d rpyByAxes(const Eigen::Vector3d& rpy) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(rpy(2), Vector3d::UnitZ()) * AngleAxisd(rpy(1), Vector3d::UnitY()) *
          AngleAxisd(rpy(0), Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d textbookQuaternion(const Eigen::Vector4d& q) {
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r;
}

}  // namespace sot::test
