#include "sot/plugin_loader.hpp"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>

#include <set>

#include <cstdlib>
#include <cstring>

#include "sot/error.hpp"
#include "sot/plugin.hpp"

namespace sot {

namespace {

/// The absolute path without links or dots of a regular file, or empty: one file, one name.
std::string canonical(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
  char* real = ::realpath(path.c_str(), nullptr);
  if (real == nullptr) return {};
  std::string out(real);
  std::free(real);
  return out;
}

std::vector<std::string> splitPath(const char* text) {
  std::vector<std::string> out;
  if (text == nullptr) return out;
  std::string s(text);
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t end = s.find(':', start);
    if (end == std::string::npos) end = s.size();
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

[[noreturn]] void refuse(const std::string& file, const std::string& why) {
  throw Error(ErrorCode::PluginError, "cannot load plugin " + file + ": " + why);
}

/// Owns a dlopen handle until release(); closes it when a load is refused.
class Handle {
 public:
  explicit Handle(void* h) : h_(h) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (h_ != nullptr) ::dlclose(h_);
  }
  void* get() const { return h_; }
  void release() { h_ = nullptr; }

 private:
  void* h_;
};

}  // namespace

PluginLoader::PluginLoader(Factory& factory) : factory_(factory) {
  path_ = splitPath(std::getenv("SOT_PLUGIN_PATH"));
  if (*defaultPluginDir() != '\0') path_.emplace_back(defaultPluginDir());
}

std::string PluginLoader::find(const std::string& plugin) const {
  if (plugin.find('/') != std::string::npos) return canonical(plugin);
  for (const std::string& dir : path_) {
    std::string file = canonical(dir + "/sot_" + plugin + ".so");
    if (!file.empty()) return file;
  }
  return {};
}

std::vector<std::string> PluginLoader::available() const {
  std::set<std::string> names;
  for (const std::string& dir : path_) {
    DIR* d = ::opendir(dir.c_str());
    if (d == nullptr) continue;
    while (const dirent* e = ::readdir(d)) {
      const std::string file = e->d_name;
      const std::size_t n = file.size();
      if (n > 7 && file.compare(0, 4, "sot_") == 0 && file.compare(n - 3, 3, ".so") == 0) {
        names.insert(file.substr(4, n - 7));
      }
    }
    ::closedir(d);
  }
  return {names.begin(), names.end()};
}

std::vector<std::string> PluginLoader::loaded() const {
  std::vector<std::string> out;
  for (const Loaded& l : loaded_) out.push_back(l.name);
  return out;
}

const SotPluginEntry* PluginLoader::entryOf(void* handle, const std::string& file) {
  using EntryFn = const SotPluginEntry* (*)();
  auto entryFn = reinterpret_cast<EntryFn>(::dlsym(handle, SOT_PLUGIN_ENTRY_SYMBOL));
  if (entryFn == nullptr) {
    refuse(file, "no entry point '" SOT_PLUGIN_ENTRY_SYMBOL "' (is it a sot plugin?)");
  }
  const SotPluginEntry* entry = nullptr;
  try {
    entry = entryFn();
  } catch (...) {
    refuse(file, "its entry point threw an exception");
  }
  if (entry == nullptr) refuse(file, "its entry point returned nothing");
  // The version comes first: the other fields' layout depends on it.
  if (entry->abiVersion != kPluginAbiVersion || entry->compilerAbi != __GXX_ABI_VERSION) {
    refuse(file, "ABI mismatch: plugin built for ABI " + std::to_string(entry->abiVersion) +
                     " (compiler ABI " + std::to_string(entry->compilerAbi) +
                     "), framework has ABI " + std::to_string(kPluginAbiVersion) +
                     " (compiler ABI " + std::to_string(__GXX_ABI_VERSION) + "); rebuild it");
  }
  if (entry->name == nullptr || entry->registerFn == nullptr || entry->build == nullptr) {
    refuse(file, "its entry point returned an incomplete description");
  }
  if (std::strcmp(entry->build, SOT_BUILD_FINGERPRINT) != 0) {
    refuse(file, std::string("build mismatch: plugin built with '") + entry->build +
                     "', framework with '" SOT_BUILD_FINGERPRINT "'; rebuild it");
  }
  return entry;
}

void PluginLoader::addStatic(const std::string& name, PluginRegisterFn fn) {
  for (const Loaded& l : loaded_) {
    if (l.name == name) refuse(name, "a plugin named '" + name + "' is already loaded");
  }
  registerPlugin(factory_, name, fn);
  loaded_.push_back({name, "(linked in)"});
}

std::string PluginLoader::load(const std::string& plugin) {
  for (const Loaded& l : loaded_) {
    if (l.name == plugin) return l.name;
  }
  std::string file = find(plugin);
  if (file.empty() && plugin.find('/') != std::string::npos) refuse(plugin, "no such file");
  if (file.empty()) {
    std::string where;
    for (const std::string& dir : path_) where += (where.empty() ? "" : ":") + dir;
    refuse(plugin, "no such file (search path: " + (where.empty() ? "empty" : where) +
                       "; set SOT_PLUGIN_PATH to add folders)");
  }
  for (const Loaded& l : loaded_) {
    if (l.file == file) return l.name;
  }
  ::dlerror();
  Handle handle(::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (handle.get() == nullptr) {
    const char* err = ::dlerror();
    refuse(file, std::string("not a loadable shared library: ") + (err ? err : "unknown error"));
  }
  const SotPluginEntry* entry = entryOf(handle.get(), file);
  std::string name = entry->name;
  for (const Loaded& l : loaded_) {
    if (l.name == name) {
      refuse(file, "a plugin named '" + name + "' is already loaded from " + l.file);
    }
  }
  try {
    registerPlugin(factory_, name, entry->registerFn);
  } catch (const Error& e) {
    refuse(file, e.what());
  }
  handle.release();
  loaded_.push_back({name, file});
  return name;
}

}  // namespace sot
