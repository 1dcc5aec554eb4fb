#include <gtest/gtest.h>

#include <sot/error.hpp>
#include <sot/value.hpp>

namespace sot {
namespace {

TEST(Value, TypesAndAccessors) {
  EXPECT_EQ(Value().type(), ValueType::None);
  EXPECT_EQ(Value(true).type(), ValueType::Bool);
  EXPECT_EQ(Value(3).type(), ValueType::Int);
  EXPECT_EQ(Value(3.0).type(), ValueType::Double);
  EXPECT_EQ(Value("s").type(), ValueType::String);
  EXPECT_EQ(Value(Vector::Zero(2)).type(), ValueType::Vector);
  EXPECT_EQ(Value(Eigen::RowVector3d(1, 2, 3)).type(), ValueType::Vector);
  EXPECT_EQ(Value(Matrix::Zero(2, 3)).type(), ValueType::Matrix);
  EXPECT_EQ(Value(Homogeneous::Identity()).type(), ValueType::Homogeneous);
  EXPECT_EQ(Value(ValueList{Value(1)}).type(), ValueType::List);
  EXPECT_EQ(Value(3).asDouble(), 3.0);
}

TEST(Value, WrongAccessNamesBothTypes) {
  try {
    Value("s").asVector();
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "expected vector, got string");
  }
  EXPECT_THROW(Value(2.0).asInt(), Error);
}

TEST(Value, TypeNamesRoundTrip) {
  for (int i = 0; i <= static_cast<int>(ValueType::None); ++i) {
    auto t = static_cast<ValueType>(i);
    EXPECT_EQ(typeFromName(typeName(t)), t);
  }
  EXPECT_THROW(typeFromName("float"), Error);
}

TEST(Value, EqualityComparesShapeAndContent) {
  EXPECT_EQ(Value(Vector::Ones(2)), Value(Vector::Ones(2)));
  EXPECT_NE(Value(Vector::Ones(2)), Value(Vector::Ones(3)));
  EXPECT_NE(Value(Matrix::Ones(2, 3)), Value(Matrix::Ones(3, 2)));
  EXPECT_NE(Value(1), Value(1.0));
}

TEST(Value, CheckValueSaysWhatWasExpected) {
  try {
    checkValue(Value(Matrix::Zero(2, 3)), ValueType::Matrix, Shape{3, 3}, "signal a.J");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "signal a.J: expected a matrix of size 3x3, got 2x3");
  }
  EXPECT_NO_THROW(checkValue(Value(Matrix::Zero(3, 7)), ValueType::Matrix, Shape{3, -1}, "x"));
}

TEST(Value, ToString) {
  EXPECT_EQ(toString(Value(Vector::Ones(2))), "[1, 1]");
  EXPECT_EQ(toString(Value(ValueList{Value(1), Value("a")})), "(1, a)");
}

}  // namespace
}  // namespace sot
