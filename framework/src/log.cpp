#include "sot/log.hpp"

#include <cstdio>

namespace sot {

const char* logLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warning:
      return "warning";
    case LogLevel::Error:
      return "error";
  }
  return "?";
}

bool Logger::log(LogLevel level, std::int64_t tick, const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  bool ok = vlog(level, tick, format, args);
  va_end(args);
  return ok;
}

bool Logger::vlog(LogLevel level, std::int64_t tick, const char* format, va_list args) noexcept {
  if (level < this->level()) return false;
  bool ok = queue_.emplace([&](LogRecord& r) {
    r.level = level;
    r.tick = tick;
    std::vsnprintf(r.text, sizeof(r.text), format, args);
  });
  if (!ok) dropped_.fetch_add(1, std::memory_order_relaxed);
  return ok;
}

std::size_t Logger::drain(const std::function<void(const LogRecord&)>& sink) {
  std::size_t n = 0;
  LogRecord record;
  while (queue_.pop(record)) {
    sink(record);
    ++n;
  }
  return n;
}

}  // namespace sot
