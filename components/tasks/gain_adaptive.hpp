#pragma once

#include <cmath>
#include <string>

#include <sot/entity.hpp>

namespace sot::tasks {

/// sot-core's GainAdaptive: a gain that is high for small errors and low for large ones,
/// gain = a exp(-b |error|) + c with a = g0 - ginf, b = slope / a, c = ginf. So gain(0) = g0,
/// gain -> ginf as |error| -> infinity, and slope = -d gain / d|error| at 0. When g0 == ginf
/// (a = 0) the gain is constant and slope is ignored, as upstream.
class GainAdaptive : public Entity {
 public:
  static constexpr const char* kDoc =
      "Adaptive gain a*exp(-b*|error|) + c: g0 at zero error, ginf at infinity, -slope as the "
      "derivative at zero";

  explicit GainAdaptive(const std::string& name);
  static ParamSchema paramSchema();
  Params currentParams() const override;

  /// Throws sot::Error on negative gains, or a slope whose sign would make the gain grow
  /// without bound with the error.
  void set(double g0, double ginf, double slope);
  /// Upstream's setByPoint: g0 and ginf, and the gain at |error| = reference is
  /// ginf + percentage * (g0 - ginf), 0 < percentage < 1.
  void setByPoint(double g0, double ginf, double reference, double percentage);

 protected:
  void configure(const Params& params) override;

 private:
  void write(double g0, double ginf, double slope, double a, double b);

  double g0_ = 0.0;  ///< as set, for currentParams()
  double ginf_ = 0.0;
  double slope_ = 0.0;

  Input<Vector> error_{this, "error"};
  /// (a, b, c), written by set(); a signal so that the gain recomputes when it changes.
  Output<Vector> coefficients_{this, "coefficients", Shape{3}};
  Output<double> gain_{this,
                       "gain",
                       [this](double& g, Time t) {
                         const Vector& k = coefficients_(t);
                         g = k[0] * std::exp(-k[1] * error_(t).norm()) + k[2];
                       },
                       {&error_, &coefficients_}};
};

}  // namespace sot::tasks
