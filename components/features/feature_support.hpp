#pragma once

#include <array>
#include <sot/entity.hpp>
#include <string>

// What every feature shares: the component selection (`selec`), size checks that name the
// signal at fault, and the copy of selected rows into outputs sized once.

namespace sot::features {

/// Which of n (at most 6) components a feature keeps, in order.
struct Selection {
  std::array<int, 6> rows{};
  int count = 0;
};

/// A string of n characters 0 or 1, character k keeping component k. A malformed string is
/// refused when set, with a message naming the signal; one arriving through a plug makes the
/// evaluation throw the same message.
class SelectionInput : public Input<std::string> {
 public:
  /// `axes` names the components for messages ("x y z rx ry rz").
  SelectionInput(Entity* entity, std::string name, int n, const char* axes);

  void setValue(const Value& v) override;
  /// The selection read at t (allocates nothing).
  Selection at(Time t);

 private:
  bool parse(const std::string& s, Selection& out) const;
  [[noreturn]] void refuse(const std::string& s) const;

  int n_;
  const char* axes_;
};

/// A number as messages show it (shortest form, "0.7" rather than "0.700000").
std::string number(double x);

/// Throw sot::Error naming the signal, its size and the size expected.
void checkSize(const SignalBase& s, const Vector& v, Eigen::Index n);
void checkShape(const SignalBase& s, const Matrix& m, Eigen::Index rows, Eigen::Index cols);

/// out = the selected entries of `full`.
template <class V>
void selectEntries(const Selection& s, const V& full, Vector& out) {
  out.resize(s.count);
  for (int i = 0; i < s.count; ++i) out(i) = full(s.rows[i]);
}

/// out (count x nv) = the selected rows of a matrix given column by column: column(c) is the
/// full column c, evaluated into a fixed-size N-vector, so nothing is allocated whatever nv.
template <int N, class ColumnFn>
void selectColumns(const Selection& s, Eigen::Index nv, Matrix& out, ColumnFn&& column) {
  out.resize(s.count, nv);
  for (Eigen::Index c = 0; c < nv; ++c) {
    const Eigen::Matrix<double, N, 1> col = column(c);
    for (int i = 0; i < s.count; ++i) out(i, c) = col(s.rows[i]);
  }
}

}  // namespace sot::features
