#pragma once

#include <string>

// Where the framework finds its plugins and data at run time. The build tree and an install
// prefix share one layout (docs/architecture.md, "The layout"), and no absolute path is compiled
// in: every folder is found relative to the file libsot was mapped from, so a build or an
// installed prefix keeps working when it is moved.

namespace sot {

/// The folder holding libsot, as a canonical path (the prefix's lib/); empty if the dynamic
/// loader cannot tell.
std::string frameworkLibraryDir();

/// The data folder beside libsot (the prefix's share/sot/): dashboard/, robots/, deploy/,
/// schema/. The deployment loader's default project root. Empty if libsot's folder is unknown.
std::string dataDir();

}  // namespace sot
