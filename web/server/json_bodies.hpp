#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

// The JSON texts the server writes itself (the API's replies come from api::Dispatcher), made
// with nlohmann-json in json_bodies.cpp only: messages keep every character, escaped as JSON
// requires, and invalid UTF-8 is replaced by U+FFFD.

namespace sot::web {

/// What GET /health reports.
struct Health {
  bool faulted = false;
  std::string state;  ///< runStateName()
  std::int64_t tick = 0;
  std::uint64_t clients = 0;
  std::uint64_t updatesDropped = 0;
  std::uint64_t disconnectedStuck = 0;
};

/// {"status", "state", "tick", "clients", "updates_dropped", "disconnected_stuck"}, in this order.
std::string healthBody(const Health& health);
/// {"error": message}: the body of an HTTP refusal.
std::string errorBody(const std::string& message);
/// The JSON-RPC error (id null) for a binary WebSocket frame.
std::string binaryFrameReply();
/// The JSON-RPC error (id null) for a call refused because too many wait for the call thread.
std::string callsWaitingReply(int perClient, std::size_t inAll);

}  // namespace sot::web
