#pragma once

#include "rpc.hpp"

namespace sot::api {

/// The method table of docs/protocol.md over a runtime and its live deployment.
MethodTable makeMethods(Runtime& runtime, LiveDeployment& live, const Factory& factory,
                        const ApiOptions& options, const Dispatcher& dispatcher);

}  // namespace sot::api
