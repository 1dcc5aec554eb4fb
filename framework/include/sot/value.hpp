#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace sot {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Homogeneous = Eigen::Matrix4d;

/// The closed set of types that signals carry and commands take and return.
enum class ValueType { Bool, Int, Double, String, Vector, Matrix, Homogeneous, List, None };

/// The name used in introspection, errors and the JSON protocol ("double", "vector", ...).
const char* typeName(ValueType type);
/// Parses a name produced by typeName(); throws sot::Error on an unknown name.
ValueType typeFromName(std::string_view name);

class Value;
using ValueList = std::vector<Value>;

/// A dynamically typed value of the closed set. Used at the edges (commands, the API, the
/// deployment loader); the tick path works on the typed signals and never builds one.
class Value {
 public:
  Value() : data_(std::monostate{}) {}
  Value(bool v) : data_(v) {}
  Value(int v) : data_(std::int64_t{v}) {}
  Value(std::int64_t v) : data_(v) {}
  Value(double v) : data_(v) {}
  Value(const char* v) : data_(std::string(v)) {}
  Value(std::string v) : data_(std::move(v)) {}
  Value(Vector v) : data_(std::move(v)) {}
  Value(Matrix v) : data_(std::move(v)) {}
  Value(const Homogeneous& v) : data_(v) {}
  Value(ValueList v) : data_(std::move(v)) {}
  /// Any other Eigen expression: fixed 4x4 ones become homogeneous matrices, one-dimensional ones
  /// vectors, the rest matrices.
  template <class Derived>
  Value(const Eigen::MatrixBase<Derived>& m) : data_(evaluate(m)) {}

  ValueType type() const;
  bool isNone() const { return std::holds_alternative<std::monostate>(data_); }

  /// Typed access; throws sot::Error naming the expected and actual type on a mismatch.
  bool asBool() const;
  std::int64_t asInt() const;
  /// Accepts an Int too: JSON writes 2 and 2.0 alike.
  double asDouble() const;
  const std::string& asString() const;
  const Vector& asVector() const;
  const Matrix& asMatrix() const;
  const Homogeneous& asHomogeneous() const;
  const ValueList& asList() const;

  bool operator==(const Value& other) const;
  bool operator!=(const Value& other) const { return !(*this == other); }

  /// Assigns `v` into the storage this value already holds, for copies made on the real-time
  /// loop. When this value holds the same type, nothing is allocated for a scalar, a
  /// homogeneous matrix, a vector or matrix with as many coefficients (Eigen keeps its buffer),
  /// a string of enough capacity, or a list of as many items that each fit. Otherwise it assigns
  /// anew, which may allocate or free, and returns false.
  template <class T>
  bool assignInPlace(const T& v);
  bool assignInPlace(const Value& v);

 private:
  static bool assignList(ValueList& held, const ValueList& v);

  template <class Derived>
  static auto evaluate(const Eigen::MatrixBase<Derived>& m) {
    if constexpr (Derived::RowsAtCompileTime == 4 && Derived::ColsAtCompileTime == 4) {
      return Homogeneous(m);
    } else if constexpr (Derived::ColsAtCompileTime == 1) {
      return Vector(m);
    } else if constexpr (Derived::RowsAtCompileTime == 1) {
      return Vector(m.transpose());
    } else {
      return Matrix(m);
    }
  }

  std::variant<std::monostate, bool, std::int64_t, double, std::string, Vector, Matrix, Homogeneous,
               ValueList>
      data_;
};

template <class T>
bool Value::assignInPlace(const T& v) {
  using Held = std::conditional_t<std::is_same_v<T, int>, std::int64_t, T>;
  Held* held = std::get_if<Held>(&data_);
  if (held == nullptr) {
    data_.emplace<Held>(v);
    return false;
  }
  if constexpr (std::is_same_v<Held, ValueList>) {
    return assignList(*held, v);
  } else {
    bool fits = true;
    if constexpr (std::is_same_v<Held, std::string>) {
      fits = held->capacity() >= v.size();
    } else if constexpr (std::is_same_v<Held, Vector> || std::is_same_v<Held, Matrix>) {
      fits = held->size() == v.size();
    }
    *held = v;
    return fits;
  }
}

/// Maps a C++ type of the closed set onto its ValueType and back.
template <class T>
struct ValueTraits;

template <>
struct ValueTraits<bool> {
  static constexpr ValueType type = ValueType::Bool;
  static bool from(const Value& v) { return v.asBool(); }
};
template <>
struct ValueTraits<std::int64_t> {
  static constexpr ValueType type = ValueType::Int;
  static std::int64_t from(const Value& v) { return v.asInt(); }
};
template <>
struct ValueTraits<int> {
  static constexpr ValueType type = ValueType::Int;
  static int from(const Value& v);
};
template <>
struct ValueTraits<double> {
  static constexpr ValueType type = ValueType::Double;
  static double from(const Value& v) { return v.asDouble(); }
};
template <>
struct ValueTraits<std::string> {
  static constexpr ValueType type = ValueType::String;
  static const std::string& from(const Value& v) { return v.asString(); }
};
template <>
struct ValueTraits<Vector> {
  static constexpr ValueType type = ValueType::Vector;
  static const Vector& from(const Value& v) { return v.asVector(); }
};
template <>
struct ValueTraits<Matrix> {
  static constexpr ValueType type = ValueType::Matrix;
  static const Matrix& from(const Value& v) { return v.asMatrix(); }
};
template <>
struct ValueTraits<Homogeneous> {
  static constexpr ValueType type = ValueType::Homogeneous;
  static const Homogeneous& from(const Value& v) { return v.asHomogeneous(); }
};
template <>
struct ValueTraits<ValueList> {
  static constexpr ValueType type = ValueType::List;
  static const ValueList& from(const Value& v) { return v.asList(); }
};
template <>
struct ValueTraits<void> {
  static constexpr ValueType type = ValueType::None;
};

/// Expected shape of a vector or matrix signal; -1 means "any".
struct Shape {
  Eigen::Index rows = -1;
  Eigen::Index cols = -1;
};

/// Checks that a value has the given type and shape and only finite numbers; throws sot::Error
/// that starts with `what` ("signal K.gain", "command IP.incr: argument 1").
void checkValue(const Value& value, ValueType type, const Shape& shape, std::string_view what);

/// A short human-readable rendering (for logs and the text tools, not for parsing).
std::string toString(const Value& value);

}  // namespace sot
