// Every feature in one scheduled graph, fed by stored outputs that the test rewrites in place
// before each tick: once the first tick has sized the outputs, ticks at new times with new
// values (a target going behind the camera, joints entering and leaving their bands) make no
// heap call.
#include <limits>
#include <sot/scheduler.hpp>

#include "../../rt/alloc_counter.hpp"
#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

/// Stored outputs standing for the Dynamic entity and the robot.
class Source : public Entity {
 public:
  explicit Source(const std::string& name) : Entity(name) {}
  Output<Homogeneous> pose{this, "pose"};
  Output<Matrix> jq{this, "jq"};
  Output<Homogeneous> poseA{this, "poseA"};
  Output<Matrix> jqA{this, "jqA"};
  Output<Vector> state{this, "state"};
  Output<Vector> com{this, "com"};
  Output<Matrix> jcom{this, "jcom"};
  Output<Vector> target{this, "target"};
  Output<Vector> errorIN{this, "errorIN"};
  Output<Matrix> jacobianIN{this, "jacobianIN"};
};

/// What the source holds at one configuration, computed before the measured window.
struct Sample {
  Homogeneous pose, poseA;
  Matrix jq, jqA, jcom, jacobianIN;
  Vector state, com, target, errorIN;
};

template <class T>
void write(Output<T>& out, const T& value, Time t) {
  out.mutableValue() = value;
  out.commit(t);
}

void writeAll(Source& s, const Sample& x, Time t) {
  write(s.pose, x.pose, t);
  write(s.jq, x.jq, t);
  write(s.poseA, x.poseA, t);
  write(s.jqA, x.jqA, t);
  write(s.state, x.state, t);
  write(s.com, x.com, t);
  write(s.jcom, x.jcom, t);
  write(s.target, x.target, t);
  write(s.errorIN, x.errorIN, t);
  write(s.jacobianIN, x.jacobianIN, t);
}

std::vector<Sample> samples(const Chain& chain, std::mt19937& rng) {
  std::vector<Sample> out;
  for (int k = 0; k < 8; ++k) {
    const Vector q = chain.randomConfiguration(rng);
    Sample x;
    x.pose = chain.link(q, 6).matrix();
    x.poseA = chain.link(q, 2).matrix();
    x.jq = chain.jacobian(q, 6);
    x.jqA = chain.jacobian(q, 2);
    x.state = q;
    x.com = chain.com(q);
    x.jcom = chain.jcom(q);
    // In front of the camera (its +x), then behind it, in turn.
    x.target = chain.link(q, 6) * Eigen::Vector3d(k % 2 == 0 ? 1.5 : -1.5, 0.1, 0.2);
    x.errorIN = q.head(4);
    x.jacobianIN = x.jq.topRows(4);
    out.push_back(x);
  }
  return out;
}

class RealTimeTest : public FeatureTest {
 protected:
  void plug(const std::string& from, const std::string& to) { pool_.plug("src." + from, to); }
};

TEST_F(RealTimeTest, EvaluationsAtNewTimesMakeNoHeapCall) {
  std::mt19937 rng(61);
  const Chain chain = randomChain(rng, 7, true);
  const std::vector<Sample> data = samples(chain, rng);
  auto& src = static_cast<Source&>(pool_.add(std::make_unique<Source>("src")));
  writeAll(src, data[0], 0);

  Entity& p6 = make("FeaturePoint6d", "p6");
  Entity& pose = make("FeaturePose", "pose");
  Params pp;
  pp.set("floating_base", true);
  pp.set("dofs", std::string("0001101111111"));
  Entity& posture = make("FeaturePosture", "posture", pp);
  Entity& com = make("FeatureCom", "com");
  Entity& generic = make("FeatureGeneric", "generic");
  Params vp;
  vp.set("camera_axes", std::string("x_forward"));
  Entity& visual = make("FeatureVisualPoint", "visual", vp);
  Entity& limits = make("FeatureJointLimits", "limits");

  plug("pose", "p6.position");
  plug("jq", "p6.Jq");
  set(p6, "reference", Value(Homogeneous(chain.link(data[1].state, 6).matrix())));
  set(p6, "referenceVelocity", Value(Vector(Twist::LinSpaced(6, -0.3, 0.3))));
  set(p6, "selec", Value("110111"));
  plug("poseA", "pose.positionA");
  plug("jqA", "pose.JqA");
  plug("pose", "pose.positionB");
  plug("jq", "pose.JqB");
  set(pose, "reference", Value(Homogeneous(Homogeneous::Identity())));
  plug("state", "posture.state");
  set(posture, "posture", Value(Vector(Vector::Zero(chain.nv()))));
  plug("com", "com.com");
  plug("jcom", "com.Jcom");
  set(com, "reference", Value(Vector(Eigen::Vector3d(0, 0, 0.8))));
  set(com, "selec", Value("011"));
  plug("errorIN", "generic.errorIN");
  plug("jacobianIN", "generic.jacobianIN");
  plug("pose", "visual.position");
  plug("jq", "visual.Jq");
  plug("target", "visual.target");
  plug("state", "limits.joint");
  Vector upper = Vector::Constant(chain.nv(), 1.2);
  upper.head<6>().setConstant(std::numeric_limits<double>::max());
  set(limits, "upperJl", Value(upper));
  set(limits, "lowerJl", Value(Vector(-upper)));

  Scheduler scheduler(pool_);
  for (Entity* e : {&p6, &pose, &posture, &com, &generic, &visual, &limits}) {
    for (const char* s : {"error", "jacobian", "errordot"}) scheduler.addSignal(e->signal(s));
  }
  scheduler.addSignal(visual.signal("visible"));
  scheduler.compile();
  ASSERT_TRUE(scheduler.tick(0, 0.001)) << scheduler.fault();

  bool sawHidden = false;
  bool sawActiveLimit = false;
  const sot::test::AllocWindow window;
  for (Time t = 1; t <= 24; ++t) {
    writeAll(src, data[static_cast<std::size_t>(t) % data.size()], t);
    ASSERT_TRUE(scheduler.tick(t, 0.001)) << scheduler.fault();
    sawHidden |= !static_cast<Output<bool>&>(visual.signal("visible")).value();
    sawActiveLimit |= static_cast<Output<Vector>&>(limits.signal("error")).value().norm() > 0;
  }
  const sot::test::AllocCount calls = window.delta();
  EXPECT_EQ(sot::test::mallocCounted() ? calls.total() : calls.news, 0u)
      << calls.news << " new, " << calls.deletes << " delete, " << calls.mallocs << " malloc, "
      << calls.frees << " free";
  EXPECT_TRUE(sawHidden && sawActiveLimit) << "the window covered both branches";
  for (Entity* e : {&p6, &pose, &posture, &com, &generic, &visual, &limits}) {
    EXPECT_EQ(e->signal("jacobian").time(), 24) << e->name() << " was recomputed";
  }
  EXPECT_EQ(p6.signal("error").peek().asVector().size(), 5);
  EXPECT_EQ(posture.signal("jacobian").peek().asMatrix().rows(), 9);
}

}  // namespace
}  // namespace sot::features::test
