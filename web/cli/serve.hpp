#pragma once

#include <memory>
#include <string>

#include "options.hpp"
#include "session.hpp"

namespace sot {
class Runtime;
}

namespace sot::cli {

/// The API server of `sot run` in real time, from --port, --bind, --token and --static.
class ApiService {
 public:
  /// Prints `token: T` when it generated the token, then `listening: URL` once ready. Throws
  /// UsageError on a bad option, sot::Error when it cannot listen.
  ApiService(Runtime& runtime, Session& session, const Options& options,
             const std::string& descriptorDir);
  ~ApiService();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::cli
