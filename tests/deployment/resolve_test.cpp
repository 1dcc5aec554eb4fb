#include <nlohmann/json.hpp>
#include <sot/error.hpp>
#include <sot/graph.hpp>
#include <sot/pool.hpp>

#include "deployment_fixture.hpp"

// Entities that name others in their params connect to them in Entity::resolve(), once every
// entity exists: the plugs they make are theirs (managed), listed in the graph but left out of
// descriptor exports, which carry the params instead.

namespace sot::test {
namespace {

/// Follows another entity's `state`: param `leader`, managed input `in`, output `copy`.
class Follower : public Entity {
 public:
  explicit Follower(const std::string& name) : Entity(name) { in_.setManaged(true); }

  static ParamSchema schema() {
    ParamSchema s;
    s.add("leader", ParamType::String, "The entity whose state is followed").mandatory();
    return s;
  }

  void configure(const Params& p) override { leader_ = p.getString("leader"); }

  void resolve() override {
    Entity* leader = pool()->find(leader_);
    if (leader == nullptr) throw Error(ErrorCode::NotFound, "no entity named " + leader_);
    static_cast<SignalBase&>(in_).plug(leader->signal("state"));
  }

 private:
  std::string leader_;
  Input<Vector> in_{this, "in"};
  Output<Vector> copy_{this, "copy", [this](Vector& v, Time t) { v = in_(t); }, {&in_}};
};

SOT_PLUGIN(linking) {
  registry.add<Follower>("Follower", "Follows another entity's state", Follower::schema());
}

class ResolveTest : public DeploymentTest {
 protected:
  ResolveTest() { plugins_.addStatic("linking", &sot_plugin_register_linking); }

  std::string descriptor(const std::string& leader) const {
    return R"({"name": "r", "plugins": ["tutorial", "linking"],
      "entities": [
        {"name": "f", "type": "Follower", "params": {"leader": ")" +
           leader + R"("}},
        {"name": "robot", "type": "InvertedPendulum", "params": {"state": [0, 0.1, 0, 0]}}],
      "set": {"robot.force": 0.0},
      "evaluate": ["f.copy"]})";
  }
};

TEST_F(ResolveTest, AnEntityConnectsToOneDeclaredAfterIt) {
  auto g = loader_.loadText(descriptor("robot"), "r.json", dir_);
  EXPECT_EQ(g->pool.signal("f.in").source(), &g->pool.signal("robot.state"));
  EXPECT_EQ(g->pool.entity("f").pool(), &g->pool);
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  EXPECT_EQ(g->pool.signal("f.copy").peek().asVector(), Vector(Eigen::Vector4d(0, 0.1, 0, 0)));
  bool listed = false;
  for (const auto& e : graphEdges(g->pool)) listed |= e.from == "robot.state" && e.to == "f.in";
  EXPECT_TRUE(listed) << "the graph shows the managed plug";
}

TEST_F(ResolveTest, AnExportLeavesManagedPlugsToTheParams) {
  auto g = loader_.loadText(descriptor("robot"), "r.json", dir_);
  const std::string text = exportDescriptor(*g, factory_);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_FALSE(j.contains("plugs")) << text;
  auto again = loader_.loadText(text, "export.json", dir_);
  EXPECT_EQ(again->pool.signal("f.in").source(), &again->pool.signal("robot.state"));
  EXPECT_EQ(exportDescriptor(*again, factory_), text);
}

TEST_F(ResolveTest, AFailureNamesTheEntityAtItsParams) {
  const std::string path = write("bad.json", descriptor("nobody"));
  const std::vector<Diagnostic> d = errorsOf(path);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/entities/0/params");
  EXPECT_NE(d[0].message.find("\"f\" (Follower): no entity named nobody"), std::string::npos)
      << d[0].message;
}

}  // namespace
}  // namespace sot::test
