#include "arithmetic_ops.hpp"

namespace sot::operators {

void StackOfVector::operator()(const std::vector<const Vector*>& xs, Vector& y) const {
  Index total = 0;
  for (const Vector* x : xs) total += x->size();
  y.resize(total);
  Index k = 0;
  for (const Vector* x : xs) {
    y.segment(k, x->size()) = *x;
    k += x->size();
  }
}

void MultiplyOfMatrix::operator()(const std::vector<const Matrix*>& xs, Matrix& y) {
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (xs[i]->rows() != xs[i - 1]->cols()) {
      failProductShape(i, xs[i]->rows(), xs[i - 1]->cols(), i - 1);
      return;
    }
  }
  if (xs.size() == 1) {
    y = *xs[0];
    return;
  }
  // Left to right through the partial products; noalias: no temporary for the result.
  const Matrix* left = xs[0];
  for (std::size_t i = 1; i + 1 < xs.size(); ++i) {
    partial_[i - 1].noalias() = *left * *xs[i];
    left = &partial_[i - 1];
  }
  y.noalias() = *left * *xs.back();
}

void MultiplyOfMatrixHomo::operator()(const std::vector<const Homogeneous*>& xs,
                                      Homogeneous& y) const {
  y = *xs[0];
  for (std::size_t i = 1; i < xs.size(); ++i) y = y * *xs[i];
}

void MultiplyMatrixVector::operator()(const Matrix& a, const Vector& b, Vector& y) const {
  if (!requireSize("sin2", b, a.cols(), "the number of columns of sin1")) return;
  y.noalias() = a * b;
}

void SubstractOfVector::operator()(const Vector& a, const Vector& b, Vector& y) const {
  if (!requireSize("sin2", b, a.size(), "the size of sin1")) return;
  y = a - b;
}

}  // namespace sot::operators
