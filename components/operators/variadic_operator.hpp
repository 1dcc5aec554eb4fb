#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "operator_entity.hpp"

// Operators over a number of inputs chosen at configuration time: param `n` or upstream's
// command setSignalNumber. The inputs are named sin0, sin1... like upstream's variadic
// operators, or sin1, sin2... for Stack_of_vector, which was a binary operator upstream: the op
// says where it starts counting (kFirstInput). Its computation receives the inputs' values as
// `const std::vector<const In*>&`, refilled in place at each evaluation.

namespace sot::operators {

constexpr std::size_t kMaxInputs = 16;

/// Defaults of a variadic op: inputs sin0, sin1 and nothing to resize with their number.
struct VariadicOpBase : OpBase {
  static constexpr std::size_t kFirstInput = 0;
  static constexpr std::size_t kDefaultInputs = 2;
  void resize(std::size_t) {}
};

/// Inputs sinK... (n of them), output `sout = Op(inputs)`.
template <class Op>
class VariadicOperator final : public OperatorEntity<Op> {
 public:
  using In = typename Op::In;
  using Out = typename Op::Out;

  explicit VariadicOperator(const std::string& name) : OperatorEntity<Op>(name) {
    resize(Op::kDefaultInputs);
    this->command("setSignalNumber",
                  "Set the number of inputs (param n in descriptors; plug the new inputs after)",
                  [this](std::int64_t n) { setSignalNumber(n); });
    this->command("getSignalNumber", "Number of inputs",
                  [this] { return static_cast<std::int64_t>(inputs_.size()); })
        .setReadOnly();
    this->start();
  }
  static ParamSchema paramSchema() {
    ParamSchema s;
    s.add("n", ParamType::Int, "Number of inputs")
        .byDefault(static_cast<std::int64_t>(Op::kDefaultInputs))
        .atLeast(1)
        .atMost(static_cast<double>(kMaxInputs));
    Op::params(s);
    return s;
  }

 protected:
  void configure(const Params& p) override {
    if (p.has("n")) resize(static_cast<std::size_t>(p.getInt("n")));
    OperatorEntity<Op>::configure(p);
  }

 private:
  void setSignalNumber(std::int64_t n) {
    if (n < 1 || n > static_cast<std::int64_t>(kMaxInputs)) {
      throw Error(ErrorCode::InvalidArgument, "expected 1 to " + std::to_string(kMaxInputs) +
                                                  " inputs, got " + std::to_string(n));
    }
    resize(static_cast<std::size_t>(n));
  }
  /// Also rebinds sout, whose dependencies must never name a removed input (this restores its
  /// callback if it was set constant).
  void resize(std::size_t n) {
    while (inputs_.size() > n) inputs_.pop_back();
    while (inputs_.size() < n) {
      const std::string name = "sin" + std::to_string(inputs_.size() + Op::kFirstInput);
      inputs_.push_back(std::make_unique<Input<In>>(this, name));
    }
    values_.assign(n, nullptr);
    this->op_.resize(n);
    bind();
  }
  void bind() override {
    std::vector<SignalBase*> deps;
    for (auto& in : inputs_) deps.push_back(in.get());
    sout_.setFunction([this](Out& y, Time t) { compute(y, t); }, deps);
  }
  void compute(Out& y, Time t) {
    for (std::size_t i = 0; i < inputs_.size(); ++i) values_[i] = &(*inputs_[i])(t);
    this->run(values_, y);
  }
  const SignalBase& output() const override { return sout_; }
  void exportHost(Params& p) const override {
    p.set("n", static_cast<std::int64_t>(inputs_.size()));
  }

  std::vector<std::unique_ptr<Input<In>>> inputs_;
  std::vector<const In*> values_;
  Output<Out> sout_{this, "sout"};
};

}  // namespace sot::operators
