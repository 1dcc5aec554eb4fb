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
