#include "sot/paths.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "sot/plugin_loader.hpp"

// Both are relative to libsot's folder, set by the build from the one layout it defines.
#ifndef SOT_PLUGIN_SUBDIR
#error "SOT_PLUGIN_SUBDIR must name the plugin folder relative to libsot's folder"
#endif
#ifndef SOT_DATA_SUBDIR
#error "SOT_DATA_SUBDIR must name the data folder relative to libsot's folder"
#endif

namespace sot {

namespace {

/// Any object of libsot: its address tells dladdr which mapped file it comes from.
const char kAnchor = 0;

std::string computeLibraryDir() {
  Dl_info info{};
  if (::dladdr(&kAnchor, &info) == 0 || info.dli_fname == nullptr) return {};
  char* real = ::realpath(info.dli_fname, nullptr);
  if (real == nullptr) return {};
  const std::filesystem::path file(real);
  std::free(real);
  return file.parent_path().string();
}

std::string below(const std::string& dir, const char* relative) {
  if (dir.empty()) return {};
  return (std::filesystem::path(dir) / relative).lexically_normal().string();
}

}  // namespace

std::string frameworkLibraryDir() {
  static const std::string dir = computeLibraryDir();
  return dir;
}

std::string dataDir() {
  static const std::string dir = below(frameworkLibraryDir(), SOT_DATA_SUBDIR);
  return dir;
}

const char* defaultPluginDir() {
  static const std::string dir = below(frameworkLibraryDir(), SOT_PLUGIN_SUBDIR);
  return dir.c_str();
}

}  // namespace sot
