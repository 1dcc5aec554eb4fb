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
  if (v.type() == ValueType::String && !parse(v.asString(), unused)) {
    throw Error(ErrorCode::InvalidArgument, "signal " + fullName() + ": expected " +
                                                std::to_string(n_) + " characters 0 or 1 (" +
                                                axes_ + "), got \"" + v.asString() + "\"");
  }
  Input<std::string>::setValue(v);
}

bool SelectionInput::at(Time t, Selection& out) {
  const std::string& s = (*this)(t);
  if (parse(s, out)) return true;
  entity()->reportFault(this, ErrorCode::InvalidArgument,
                        "expected %d characters 0 or 1 (%s), got \"%.64s\"", n_, axes_, s.c_str());
  return false;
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

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool checkSize(const SignalBase& s, const Vector& v, Eigen::Index n) {
  if (v.size() == n) return true;
  s.entity()->reportFault(&s, ErrorCode::InvalidArgument, "expected size %lld, got %lld",
                          static_cast<long long>(n), static_cast<long long>(v.size()));
  return false;
}

bool checkShape(const SignalBase& s, const Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() == rows && m.cols() == cols) return true;
  s.entity()->reportFault(&s, ErrorCode::InvalidArgument,
                          "expected a %lld x %lld matrix, got %lld x %lld",
                          static_cast<long long>(rows), static_cast<long long>(cols),
                          static_cast<long long>(m.rows()), static_cast<long long>(m.cols()));
  return false;
}

void validateSize(ValidationContext& ctx, const Input<Vector>& in, Eigen::Index n) {
  const Vector* v = ValidationContext::known(in);
  if (v != nullptr && v->size() != n) {
    ctx.fail(in, "expected size " + std::to_string(n) + ", got " + std::to_string(v->size()));
  }
}

void validateRows(ValidationContext& ctx, const Input<Matrix>& in, Eigen::Index rows) {
  const Matrix* m = ValidationContext::known(in);
  if (m != nullptr && m->rows() != rows) {
    ctx.fail(in, "expected " + std::to_string(rows) + " rows, got " + std::to_string(m->rows()));
  }
}

}  // namespace sot::features
