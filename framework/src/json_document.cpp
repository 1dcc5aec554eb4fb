#include "sot/json_document.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sot {

namespace {

class Reader {
 public:
  Reader(std::string_view text, JsonDocument& doc, int maxDepth)
      : text_(text), doc_(doc), maxDepth_(maxDepth) {}

  void run() {
    skipSpace();
    doc_.value = parseValue("", 0);
    skipSpace();
    if (pos_ < text_.size()) fail("unexpected text after the JSON value");
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { failAt(here(), message); }
  [[noreturn]] void failAt(SourceLocation at, const std::string& message) const {
    throw JsonSyntaxError(doc_.file + ":" + std::to_string(at.line) + ":" +
                              std::to_string(at.column) + ": " + message,
                          at);
  }

  SourceLocation here() const { return {line_, column_}; }
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }

  void advance() {
    const char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++column_;  // UTF-8 continuation bytes do not start a character
    }
  }

  void skipSpace() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) {
      advance();
    }
  }

  void expect(char c, const char* what) {
    if (peek() != c) fail(std::string("expected ") + what + describeNext());
    advance();
  }

  std::string describeNext() const {
    if (atEnd()) return ", got the end of the text";
    return std::string(", got '") + peek() + "'";
  }

  nlohmann::json parseValue(const std::string& pointer, int depth) {
    doc_.locations.emplace(pointer, here());
    switch (peek()) {
      case '{':
        return parseObject(pointer, depth + 1);
      case '[':
        return parseArray(pointer, depth + 1);
      case '"':
        return parseString();
      case 't':
        return parseWord("true", true);
      case 'f':
        return parseWord("false", false);
      case 'n':
        return parseWord("null", nullptr);
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9')) return parseNumber();
        fail("expected a value" + describeNext());
    }
  }

  void checkDepth(int depth) const {
    if (depth > maxDepth_) fail("nesting deeper than " + std::to_string(maxDepth_) + " levels");
  }

  nlohmann::json parseObject(const std::string& pointer, int depth) {
    checkDepth(depth);
    advance();
    nlohmann::json object = nlohmann::json::object();
    skipSpace();
    if (peek() == '}') {
      advance();
      return object;
    }
    for (;;) {
      skipSpace();
      const SourceLocation keyAt = here();
      if (peek() != '"') fail("expected a key in double quotes" + describeNext());
      std::string key = parseString();
      const std::string member = pointer + "/" + pointerToken(key);
      skipSpace();
      expect(':', "':' after the key");
      skipSpace();
      const bool duplicate = object.contains(key);
      if (duplicate) {
        doc_.issues.push_back({keyAt, member, "duplicate key '" + key + "'"});
        JsonDocument scratch;  // parse and drop the repeated value, keep the first one's locations
        scratch.file = doc_.file;
        Reader sub(*this, scratch);
        sub.parseValue(member, depth);
        adopt(sub);
      } else {
        object[key] = parseValue(member, depth);
        doc_.locations[member] = keyAt;
      }
      skipSpace();
      if (peek() == ',') {
        advance();
        continue;
      }
      expect('}', "',' or '}' in an object");
      return object;
    }
  }

  nlohmann::json parseArray(const std::string& pointer, int depth) {
    checkDepth(depth);
    advance();
    nlohmann::json array = nlohmann::json::array();
    skipSpace();
    if (peek() == ']') {
      advance();
      return array;
    }
    for (;;) {
      skipSpace();
      array.push_back(parseValue(pointer + "/" + std::to_string(array.size()), depth));
      skipSpace();
      if (peek() == ',') {
        advance();
        continue;
      }
      expect(']', "',' or ']' in an array");
      return array;
    }
  }

  nlohmann::json parseWord(const char* word, nlohmann::json value) {
    for (const char* c = word; *c != '\0'; ++c) {
      if (peek() != *c) fail(std::string("expected '") + word + "'" + describeNext());
      advance();
    }
    return value;
  }

  unsigned hex4() {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = peek();
      int d = (c >= '0' && c <= '9')   ? c - '0'
              : (c >= 'a' && c <= 'f') ? c - 'a' + 10
              : (c >= 'A' && c <= 'F') ? c - 'A' + 10
                                       : -1;
      if (d < 0) fail("expected four hexadecimal digits after \\u");
      v = v * 16 + static_cast<unsigned>(d);
      advance();
    }
    return v;
  }

  static void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  unsigned escapedCodePoint() {
    unsigned cp = hex4();
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (peek() != '\\') fail("a high surrogate must be followed by a low one");
      advance();
      expect('u', "'u' of a low surrogate");
      unsigned low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) fail("invalid low surrogate");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
      fail("a low surrogate without a high one");
    }
    return cp;
  }

  void parseEscape(std::string& out) {
    advance();
    const char c = peek();
    static constexpr std::string_view kFrom = "\"\\/bfnrt";
    static constexpr std::string_view kTo = "\"\\/\b\f\n\r\t";
    if (std::size_t i = kFrom.find(c); c != '\0' && i != std::string_view::npos) {
      out += kTo[i];
      advance();
    } else if (c == 'u') {
      advance();
      appendUtf8(out, escapedCodePoint());
    } else {
      fail("invalid escape sequence in a string");
    }
  }

  std::string parseString() {
    advance();
    std::string out;
    for (;;) {
      if (atEnd()) fail("unterminated string");
      const char c = peek();
      if (c == '"') {
        advance();
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c == '\\') {
        parseEscape(out);
      } else {
        out += c;
        advance();
      }
    }
  }

  void digits() {
    if (!(peek() >= '0' && peek() <= '9')) fail("expected a digit" + describeNext());
    while (peek() >= '0' && peek() <= '9') advance();
  }

  nlohmann::json parseNumber() {
    const std::size_t start = pos_;
    bool integer = true;
    if (peek() == '-') advance();
    if (peek() == '0') {
      advance();
      if (peek() >= '0' && peek() <= '9') fail("a number cannot start with 0");
    } else {
      digits();
    }
    if (peek() == '.') {
      integer = false;
      advance();
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      integer = false;
      advance();
      if (peek() == '+' || peek() == '-') advance();
      digits();
    }
    const std::string_view token = text_.substr(start, pos_ - start);
    if (integer) {
      std::int64_t i = 0;
      auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
      if (ec == std::errc() && end == token.data() + token.size()) return i;
    }
    const std::string copy(token);
    const double d = std::strtod(copy.c_str(), nullptr);
    // A number holds on one line of ASCII: its start is that many columns back.
    const SourceLocation at{line_, column_ - static_cast<int>(pos_ - start)};
    if (!std::isfinite(d)) failAt(at, "number " + copy + " is out of range");
    return d;
  }

  // Continues a parse inside another document (used to read and drop a duplicate key's value).
  Reader(Reader& parent, JsonDocument& doc)
      : text_(parent.text_),
        doc_(doc),
        maxDepth_(parent.maxDepth_),
        pos_(parent.pos_),
        line_(parent.line_),
        column_(parent.column_) {}

  void adopt(const Reader& sub) {
    pos_ = sub.pos_;
    line_ = sub.line_;
    column_ = sub.column_;
    for (const JsonIssue& issue : sub.doc_.issues) doc_.issues.push_back(issue);
  }

  std::string_view text_;
  JsonDocument& doc_;
  int maxDepth_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::string pointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

