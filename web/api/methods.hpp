#pragma once

#include "rpc.hpp"

namespace sot::api {

/// The method table of docs/protocol.md over a runtime and its live deployment.
/// Each method that changes the graph bumps `graph` once the change is done.
MethodTable makeMethods(Runtime& runtime, LiveDeployment& live, const Factory& factory,
                        const ApiOptions& options, const Dispatcher& dispatcher,
                        GraphVersion& graph);

}  // namespace sot::api
