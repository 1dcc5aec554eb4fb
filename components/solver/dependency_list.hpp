#pragma once

#include <array>
#include <cstddef>
#include <sot/error.hpp>
#include <sot/signal.hpp>
#include <string>
#include <utility>
#include <vector>

// Output<T>::setFunction names its dependencies in an initializer_list, whose length is fixed
// at compile time; the SOT's control depends on two or three inputs per task pushed. One
// instantiation per length, up to kMaxDependencies, is picked at run time.

namespace sot::solver {

inline constexpr std::size_t kMaxDependencies = 128;

namespace detail {

template <class T>
using Declare = void (*)(Output<T>&, typename Output<T>::Function&&, SignalBase* const*, Recompute);

template <class T, std::size_t... I>
void declareList(Output<T>& out, typename Output<T>::Function&& fn,
                 [[maybe_unused]] SignalBase* const* deps, Recompute policy,
                 std::index_sequence<I...>) {
  out.setFunction(std::move(fn), {deps[I]...}, policy);
}

template <class T, std::size_t N>
void declareLength(Output<T>& out, typename Output<T>::Function&& fn, SignalBase* const* deps,
                   Recompute policy) {
  declareList(out, std::move(fn), deps, policy, std::make_index_sequence<N>{});
}

template <class T, std::size_t... N>
constexpr std::array<Declare<T>, sizeof...(N)> declarations(std::index_sequence<N...>) {
  return {&declareLength<T, N>...};
}

}  // namespace detail

/// out.setFunction(fn, {deps...}, policy) for a list known at run time. Throws sot::Error
/// beyond kMaxDependencies.
template <class T>
void declareFunction(Output<T>& out, typename Output<T>::Function fn,
                     const std::vector<SignalBase*>& deps, Recompute policy) {
  static constexpr std::array<detail::Declare<T>, kMaxDependencies + 1> table =
      detail::declarations<T>(std::make_index_sequence<kMaxDependencies + 1>{});
  if (deps.size() > kMaxDependencies) {
    throw Error(ErrorCode::InvalidArgument,
                "signal " + out.fullName() + ": " + std::to_string(deps.size()) +
                    " dependencies, at most " + std::to_string(kMaxDependencies));
  }
  table[deps.size()](out, std::move(fn), deps.data(), policy);
}

}  // namespace sot::solver
