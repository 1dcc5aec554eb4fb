#include "feature_support.hpp"

#include <sot/error.hpp>
#include <sstream>

namespace sot::features {

SelectionInput::SelectionInput(Entity* entity, std::string name, int n, const char* axes)
    : Input<std::string>(entity, std::move(name), std::string(static_cast<std::size_t>(n), '1')),
      n_(n),
      axes_(axes) {}

void SelectionInput::setValue(const Value& v) {
  Selection unused;
  if (v.type() == ValueType::String && !parse(v.asString(), unused)) refuse(v.asString());
  Input<std::string>::setValue(v);
}

Selection SelectionInput::at(Time t) {
  const std::string& s = (*this)(t);
  Selection out;
  if (!parse(s, out)) refuse(s);
  return out;
}

bool SelectionInput::parse(const std::string& s, Selection& out) const {
  if (static_cast<int>(s.size()) != n_) return false;
  out.count = 0;
  for (int k = 0; k < n_; ++k) {
    const char c = s[static_cast<std::size_t>(k)];
    if (c != '0' && c != '1') return false;
    if (c == '1') out.rows[static_cast<std::size_t>(out.count++)] = k;
  }
  return true;
}

void SelectionInput::refuse(const std::string& s) const {
  throw Error(ErrorCode::InvalidArgument, "signal " + fullName() + ": expected " +
                                              std::to_string(n_) + " characters 0 or 1 (" + axes_ +
                                              "), got \"" + s + "\"");
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void checkSize(const SignalBase& s, const Vector& v, Eigen::Index n) {
  if (v.size() != n) {
    throw Error(ErrorCode::InvalidArgument, "signal " + s.fullName() + ": expected size " +
                                                std::to_string(n) + ", got " +
                                                std::to_string(v.size()));
  }
}

void checkShape(const SignalBase& s, const Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) {
    throw Error(ErrorCode::InvalidArgument,
                "signal " + s.fullName() + ": expected a " + std::to_string(rows) + " x " +
                    std::to_string(cols) + " matrix, got " + std::to_string(m.rows()) + " x " +
                    std::to_string(m.cols()));
  }
}

}  // namespace sot::features
