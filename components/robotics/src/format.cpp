#include <cstdio>
#include <cstdlib>
#include <robotics/format.hpp>

namespace sot::robotics {

std::string formatNumber(double v) {
  char text[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

}  // namespace sot::robotics
