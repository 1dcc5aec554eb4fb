#pragma once

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sot/value.hpp"

namespace sot {

/// A typed, documented action on an entity (the upstream "asynchronous interface"). Commands run
/// outside the tick path; they may allocate and throw.
class Command {
 public:
  using Function = std::function<Value(const ValueList&)>;

  Command(std::string name, std::string doc, std::vector<ValueType> args, ValueType returns,
          Function fn)
      : name_(std::move(name)),
        doc_(std::move(doc)),
        args_(std::move(args)),
        returns_(returns),
        fn_(std::move(fn)) {}

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const std::vector<ValueType>& argTypes() const { return args_; }
  ValueType returnType() const { return returns_; }

  /// A read-only command changes nothing: neither the graph, nor a signal, nor its entity's
  /// configuration (a getter, a listing). Remote clients may call it where they may read
  /// (docs/protocol.md); every other command counts as a write. Declared by the component.
  bool readOnly() const { return readOnly_; }
  Command& setReadOnly(bool readOnly = true) {
    readOnly_ = readOnly;
    return *this;
  }

  /// Checks count, types and finiteness of the arguments, then runs the command. `owner` names
  /// the entity in error messages ("command IP.incr: argument 1: expected double, got string").
  Value call(const std::string& owner, const ValueList& args) const;

 private:
  std::string name_;
  std::string doc_;
  std::vector<ValueType> args_;
  ValueType returns_;
  Function fn_;
  bool readOnly_ = false;
};

namespace detail {

template <class T>
using Bare = std::remove_cv_t<std::remove_reference_t<T>>;

template <class R, class... A, std::size_t... I>
Command makeCommandImpl(std::string name, std::string doc, std::function<R(A...)> fn,
                        std::index_sequence<I...>) {
  std::vector<ValueType> args{ValueTraits<Bare<A>>::type...};
  auto call = [fn = std::move(fn)](const ValueList& v) -> Value {
    if constexpr (std::is_void_v<R>) {
      fn(ValueTraits<Bare<A>>::from(v[I])...);
      return Value();
    } else {
      return Value(fn(ValueTraits<Bare<A>>::from(v[I])...));
    }
  };
  return Command(std::move(name), std::move(doc), std::move(args), ValueTraits<Bare<R>>::type,
                 std::move(call));
}

template <class R, class... A>
Command makeCommandFrom(std::string name, std::string doc, std::function<R(A...)> fn) {
  return makeCommandImpl(std::move(name), std::move(doc), std::move(fn),
                         std::index_sequence_for<A...>{});
}

}  // namespace detail

/// Builds a command from any callable whose argument and return types are in the value set; the
/// signature gives the argument types that calls are checked against.
template <class F>
Command makeCommand(std::string name, std::string doc, F&& f) {
  return detail::makeCommandFrom(std::move(name), std::move(doc),
                                 std::function{std::forward<F>(f)});
}

}  // namespace sot
