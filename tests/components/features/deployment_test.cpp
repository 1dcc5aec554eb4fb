// A deployment descriptor with a FeaturePosture and a FeatureCom loads through the
// DeploymentLoader, runs a tick with the values it sets, and bad params or a bad selection
// are reported at their place. The shared module sot_features.so loads and registers every
// type.
#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>

#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

/// A loader with the features plugin linked in, as a descriptor naming "features" finds it.
class FeatureDeploymentTest : public ::testing::Test {
 protected:
  FeatureDeploymentTest() { plugins_.addStatic("features", &sot_plugin_register_features); }

  static std::string descriptor(const std::string& postureParams, const std::string& selec) {
    return R"({"name": "features", "plugins": ["features"],
      "entities": [
        {"name": "posture", "type": "FeaturePosture", "params": )" +
           postureParams + R"(},
        {"name": "com", "type": "FeatureCom"}],
      "set": {
        "posture.state": [1, 2, 3, 0.1, 0.2, 0.3, 0.5, -0.5, 0.25],
        "posture.posture": [0, 0, 0, 0, 0, 0, 0.5, 0.5, 0.5],
        "com.com": [0.1, 0.2, 0.9],
        "com.Jcom": [[1, 0, 0, 0, 0, 0, 1, 2, 3], [0, 1, 0, 0, 0, 0, 4, 5, 6],
                     [0, 0, 1, 0, 0, 0, 7, 8, 9]],
        "com.reference": [0, 0, 0.8],
        "com.selec": ")" +
           selec + R"("},
      "evaluate": ["posture.error", "posture.jacobian", "com.error", "com.jacobian",
                   "com.errordot"]})";
  }

  /// The diagnostics of a descriptor that must fail.
  std::vector<Diagnostic> errorsOf(const std::string& text) {
    try {
      loader_.loadText(text, "features.json", "");
    } catch (const DeploymentError& e) {
      return e.diagnostics();
    }
    ADD_FAILURE() << "the descriptor loaded";
    return {};
  }

  static bool mentions(const std::vector<Diagnostic>& list, const std::string& fragment) {
    for (const auto& d : list) {
      if (d.text().find(fragment) != std::string::npos) return true;
    }
    return false;
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_};
};

TEST_F(FeatureDeploymentTest, PostureAndComLoadAndRun) {
  auto g = loader_.loadText(descriptor(R"({"floating_base": true})", "110"), "features.json", "");
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  EXPECT_EQ(g->pool.entity("posture").className(), "FeaturePosture");
  EXPECT_EQ(g->pool.signal("posture.error").peek().asVector(),
            Vector(Eigen::Vector3d(0.0, -1.0, -0.25)))
      << "the free flyer is left out";
  Matrix selection = Matrix::Zero(3, 9);
  selection.rightCols<3>().setIdentity();
  EXPECT_EQ(g->pool.signal("posture.jacobian").peek().asMatrix(), selection);
  EXPECT_LT((g->pool.signal("com.error").peek().asVector() - Eigen::Vector2d(0.1, 0.2)).norm(),
            1e-15);
  const Matrix jcom = g->pool.signal("com.jacobian").peek().asMatrix();
  ASSERT_EQ(jcom.rows(), 2);
  EXPECT_EQ(jcom.row(1), (Eigen::Matrix<double, 1, 9>() << 0, 1, 0, 0, 0, 0, 4, 5, 6).finished());
  EXPECT_EQ(g->pool.signal("com.errordot").peek().asVector(), Vector(Vector::Zero(2)));
}

TEST_F(FeatureDeploymentTest, DofsSelectThePostureCoordinates) {
  auto g = loader_.loadText(descriptor(R"({"dofs": "000000101"})", "111"), "features.json", "");
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  EXPECT_EQ(g->pool.signal("posture.error").peek().asVector(), Vector(Eigen::Vector2d(0.0, -0.25)));
}

TEST_F(FeatureDeploymentTest, TheSharedModuleRegistersEveryType) {
  Factory factory;
  PluginLoader loader(factory);
  EXPECT_EQ(loader.load("features"), "features");
  for (const char* type : {"FeaturePoint6d", "FeaturePose", "FeaturePosture", "FeatureGeneric",
                           "FeatureCom", "FeatureVisualPoint", "FeatureJointLimits"}) {
    EXPECT_TRUE(factory.has(type)) << type;
    EXPECT_EQ(factory.entry(type).plugin, "features");
  }
  EXPECT_NE(factory.entry("FeaturePosture").params.find("dofs"), nullptr);
}

TEST_F(FeatureDeploymentTest, BadParamsAndSelectionsAreReportedWhereTheyAre) {
  const std::vector<Diagnostic> d = errorsOf(descriptor(R"({"dofs": "10x"})", "1101"));
  EXPECT_TRUE(mentions(d, "/entities/0/params/dofs")) << d.size();
  EXPECT_TRUE(mentions(
      d, "/set/com.selec: signal com.selec: expected 3 characters 0 or 1 (x y z), got \"1101\""))
      << (d.empty() ? "" : d.back().text());
}

}  // namespace
}  // namespace sot::features::test
