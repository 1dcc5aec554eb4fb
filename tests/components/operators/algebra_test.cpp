// Selections, stacks, sums and products against element-by-element loops written here.
#include <random>

#include "operators_test_support.hpp"

namespace sot::test {
namespace {

Vector randomVector(std::mt19937& rng, Eigen::Index n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

Matrix randomMatrix(std::mt19937& rng, Eigen::Index r, Eigen::Index c) {
  Matrix m(r, c);
  for (Eigen::Index j = 0; j < c; ++j) m.col(j) = randomVector(rng, r);
  return m;
}

Matrix rangeRows(std::initializer_list<std::pair<int, int>> ranges) {
  Matrix m(static_cast<Eigen::Index>(ranges.size()), 2);
  Eigen::Index i = 0;
  for (auto [a, b] : ranges) m.row(i++) << a, b;
  return m;
}

TEST(SelecOfVector, CommandsParamsAndListsOfRanges) {
  std::mt19937 rng(1);
  OperatorBench b;
  const Vector x = randomVector(rng, 10);
  Entity& s = b.create("Selec_of_vector", "s");
  b.set(s, "sin", Value(x));
  EXPECT_EQ(b.read(s).asVector(), x);  // nothing selected yet: the whole vector
  s.call("selec", {Value(2), Value(5)});
  EXPECT_EQ(b.read(s).asVector(), Vector((Vector(3) << x(2), x(3), x(4)).finished()));
  s.call("addSelec", {Value(8), Value(10)});
  EXPECT_EQ(b.read(s).asVector(), Vector((Vector(5) << x(2), x(3), x(4), x(8), x(9)).finished()));

  Params p;
  p.set("ranges", rangeRows({{7, 9}, {0, 1}, {4, 4}}));
  Entity& l = b.create("Selec_of_vector", "l", p);
  b.set(l, "sin", Value(x));
  EXPECT_EQ(b.read(l).asVector(), Vector((Vector(3) << x(7), x(8), x(0)).finished()));
  EXPECT_EQ(l.currentParams().getMatrix("ranges"), rangeRows({{7, 9}, {0, 1}, {4, 4}}));

  Params one;
  one.set("range", Vector((Vector(2) << 9, 10).finished()));
  Entity& o = b.create("Selec_of_vector", "o", one);
  b.set(o, "sin", Value(x));
  EXPECT_EQ(b.read(o).asVector(), Vector::Constant(1, x(9)));
}

TEST(SelecOfVector, RefusesBadRangesAndShortInputs) {
  OperatorBench b;
  Entity& s = b.create("Selec_of_vector", "s");
  EXPECT_NE(errorOf([&] {
              s.call("selec", {Value(4), Value(2)});
            }).find("0 <= start <= end"),
            std::string::npos);
  Params both;
  both.set("range", Vector((Vector(2) << 0, 1).finished()));
  both.set("ranges", rangeRows({{0, 1}}));
  EXPECT_NE(errorOf([&] { b.create("Selec_of_vector", "t", both); }).find("range and ranges"),
            std::string::npos);
  Params fractional;
  fractional.set("range", Vector((Vector(2) << 0, 1.5).finished()));
  EXPECT_NE(errorOf([&] { b.create("Selec_of_vector", "u", fractional); }).find("param range"),
            std::string::npos);
  s.call("selec", {Value(3), Value(8)});
  b.set(s, "sin", Value(Vector(Vector::Zero(5))));
  EXPECT_EQ(errorOf([&] { b.read(s); }), "signal s.sin: 5 elements: the selection [3, 8) needs 8");
}

TEST(SelecOfMatrix, BlocksColumnsAndComponents) {
  std::mt19937 rng(2);
  OperatorBench b;
  const Matrix m = randomMatrix(rng, 6, 9);
  Params p;
  p.set("rows", Vector((Vector(2) << 1, 4).finished()));
  p.set("cols", Vector((Vector(2) << 2, 7).finished()));
  Entity& blk = b.create("Selec_of_matrix", "blk", p);
  b.set(blk, "sin", Value(m));
  const Matrix got = b.read(blk).asMatrix();
  ASSERT_EQ(got.rows(), 3);
  ASSERT_EQ(got.cols(), 5);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 5; ++j) EXPECT_EQ(got(i, j), m(1 + i, 2 + j));
  }
  blk.call("selecCols", {Value(8), Value(9)});
  EXPECT_EQ(b.read(blk).asMatrix(), Matrix(m.block(1, 8, 3, 1)));
  blk.call("selecRows", {Value(0), Value(7)});
  EXPECT_NE(errorOf([&] { b.read(blk); }).find("signal blk.sin: 6 rows"), std::string::npos);

