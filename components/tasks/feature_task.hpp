#pragma once

#include <string>
#include <vector>

#include <sot/entity.hpp>

#include "feature_stack.hpp"

namespace sot::tasks {

/// What Task and TaskUnilateral share: the `features` param, resolved once every entity exists;
/// the commands add, remove, clear and list; the stacked outputs error and jacobian.
class FeatureTask : public Entity {
 public:
  /// Plugs the features named by the `features` param.
  void resolve() override;
  /// The features stacked now, so that an export reloads them.
  Params currentParams() const override;

  void add(const std::string& feature);
  void remove(const std::string& feature);
  void clear();
  std::vector<std::string> features() const { return stack_.names(); }

 protected:
  explicit FeatureTask(const std::string& name);
  static void addFeaturesParam(ParamSchema& schema);
  void configure(const Params& params) override;
  /// Re-declares the outputs' dependencies after the stack changed; overriders call this one.
  virtual void rewire();

  FeatureStack stack_{*this, false};
  Output<Vector> error_{this, "error"};
  Output<Matrix> jacobian_{this, "jacobian"};

 private:
  std::vector<std::string> pending_;  ///< from the params, until resolve() plugs them
  bool resolved_ = false;
};

}  // namespace sot::tasks
