#include "sot/command.hpp"

#include "sot/error.hpp"

namespace sot {

Value Command::call(const std::string& owner, const ValueList& args) const {
  const std::string where = "command " + owner + "." + name_;
  if (args.size() != args_.size()) {
    throw Error(ErrorCode::InvalidArgument, where + ": expected " + std::to_string(args_.size()) +
                                                " argument(s), got " + std::to_string(args.size()));
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    checkValue(args[i], args_[i], Shape{}, where + ": argument " + std::to_string(i + 1));
  }
  try {
    return fn_(args);
  } catch (const Error& e) {
    throw Error(e.code(), where + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(ErrorCode::Internal, where + ": " + e.what());
  }
}

}  // namespace sot