  Entity& col = b.create("Selec_column_of_matrix", "col");
  b.set(col, "sin", Value(m));
  col.call("selecCols", {Value(4)});
  col.call("selecRows", {Value(2), Value(5)});
  EXPECT_EQ(b.read(col).asVector(), Vector((Vector(3) << m(2, 4), m(3, 4), m(4, 4)).finished()));
  col.call("selecCols", {Value(9)});
  EXPECT_NE(errorOf([&] { b.read(col); }).find("signal col.sin: 9 columns"), std::string::npos);

  Entity& c = b.create("Component_of_vector", "c");
  b.set(c, "sin", Value(Vector(m.col(0))));
  c.call("setIndex", {Value(5)});
  EXPECT_EQ(b.read(c).asDouble(), m(5, 0));
}

TEST(StackOfVector, TwoInputsAsUpstreamAndN) {
  std::mt19937 rng(3);
  OperatorBench b;
  const Vector a = randomVector(rng, 3), c = randomVector(rng, 2), d = randomVector(rng, 4);
  Entity& two = b.create("Stack_of_vector", "two");
  b.set(two, "sin1", Value(a));
  b.set(two, "sin2", Value(c));
  const Vector got2 = b.read(two).asVector();
  ASSERT_EQ(got2.size(), 5);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(got2(i), a(i));
  for (int i = 0; i < 2; ++i) EXPECT_EQ(got2(3 + i), c(i));
  Params p;
  p.set("n", std::int64_t{3});
  Entity& three = b.create("Stack_of_vector", "three", p);
  b.set(three, "sin1", Value(d));
  b.set(three, "sin2", Value(a));
  b.set(three, "sin3", Value(c));
  const Vector got = b.read(three).asVector();
  ASSERT_EQ(got.size(), 9);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(got(i), d(i));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(got(4 + i), a(i));
  for (int i = 0; i < 2; ++i) EXPECT_EQ(got(7 + i), c(i));
  EXPECT_EQ(three.findSignal("sin0"), nullptr);
  EXPECT_EQ(three.call("getSignalNumber", {}).asInt(), 3);
}

TEST(AddOfVector, WeightedSumsAndSignalNumber) {
  std::mt19937 rng(4);
  OperatorBench b;
  const Vector x0 = randomVector(rng, 5), x1 = randomVector(rng, 5), x2 = randomVector(rng, 5);
  Entity& add = b.create("Add_of_vector", "add");
  b.set(add, "sin0", Value(x0));
  b.set(add, "sin1", Value(x1));
  const Vector sum = b.read(add).asVector();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(sum(i), x0(i) + x1(i));
  add.call("setSignalNumber", {Value(3)});
  b.set(add, "sin2", Value(x2));
  add.call("setCoeffs", {Value(Vector((Vector(3) << 2.0, -1.0, 0.5).finished()))});
  const Vector w = b.read(add).asVector();
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(w(i), 2.0 * x0(i) - x1(i) + 0.5 * x2(i));
  EXPECT_NE(errorOf([&] {
              add.call("setCoeffs", {Value(Vector(Vector::Ones(2)))});
            }).find("has size 2, expected 3"),
            std::string::npos);
  b.set(add, "sin1", Value(Vector(Vector::Zero(4))));
  EXPECT_EQ(errorOf([&] { b.read(add); }),
            "signal add.sin1: size 4, expected 5 (the size of sin0)");
  EXPECT_EQ(add.currentParams().getInt("n"), 3);
}

TEST(AddOfDouble, WeightedSumOfNumbers) {
  OperatorBench b;
  Params p;
  p.set("n", std::int64_t{3});
  p.set("coeffs", Vector((Vector(3) << 1.0, 10.0, 100.0).finished()));
  Entity& add = b.create("Add_of_double", "add", p);
  for (int i = 0; i < 3; ++i) b.set(add, "sin" + std::to_string(i), Value(1.0 + i));
  EXPECT_DOUBLE_EQ(b.read(add).asDouble(), 1.0 + 20.0 + 300.0);
  Params bad = p;
  bad.set("coeffs", Vector(Vector::Ones(2)));
  EXPECT_NE(errorOf([&] { b.create("Add_of_double", "bad", bad); }).find("param coeffs"),
            std::string::npos);
}

TEST(Products, MatrixChainsAgainstLoops) {
  std::mt19937 rng(5);
  OperatorBench b;
  const Matrix a = randomMatrix(rng, 4, 3), c = randomMatrix(rng, 3, 6),
               d = randomMatrix(rng, 6, 2);
  Params p;
  p.set("n", std::int64_t{3});
  Entity& mul = b.create("Multiply_of_matrix", "mul", p);
  b.set(mul, "sin0", Value(a));
  b.set(mul, "sin1", Value(c));
  b.set(mul, "sin2", Value(d));
  const Matrix got = b.read(mul).asMatrix();
  ASSERT_EQ(got.rows(), 4);
  ASSERT_EQ(got.cols(), 2);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 2; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) {
        for (int l = 0; l < 6; ++l) s += a(i, k) * c(k, l) * d(l, j);
      }
      EXPECT_NEAR(got(i, j), s, 1e-13);
    }
  }
  b.set(mul, "sin2", Value(Matrix(a)));
  EXPECT_EQ(errorOf([&] { b.read(mul); }),
            "signal mul.sin2: 4 rows, expected 6 (the columns of sin1)");

  Entity& mv = b.create("Multiply_matrix_vector", "mv");
  const Vector v = randomVector(rng, 6);
  b.set(mv, "sin1", Value(c));
  b.set(mv, "sin2", Value(v));
  const Vector cv = b.read(mv).asVector();
  for (int i = 0; i < 3; ++i) {
    double s = 0;
    for (int k = 0; k < 6; ++k) s += c(i, k) * v(k);
    EXPECT_NEAR(cv(i), s, 1e-14);
  }
  b.set(mv, "sin2", Value(Vector(Vector::Zero(5))));
  EXPECT_EQ(errorOf([&] { b.read(mv); }),
            "signal mv.sin2: size 5, expected 6 (the number of columns of sin1)");
}

