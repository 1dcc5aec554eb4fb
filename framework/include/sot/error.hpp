#pragma once

#include <stdexcept>
#include <string>

namespace sot {

/// What went wrong, so that adapters (the API server, the command line) can map an error onto
/// their own codes without parsing messages.
enum class ErrorCode {
  InvalidArgument,    ///< wrong type, size, count or a non-finite number
  NotFound,           ///< unknown entity, signal, command, type or plugin
  AlreadyExists,      ///< duplicate entity name or entity type
  TypeMismatch,       ///< plugging signals of different types
  Cycle,              ///< a plug that would close a dependency cycle
  NotPlugged,         ///< reading an input that has neither a plug nor a constant
  PluginError,        ///< a shared library that cannot be loaded as a plugin
  Internal,           ///< an exception escaping a component's code
  InvalidDeployment,  ///< a deployment descriptor that does not validate
  Busy,               ///< the runtime cannot take the request now (queue full, wrong state)
};

/// The one exception type of the framework. Thrown at configuration time and on user input; the
/// tick path never throws it.
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

const char* errorCodeName(ErrorCode code);

}  // namespace sot
