// Size and finiteness checks and number formatting: the messages users read.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <robotics/checks.hpp>
#include <robotics/format.hpp>
#include <sot/error.hpp>

namespace sot::test {
namespace {

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Checks, SizesShapesAndNonFiniteEntriesAreNamed) {
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(message([&] { robotics::requireSize(v, 4, "dyn.position"); }),
            "dyn.position has size 3, expected 4");
  EXPECT_EQ(message([&] { robotics::requireSize(v, 3, "dyn.position"); }), "accepted");
  const Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 5);
  EXPECT_EQ(message([&] { robotics::requireShape(m, 6, 5, "J"); }), "J is 2x5, expected 6x5");
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (int at = 0; at < 3; ++at) {
      Eigen::VectorXd w = v;
      w(at) = bad;
      EXPECT_EQ(message([&] { robotics::requireFinite(w, "q"); }),
                "q is not finite (entry " + std::to_string(at) + ")");
    }
  }
}

TEST(Format, NumbersReadBackExactly) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng) / (i + 1);
    EXPECT_EQ(std::strtod(robotics::formatNumber(x).c_str(), nullptr), x);
  }
  EXPECT_EQ(robotics::formatNumber(0.1), "0.1");
  EXPECT_EQ(robotics::formatNumber(-2.0), "-2");
}

}  // namespace
}  // namespace sot::test
