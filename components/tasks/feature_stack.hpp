#pragma once

#include <memory>
#include <string>
#include <vector>

#include <sot/entity.hpp>

namespace sot::tasks {

/// The features a task stacks, in the order they were added. For each feature NAME the owner
/// gets managed inputs error_NAME, jacobian_NAME and (when the feature has one) errordot_NAME,
/// plugged through the pool to the feature's outputs error, jacobian and errordot.
///
/// Removing a feature unplugs its inputs and keeps them (status unplugged) for a later add of
/// the same name: other parts of the framework (the scheduler, runtime watches) hold signal
/// pointers and look them up again only when the pool changes, which an entity's own command
/// cannot signal. Adding plugs through the pool, so a compiled schedule knows it is stale.
class FeatureStack {
 public:
  /// `needErrordot`: refuse features without an errordot output (a task with feed-forward).
  FeatureStack(Entity& owner, bool needErrordot) : owner_(owner), needErrordot_(needErrordot) {}

  /// Throws sot::Error naming the feature: not in the pool, stacked already, missing or
  /// mistyped outputs, a feature that depends on the owner, or more than kMaxFeatures.
  void add(const std::string& feature);
  /// Throws sot::Error (NotFound) when the feature is not stacked.
  void remove(const std::string& feature);
  void clear();
  std::vector<std::string> names() const;
  std::size_t size() const { return active_.size(); }

  /// Throws when a stacked feature has no errordot.
  void setNeedErrordot(bool need);
  bool needErrordot() const { return needErrordot_; }

  /// The inputs each stacked output reads, for its dependency list.
  std::vector<SignalBase*> errorInputs() const;
  std::vector<SignalBase*> errorAndJacobianInputs() const;
  std::vector<SignalBase*> errorAndErrordotInputs() const;

  /// Tick path: write the stacked values at time t into `out`, resized only when a feature's
  /// size changed. Inconsistent sizes are reported as a fault of the owner, naming its input
  /// and the feature, and leave `out` as it was.
  void stackError(Vector& out, Time t) const;
  void stackJacobian(Matrix& out, Time t) const;
  /// A feature without errordot contributes zeros.
  void stackErrordot(Vector& out, Time t) const;

  /// A sanity bound: a task stacks a handful of features.
  static constexpr std::size_t kMaxFeatures = 32;

 private:
  struct Slot {
    std::string feature;
    std::unique_ptr<Input<Vector>> error;
    std::unique_ptr<Input<Matrix>> jacobian;
    std::unique_ptr<Input<Vector>> errordot;
  };

  void checkFeature(const Entity& feature) const;
  void checkNoCycle(const Entity& feature) const;
  Slot& slotFor(const std::string& feature, bool withErrordot);
  void plug(Slot& slot, const std::string& feature);
  static void unplug(Slot& slot);

  Entity& owner_;
  bool needErrordot_;
  std::vector<std::unique_ptr<Slot>> slots_;  ///< every slot ever made, stacked or retired
  std::vector<Slot*> active_;                 ///< the stacked ones, in order
};

}  // namespace sot::tasks
