#include "sot/fault.hpp"

#include <cstdio>

namespace sot {

namespace {
thread_local FaultSink* t_sink = nullptr;
}  // namespace

const char* formatFault(const Fault& f, char* out, std::size_t size) noexcept {
  if (size == 0) return out;
  if (f.entity[0] != '\0' && f.signal[0] != '\0') {
    std::snprintf(out, size, "signal %s.%s: %s", f.entity.data(), f.signal.data(),
                  f.message.data());
  } else if (f.entity[0] != '\0') {
    std::snprintf(out, size, "entity %s: %s", f.entity.data(), f.message.data());
  } else {
    std::snprintf(out, size, "%s", f.message.data());
  }
  return out;
}

std::string faultText(const Fault& f) {
  std::array<char, 2 * Fault::kNameSize + Fault::kMessageSize + 16> buf{};
  return formatFault(f, buf.data(), buf.size());
}

FaultScope::FaultScope(FaultSink& sink) noexcept : previous_(t_sink) { t_sink = &sink; }

FaultScope::~FaultScope() { t_sink = previous_; }

FaultSink* FaultScope::current() noexcept { return t_sink; }

void FirstFault::onFault(Entity&, const Fault& fault) noexcept {
  if (has_) return;
  fault_ = fault;
  has_ = true;
}

void FirstFault::rethrow() const {
  if (has_) throw Error(fault_.code, faultText(fault_));
}

}  // namespace sot
