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
/// refused when set, with a message naming the signal; one arriving through a plug is reported
/// as a fault of the same text.
class SelectionInput : public Input<std::string> {
 public:
  /// `axes` names the components for messages ("x y z rx ry rz").
  SelectionInput(Entity* entity, std::string name, int n, const char* axes);

  void setValue(const Value& v) override;
  /// The selection read at t into `out` (allocates nothing); false after reporting a fault of
  /// the entity when the string is malformed.
  bool at(Time t, Selection& out);

 private:
  bool parse(const std::string& s, Selection& out) const;

  int n_;
  const char* axes_;
};

/// A number as messages show it (shortest form, "0.7" rather than "0.700000").
std::string number(double x);

/// True when the size fits; otherwise false, after reporting a fault of the signal's entity
/// naming the signal, its size and the size expected (tick path: allocates nothing).
bool checkSize(const SignalBase& s, const Vector& v, Eigen::Index n);
bool checkShape(const SignalBase& s, const Matrix& m, Eigen::Index rows, Eigen::Index cols);
/// The same at compile time, for Entity::validate: a known value that does not fit fails `ctx`.
void validateSize(ValidationContext& ctx, const Input<Vector>& in, Eigen::Index n);
void validateRows(ValidationContext& ctx, const Input<Matrix>& in, Eigen::Index rows);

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
