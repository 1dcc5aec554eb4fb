#include "sot_entity.hpp"

#include <algorithm>
#include <optional>
#include <sot/error.hpp>
#include <sot/pool.hpp>
#include <sstream>

#include "sot_slot.hpp"

namespace sot::solver {

namespace {

/// A sanity bound on the stack's depth.
constexpr std::size_t kMaxTasks = 40;

double residualOf(const LevelReport& r) { return r.residual; }
double rankOf(const LevelReport& r) { return static_cast<double>(r.rank); }
double activeOf(const LevelReport& r) { return static_cast<double>(r.active); }

}  // namespace

Sot::Sot(const std::string& name)
    : Entity(name),
      residuals_(this, "residuals", [this](Vector& v, Time t) { fillReports(v, t, &residualOf); },
                 {&control_}),
      ranks_(this, "ranks", [this](Vector& v, Time t) { fillReports(v, t, &rankOf); }, {&control_}),
      active_(this, "active", [this](Vector& v, Time t) { fillReports(v, t, &activeOf); },
              {&control_}),
      status_(this, "status", [this](std::int64_t& s, Time t) { s = computeStatus(t); },
              {&control_}),
      limitsActive_(this, "limitsActive",
                    [this](std::int64_t& n, Time t) {
                      control_(t);
                      n = limitsActiveNow();
                    },
                    {&control_}) {
  stackChanged();
  addCommand("push", "Append a task (lowest priority so far)",
             [this](const std::string& task) { push(task); });
  addCommand("remove", "Remove a task from the stack",
             [this](const std::string& task) { remove(task); });
  addCommand("up", "Raise a task's priority by one place",
             [this](const std::string& task) { up(task); });
  addCommand("down", "Lower a task's priority by one place",
             [this](const std::string& task) { down(task); });
  addCommand("clear", "Remove every task", [this] { clear(); });
  addCommand("list", "Task names, highest priority first", [this] {
    ValueList names;
    for (const std::string& n : list()) names.emplace_back(n);
    return names;
  }).setReadOnly();
  addCommand("display", "The stack with each level's residual, rank and active bounds", [this] {
    return display();
  }).setReadOnly();
  declareMetadata();
}

void Sot::declareMetadata() {
  addRole("solver");
  setProperty("accepts", "task");
  for (const char* c : {"list", "push", "remove", "up", "down"}) {
    setProperty(std::string(c) + "_command", c);
  }
  residuals_.addRole("level_report").setProperty("label", "residual");
  ranks_.addRole("level_report").setProperty("label", "rank");
  active_.addRole("level_report").setProperty("label", "active");
  status_.addRole("bitfield")
      .setProperty("bit0", "a task is not met")
      .setProperty("bit1", "the iteration cap stopped a level")
      .setProperty("bit2", "the joint limits cannot be met")
      .setProperty("clear", "every task met");
  limitsActive_.addRole("report").setProperty("label", "joint-limit rows at a bound");
}

Sot::~Sot() = default;

ParamSchema Sot::paramSchema() {
  ParamSchema s;
  s.add("dimension", ParamType::Int, "Size of the control (nv)").mandatory().atLeast(1);
  s.add("stack", ParamType::StringList, "Tasks in priority order, highest first")
      .byDefault(Value(ValueList{}));
  s.add("period", ParamType::Double,
        "Control period in seconds, for the joint position limits (pass ${robot.period})")
      .byDefault(0.005)
      .above(0.0);
  s.add("control_selection", ParamType::String,
        "One 0/1 per column of the control; 0 keeps that velocity at 0 (all used by default)")
      .matching("^[01]+$");
  return s;
}

void Sot::configure(const Params& params) {
  nv_ = static_cast<Eigen::Index>(params.getInt("dimension"));
  period_ = params.getDouble("period");
  pending_ = params.getStringList("stack");
  selection_.clear();
  if (params.has("control_selection")) {
    const std::string& s = params.getString("control_selection");
    if (static_cast<Eigen::Index>(s.size()) != nv_) {
      throw Error(ErrorCode::InvalidArgument,
                  "control_selection has " + std::to_string(s.size()) +
                      " characters, expected dimension = " + std::to_string(nv_));
    }
    for (char c : s) selection_.push_back(c == '1');
  }
  solver_.setDimension(nv_);
  solver_.setColumnMask(selection_);
  limitRows_ = Matrix::Identity(nv_, nv_);
  limitLower_ = Vector::Constant(nv_, -kInfinity);
  limitUpper_ = Vector::Constant(nv_, kInfinity);
}

Params Sot::currentParams() const {
  Params p = Entity::currentParams();
  ValueList names;
  for (const std::string& n : list()) names.emplace_back(n);
  p.set("stack", Value(std::move(names)));
  return p;
}

void Sot::resolve() {
  std::vector<std::string> names;
  names.swap(pending_);
  for (const std::string& n : names) push(n);
}

Sot::Stack::iterator Sot::find(const std::string& task) {
  return std::find_if(stack_.begin(), stack_.end(),
                      [&](const std::unique_ptr<Slot>& s) { return s->name == task; });
}

std::size_t Sot::indexOf(const std::string& task) {
  const auto it = find(task);
  if (it == stack_.end()) {
    std::string names;
    for (const auto& s : stack_) names += (names.empty() ? "" : ", ") + s->name;
    throw Error(ErrorCode::NotFound, "task " + task + " is not in the stack (stack: " +
                                         (names.empty() ? "empty" : names) + ")");
  }
  return static_cast<std::size_t>(it - stack_.begin());
}

void Sot::push(const std::string& task) {
  if (pool() == nullptr) {
    throw Error(ErrorCode::InvalidArgument, "cannot push " + task + ": the SOT is in no pool");
  }
  if (find(task) != stack_.end()) {
    throw Error(ErrorCode::AlreadyExists, "task " + task + " is already in the stack");
  }
  if (stack_.size() >= kMaxTasks) {
    throw Error(ErrorCode::InvalidArgument, "cannot push " + task + ": the stack holds at most " +
                                                std::to_string(kMaxTasks) + " tasks");
  }
  Entity* entity = pool()->find(task);
  if (entity == nullptr) throw Error(ErrorCode::NotFound, "no entity named '" + task + "'");
  stack_.push_back(std::make_unique<Slot>(*this, *entity));
  levels_.reserve(stack_.size() + 1);
  stackChanged();
}

void Sot::remove(const std::string& task) {
  stack_.erase(stack_.begin() + static_cast<std::ptrdiff_t>(indexOf(task)));
  stackChanged();
}

void Sot::up(const std::string& task) {
  const std::size_t i = indexOf(task);
  if (i == 0) return;
  std::swap(stack_[i], stack_[i - 1]);
  stackChanged();
}

void Sot::down(const std::string& task) {
  const std::size_t i = indexOf(task);
  if (i + 1 == stack_.size()) return;
  std::swap(stack_[i], stack_[i + 1]);
  stackChanged();
}

void Sot::clear() {
  stack_.clear();
  stackChanged();
}

std::vector<std::string> Sot::list() const {
  std::vector<std::string> names;
  for (const auto& s : stack_) names.push_back(s->name);
  return names;
}

void Sot::stackChanged() {
  // EveryTick as well as the full list: after a push at run time the schedule may predate the
  // new inputs, and control must still be recomputed (reading them brings their tasks up to
  // date); compile() orders and checks them.
  std::vector<SignalBase*> deps{&damping_, &q0_, &state_, &lowerJl_, &upperJl_, &upperVl_};
  for (const auto& s : stack_) s->appendInputs(deps);
  const bool constant = control_.status() == SignalStatus::Constant;
  const Vector kept = control_.value();
  control_.setFunction([this](Vector& u, Time t) { computeControl(u, t); }, deps,
                       Recompute::EveryTick);
  if (constant) control_.setConstant(kept);
  solver_.resetWarmStart();
}

const LevelReport* Sot::taskReport(std::size_t i) const {
  const std::size_t k = i + (limited_ ? 1 : 0);
  return k < solver_.reports().size() ? &solver_.reports()[k] : nullptr;
}

void Sot::fillReports(Vector& out, Time t, double (*field)(const LevelReport&)) {
  control_(t);
  copyReports(out, field);
}

void Sot::copyReports(Vector& out, double (*field)(const LevelReport&)) const {
  out.resize(static_cast<Eigen::Index>(stack_.size()));
  for (std::size_t i = 0; i < stack_.size(); ++i) {
    const LevelReport* r = taskReport(i);
    out(static_cast<Eigen::Index>(i)) = r != nullptr ? field(*r) : 0.0;
  }
}

std::int64_t Sot::computeStatus(Time t) {
  control_(t);
  return statusFlags();
}

std::int64_t Sot::statusFlags() const {
  std::int64_t flags = 0;
  for (std::size_t i = 0; i < stack_.size(); ++i) {
    const LevelReport* r = taskReport(i);
    if (r == nullptr) continue;
    if (!r->feasible) flags |= 1;
    if (!r->converged) flags |= 2;
  }
  if (limited_ && !solver_.reports().empty()) {
    const LevelReport& limits = solver_.reports()[0];
    if (!limits.feasible) flags |= 4;
    if (!limits.converged) flags |= 2;
  }
  return flags;
}

void Sot::publishReports(Time t) {
  copyReports(residuals_.mutableValue(), &residualOf);
  residuals_.commit(t);
  copyReports(ranks_.mutableValue(), &rankOf);
  ranks_.commit(t);
  copyReports(active_.mutableValue(), &activeOf);
  active_.commit(t);
  status_.mutableValue() = statusFlags();
  status_.commit(t);
  limitsActive_.mutableValue() = limitsActiveNow();
  limitsActive_.commit(t);
}

std::int64_t Sot::limitsActiveNow() const {
  return limited_ && !solver_.reports().empty() ? solver_.reports()[0].active : 0;
}

std::string Sot::display() const {
  std::ostringstream out;
  out << "SOT " << name() << " (dimension " << nv_ << ", damping " << damping_.value() << ")\n";
  if (limited_ && !solver_.reports().empty()) {
    out << "  [limits] active " << solver_.reports()[0].active << "\n";
  }
  for (std::size_t i = 0; i < stack_.size(); ++i) {
    out << "  " << i << " " << stack_[i]->name << (stack_[i]->upper ? " (inequality)" : "");
    if (const LevelReport* r = taskReport(i)) {
      out << ": residual " << r->residual << ", rank " << r->rank << ", active " << r->active
          << (r->feasible ? "" : ", not met") << (r->converged ? "" : ", iteration cap");
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace sot::solver
