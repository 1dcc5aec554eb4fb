#include "sot/value.hpp"

#include <cmath>
#include <sstream>

#include "sot/error.hpp"

namespace sot {

namespace {

constexpr const char* kTypeNames[] = {"bool",   "int",         "double", "string", "vector",
                                      "matrix", "homogeneous", "list",   "none"};

[[noreturn]] void wrongType(ValueType expected, ValueType actual) {
  throw Error(ErrorCode::InvalidArgument,
              std::string("expected ") + typeName(expected) + ", got " + typeName(actual));
}

bool allFinite(const Value& v) {
  switch (v.type()) {
    case ValueType::Double:
      return std::isfinite(v.asDouble());
    case ValueType::Vector:
      return v.asVector().allFinite();
    case ValueType::Matrix:
      return v.asMatrix().allFinite();
    case ValueType::Homogeneous:
      return v.asHomogeneous().allFinite();
    case ValueType::List:
      for (const Value& item : v.asList()) {
        if (!allFinite(item)) return false;
      }
      return true;
    default:
      return true;
  }
}

std::string shapeText(const Shape& s) {
  std::string rows = s.rows < 0 ? "any" : std::to_string(s.rows);
  std::string cols = s.cols < 0 ? "any" : std::to_string(s.cols);
  return rows + "x" + cols;
}

}  // namespace

int ValueTraits<int>::from(const Value& v) {
  std::int64_t i = v.asInt();
  if (i < INT32_MIN || i > INT32_MAX) {
    throw Error(ErrorCode::InvalidArgument, "integer " + std::to_string(i) + " is out of range");
  }
  return static_cast<int>(i);
}

const char* typeName(ValueType type) { return kTypeNames[static_cast<int>(type)]; }

ValueType typeFromName(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(ValueType::None); ++i) {
    if (name == kTypeNames[i]) return static_cast<ValueType>(i);
  }
  throw Error(ErrorCode::InvalidArgument, "unknown value type '" + std::string(name) + "'");
}

ValueType Value::type() const {
  static constexpr ValueType kByIndex[] = {
      ValueType::None,   ValueType::Bool,        ValueType::Int,
      ValueType::Double, ValueType::String,      ValueType::Vector,
      ValueType::Matrix, ValueType::Homogeneous, ValueType::List};
  return kByIndex[data_.index()];
}

bool Value::asBool() const {
  if (auto* v = std::get_if<bool>(&data_)) return *v;
  wrongType(ValueType::Bool, type());
}

std::int64_t Value::asInt() const {
  if (auto* v = std::get_if<std::int64_t>(&data_)) return *v;
  wrongType(ValueType::Int, type());
}

double Value::asDouble() const {
  if (auto* v = std::get_if<double>(&data_)) return *v;
  if (auto* v = std::get_if<std::int64_t>(&data_)) return static_cast<double>(*v);
  wrongType(ValueType::Double, type());
}

const std::string& Value::asString() const {
  if (auto* v = std::get_if<std::string>(&data_)) return *v;
  wrongType(ValueType::String, type());
}

const Vector& Value::asVector() const {
  if (auto* v = std::get_if<Vector>(&data_)) return *v;
  wrongType(ValueType::Vector, type());
}

const Matrix& Value::asMatrix() const {
  if (auto* v = std::get_if<Matrix>(&data_)) return *v;
  wrongType(ValueType::Matrix, type());
}

const Homogeneous& Value::asHomogeneous() const {
  if (auto* v = std::get_if<Homogeneous>(&data_)) return *v;
  wrongType(ValueType::Homogeneous, type());
}

const ValueList& Value::asList() const {
  if (auto* v = std::get_if<ValueList>(&data_)) return *v;
  wrongType(ValueType::List, type());
}

bool Value::operator==(const Value& other) const {
  if (type() != other.type()) return false;
  switch (type()) {
    case ValueType::Vector: {
      const Vector& a = asVector();
      const Vector& b = other.asVector();
      return a.size() == b.size() && a == b;
    }
    case ValueType::Matrix: {
      const Matrix& a = asMatrix();
      const Matrix& b = other.asMatrix();
      return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
    }
    case ValueType::Homogeneous:
      return asHomogeneous() == other.asHomogeneous();
    default:
      return data_ == other.data_;
  }
}

bool Value::assignInPlace(const Value& v) {
  if (&v == this) return true;
  return std::visit(
      [this](const auto& x) {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) {
          const bool wasNone = isNone();
          data_ = std::monostate{};
          return wasNone;
        } else {
          return assignInPlace(x);
        }
      },
      v.data_);
}

bool Value::assignList(ValueList& held, const ValueList& v) {
  if (held.size() != v.size()) {
    held = v;
    return false;
  }
  bool fits = true;
  for (std::size_t i = 0; i < v.size(); ++i) fits = held[i].assignInPlace(v[i]) && fits;
  return fits;
}

void checkValue(const Value& value, ValueType type, const Shape& shape, std::string_view what) {
  const std::string prefix = std::string(what) + ": ";
  ValueType actual = value.type();
  bool promotable = type == ValueType::Double && actual == ValueType::Int;
  if (actual != type && !promotable) {
    throw Error(ErrorCode::InvalidArgument,
                prefix + "expected " + typeName(type) + ", got " + typeName(actual));
  }
  if (!allFinite(value)) {
    throw Error(ErrorCode::InvalidArgument, prefix + "non-finite numbers are not accepted");
  }
  if (type == ValueType::Vector && shape.rows >= 0 && value.asVector().size() != shape.rows) {
    throw Error(ErrorCode::InvalidArgument, prefix + "expected a vector of size " +
                                                std::to_string(shape.rows) + ", got size " +
                                                std::to_string(value.asVector().size()));
  }
  if (type == ValueType::Homogeneous) {
    const Homogeneous& h = value.asHomogeneous();
    if (h(3, 0) != 0 || h(3, 1) != 0 || h(3, 2) != 0 || h(3, 3) != 1) {
      throw Error(ErrorCode::InvalidArgument,
                  prefix + "the last row of a homogeneous matrix must be [0, 0, 0, 1]");
    }
  }
  if (type == ValueType::Matrix) {
    const Matrix& m = value.asMatrix();
    if ((shape.rows >= 0 && m.rows() != shape.rows) ||
        (shape.cols >= 0 && m.cols() != shape.cols)) {
      throw Error(ErrorCode::InvalidArgument,
                  prefix + "expected a matrix of size " + shapeText(shape) + ", got " +
                      std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
    }
  }
}

std::string toString(const Value& value) {
  std::ostringstream out;
  Eigen::IOFormat row(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]");
  switch (value.type()) {
    case ValueType::None:
      out << "none";
      break;
    case ValueType::Bool:
      out << (value.asBool() ? "true" : "false");
      break;
    case ValueType::Int:
      out << value.asInt();
      break;
    case ValueType::Double:
      out << value.asDouble();
      break;
    case ValueType::String:
      out << value.asString();
      break;
    case ValueType::Vector:
      out << value.asVector().transpose().format(row);
      break;
    case ValueType::Matrix:
      out << value.asMatrix().format(row);
      break;
    case ValueType::Homogeneous:
      out << value.asHomogeneous().format(row);
      break;
    case ValueType::List: {
      out << "(";
      const char* sep = "";
      for (const Value& item : value.asList()) {
        out << sep << toString(item);
        sep = ", ";
      }
      out << ")";
      break;
    }
  }
  return out.str();
}

}  // namespace sot
