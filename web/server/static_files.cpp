#include "static_files.hpp"

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "http_rules.hpp"
#include "json_bodies.hpp"

namespace sot::web {

bool insideRoot(const std::string& root, const std::string& file) {
  char* realRoot = ::realpath(root.c_str(), nullptr);
  char* realFile = ::realpath(file.c_str(), nullptr);
  const bool inside = realRoot != nullptr && realFile != nullptr &&
                      std::string(realFile).rfind(std::string(realRoot) + "/", 0) == 0;
  std::free(realRoot);
  std::free(realFile);
  return inside;
}

HttpResponse serveStaticFile(const std::string& root, const HttpRequest& request) {
  HttpResponse r;
  const auto file = root.empty() ? std::nullopt : staticFilePath(root, request.resource);
  struct stat info {};
  if (!file || !insideRoot(root, *file) || ::stat(file->c_str(), &info) != 0 ||
      !S_ISREG(info.st_mode)) {
    r.status = 404;
    r.header("Content-Type", "application/json");
    r.body = errorBody("no such file: " + request.resource.substr(0, 200));
    return r;
  }
  const std::string etag = "\"" + std::to_string(info.st_size) + "-" +
                           std::to_string(static_cast<long long>(info.st_mtime)) + "\"";
  r.header("ETag", etag);
  r.header("Cache-Control", "no-cache");  // revalidate: cheap with the ETag
  if (request.ifNoneMatch == etag) {
    r.status = 304;
    return r;
  }
  r.header("Content-Type", contentType(*file));
  if (request.method == "HEAD") {
    r.header("Content-Length", std::to_string(info.st_size));
    return r;
  }
  std::ifstream in(*file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  r.body = content.str();
  return r;
}

}  // namespace sot::web
