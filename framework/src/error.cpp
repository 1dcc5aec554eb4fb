#include "sot/error.hpp"

namespace sot {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument:
      return "invalid argument";
    case ErrorCode::NotFound:
      return "not found";
    case ErrorCode::AlreadyExists:
      return "already exists";
    case ErrorCode::TypeMismatch:
      return "type mismatch";
    case ErrorCode::Cycle:
      return "cycle";
    case ErrorCode::NotPlugged:
      return "not plugged";
    case ErrorCode::PluginError:
      return "plugin error";
    case ErrorCode::Internal:
      return "internal error";
    case ErrorCode::InvalidDeployment:
      return "invalid deployment";
    case ErrorCode::Busy:
      return "busy";
  }
  return "?";
}

}  // namespace sot
