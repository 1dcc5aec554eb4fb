#include "oscillator.hpp"

#include <cmath>
#include <sot/error.hpp>

namespace sot::operators {

Oscillator::Oscillator(const std::string& name) : Entity(name) { setPeriodic(true); }

ParamSchema Oscillator::paramSchema() {
  ParamSchema s;
  s.add("amplitude", ParamType::Vector, "Amplitude of each entry").mandatory();
  s.add("omega", ParamType::Double, "Angular frequency, rad/s").byDefault(1.0);
  s.add("phase", ParamType::Vector, "Phase of each entry, rad (default zeros)");
  s.add("offset", ParamType::Vector, "Value about which each entry oscillates (default zeros)");
  return s;
}

void Oscillator::configure(const Params& params) {
  amplitude_ = params.getVector("amplitude");
  const Eigen::Index n = amplitude_.size();
  omega_ = params.getDouble("omega");
  phase_ = params.has("phase") ? params.getVector("phase") : Vector(Vector::Zero(n));
  offset_ = params.has("offset") ? params.getVector("offset") : Vector(Vector::Zero(n));
  for (const auto& [key, v] : {std::pair{"phase", &phase_}, std::pair{"offset", &offset_}}) {
    if (v->size() != n) {
      throw Error(ErrorCode::InvalidArgument,
                  std::string("param ") + key + " has size " + std::to_string(v->size()) +
                      ", expected that of amplitude, " + std::to_string(n));
    }
  }
  sout_.write(Vector::Zero(n), kNever);
  soutdot_.write(Vector::Zero(n), kNever);
  sample(0.0, kNever);
}

void Oscillator::tick(const TickContext& ctx) {
  sample(static_cast<double>(ctx.time + 1) * ctx.period, ctx.time);
}

void Oscillator::sample(double t, Time stamp) {
  Vector& s = sout_.mutableValue();
  Vector& d = soutdot_.mutableValue();
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double angle = omega_ * t + phase_(i);
    s(i) = offset_(i) + amplitude_(i) * std::sin(angle);
    d(i) = amplitude_(i) * omega_ * std::cos(angle);
  }
  sout_.commit(stamp);
  soutdot_.commit(stamp);
}

}  // namespace sot::operators
