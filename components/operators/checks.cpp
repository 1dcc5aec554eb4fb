#include "checks.hpp"

#include <cmath>

namespace sot::operators {

namespace {

std::string str(Index i) { return std::to_string(i); }

std::string rangeText(Range r) { return "[" + str(r.start) + ", " + str(r.end) + ")"; }

Index integral(double v, const std::string& what) {
  if (v != std::floor(v)) {
    throw Error(ErrorCode::InvalidArgument, what + ": expected an integer, got " + toString(v));
  }
  return static_cast<Index>(v);
}

}  // namespace

void throwSize(const char* signal, Index got, Index expected, const char* hint) {
  std::string m = std::string(signal) + " has size " + str(got) + ", expected " + str(expected);
  if (*hint != '\0') m += std::string(" (") + hint + ")";
  throw Error(ErrorCode::InvalidArgument, m);
}

void throwShape(const char* signal, Index rows, Index cols, Index erows, Index ecols) {
  throw Error(ErrorCode::InvalidArgument, std::string(signal) + " is " + str(rows) + "x" +
                                              str(cols) + ", expected " + str(erows) + "x" +
                                              str(ecols));
}

void throwRange(const char* signal, Index size, Range range, const char* unit) {
  throw Error(ErrorCode::InvalidArgument, std::string(signal) + " has " + str(size) + " " + unit +
                                              ": the selection " + rangeText(range) + " needs " +
                                              str(range.end));
}

void throwSizeOf(const SignalBase& signal, Index got, Index expected, const std::string& why) {
  throw Error(ErrorCode::InvalidArgument, signal.fullName() + " has size " + str(got) +
                                              ", expected " + str(expected) + " (" + why + ")");
}

void throwInputSize(std::size_t input, Index got, Index expected, std::size_t reference) {
  throw Error(ErrorCode::InvalidArgument, "sin" + std::to_string(input) + " has size " + str(got) +
                                              ", expected " + str(expected) + " (the size of sin" +
                                              std::to_string(reference) + ")");
}

void throwProductShape(std::size_t input, Index rows, Index cols, std::size_t previous) {
  throw Error(ErrorCode::InvalidArgument,
              "sin" + std::to_string(input) + " has " + str(rows) + " rows, expected " + str(cols) +
                  " (the columns of sin" + std::to_string(previous) + ")");
}

void rethrowFor(const Entity& entity, const Error& error) {
  throw Error(error.code(), entity.name() + "." + error.what());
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
