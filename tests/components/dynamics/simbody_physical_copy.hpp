#pragma once

#include <string>
#include <vector>

// Simbody refuses inertias that break the triangle inequality, which two published models of
// the corpus have (TALOS, Romeo). To compare the engines on those robots all the same, both run
// on a copy of the URDF in which each such inertia is made physical: the two smaller principal
// moments raised equally until the largest is their sum, the principal axes kept.

namespace sot::dynamics::robots {

struct PhysicalCopy {
  std::string path;                ///< the copy, or the original when nothing had to change
  std::vector<std::string> links;  ///< the links whose inertia was changed
};

/// Writes the copy (when needed) to `directory`, named after `tag`.
PhysicalCopy physicalCopy(const std::string& urdfPath, const std::string& directory,
                          const std::string& tag);

}  // namespace sot::dynamics::robots
