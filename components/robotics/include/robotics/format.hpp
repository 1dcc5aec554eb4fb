#pragma once

#include <string>

// Numbers in messages, as JSON and the API print them.

namespace sot::robotics {

/// The shortest text that reads back as the same double (17 significant digits at most).
std::string formatNumber(double v);

}  // namespace sot::robotics
