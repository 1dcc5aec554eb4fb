#pragma once

#include <type_traits>
#include <vector>

#include "variadic_operator.hpp"

// Stacking, sums and products.

namespace sot::operators {

/// sout = (sin1, sin2, ..., sinN).
struct StackOfVector : VariadicOpBase {
  using In = Vector;
  using Out = Vector;
  static constexpr const char* kType = "Stack_of_vector";
  static constexpr const char* kDoc =
      "Stacks vectors: sout = (sin1, sin2, ..., sinN); N = 2 unless param n says otherwise";
  static constexpr std::size_t kFirstInput = 1;  // upstream's binary operator: sin1, sin2

  void operator()(const std::vector<const Vector*>& xs, Vector& y) const;
};

/// sout = sum of coeffs[i] * sin_i.
template <class T>
struct LinearCombination : VariadicOpBase {
  using In = T;
  using Out = T;

  static void params(ParamSchema& s) {
    s.add("coeffs", ParamType::Vector, "One coefficient per input (default: all 1)");
  }
  void resize(std::size_t n) { coeffs_ = Vector::Ones(static_cast<Index>(n)); }
  void configure(const Params& p) {
    if (p.has("coeffs")) setCoeffs(p.getVector("coeffs"), "param coeffs");
  }
  void exportParams(Params& p) const { p.set("coeffs", coeffs_); }
  template <class Host>
  void addCommands(Host& h) {
    h.command("setCoeffs", "Set the coefficients, one per input", [this, &h](const Vector& c) {
      setCoeffs(c, "setCoeffs");
      h.changed();
    });
    Command& get =
        h.command("getCoeffs", "The coefficients, one per input", [this] { return coeffs_; });
    get.setReadOnly();
  }
  void setCoeffs(const Vector& c, const char* what) {
    if (c.size() != coeffs_.size()) {
      throwSize(what, c.size(), coeffs_.size(), "one coefficient per input");
    }
    coeffs_ = c;
  }
  void operator()(const std::vector<const T*>& xs, T& y) const {
    if constexpr (std::is_same_v<T, Vector>) {
      for (std::size_t i = 1; i < xs.size(); ++i) {
        if (xs[i]->size() != xs[0]->size()) {
          failInputSize(i, xs[i]->size(), xs[0]->size(), 0);
          return;
        }
      }
    }
    y = coeffs_(0) * *xs[0];
    for (std::size_t i = 1; i < xs.size(); ++i) y += coeffs_(static_cast<Index>(i)) * *xs[i];
  }

  Vector coeffs_;
};

struct AddOfVector : LinearCombination<Vector> {
  static constexpr const char* kType = "Add_of_vector";
  static constexpr const char* kDoc =
      "Linear combination of vectors of one size: sout = sum of coeffs[i] * sin_i, i = 0..n-1 "
      "(n = 2 by default; coeffs all 1 by default, command setCoeffs)";
};

struct AddOfDouble : LinearCombination<double> {
  static constexpr const char* kType = "Add_of_double";
  static constexpr const char* kDoc =
      "Linear combination of numbers: sout = sum of coeffs[i] * sin_i, i = 0..n-1 (n = 2 by "
      "default; coeffs all 1 by default, command setCoeffs)";
};

/// sout = sin0 * sin1 * ... (matrix products, in order).
struct MultiplyOfMatrix : VariadicOpBase {
  using In = Matrix;
  using Out = Matrix;
  static constexpr const char* kType = "Multiply_of_matrix";
  static constexpr const char* kDoc =
      "Product of matrices: sout = sin0 * sin1 * ... * sin(n-1) (n = 2 by default)";

  void resize(std::size_t n) { partial_.resize(n > 2 ? n - 2 : 0); }
  void operator()(const std::vector<const Matrix*>& xs, Matrix& y);

  /// The partial products, each kept at its size so that no evaluation allocates.
  std::vector<Matrix> partial_;
};

/// sout = sin0 * sin1 * ... (4x4).
struct MultiplyOfMatrixHomo : VariadicOpBase {
  using In = Homogeneous;
  using Out = Homogeneous;
  static constexpr const char* kType = "Multiply_of_matrixHomo";
  static constexpr const char* kDoc =
      "Composition of homogeneous matrices: sout = sin0 * sin1 * ... * sin(n-1) (n = 2 by "
      "default)";

  void operator()(const std::vector<const Homogeneous*>& xs, Homogeneous& y) const;
};

/// sout = sin1 * sin2 (a number times a vector).
struct MultiplyDoubleVector : OpBase {
  using In1 = double;
  using In2 = Vector;
  using Out = Vector;
  static constexpr const char* kType = "Multiply_double_vector";
  static constexpr const char* kDoc = "Scales a vector: sout = sin1 * sin2 (sin1 a number)";

  void operator()(double a, const Vector& b, Vector& y) const { y = a * b; }
};

/// sout = sin1 * sin2 (a matrix times a vector).
struct MultiplyMatrixVector : OpBase {
  using In1 = Matrix;
  using In2 = Vector;
  using Out = Vector;
  static constexpr const char* kType = "Multiply_matrix_vector";
  static constexpr const char* kDoc = "Matrix times vector: sout = sin1 * sin2";

  void operator()(const Matrix& a, const Vector& b, Vector& y) const;
};

/// sout = sin1 - sin2.
struct SubstractOfVector : OpBase {
  using In1 = Vector;
  using In2 = Vector;
  using Out = Vector;
  static constexpr const char* kType = "Substract_of_vector";
  static constexpr const char* kDoc = "Difference of two vectors of one size: sout = sin1 - sin2";

  void operator()(const Vector& a, const Vector& b, Vector& y) const;
};

}  // namespace sot::operators
