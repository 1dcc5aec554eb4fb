#pragma once

#include <atomic>
#include <cstdarg>
#include <cstdint>
#include <functional>

#include "sot/rt/bounded_queue.hpp"

namespace sot {

enum class LogLevel { Debug, Info, Warning, Error };
const char* logLevelName(LogLevel level);

struct LogRecord {
  static constexpr std::size_t kTextSize = 240;
  LogLevel level = LogLevel::Info;
  std::int64_t tick = 0;
  char text[kTextSize] = {};
};

/// A logger that the control loop can use: log() formats into a preallocated ring buffer (no
/// allocation, no lock, no I/O); another thread drains it. When the ring is full the record is
/// dropped and counted, never blocking the loop.
class Logger {
 public:
  explicit Logger(std::size_t capacity = 1024) : queue_(capacity) {}

  void setLevel(LogLevel level) { level_.store(level, std::memory_order_relaxed); }
  LogLevel level() const { return level_.load(std::memory_order_relaxed); }

  /// printf-style; returns false when the record was filtered out or dropped.
  bool log(LogLevel level, std::int64_t tick, const char* format, ...) noexcept
      __attribute__((format(printf, 4, 5)));
  bool vlog(LogLevel level, std::int64_t tick, const char* format, va_list args) noexcept;

  /// Hands every pending record to `sink` (outside the loop). Returns how many.
  std::size_t drain(const std::function<void(const LogRecord&)>& sink);
  /// Records lost because the ring was full.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  rt::BoundedQueue<LogRecord> queue_;
  std::atomic<LogLevel> level_{LogLevel::Info};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace sot
