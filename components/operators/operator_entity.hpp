#pragma once

#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <sot/params.hpp>
#include <string>
#include <utility>

#include "checks.hpp"

// The entity templates behind the stateless operators. An operator is a small struct `Op`:
//   using In = ...; using Out = ...;                   (In1, In2 for a binary operator)
//   static constexpr const char* kType, kDoc;          factory name and documentation
//   void operator()(const In&, Out&);                  the computation, into a sized output
// and, when it has a configuration, hides the defaults of OpBase: params (its ParamSchema),
// configure, exportParams and addCommands. Its failed checks (checks.hpp) report faults of the
// entity's signal named by its short name ("sin": "size 5, expected 6") and return early.

namespace sot::operators {

/// Defaults for an operator's optional parts: no params, no commands, nothing to export, no
/// declared input shape.
struct OpBase {
  static constexpr Shape kIn{};
  static void params(ParamSchema&) {}
  void configure(const Params&) {}
  void exportParams(Params&) const {}
  template <class Host>
  void addCommands(Host&) {}
};

/// What every operator entity shares: the op, its commands, params and export, and re-arming
/// the output after a command changed the configuration. The derived classes declare the
/// signals (inputs first, then sout, the order displaySignals shows).
template <class Op>
class OperatorEntity : public Entity {
 public:
  static ParamSchema paramSchema() {
    ParamSchema s;
    Op::params(s);
    return s;
  }
  /// Declares one of the op's commands; returns it, to mark it read-only.
  template <class F>
  Command& command(std::string name, std::string doc, F&& f) {
    return addCommand(std::move(name), std::move(doc), std::forward<F>(f));
  }
  /// The configuration changed (a command ran): recompute sout at the next read. A constant set
  /// on sout stays.
  void changed() {
    if (output().status() == SignalStatus::Computed) bind();
  }
  Params currentParams() const override {
    Params p;
    exportHost(p);
    op_.exportParams(p);
    return p;
  }

 protected:
  explicit OperatorEntity(const std::string& name) : Entity(name) {}

  void configure(const Params& p) override {
    op_.configure(p);
    changed();
  }
  /// Installs sout's callback and dependencies.
  virtual void bind() = 0;
  virtual const SignalBase& output() const = 0;
  virtual void exportHost(Params&) const {}
  /// Called by the derived constructor once its signals exist.
  void start() {
    bind();
    op_.addCommands(*this);
  }
  /// Runs the op, its failed checks reported as this entity's faults.
  template <class... Args>
  void run(Args&&... args) {
    const FaultTarget target(*this);
    op_(std::forward<Args>(args)...);
  }

  Op op_;
};

/// Input `sin`, output `sout = Op(sin)`.
template <class Op>
class UnaryOperator final : public OperatorEntity<Op> {
 public:
  using In = typename Op::In;
  using Out = typename Op::Out;

  explicit UnaryOperator(const std::string& name) : OperatorEntity<Op>(name) { this->start(); }

 private:
  void bind() override {
    sout_.setFunction([this](Out& y, Time t) { this->run(sin_(t), y); }, {&sin_});
  }
  const SignalBase& output() const override { return sout_; }

  Input<In> sin_{this, "sin", Op::kIn};
  Output<Out> sout_{this, "sout"};
};

/// Inputs `sin1`, `sin2`, output `sout = Op(sin1, sin2)`.
template <class Op>
class BinaryOperator final : public OperatorEntity<Op> {
 public:
  using In1 = typename Op::In1;
  using In2 = typename Op::In2;
  using Out = typename Op::Out;

  explicit BinaryOperator(const std::string& name) : OperatorEntity<Op>(name) { this->start(); }

 private:
  void bind() override {
    sout_.setFunction([this](Out& y, Time t) { this->run(sin1_(t), sin2_(t), y); },
                      {&sin1_, &sin2_});
  }
  const SignalBase& output() const override { return sout_; }

  Input<In1> sin1_{this, "sin1"};
  Input<In2> sin2_{this, "sin2"};
  Output<Out> sout_{this, "sout"};
};

}  // namespace sot::operators
