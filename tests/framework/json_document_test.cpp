#include <gtest/gtest.h>

#include <sot/json_document.hpp>

namespace sot {
namespace {

std::string syntaxError(const std::string& text) {
  try {
    parseJsonDocument(text, "d.json");
  } catch (const JsonSyntaxError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JsonDocument, ParsesLikeNlohmann) {
  const std::string text = R"({"a": [1, -2.5e3, true, false, null, "x\"\u00e9\ud83d\ude00"],
    "b": {"c": {}, "d": []}, "big": 123456789012345678901234567890, "e": 0.000001})";
  JsonDocument doc = parseJsonDocument(text, "d.json");
  EXPECT_EQ(doc.value, nlohmann::json::parse(text));
  EXPECT_TRUE(doc.issues.empty());
  EXPECT_TRUE(doc.value["a"][0].is_number_integer());
  EXPECT_TRUE(doc.value["a"][1].is_number_float());
}

TEST(JsonDocument, LocatesEveryValue) {
  const std::string text = "{\n  \"name\": \"x\",\n  \"list\": [10,\n    20]\n}";
  JsonDocument doc = parseJsonDocument(text, "d.json");
  EXPECT_EQ(doc.locate("").line, 1);
  EXPECT_EQ(doc.locate("/name").line, 2);
  EXPECT_EQ(doc.locate("/name").column, 3);
  EXPECT_EQ(doc.locate("/list/0").line, 3);
  EXPECT_EQ(doc.locate("/list/0").column, 12);
  EXPECT_EQ(doc.locate("/list/1").line, 4);
  EXPECT_EQ(doc.locate("/list/1").column, 5);
  // A pointer into something absent falls back to its nearest present ancestor.
  EXPECT_EQ(doc.locate("/list/7/x").line, 3);
  EXPECT_EQ(doc.format("/list/1", "expected a string"), "d.json:4:5: /list/1: expected a string");
}

TEST(JsonDocument, ColumnsCountCharactersNotBytes) {
  JsonDocument doc = parseJsonDocument("{\"\xc3\xa9t\xc3\xa9\": 1, \"k\": 2}", "d.json");
  EXPECT_EQ(doc.locate("/k").column, 12);  // 14 in bytes
}

TEST(JsonDocument, DuplicateKeysAreReportedAndTheFirstIsKept) {
  JsonDocument doc = parseJsonDocument("{\"a\": 1,\n \"a\": {\"z\": 2}, \"b\": 3}", "d.json");
  ASSERT_EQ(doc.issues.size(), 1u);
  EXPECT_EQ(doc.issues[0].pointer, "/a");
  EXPECT_EQ(doc.issues[0].message, "duplicate key 'a'");
  EXPECT_EQ(doc.issues[0].where.line, 2);
  EXPECT_EQ(doc.issues[0].where.column, 2);
  EXPECT_EQ(doc.value["a"], 1);
  EXPECT_EQ(doc.value["b"], 3);
  EXPECT_EQ(doc.locate("/a").line, 1);
}

TEST(JsonDocument, KeysAreEscapedInPointers) {
  JsonDocument doc = parseJsonDocument(R"({"a/b": {"c~d": 1}})", "d.json");
  EXPECT_EQ(doc.locate("/a~1b/c~0d").column, 10);
  EXPECT_EQ(pointerToken("a/b~"), "a~1b~0");
}

TEST(JsonDocument, RefusesTextThatIsNotUtf8) {
  EXPECT_EQ(syntaxError("{\"a\":\n \"j\xff\"}"),
            "d.json:2:4: invalid UTF-8 byte 0xFF (JSON text must be UTF-8)");
  EXPECT_EQ(syntaxError("[\"caf\xe9\"]"),
            "d.json:1:6: invalid UTF-8 byte 0xE9 (JSON text must be UTF-8)");
  // An overlong encoding of '/' and a UTF-16 surrogate written in UTF-8.
  EXPECT_EQ(syntaxError("[\"\xc0\xaf\"]"),
            "d.json:1:3: invalid UTF-8 byte 0xC0 (JSON text must be UTF-8)");
  EXPECT_EQ(syntaxError("[\"\xed\xa0\x80\"]"),
            "d.json:1:3: invalid UTF-8 byte 0xED (JSON text must be UTF-8)");
  EXPECT_EQ(syntaxError("\xef\xbb\xbf{}"),
            "d.json:1:1: a UTF-8 byte-order mark is not allowed; save the file without it");
  EXPECT_NO_THROW(
      sot::parseJsonDocument("[\"h\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"]", "d.json"));
}

TEST(JsonDocument, SyntaxErrorsNamePlaceAndProblem) {
  EXPECT_EQ(syntaxError("{\"a\": 1,}"), "d.json:1:9: expected a key in double quotes, got '}'");
  EXPECT_EQ(syntaxError("[1 2]"), "d.json:1:4: expected ',' or ']' in an array, got '2'");
  EXPECT_EQ(syntaxError("{\"a\" 1}"), "d.json:1:6: expected ':' after the key, got '1'");
  EXPECT_EQ(syntaxError("{\n  \"a\": tru}"), "d.json:2:11: expected 'true', got '}'");
  EXPECT_EQ(syntaxError("[NaN]"), "d.json:1:2: expected a value, got 'N'");
  EXPECT_EQ(syntaxError("[01]"), "d.json:1:3: a number cannot start with 0");
  EXPECT_EQ(syntaxError("[1e999]"), "d.json:1:2: number 1e999 is out of range");
  EXPECT_EQ(syntaxError("\"abc"), "d.json:1:5: unterminated string");
  EXPECT_EQ(syntaxError("{} x"), "d.json:1:4: unexpected text after the JSON value");
  EXPECT_EQ(syntaxError(""), "d.json:1:1: expected a value, got the end of the text");
  EXPECT_EQ(syntaxError("// c\n{}"), "d.json:1:1: expected a value, got '/'");
  EXPECT_EQ(syntaxError("[\"\\ud800\"]"),
            "d.json:1:9: a high surrogate must be followed by a low one");
}

TEST(JsonDocument, DepthIsBounded) {
  std::string deep(100000, '[');
  EXPECT_EQ(syntaxError(deep), "d.json:1:129: nesting deeper than 128 levels");
  std::string fine = std::string(100, '[') + std::string(100, ']');
  EXPECT_NO_THROW(parseJsonDocument(fine, "d.json"));
}

}  // namespace
}  // namespace sot
