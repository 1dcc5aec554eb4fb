#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <sot/error.hpp>
#include <sot/signal.hpp>

// Output::setFunction takes its dependencies as an initializer_list, whose length is fixed at
// compile time. A task's stacked outputs depend on as many inputs as it has features, known only
// at run time: a table of setters, one per length up to kMaxDependencies, bridges the two.

namespace sot::tasks {

constexpr std::size_t kMaxDependencies = 64;

namespace detail {

template <class T>
using Setter = void (*)(Output<T>&, typename Output<T>::Function&&, SignalBase* const*);

template <class T, std::size_t... I>
void setFunctionFrom(Output<T>& out, typename Output<T>::Function&& fn, SignalBase* const* deps,
                     std::index_sequence<I...>) {
  (void)deps;  // unused when the list is empty
  out.setFunction(std::move(fn), {deps[I]...});
}

template <class T, std::size_t N>
void setFunctionOfLength(Output<T>& out, typename Output<T>::Function&& fn,
                         SignalBase* const* deps) {
  setFunctionFrom(out, std::move(fn), deps, std::make_index_sequence<N>{});
}

template <class T, std::size_t... N>
constexpr std::array<Setter<T>, sizeof...(N)> setterTable(std::index_sequence<N...>) {
  return {&setFunctionOfLength<T, N>...};
}

}  // namespace detail

/// out.setFunction(fn, deps) for a list of any length up to kMaxDependencies. An output that was
/// set constant stays constant (with its value); the callback is only re-declared.
template <class T>
void setFunction(Output<T>& out, typename Output<T>::Function fn,
                 const std::vector<SignalBase*>& deps) {
  static constexpr std::array<detail::Setter<T>, kMaxDependencies + 1> table =
      detail::setterTable<T>(std::make_index_sequence<kMaxDependencies + 1>{});
  if (deps.size() > kMaxDependencies) {
    throw Error(ErrorCode::InvalidArgument,
                "signal " + out.fullName() + ": " + std::to_string(deps.size()) +
                    " dependencies, at most " + std::to_string(kMaxDependencies) + " supported");
  }
  const bool constant = out.status() == SignalStatus::Constant;
  const T kept = out.value();
  table[deps.size()](out, std::move(fn), deps.data());
  if (constant) out.setConstant(kept);
}

}  // namespace sot::tasks
