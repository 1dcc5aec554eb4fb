#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

// Preconditions checked where data enters at configuration or on user input (a parameter, a
// command argument): sizes and finite values. In a tick, entities report faults instead.
// The checks are inline and cheap; the messages are built out of line, only on failure.

namespace sot::robotics {

/// Throws sot::Error (InvalidArgument) "WHAT has size GOT, expected EXPECTED".
[[noreturn]] void throwSize(const std::string& what, Eigen::Index got, Eigen::Index expected);
/// Throws "WHAT is ROWSxCOLS, expected EROWSxECOLS".
[[noreturn]] void throwShape(const std::string& what, Eigen::Index rows, Eigen::Index cols,
                             Eigen::Index erows, Eigen::Index ecols);
/// Throws "WHAT is not finite (entry I)".
[[noreturn]] void throwNotFinite(const std::string& what, Eigen::Index entry);

template <class Derived>
void requireSize(const Eigen::DenseBase<Derived>& v, Eigen::Index n, const char* what) {
  if (v.size() != n) throwSize(what, v.size(), n);
}

template <class Derived>
void requireShape(const Eigen::DenseBase<Derived>& m, Eigen::Index rows, Eigen::Index cols,
                  const char* what) {
  if (m.rows() != rows || m.cols() != cols) throwShape(what, m.rows(), m.cols(), rows, cols);
}

/// One vectorised sum: finite entries give a finite sum (NaN and +-inf do not).
template <class Derived>
void requireFinite(const Eigen::DenseBase<Derived>& v, const char* what) {
  if (std::isfinite(v.sum())) return;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v.derived().data()[i])) throwNotFinite(what, i);
  }
  throwNotFinite(what, 0);
}

}  // namespace sot::robotics
