#include "json_bodies.hpp"

#include <rpc.hpp>

namespace sot::web {

namespace {

std::string rpcError(int code, const std::string& message) {
  const api::Json reply = {
      {"jsonrpc", "2.0"}, {"error", {{"code", code}, {"message", message}}}, {"id", nullptr}};
  return api::toText(reply);
}

}  // namespace

std::string healthBody(const Health& health) {
  // Ordered as documented: a person reading curl's output sees the status first.
  nlohmann::ordered_json body;
  body["status"] = health.faulted ? "faulted" : "ok";
  body["state"] = health.state;
  body["tick"] = health.tick;
  body["clients"] = health.clients;
  body["updates_dropped"] = health.updatesDropped;
  body["disconnected_stuck"] = health.disconnectedStuck;
  return body.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string errorBody(const std::string& message) { return api::toText({{"error", message}}); }

std::string binaryFrameReply() {
  return rpcError(api::kInvalidRequest, "binary frames are not JSON-RPC: send text");
}

std::string callsWaitingReply(int perClient, std::size_t inAll) {
  return rpcError(api::kBusy, "too many calls waiting (" + std::to_string(perClient) +
                                  " per client, " + std::to_string(inAll) + " in all): try again");
}

}  // namespace sot::web
