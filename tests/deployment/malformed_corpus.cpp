#include "malformed_corpus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

#ifndef SOT_MALFORMED_SOURCE_DIR
#error "SOT_MALFORMED_SOURCE_DIR must name the source tree"
#endif

namespace malformed {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const json& goldens() {
  static const json doc = [] {
    const std::string path = corpusDir() + "/expected.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::stringstream text;
    text << in.rdbuf();
    json parsed = json::parse(text.str());
    if (!parsed.is_object()) throw std::runtime_error(path + " must hold an object");
    return parsed;
  }();
  return doc;
}

std::string canonicalPath(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : p.string();
}

/// A member of a golden entry, of the type asked for.
template <class T>
T field(const json& entry, const char* key, const std::string& where) {
  auto it = entry.find(key);
  if (it == entry.end()) throw std::runtime_error(where + ": missing \"" + key + "\"");
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw std::runtime_error(where + ": \"" + key + "\" has the wrong type");
  }
}

Expected expectationFrom(const json& entry, const std::string& name, std::size_t index) {
  const std::string where = "expected.json: " + name + "[" + std::to_string(index) + "]";
  if (!entry.is_object()) throw std::runtime_error(where + ": not an object");
  for (const auto& [key, unused] : entry.items()) {
    static const std::vector<std::string> kKeys = {"file", "pointer", "message",
                                                   "line", "column",  "known_bug"};
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      throw std::runtime_error(where + ": unknown key \"" + key + "\"");
    }
  }
  Expected e;
  e.file = entry.contains("file") ? corpusDir() + "/" + field<std::string>(entry, "file", where)
                                  : casePath(name);
  e.pointer = field<std::string>(entry, "pointer", where);
  e.message = field<std::string>(entry, "message", where);
  e.line = field<int>(entry, "line", where);
  e.column = field<int>(entry, "column", where);
  if (entry.contains("known_bug")) e.knownBug = field<std::string>(entry, "known_bug", where);
  if (e.message.empty()) throw std::runtime_error(where + ": empty message fragment");
  return e;
}

}  // namespace

std::string Expected::text() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + pointer +
         ": ..." + message + "...";
}

std::string sourceDir() {
  if (const char* env = std::getenv("SOT_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return SOT_MALFORMED_SOURCE_DIR;
}

std::string corpusDir() { return sourceDir() + "/tests/deployment/malformed"; }

std::string casePath(const std::string& name) { return corpusDir() + "/" + name; }

std::string testName(const std::string& caseName) {
  std::string out = caseName.substr(0, caseName.rfind(".json"));
  std::replace_if(
      out.begin(), out.end(),
      [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return out;
}

std::vector<std::string> caseNames() {
  static const std::regex kCase("[0-9][0-9]_[A-Za-z0-9_]+\\.json");
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(corpusDir(), ec)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, kCase)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> goldenNames() {
  std::vector<std::string> out;
  for (const auto& [name, unused] : goldens().items()) out.push_back(name);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Expected> expectationsOf(const std::string& name) {
  auto it = goldens().find(name);
  if (it == goldens().end()) throw std::runtime_error("expected.json has no entry " + name);
  if (!it->is_array() || it->empty()) {
    throw std::runtime_error("expected.json: " + name + " must list at least one diagnostic");
  }
  std::vector<Expected> out;
  for (std::size_t i = 0; i < it->size(); ++i) out.push_back(expectationFrom((*it)[i], name, i));
  return out;
}

bool allKnownBugs(const std::vector<Expected>& expected) {
  return std::all_of(expected.begin(), expected.end(),
                     [](const Expected& e) { return !e.knownBug.empty(); });
}

bool matches(const Expected& e, const sot::Diagnostic& d) {
  return d.pointer == e.pointer && d.line == e.line && d.column == e.column &&
         d.message.find(e.message) != std::string::npos &&
         canonicalPath(d.file) == canonicalPath(e.file);
}

void checkExpectations(const std::vector<Expected>& expected,
                       const std::vector<sot::Diagnostic>& reported, const std::string& context) {
  for (const Expected& e : expected) {
    const bool found = std::any_of(reported.begin(), reported.end(),
                                   [&](const sot::Diagnostic& d) { return matches(e, d); });
    if (e.knownBug.empty()) {
      EXPECT_TRUE(found) << "expected " << e.text() << "\nreported:\n"
                         << listing(reported) << "\n"
                         << context;
    } else if (found) {
      std::cout << "[   NOTE   ] known bug no longer shows (" << e.knownBug << "): " << e.text()
                << "\n";
    }
  }
}

std::string listing(const std::vector<sot::Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += "  " + d.text() + "\n";
  return out.empty() ? "  (nothing)\n" : out;
}

}  // namespace malformed
