#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

// A validator for the subset of JSON Schema (2020-12) that the project's schemas use: $ref to
// "#/$defs/...", type, properties, required, additionalProperties, items, minItems, maxItems,
// uniqueItems, minimum, maximum, exclusiveMinimum, exclusiveMaximum, enum, pattern, minLength.
// Annotations (title, description, default, examples, $schema, $id, format) are ignored. Messages
// say what was expected and what was found. Includes the full nlohmann header.

namespace sot {

struct SchemaIssue {
  std::string pointer;  ///< of the value at fault (for an unknown key, of the key)
  std::string message;
};

/// Checks `value`, found at JSON pointer `pointer`, against `schema`; `root` resolves $ref.
/// Appends every problem found to `out`; returns true when there was none.
bool validateSchema(const nlohmann::json& root, const nlohmann::json& schema,
                    const nlohmann::json& value, const std::string& pointer,
                    std::vector<SchemaIssue>& out);

/// "a string", "the number 2.5", "an array of 3 element(s)"... for messages.
std::string describeJson(const nlohmann::json& value);

/// The closest of `candidates` to `word` within two edits, or empty.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
/// ` (did you mean "X"?)` for a non-empty closest match, else nothing: for message suffixes.
std::string didYouMean(const std::string& closest);

}  // namespace sot
