#pragma once

#include <string>

#include "http_message.hpp"

// The dashboard's files: which file a GET or HEAD names, whether it may be served, and the
// response, with its ETag and Content-Type (docs/protocol.md, "Static files").

namespace sot::web {

/// Whether `file`, links resolved, is still inside `root`, links resolved: a link inside the
/// dashboard's folder must not serve what lies outside it. False when either does not exist.
bool insideRoot(const std::string& root, const std::string& file);

/// The response to a GET or HEAD of `request.resource` from the files under `root`: the file
/// (200, or 304 when If-None-Match is its ETag), or 404 with an error body. An empty root
/// serves nothing.
HttpResponse serveStaticFile(const std::string& root, const HttpRequest& request);

}  // namespace sot::web
