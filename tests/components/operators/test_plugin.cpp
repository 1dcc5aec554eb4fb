// Plugin `optest`: a signal source for the operators' tests.
#include <cmath>
#include <sot/entity.hpp>
#include <sot/plugin.hpp>

namespace {

using sot::Matrix;
using sot::Params;
using sot::ParamSchema;
using sot::ParamType;
using sot::Time;
using sot::Vector;

/// value(t)_i = sin(omega_i t + phase_i) and matrix(t)_ij = sin(omega_0 t + i + 2 j), with t
/// the tick, recomputed at every tick.
class Wave : public sot::Entity {
 public:
  explicit Wave(const std::string& name) : Entity(name) {}
  static ParamSchema paramSchema() {
    ParamSchema s;
    s.add("omega", ParamType::Vector, "rad per tick").byDefault(Vector(Vector::Constant(3, 0.1)));
    s.add("phase", ParamType::Vector, "rad (default 0)");
    s.add("rows", ParamType::Int, "rows of matrix").byDefault(std::int64_t{3}).atLeast(1);
    s.add("cols", ParamType::Int, "columns of matrix").byDefault(std::int64_t{3}).atLeast(1);
    return s;
  }

 protected:
  void configure(const Params& p) override {
    omega_ = p.getVector("omega");
    phase_ = p.has("phase") ? p.getVector("phase") : Vector(Vector::Zero(omega_.size()));
    rows_ = p.getInt("rows");
    cols_ = p.getInt("cols");
  }

 private:
  Vector omega_ = Vector::Constant(3, 0.1);
  Vector phase_ = Vector::Zero(3);
  Eigen::Index rows_ = 3;
  Eigen::Index cols_ = 3;
  sot::Output<Vector> value_{
      this,
      "value",
      [this](Vector& y, Time t) { y = (omega_ * static_cast<double>(t) + phase_).array().sin(); },
      {},
      sot::Recompute::EveryTick};
  sot::Output<Matrix> matrix_{
      this,
      "matrix",
      [this](Matrix& m, Time t) {
        m.resize(rows_, cols_);
        for (Eigen::Index i = 0; i < rows_; ++i) {
          for (Eigen::Index j = 0; j < cols_; ++j) {
            m(i, j) = std::sin(omega_(0) * static_cast<double>(t) + static_cast<double>(i + 2 * j));
          }
        }
      },
      {},
      sot::Recompute::EveryTick};
};

}  // namespace

SOT_PLUGIN(optest) {
  registry.add<Wave>("Wave", "Test source: sines of the tick", Wave::paramSchema());
}
