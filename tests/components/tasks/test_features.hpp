// Test-local features (outputs error, jacobian and optionally errordot), so that the tasks
// plugin is tested without the features plugin.
#pragma once

#include <cmath>
#include <memory>
#include <random>
#include <sot/entity.hpp>
#include <sot/plugin.hpp>
#include <string>

namespace sot::test {

/// error, jacobian and errordot as stored values: set from params or from the test.
class ConstantFeature : public Entity {
 public:
  explicit ConstantFeature(const std::string& name, bool withErrordot = true)
      : Entity(name),
        errordot_(withErrordot ? std::make_unique<Output<Vector>>(this, "errordot") : nullptr) {
    set(Vector::Zero(0), Matrix::Zero(0, 0), Vector::Zero(0));
  }

  static ParamSchema schema() {
    ParamSchema s;
    s.add("error", ParamType::Vector, "error").byDefault(Value(Vector(Vector::Zero(1))));
    s.add("jacobian", ParamType::Matrix, "jacobian").byDefault(Value(Matrix(Matrix::Zero(1, 1))));
    s.add("errordot", ParamType::Vector, "errordot").byDefault(Value(Vector(Vector::Zero(1))));
    return s;
  }

  void configure(const Params& p) override {
    set(p.getVector("error"), p.getMatrix("jacobian"), p.getVector("errordot"));
  }

  void set(const Vector& e, const Matrix& j, const Vector& edot) {
    error_.write(e, error_.time());
    jacobian_.write(j, jacobian_.time());
    if (errordot_) errordot_->write(edot, errordot_->time());
  }

 private:
  Output<Vector> error_{this, "error"};
  Output<Matrix> jacobian_{this, "jacobian"};
  std::unique_ptr<Output<Vector>> errordot_;
};

/// A feature that moves at every tick without allocating: error_i = sin(0.01 t + i),
/// errordot_i = cos(0.01 t + i), a constant m x n jacobian.
class WaveFeature : public Entity {
 public:
  WaveFeature(const std::string& name, int m, int n) : Entity(name) {
    error_.write(Vector::Zero(m), kNever);
    errordot_.write(Vector::Zero(m), kNever);
    jacobian_.write(Matrix::Constant(m, n, 0.5), kNever);
  }

 private:
  static void wave(Vector& v, Time t, bool derivative) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double a = 0.01 * static_cast<double>(t) + static_cast<double>(i);
      v[i] = derivative ? std::cos(a) : std::sin(a);
    }
  }
  Output<Vector> error_{
      this, "error", [](Vector& e, Time t) { wave(e, t, false); }, {}, Recompute::EveryTick};
  Output<Matrix> jacobian_{this, "jacobian"};
  Output<Vector> errordot_{
      this, "errordot", [](Vector& e, Time t) { wave(e, t, true); }, {}, Recompute::EveryTick};
};

/// error = J x - r with a constant reference: jacobian J, errordot 0.
class LinearFeature : public Entity {
 public:
  explicit LinearFeature(const std::string& name) : Entity(name) {}

 private:
  Input<Vector> x_{this, "x"};
  Input<Matrix> J_{this, "J"};
  Input<Vector> r_{this, "r"};
  Output<Vector> error_{this,
                        "error",
                        [this](Vector& e, Time t) {
                          e.noalias() = J_(t) * x_(t);
                          e -= r_(t);
                        },
                        {&x_, &J_, &r_}};
  Output<Matrix> jacobian_{this, "jacobian", [this](Matrix& j, Time t) { j = J_(t); }, {&J_}};
  Output<Vector> errordot_{
      this, "errordot", [this](Vector& d, Time t) { d = Vector::Zero(r_(t).size()); }, {&r_}};
};

inline Vector randomVector(std::mt19937& rng, Eigen::Index n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

inline Matrix randomMatrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  return m;
}

}  // namespace sot::test
