#include <robotics/checks.hpp>
#include <sot/error.hpp>

namespace sot::robotics {

void throwSize(const std::string& what, Eigen::Index got, Eigen::Index expected) {
  throw Error(ErrorCode::InvalidArgument,
              what + " has size " + std::to_string(got) + ", expected " + std::to_string(expected));
}

void throwShape(const std::string& what, Eigen::Index rows, Eigen::Index cols, Eigen::Index erows,
                Eigen::Index ecols) {
  throw Error(ErrorCode::InvalidArgument, what + " is " + std::to_string(rows) + "x" +
                                              std::to_string(cols) + ", expected " +
                                              std::to_string(erows) + "x" + std::to_string(ecols));
}

void throwNotFinite(const std::string& what, Eigen::Index entry) {
  throw Error(ErrorCode::InvalidArgument,
              what + " is not finite (entry " + std::to_string(entry) + ")");
}

}  // namespace sot::robotics
