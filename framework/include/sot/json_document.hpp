#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

// A strict JSON reader that remembers where every value stands in the text, for error messages
// of the form FILE:LINE:COL: /json/pointer: message. Includes the full nlohmann header: use it
// only in the translation units that read documents.

namespace sot {

struct SourceLocation {
  int line = 0;    ///< 1-based
  int column = 0;  ///< 1-based, in characters
};

/// One problem found in a document.
struct JsonIssue {
  SourceLocation where;
  std::string pointer;  ///< JSON pointer of the value at fault ("" for the root)
  std::string message;
};

struct JsonDocument {
  std::string file;
  nlohmann::json value;
  /// Location of the start of every value, by JSON pointer; for an object member, of its key.
  std::map<std::string, SourceLocation> locations;
  /// Duplicate keys (the first one is kept); the document is usable but must be refused.
  std::vector<JsonIssue> issues;

  /// The location of `pointer`, or of its nearest ancestor present in the document.
  SourceLocation locate(const std::string& pointer) const;
  /// "FILE:LINE:COL: POINTER: MESSAGE", located as locate() says.
  std::string format(const std::string& pointer, const std::string& message) const;
};

/// Thrown on text that is not JSON: what() is "FILE:LINE:COL: message".
class JsonSyntaxError : public std::runtime_error {
 public:
  JsonSyntaxError(const std::string& what, SourceLocation where)
      : std::runtime_error(what), where_(where) {}
  SourceLocation where() const { return where_; }

 private:
  SourceLocation where_;
};

/// Parses RFC 8259 JSON: no comments, no trailing commas, no NaN, at most `maxDepth` nested
/// arrays and objects. Duplicate keys are collected in issues, not thrown.
JsonDocument parseJsonDocument(std::string_view text, const std::string& file, int maxDepth = 128);

/// Escapes a key for a JSON pointer ("~" -> "~0", "/" -> "~1").
std::string pointerToken(const std::string& key);

}  // namespace sot