TEST(Products, ScalingDifferencesAndPoseComposition) {
  std::mt19937 rng(6);
  OperatorBench b;
  const Vector x = randomVector(rng, 4), y = randomVector(rng, 4);
  Entity& dv = b.create("Multiply_double_vector", "dv");
  b.set(dv, "sin1", Value(-2.5));
  b.set(dv, "sin2", Value(x));
  const Vector scaled = b.read(dv).asVector();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(scaled(i), -2.5 * x(i));
  Entity& sub = b.create("Substract_of_vector", "sub");
  b.set(sub, "sin1", Value(x));
  b.set(sub, "sin2", Value(y));
  const Vector diff = b.read(sub).asVector();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(diff(i), x(i) - y(i));

  // Composition of rigid motions: applying the product to a point applies each in turn.
  Params p;
  p.set("n", std::int64_t{3});
  Entity& mh = b.create("Multiply_of_matrixHomo", "mh", p);
  Homogeneous m[3];
  for (int i = 0; i < 3; ++i) {
    m[i] = randomPose(rng);
    b.set(mh, "sin" + std::to_string(i), Value(m[i]));
  }
  const Homogeneous prod = b.read(mh).asHomogeneous();
  const Eigen::Vector3d point(0.3, -0.7, 1.1);
  Eigen::Vector3d moved = point;
  for (int i = 2; i >= 0; --i) {
    moved = m[i].topLeftCorner<3, 3>() * moved + m[i].topRightCorner<3, 1>();
  }
  EXPECT_LT((prod.topLeftCorner<3, 3>() * point + prod.topRightCorner<3, 1>() - moved).norm(),
            1e-14);
  EXPECT_EQ(prod.row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

}  // namespace
}  // namespace sot::test
