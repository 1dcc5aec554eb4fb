#pragma once

#include <cstdint>
#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <string>
#include <vector>

// Size and index checks shared by the operators. The checks are inline and cheap; the messages
// are built out of line, only when a check fails, so that the tick path builds no string.

namespace sot::operators {

using Index = Eigen::Index;

/// A half-open index range [start, end).
struct Range {
  Index start = 0;
  Index end = 0;
  Index size() const { return end - start; }
};

/// Throws "SIGNAL has size GOT, expected EXPECTED" (and ` (HINT)` when a hint is given).
[[noreturn]] void throwSize(const char* signal, Index got, Index expected, const char* hint = "");
/// Throws "SIGNAL is ROWSxCOLS, expected EROWSxECOLS".
[[noreturn]] void throwShape(const char* signal, Index rows, Index cols, Index erows, Index ecols);
/// Throws "SIGNAL has SIZE UNIT: the selection [START, END) needs END".
[[noreturn]] void throwRange(const char* signal, Index size, Range range,
                             const char* unit = "elements");

/// Throws "ENTITY.SIGNAL has size GOT, expected EXPECTED (WHY)", for entities that name their
/// own signals.
[[noreturn]] void throwSizeOf(const SignalBase& signal, Index got, Index expected,
                              const std::string& why);

/// For variadic operators, whose inputs are numbered: "sinI has size GOT, expected EXPECTED
/// (the size of sinREF)".
[[noreturn]] void throwInputSize(std::size_t input, Index got, Index expected,
                                 std::size_t reference);
/// For products: "sinI has ROWS rows, expected COLS (the columns of sinPREV)".
[[noreturn]] void throwProductShape(std::size_t input, Index rows, Index cols,
                                    std::size_t previous);

inline void requireSize(const char* signal, const Vector& v, Index n, const char* hint = "") {
  if (v.size() != n) throwSize(signal, v.size(), n, hint);
}
inline void requireShape(const char* signal, const Matrix& m, Index rows, Index cols) {
  if (m.rows() != rows || m.cols() != cols) throwShape(signal, m.rows(), m.cols(), rows, cols);
}
inline void requireRange(const char* signal, Index size, Range range,
                         const char* unit = "elements") {
  if (range.end > size) throwRange(signal, size, range, unit);
}

/// Rethrows an error raised by an operator's computation with the entity's name before the
/// signal it starts with: "sin has size 5, ..." becomes "sel.sin has size 5, ...".
[[noreturn]] void rethrowFor(const Entity& entity, const Error& error);

/// [start, end) from command arguments or a param; throws naming `what` unless
/// 0 <= start <= end.
Range makeRange(std::int64_t start, std::int64_t end, const std::string& what);
/// [start, end) from a param vector of two integers.
Range rangeFromVector(const Vector& v, const std::string& what);
/// Rows of [start, end) pairs from a param matrix with two columns.
std::vector<Range> rangesFromMatrix(const Matrix& m, const std::string& what);
/// A non-negative integer from a command argument or a param.
Index makeIndex(std::int64_t i, const std::string& what);
/// The [start, end) pair as a param vector, for exports.
Vector rangeToVector(Range r);

}  // namespace sot::operators
