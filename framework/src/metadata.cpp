#include "sot/metadata.hpp"

#include <algorithm>

#include "sot/error.hpp"

namespace sot {

namespace {

void checkWord(const std::string& word, const char* what) {
  const bool ok = !word.empty() && word[0] >= 'a' && word[0] <= 'z' &&
                  std::all_of(word.begin(), word.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                  });
  if (!ok) {
    throw Error(ErrorCode::InvalidArgument,
                std::string(what) + " '" + word +
                    "': expected lowercase letters, digits and '_', starting with a letter");
  }
}

}  // namespace

bool Metadata::hasRole(const std::string& role) const {
  return std::find(roles.begin(), roles.end(), role) != roles.end();
}

std::string Metadata::property(const std::string& key) const {
  const auto it = properties.find(key);
  return it == properties.end() ? std::string() : it->second;
}

void Metadata::addRole(const std::string& role) {
  checkWord(role, "role");
  if (!hasRole(role)) roles.push_back(role);
}

void Metadata::setProperty(const std::string& key, std::string value) {
  checkWord(key, "property");
  properties[key] = std::move(value);
}

}  // namespace sot
