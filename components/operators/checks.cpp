#include "checks.hpp"

#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sot/fault.hpp>

namespace sot::operators {

namespace {

std::string str(Index i) { return std::to_string(i); }

Index integral(double v, const std::string& what) {
  if (v != std::floor(v)) {
    throw Error(ErrorCode::InvalidArgument, what + ": expected an integer, got " + toString(v));
  }
  return static_cast<Index>(v);
}

}  // namespace

void throwSize(const char* what, Index got, Index expected, const char* hint) {
  std::string m = std::string(what) + " has size " + str(got) + ", expected " + str(expected);
  if (*hint != '\0') m += std::string(" (") + hint + ")";
  throw Error(ErrorCode::InvalidArgument, m);
}

namespace {
thread_local Entity* t_target = nullptr;
}  // namespace

FaultTarget::FaultTarget(Entity& entity) noexcept : previous_(t_target) { t_target = &entity; }

FaultTarget::~FaultTarget() { t_target = previous_; }

bool fail(const char* signal, const char* format, ...) {
  std::array<char, Fault::kMessageSize> message{};
  va_list args;
  va_start(args, format);
  std::vsnprintf(message.data(), message.size(), format, args);
  va_end(args);
  if (t_target == nullptr) {
    throw Error(ErrorCode::InvalidArgument, std::string(signal) + ": " + message.data());
  }
  t_target->reportFault(t_target->findSignal(signal), ErrorCode::InvalidArgument, "%s",
                        message.data());
  return false;
}

bool failSize(const char* signal, Index got, Index expected, const char* hint) {
  return fail(signal, "size %lld, expected %lld%s%s%s", static_cast<long long>(got),
              static_cast<long long>(expected), *hint != '\0' ? " (" : "", hint,
              *hint != '\0' ? ")" : "");
}

bool failShape(const char* signal, Index rows, Index cols, Index erows, Index ecols) {
  return fail(signal, "%lldx%lld, expected %lldx%lld", static_cast<long long>(rows),
              static_cast<long long>(cols), static_cast<long long>(erows),
              static_cast<long long>(ecols));
}

bool failRange(const char* signal, Index size, Range range, const char* unit) {
  return fail(signal, "%lld %s: the selection [%lld, %lld) needs %lld",
              static_cast<long long>(size), unit, static_cast<long long>(range.start),
              static_cast<long long>(range.end), static_cast<long long>(range.end));
}

bool failInputSize(std::size_t input, Index got, Index expected, std::size_t reference) {
  std::array<char, 16> name{};
  std::snprintf(name.data(), name.size(), "sin%zu", input);
  return fail(name.data(), "size %lld, expected %lld (the size of sin%zu)",
              static_cast<long long>(got), static_cast<long long>(expected), reference);
}

bool failProductShape(std::size_t input, Index rows, Index cols, std::size_t previous) {
  std::array<char, 16> name{};
  std::snprintf(name.data(), name.size(), "sin%zu", input);
  return fail(name.data(), "%lld rows, expected %lld (the columns of sin%zu)",
              static_cast<long long>(rows), static_cast<long long>(cols), previous);
}

Range makeRange(std::int64_t start, std::int64_t end, const std::string& what) {
  if (start < 0 || end < start) {
    throw Error(ErrorCode::InvalidArgument, what + ": expected 0 <= start <= end, got [" +
                                                std::to_string(start) + ", " + std::to_string(end) +
                                                ")");
  }
  return {static_cast<Index>(start), static_cast<Index>(end)};
}

Range rangeFromVector(const Vector& v, const std::string& what) {
  if (v.size() != 2) {
    throw Error(ErrorCode::InvalidArgument,
                what + ": expected [start, end], got " + str(v.size()) + " numbers");
  }
  return makeRange(integral(v(0), what), integral(v(1), what), what);
}

std::vector<Range> rangesFromMatrix(const Matrix& m, const std::string& what) {
  if (m.size() != 0 && m.cols() != 2) {
    throw Error(ErrorCode::InvalidArgument,
                what + ": expected rows [start, end], got " + str(m.cols()) + " columns");
  }
  std::vector<Range> ranges;
  for (Index i = 0; i < m.rows() && m.cols() == 2; ++i) {
    ranges.push_back(rangeFromVector(m.row(i).transpose(), what + " row " + str(i)));
  }
  return ranges;
}

Index makeIndex(std::int64_t i, const std::string& what) {
  if (i < 0) {
    throw Error(ErrorCode::InvalidArgument,
                what + ": expected an index >= 0, got " + std::to_string(i));
  }
  return static_cast<Index>(i);
}

Vector rangeToVector(Range r) {
  Vector v(2);
  v << static_cast<double>(r.start), static_cast<double>(r.end);
  return v;
}

}  // namespace sot::operators
