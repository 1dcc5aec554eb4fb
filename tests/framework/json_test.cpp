#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sot/error.hpp>
#include <sot/json.hpp>

namespace sot {
namespace {

using nlohmann::json;

std::string errorOf(const json& j, ValueType type, Shape shape = {}) {
  try {
    valueFromJson(j, type, shape, "/set/K.gain");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    return e.what();
  }
  return "no error";
}

TEST(Json, ScalarsAreStrict) {
  EXPECT_EQ(valueFromJson(json(true), ValueType::Bool, {}, "x").asBool(), true);
  EXPECT_EQ(valueFromJson(json(3), ValueType::Int, {}, "x").asInt(), 3);
  EXPECT_EQ(valueFromJson(json(3), ValueType::Double, {}, "x").asDouble(), 3.0);
  EXPECT_EQ(valueFromJson(json(2.5), ValueType::Double, {}, "x").asDouble(), 2.5);
  EXPECT_EQ(valueFromJson(json("a"), ValueType::String, {}, "x").asString(), "a");
  EXPECT_EQ(errorOf(json(1), ValueType::Bool),
            "/set/K.gain: expected a boolean, got the integer 1");
  EXPECT_EQ(errorOf(json(2.5), ValueType::Int),
            "/set/K.gain: expected an integer, got the number 2.5");
  EXPECT_EQ(errorOf(json("1"), ValueType::Double), "/set/K.gain: expected a number, got a string");
  EXPECT_EQ(errorOf(json(std::nan("")), ValueType::Double),
            "/set/K.gain: non-finite numbers are not accepted");
  EXPECT_EQ(errorOf(json(INFINITY), ValueType::Double),
            "/set/K.gain: non-finite numbers are not accepted");
  EXPECT_EQ(errorOf(json(std::uint64_t{1} << 63), ValueType::Int),
            "/set/K.gain: integer out of range");
}

TEST(Json, VectorsCheckSizeAndElements) {
  Value v = valueFromJson(json::parse("[1, 2.5, -3]"), ValueType::Vector, Shape{3}, "x");
  EXPECT_EQ(v.asVector(), (Vector(3) << 1, 2.5, -3).finished());
  EXPECT_EQ(errorOf(json::parse("[1, 2]"), ValueType::Vector, Shape{3}),
            "/set/K.gain: expected a vector of size 3, got an array of 2 element(s)");
  EXPECT_EQ(errorOf(json::parse("[1, \"a\"]"), ValueType::Vector),
            "/set/K.gain/1: expected a number, got a string");
  EXPECT_EQ(errorOf(json::parse("{}"), ValueType::Vector),
            "/set/K.gain: expected an array of numbers, got an object");
}

TEST(Json, MatricesAreArraysOfRows) {
  Value m = valueFromJson(json::parse("[[1, 2, 3], [4, 5, 6]]"), ValueType::Matrix, {}, "x");
  EXPECT_EQ(m.asMatrix(), (Matrix(2, 3) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(errorOf(json::parse("[[1, 2], [3]]"), ValueType::Matrix),
            "/set/K.gain/1: expected a vector of size 2, got an array of 1 element(s)");
  EXPECT_EQ(errorOf(json::parse("[[1, 2]]"), ValueType::Matrix, Shape{2, 2}),
            "/set/K.gain: expected 2 rows, got an array of 1 element(s)");
  EXPECT_EQ(valueFromJson(json::array(), ValueType::Matrix, {}, "x").asMatrix().size(), 0);
}

TEST(Json, HomogeneousNeedsFourByFourWithAffineLastRow) {
  json pose = json::parse("[[1,0,0,0.5],[0,1,0,0],[0,0,1,1.2],[0,0,0,1]]");
  Homogeneous h = valueFromJson(pose, ValueType::Homogeneous, {}, "x").asHomogeneous();
  EXPECT_EQ(h(0, 3), 0.5);
  EXPECT_EQ(h(2, 3), 1.2);
  pose[3][3] = 2;
  EXPECT_EQ(errorOf(pose, ValueType::Homogeneous),
            "/set/K.gain/3: the last row of a homogeneous matrix must be [0, 0, 0, 1]");
  EXPECT_EQ(errorOf(json::parse("[[1,0,0],[0,1,0],[0,0,1]]"), ValueType::Homogeneous),
            "/set/K.gain: expected 4 rows, got an array of 3 element(s)");
}

TEST(Json, ListsGuessElementTypes) {
  Value l = valueFromJson(json::parse(R"([true, 2, 2.5, "s", [1, 2], [[1], [2]], ["a", 1]])"),
                          ValueType::List, {}, "x");
  const ValueList& items = l.asList();
  ASSERT_EQ(items.size(), 7u);
  EXPECT_EQ(items[0].type(), ValueType::Bool);
  EXPECT_EQ(items[1].type(), ValueType::Int);
  EXPECT_EQ(items[2].type(), ValueType::Double);
  EXPECT_EQ(items[3].type(), ValueType::String);
  EXPECT_EQ(items[4].type(), ValueType::Vector);
  EXPECT_EQ(items[5].type(), ValueType::Matrix);
  EXPECT_EQ(items[6].type(), ValueType::List);
  EXPECT_NE(errorOf(json::parse("[null]"), ValueType::List).find("/set/K.gain/0: expected a value"),
            std::string::npos);
}

TEST(Json, RoundTripsEveryType) {
  Homogeneous h = Homogeneous::Identity();
  h(1, 3) = -0.25;
  std::vector<Value> values{Value(false),
                            Value(-7),
                            Value(0.125),
                            Value("text"),
                            Value(Vector((Vector(2) << 1, 2).finished())),
                            Value(Matrix((Matrix(2, 2) << 1, 2, 3, 4).finished())),
                            Value(h),
                            Value(ValueList{Value(1), Value("a")})};
  for (const Value& v : values) {
    json j = valueToJson(v);
    EXPECT_EQ(valueFromJson(j, v.type(), {}, "x"), v) << j.dump();
  }
}

TEST(Json, NonFiniteOutputsBecomeNull) {
  Vector v(2);
  v << 1.0, std::nan("");
  EXPECT_EQ(valueToJson(Value(v)).dump(), "[1.0,null]");
}

}  // namespace
}  // namespace sot
