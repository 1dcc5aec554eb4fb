#pragma once

#include <sot/signal.hpp>
#include <vector>

// A task's stacked outputs depend on as many inputs as it has features, known only at run
// time: they are re-declared whenever the stack changes.

namespace sot::tasks {

/// out.setFunction(fn, deps), keeping an output that was set constant constant (with its
/// value): only the callback is re-declared.
template <class T>
void setFunction(Output<T>& out, typename Output<T>::Function fn,
                 const std::vector<SignalBase*>& deps) {
  const bool constant = out.status() == SignalStatus::Constant;
  const T kept = out.value();
  out.setFunction(std::move(fn), deps);
  if (constant) out.setConstant(kept);
}

}  // namespace sot::tasks
