#pragma once

#include <cstdint>
#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <string>
#include <vector>

// Size and index checks shared by the operators. The checks are inline and cheap; a failed one
// reports a fault of the operator that is computing (OperatorEntity::run names it for the
// thread), formatted into a fixed buffer: the tick path builds no string and throws nothing.

namespace sot::operators {

using Index = Eigen::Index;

/// A half-open index range [start, end).
struct Range {
  Index start = 0;
  Index end = 0;
  Index size() const { return end - start; }
};

/// Configuration and commands: throws "WHAT has size GOT, expected EXPECTED" (and ` (HINT)`).
[[noreturn]] void throwSize(const char* what, Index got, Index expected, const char* hint = "");

/// Names, for the thread it is made on, the operator entity whose computation runs: the checks
/// below report its faults. Outside one (an op called directly) a failed check throws
/// sot::Error with the same text instead.
class FaultTarget {
 public:
  explicit FaultTarget(Entity& entity) noexcept;
  ~FaultTarget();
  FaultTarget(const FaultTarget&) = delete;
  FaultTarget& operator=(const FaultTarget&) = delete;

 private:
  Entity* previous_;
};

/// Reports "MESSAGE" as a fault of the computing operator's signal `signal` (its short name);
/// returns false, for `if (!check) return;`.
bool fail(const char* signal, const char* format, ...) __attribute__((format(printf, 2, 3)));

/// "size GOT, expected EXPECTED" (and ` (HINT)` when a hint is given).
bool failSize(const char* signal, Index got, Index expected, const char* hint = "");
/// "ROWSxCOLS, expected EROWSxECOLS".
bool failShape(const char* signal, Index rows, Index cols, Index erows, Index ecols);
/// "SIZE UNIT: the selection [START, END) needs END".
bool failRange(const char* signal, Index size, Range range, const char* unit = "elements");
/// For variadic operators, whose inputs are numbered: sinI, "size GOT, expected EXPECTED (the
/// size of sinREF)".
bool failInputSize(std::size_t input, Index got, Index expected, std::size_t reference);
/// For products: sinI, "ROWS rows, expected COLS (the columns of sinPREV)".
bool failProductShape(std::size_t input, Index rows, Index cols, std::size_t previous);

inline bool requireSize(const char* signal, const Vector& v, Index n, const char* hint = "") {
  return v.size() == n || failSize(signal, v.size(), n, hint);
}
inline bool requireShape(const char* signal, const Matrix& m, Index rows, Index cols) {
  return (m.rows() == rows && m.cols() == cols) ||
         failShape(signal, m.rows(), m.cols(), rows, cols);
}
inline bool requireRange(const char* signal, Index size, Range range,
                         const char* unit = "elements") {
  return range.end <= size || failRange(signal, size, range, unit);
}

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
