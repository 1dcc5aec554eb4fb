#include "sot/entity.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <sstream>

#include "sot/error.hpp"
#include "sot/pool.hpp"

namespace sot {

Entity::Entity(std::string name) : name_(std::move(name)) {}

Entity::~Entity() = default;

void Entity::applyParams(const Params& params) {
  configure(params);
  params_ = params;
}

void Entity::setDescription(std::string type, std::string doc) {
  type_ = std::move(type);
  doc_ = std::move(doc);
}

void Entity::addSignal(SignalBase& s) {
  if (findSignal(s.name()) != nullptr) {
    throw Error(ErrorCode::AlreadyExists,
                "entity " + name_ + ": signal '" + s.name() + "' is declared twice");
  }
  signals_.push_back(&s);
  if (pool_ != nullptr) ++pool_->signalChanges_;
}

void Entity::removeSignal(SignalBase& s) {
  signals_.erase(std::remove(signals_.begin(), signals_.end(), &s), signals_.end());
  tickSignals_.erase(std::remove(tickSignals_.begin(), tickSignals_.end(), &s), tickSignals_.end());
  if (pool_ != nullptr) ++pool_->signalChanges_;
}

SignalBase* Entity::findSignal(const std::string& name) const {
  for (SignalBase* s : signals_) {
    if (s->name() == name) return s;
  }
  return nullptr;
}

SignalBase& Entity::signal(const std::string& name) const {
  if (SignalBase* s = findSignal(name)) return *s;
  std::string known;
  for (SignalBase* s : signals_) known += (known.empty() ? "" : ", ") + s->name();
  throw Error(ErrorCode::NotFound,
              "entity " + name_ + " has no signal '" + name + "' (signals: " + known + ")");
}

void Entity::evaluateEachTick(SignalBase& s) {
  if (std::find(tickSignals_.begin(), tickSignals_.end(), &s) == tickSignals_.end()) {
    tickSignals_.push_back(&s);
  }
}

Command& Entity::addCommand(Command command) {
  std::string key = command.name();
  if (commands_.count(key) != 0) {
    throw Error(ErrorCode::AlreadyExists,
                "entity " + name_ + ": command '" + key + "' is declared twice");
  }
  return commands_.emplace(std::move(key), std::move(command)).first->second;
}

Value Entity::call(const std::string& command, const ValueList& args) {
  auto it = commands_.find(command);
  if (it == commands_.end()) {
    std::string known;
    for (const auto& [name, cmd] : commands_) known += (known.empty() ? "" : ", ") + name;
    throw Error(ErrorCode::NotFound,
                "entity " + name_ + " has no command '" + command + "' (commands: " + known + ")");
  }
  return it->second.call(name_, args);
}

void Entity::reportFault(const SignalBase* signal, ErrorCode code, const char* format,
                         ...) noexcept {
  Fault f;
  f.code = code;
  std::snprintf(f.entity.data(), f.entity.size(), "%s", name_.c_str());
  if (signal != nullptr)
    std::snprintf(f.signal.data(), f.signal.size(), "%s", signal->name().c_str());
  va_list args;
  va_start(args, format);
  std::vsnprintf(f.message.data(), f.message.size(), format, args);
  va_end(args);
  // An empty message would read as "no fault".
  if (f.message[0] == '\0') std::snprintf(f.message.data(), f.message.size(), "fault");
  if (FaultSink* sink = FaultScope::current()) {
    sink->onFault(*this, f);
  } else {
    latchFault(f);
  }
}

void Entity::latchFault(const Fault& fault) noexcept {
  if (fault_.empty()) fault_ = fault;
}

EntityInfo Entity::describe() const {
  EntityInfo info{name_, type_, doc_, {}, {}, metadata_, warnings_, fault_};
  for (const SignalBase* s : signals_) {
    std::string source = s->source() ? s->source()->fullName() : std::string();
    info.signals.push_back(
        {s->name(), s->direction(), s->type(), s->status(), source, s->time(), s->metadata()});
  }
  for (const auto& [name, cmd] : commands_) {
    info.commands.push_back({name, cmd.doc(), cmd.argTypes(), cmd.returnType(), cmd.readOnly()});
  }
  return info;
}

std::string Entity::help() const {
  std::ostringstream out;
  out << (doc_.empty() ? type_ : doc_) << "\nList of commands:\n-----------------\n";
  std::size_t width = 0;
  for (const auto& [name, cmd] : commands_) width = std::max(width, name.size());
  for (const auto& [name, cmd] : commands_) {
    out << "  " << name << ":" << std::string(width - name.size() + 1, ' ') << cmd.doc() << "\n";
  }
  return out.str();
}

std::string Entity::displaySignals() const {
  std::ostringstream out;
  out << "--- <" << name_ << "> signal list:\n";
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    const SignalBase* s = signals_[i];
    out << (i + 1 == signals_.size() ? "`-- " : "|-- ") << directionName(s->direction()) << "("
        << typeName(s->type()) << ") " << s->name() << " [" << statusName(s->status());
    if (s->source() != nullptr) out << " from " << s->source()->fullName();
    if (s->time() != kNever) out << ", t=" << s->time();
    out << "]\n";
  }
  return out.str();
}

}  // namespace sot
