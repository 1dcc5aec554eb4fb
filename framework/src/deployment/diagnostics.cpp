#include "descriptor.hpp"

namespace sot {

std::string Diagnostic::text() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + pointer + ": " +
         message;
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
