#include <gtest/gtest.h>

#include <sot/entity.hpp>
#include <sot/error.hpp>

#include "test_signals.hpp"

namespace sot {
namespace {

using test::errorOf;

class Calculator : public Entity {
 public:
  explicit Calculator(const std::string& name) : Entity(name) {
    setDescription("Calculator", "Does arithmetic");
    addCommand("scale", "Multiply a vector by a factor",
               [](const Vector& v, double k) { return Vector(k * v); });
    addCommand("repeat", "Repeat a string n times", [](const std::string& s, std::int64_t n) {
      std::string out;
      for (std::int64_t i = 0; i < n; ++i) out += s;
      return out;
    });
    addCommand("reset", "Forget everything", [this] { ++resets; });
    addCommand("fail", "Always fails", []() -> double { throw std::runtime_error("boom"); });
  }
  Input<double> in{this, "in", 1.0};
  Output<double> out{this, "out", [this](double& v, Time t) { v = 2 * in(t); }, {&in}};
  int resets = 0;
};

TEST(Command, TypedCallReturnsTypedResult) {
  Calculator c("calc");
  Value r = c.call("scale", {Value(Vector::Ones(3)), Value(2.5)});
  EXPECT_EQ(r.asVector(), Vector::Constant(3, 2.5));
  EXPECT_EQ(c.call("repeat", {Value("ab"), Value(3)}).asString(), "ababab");
  EXPECT_TRUE(c.call("reset", {}).isNone());
  EXPECT_EQ(c.resets, 1);
}

TEST(Command, IntegerIsAcceptedForADouble) {
  Calculator c("calc");
  EXPECT_EQ(c.call("scale", {Value(Vector::Ones(2)), Value(2)}).asVector(), Vector::Constant(2, 2));
}

TEST(Command, ErrorsNameCommandAndArgument) {
  Calculator c("calc");
  EXPECT_EQ(errorOf([&] { c.call("scale", {Value(1.0)}); }),
            "command calc.scale: expected 2 argument(s), got 1");
  EXPECT_EQ(errorOf([&] {
              c.call("scale", {Value(Vector::Ones(2)), Value("x")});
            }),
            "command calc.scale: argument 2: expected double, got string");
  EXPECT_EQ(errorOf([&] {
              c.call("repeat", {Value("a"), Value(1.5)});
            }),
            "command calc.repeat: argument 2: expected int, got double");
  EXPECT_EQ(errorOf([&] {
              c.call("scale", {Value(Vector::Ones(2)), Value(std::nan(""))});
            }),
            "command calc.scale: argument 2: non-finite numbers are not accepted");
  EXPECT_EQ(errorOf([&] { c.call("fail", {}); }), "command calc.fail: boom");
  EXPECT_EQ(errorOf([&] { c.call("nope", {}); }),
            "entity calc has no command 'nope' (commands: fail, repeat, reset, scale)");
}

TEST(Entity, DescribeListsSignalsAndCommands) {
  Calculator c("calc");
  test::Offset src("src");
  src.x.setConstant(1.0);
  c.in.plug(src.y);
  c.out(3);
  EntityInfo info = c.describe();
  EXPECT_EQ(info.name, "calc");
  EXPECT_EQ(info.type, "Calculator");
  EXPECT_EQ(info.doc, "Does arithmetic");
  ASSERT_EQ(info.signals.size(), 2u);
  EXPECT_EQ(info.signals[0].name, "in");
  EXPECT_EQ(info.signals[0].direction, Direction::In);
  EXPECT_EQ(info.signals[0].status, SignalStatus::Plugged);
  EXPECT_EQ(info.signals[0].source, "src.y");
  EXPECT_EQ(info.signals[1].status, SignalStatus::Computed);
  EXPECT_EQ(info.signals[1].time, 3);
  ASSERT_EQ(info.commands.size(), 4u);
  EXPECT_EQ(info.commands[2].name, "reset");
  EXPECT_EQ(info.commands[3].name, "scale");
  EXPECT_EQ(info.commands[3].args, (std::vector<ValueType>{ValueType::Vector, ValueType::Double}));
  EXPECT_EQ(info.commands[3].returns, ValueType::Vector);
}

/// An entity declaring metadata as a component would: roles and properties of its own and of
/// its signals, and a read-only command.
class Viewed : public Entity {
 public:
  explicit Viewed(const std::string& name) : Entity(name) {
    setDescription("Viewed", "Has metadata");
    addCommand("get", "Reads", [this] { return level; }).setReadOnly();
    addCommand("set", "Writes", [this](std::int64_t v) { level = v; });
    addRole("robot_model");
    addRole("robot_model");
    setProperty("urdf_command", "get");
    pose.addRole("pose").setProperty("frame", "hand");
  }
  Output<Homogeneous> pose{this, "pose"};
  Input<double> gain{this, "gain", 1.0};
  std::int64_t level = 0;
};

TEST(Entity, MetadataAndReadOnlyCommandsAreDescribed) {
  Viewed v("v");
  const EntityInfo info = v.describe();
  EXPECT_EQ(info.metadata.roles, std::vector<std::string>{"robot_model"}) << "each role once";
  EXPECT_EQ(info.metadata.property("urdf_command"), "get");
  EXPECT_EQ(info.metadata.property("missing"), "");
  ASSERT_EQ(info.signals.size(), 2u);
  EXPECT_TRUE(info.signals[0].metadata.hasRole("pose"));
  EXPECT_EQ(info.signals[0].metadata.property("frame"), "hand");
  EXPECT_TRUE(info.signals[1].metadata.empty());
  ASSERT_EQ(info.commands.size(), 2u);
  EXPECT_EQ(info.commands[0].name, "get");
  EXPECT_TRUE(info.commands[0].readOnly);
  EXPECT_FALSE(info.commands[1].readOnly) << "a command writes unless declared read-only";
  EXPECT_EQ(v.commands().at("get").readOnly(), true);
}

TEST(Entity, MetadataWordsAreChecked) {
  Metadata m;
  EXPECT_EQ(errorOf([&] { m.addRole("Robot model"); }),
            "role 'Robot model': expected lowercase letters, digits and '_', starting with a "
            "letter");
  EXPECT_EQ(errorOf([&] { m.setProperty("", "x"); }),
            "property '': expected lowercase letters, digits and '_', starting with a letter");
  m.addRole("level_report2");
  m.setProperty("bit0", "a task is not met");
  EXPECT_TRUE(m.hasRole("level_report2"));
  EXPECT_FALSE(m.hasRole("level_report"));
}

TEST(Entity, TextListingsAsUpstream) {
  Calculator c("calc");
  EXPECT_EQ(c.displaySignals(),
            "--- <calc> signal list:\n"
            "|-- in(double) in [constant]\n"
            "`-- out(double) out [computed]\n");
  std::string help = c.help();
  EXPECT_NE(help.find("Does arithmetic\nList of commands:"), std::string::npos);
  EXPECT_NE(help.find("  repeat: Repeat a string n times\n"), std::string::npos);
}

TEST(Entity, SignalLookupErrorsListKnownSignals) {
  Calculator c("calc");
  EXPECT_EQ(&c.signal("out"), &c.out);
  EXPECT_EQ(errorOf([&] { c.signal("bad"); }),
            "entity calc has no signal 'bad' (signals: in, out)");
}

class Twice : public Entity {
 public:
  explicit Twice(const std::string& name) : Entity(name) {}
  Input<double> a{this, "a"};
  Input<double> b{this, "a"};
};

TEST(Entity, DuplicateSignalNameIsRefused) {
  EXPECT_EQ(errorOf([] { Twice t("t"); }), "entity t: signal 'a' is declared twice");
}

}  // namespace
}  // namespace sot
