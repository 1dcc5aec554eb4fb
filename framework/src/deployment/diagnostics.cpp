#include <algorithm>
#include <tuple>

#include "descriptor.hpp"

namespace sot {

std::string Diagnostic::text() const {
  // The root's pointer is "", written "/" so that every line has the same shape.
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
         (pointer.empty() ? "/" : pointer) + ": " + message;
}

namespace {

std::string joined(const std::vector<Diagnostic>& list) {
  std::string out;
  for (const auto& d : list) out += (out.empty() ? "" : "\n") + d.text();
  return out;
}

}  // namespace

DeploymentError::DeploymentError(std::vector<Diagnostic> diagnostics)
    : Error(ErrorCode::InvalidDeployment, joined(diagnostics)),
      diagnostics_(std::move(diagnostics)) {}

namespace deployment {

void Diagnostics::add(const SourceFile& file, const std::string& pointer,
                      const std::string& message) {
  const SourceLocation at = file.doc.locate(pointer);
  list_.push_back({file.doc.file, at.line, at.column, pointer, message});
}

bool Diagnostics::has(const Origin& at, const std::string& subPointer) const {
  const std::string pointer = at.pointer + subPointer;
  const std::string& file = at.viaFile ? at.viaFile->doc.file : at.file->doc.file;
  for (const auto& d : list_) {
    if (d.file != file) continue;
    if (!at.viaFile && d.pointer == pointer) return true;
    // A template's item is reported at its instance, naming its own place in the message.
    if (at.viaFile && d.pointer == at.viaPointer &&
        d.message.find(" " + pointer + "): ") != std::string::npos) {
      return true;
    }
  }
  return false;
}

std::vector<Diagnostic> Diagnostics::take() {
  std::vector<std::string> files;
  for (const auto& d : list_) {
    if (std::find(files.begin(), files.end(), d.file) == files.end()) files.push_back(d.file);
  }
  auto rank = [&](const Diagnostic& d) {
    return std::make_tuple(std::find(files.begin(), files.end(), d.file) - files.begin(), d.line,
                           d.column);
  };
  std::stable_sort(list_.begin(), list_.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return rank(a) < rank(b); });
  return std::move(list_);
}

void Diagnostics::add(const Origin& at, const std::string& subPointer, const std::string& message) {
  const std::string pointer = at.pointer + subPointer;
  if (at.viaFile == nullptr) {
    add(*at.file, pointer, message);
    return;
  }
  // Items made by a template are reported where the template is used, naming the place in the
  // template that is at fault.
  const SourceLocation where = at.file->doc.locate(pointer);
  add(*at.viaFile, at.viaPointer,
      "in template \"" + at.viaTemplate + "\" (" + at.file->doc.file + ":" +
          std::to_string(where.line) + ":" + std::to_string(where.column) + " " + pointer +
          "): " + message);
}

}  // namespace deployment
}  // namespace sot
