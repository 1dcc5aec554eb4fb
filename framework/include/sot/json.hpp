#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "sot/entity.hpp"
#include "sot/params.hpp"
#include "sot/value.hpp"

// JSON conversions of the remote API (docs/protocol.md) (values, introspection, graph). Only the
// forward declarations of nlohmann::json are seen here; the translation units that build JSON
// include the full header.

namespace sot {

class Pool;
class Factory;

/// Strict conversion: the JSON must have the expected type and shape and hold only finite
/// numbers; a double accepts an integer. Errors (sot::Error, InvalidArgument) start with `what`.
Value valueFromJson(const nlohmann::json& j, ValueType type, const Shape& shape,
                    const std::string& what);
/// Conversion without an expected type: booleans, integers, numbers, strings, arrays of numbers
/// (vectors), arrays of equal-length arrays of numbers (matrices), other arrays (lists).
Value valueFromJsonGuess(const nlohmann::json& j, const std::string& what);
/// Vectors become arrays, matrices arrays of rows; a non-finite number becomes null.
nlohmann::json valueToJson(const Value& v);

nlohmann::json toJson(const EntityInfo& info);
/// null when empty, else {"code" (the ErrorCode's name), "message", "entity", "signal" (short
/// name; null for a tick hook or the framework), "tick" (null outside a tick), "text"}.
nlohmann::json toJson(const Fault& fault);
/// {"entities": [{"name", "type", "roles"}], "edges": [{"from", "to"}]}
nlohmann::json graphToJson(const Pool& pool);
/// [{"type", "plugin", "doc", "params"}], params as a JSON Schema.
nlohmann::json factoryToJson(const Factory& factory);

/// A type's parameters as a JSON Schema object (types, sizes, ranges, defaults, docs).
nlohmann::json toJsonSchema(const ParamSchema& schema);
/// One parameter's value from JSON already checked against toJsonSchema(); paths as given.
Value paramFromJson(const ParamSpec& spec, const nlohmann::json& j, const std::string& what);
/// Parameters back to JSON, as a descriptor writes them.
nlohmann::json paramsToJson(const Params& params);

}  // namespace sot
