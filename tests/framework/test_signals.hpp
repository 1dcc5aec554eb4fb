#pragma once

#include <functional>
#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <string>

namespace sot::test {

/// The message of the sot::Error that f throws, or "no error".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

/// y = x + offset, counting its computations.
class Offset : public Entity {
 public:
  explicit Offset(const std::string& name, double offset = 1.0) : Entity(name), offset_(offset) {
    setDescription("Offset", "y = x + offset");
  }
  Input<double> x{this, "x"};
  Output<double> y{this,
                   "y",
                   [this](double& v, Time t) {
                     ++computations;
                     v = x(t) + offset_;
                   },
                   {&x}};
  int computations = 0;

 private:
  double offset_;
};

/// A time-dependent source: value = scale * t.
class Clock : public Entity {
 public:
  explicit Clock(const std::string& name, double scale = 1.0) : Entity(name), scale_(scale) {
    setDescription("Clock", "value = scale * t");
  }
  Output<double> value{this,
                       "value",
                       [this](double& v, Time t) {
                         ++computations;
                         v = scale_ * static_cast<double>(t);
                       },
                       {},
                       Recompute::EveryTick};
  int computations = 0;

 private:
  double scale_;
};

/// sum = a + b.
class Sum : public Entity {
 public:
  explicit Sum(const std::string& name) : Entity(name) { setDescription("Sum", "sum = a + b"); }
  Input<double> a{this, "a"};
  Input<double> b{this, "b"};
  Output<double> sum{this,
                     "sum",
                     [this](double& v, Time t) {
                       ++computations;
                       v = a(t) + b(t);
                     },
                     {&a, &b}};
  int computations = 0;
};

}  // namespace sot::test
