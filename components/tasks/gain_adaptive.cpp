#include "gain_adaptive.hpp"

#include <cmath>
#include <sot/error.hpp>

namespace sot::tasks {

namespace {

// Upstream's defaults: a constant gain of 0.1.
constexpr double kG0 = 0.1;
constexpr double kGinf = 0.1;
constexpr double kSlope = 1.0;

std::string text(double v) { return toString(Value(v)); }

void checkGains(double g0, double ginf) {
  if (!(g0 >= 0.0) || !(ginf >= 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                "gains must be >= 0, got g0 = " + text(g0) + " and ginf = " + text(ginf));
  }
}

}  // namespace

GainAdaptive::GainAdaptive(const std::string& name) : Entity(name) {
  set(kG0, kGinf, kSlope);
  addCommand("set", "Set (g0, ginf, slope): gain at 0, gain at infinity, -derivative at 0",
             [this](double g0, double ginf, double slope) { set(g0, ginf, slope); });
  addCommand(
      "setByPoint",
      "Set (g0, ginf, reference, percentage): the gain at |error| = reference is "
      "ginf + percentage * (g0 - ginf)",
      [this](double g0, double ginf, double ref, double p) { setByPoint(g0, ginf, ref, p); });
  addCommand("setConstant", "Set a constant gain", [this](double g) { set(g, g, 0.0); });
}

ParamSchema GainAdaptive::paramSchema() {
  ParamSchema s;
  s.add("g0", ParamType::Double, "Gain at zero error").byDefault(kG0).atLeast(0.0);
  s.add("ginf", ParamType::Double, "Gain as the error grows to infinity")
      .byDefault(kGinf)
      .atLeast(0.0);
  s.add("slope", ParamType::Double, "-d gain / d|error| at zero error (sign of g0 - ginf)")
      .byDefault(kSlope);
  return s;
}

void GainAdaptive::configure(const Params& params) {
  set(params.getDouble("g0"), params.getDouble("ginf"), params.getDouble("slope"));
}

Params GainAdaptive::currentParams() const {
  Params p;
  p.set("g0", g0_);
  p.set("ginf", ginf_);
  p.set("slope", slope_);
  return p;
}

void GainAdaptive::set(double g0, double ginf, double slope) {
  checkGains(g0, ginf);
  const double a = g0 - ginf;
  if (a == 0.0) {
    write(g0, ginf, slope, 0.0, 0.0);  // slope is ignored, but kept as given
    return;
  }
  const double b = slope / a;
  if (b < 0.0) {
    throw Error(ErrorCode::InvalidArgument,
                "slope " + text(slope) + " must have the sign of g0 - ginf = " + text(a) +
                    ": otherwise the gain grows without bound with the error");
  }
  write(g0, ginf, slope, a, b);
}

void GainAdaptive::setByPoint(double g0, double ginf, double reference, double percentage) {
  checkGains(g0, ginf);
  if (!(reference > 0.0) || !(percentage > 0.0 && percentage < 1.0)) {
    throw Error(ErrorCode::InvalidArgument, "expected reference > 0 and 0 < percentage < 1, got " +
                                                text(reference) + " and " + text(percentage));
  }
  const double a = g0 - ginf;
  const double b = a == 0.0 ? 0.0 : -std::log(percentage) / reference;
  write(g0, ginf, a * b, a, b);
}

void GainAdaptive::write(double g0, double ginf, double slope, double a, double b) {
  g0_ = g0;
  ginf_ = ginf;
  slope_ = slope;
  coefficients_.write(Eigen::Vector3d(a, b, ginf), coefficients_.time());
}

}  // namespace sot::tasks