SourceLocation JsonDocument::locate(const std::string& pointer) const {
  std::string p = pointer;
  for (;;) {
    auto it = locations.find(p);
    if (it != locations.end()) return it->second;
    if (p.empty()) return {1, 1};
    p = p.substr(0, p.rfind('/'));
  }
}

std::string JsonDocument::format(const std::string& pointer, const std::string& message) const {
  const SourceLocation at = locate(pointer);
  return file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " +
         (pointer.empty() ? "/" : pointer) + ": " + message;
}

namespace {

/// Length of the UTF-8 sequence starting at text[i] (RFC 3629: no overlongs, no surrogates, at
/// most U+10FFFF), or 0 when it is not one.
std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto b = [&](std::size_t k) {
    return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u;
  };
  const auto cont = [&](std::size_t k) { return (b(k) & 0xC0u) == 0x80u; };
  const unsigned c = b(0);
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const bool ok =
        cont(1) && cont(2) && !(c == 0xE0 && b(1) < 0xA0) && !(c == 0xED && b(1) > 0x9F);
    return ok ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const bool ok =
        cont(1) && cont(2) && cont(3) && !(c == 0xF0 && b(1) < 0x90) && !(c == 0xF4 && b(1) > 0x8F);
    return ok ? 4 : 0;
  }
  return 0;
}

/// JSON text is UTF-8 without a byte-order mark (RFC 8259 section 8.1).
void checkEncoding(std::string_view text, const std::string& file) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    throw JsonSyntaxError(file +
                              ":1:1: a UTF-8 byte-order mark is not allowed; save the file "
                              "without it",
                          {1, 1});
  }
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Length(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[i]));
      throw JsonSyntaxError(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                ": invalid UTF-8 byte " + hex + " (JSON text must be UTF-8)",
                            {line, column});
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

}  // namespace

JsonDocument parseJsonDocument(std::string_view text, const std::string& file, int maxDepth) {
  checkEncoding(text, file);
  JsonDocument doc;
  doc.file = file;
  Reader(text, doc, maxDepth).run();
  return doc;
}

}  // namespace sot
