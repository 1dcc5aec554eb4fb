"""A client of the Stack of Tasks remote API (docs/protocol.md) over HTTP JSON-RPC.

Standard library only. The server is `sot run DEPLOYMENT.json`; its token, printed on start
as `token: T`, is needed for writes (pass it, or set SOT_TOKEN).

    from sotclient import Client
    sot = Client("http://127.0.0.1:8080", token="...")
    sot.set("right_hand.controlGain", 4.0)
    print(sot.get("right_hand.errorNorm", recompute=True))
"""

import json
import os
import urllib.error
import urllib.request

__all__ = ["Client", "RpcError", "TransportError"]


class RpcError(Exception):
    """A JSON-RPC error reply: its code, message and data (docs/protocol.md, "Errors")."""

    def __init__(self, code, message, data=None):
        super().__init__(f"{code}: {message}")
        self.code = code
        self.message = message
        self.data = data


class TransportError(Exception):
    """The server could not be reached, or refused the HTTP request (status and message)."""


class Client:
    """Calls methods of a running `sot run`. Every call is one HTTP POST to URL/rpc."""

    def __init__(self, url=None, token=None, timeout=10.0):
        self.url = (url or os.environ.get("SOT_URL") or "http://127.0.0.1:8080").rstrip("/")
        self.token = token if token is not None else os.environ.get("SOT_TOKEN")
        self.timeout = timeout
        self._next_id = 1

    # -- JSON-RPC ------------------------------------------------------------------------

    def call(self, method, **params):
        """The result of METHOD(params); raises RpcError on an error reply."""
        reply = self._post(self._request(method, params))
        return _result(reply)

    def batch(self, calls):
        """Several calls in one request: [(method, params), ...] -> results in order, each
        either the result or the RpcError instance (not raised)."""
        requests = [self._request(m, p) for m, p in calls]
        answer = self._post(requests)
        if isinstance(answer, dict):  # the batch itself was refused
            _result(answer)
        replies = {r["id"]: r for r in answer}
        out = []
        for r in requests:
            try:
                out.append(_result(replies[r["id"]]))
            except RpcError as e:
                out.append(e)
        return out

    # -- The methods of docs/protocol.md ----------------------------------------------------------

    def info(self):
        return self.call("runtime.info")

    def stats(self):
        return self.call("runtime.stats")

    def start(self):
        return self.call("runtime.start")["tick"]

    def pause(self):
        return self.call("runtime.pause")["tick"]

    def step(self, ticks=1):
        """Paused only: computes `ticks` ticks; returns the tick counter after them."""
        return self.call("runtime.step", ticks=ticks)["tick"]

    def entities(self):
        return {e["name"]: e["type"] for e in self.call("entity.list")}

    def describe(self, entity):
        return self.call("entity.describe", name=entity)

    def create(self, entity_type, name, **params):
        return self.call("entity.create", type=entity_type, name=name, params=params)["tick"]

    def delete(self, name):
        return self.call("entity.delete", name=name)["tick"]

    def get(self, signal, recompute=False):
        """The signal's value (numbers, lists of numbers, lists of rows for matrices)."""
        return self.call("signal.get", signal=signal, recompute=recompute)["value"]

    def set(self, signal, value):
        """Sets an input's constant; returns the first tick that sees it."""
        return self.call("signal.set", signal=signal, value=value)["tick"]

    def plug(self, source, destination):
        return self.call("signal.plug", **{"from": source, "to": destination})["tick"]

    def unplug(self, signal):
        return self.call("signal.unplug", signal=signal)["tick"]

    def command(self, entity, command, *args):
        return self.call("command.call", entity=entity, command=command, args=list(args))[
            "result"
        ]

    def graph(self):
        return self.call("graph.get")

    def export(self):
        return self.call("deployment.export")

    def load(self, descriptor):
        return self.call("deployment.load", descriptor=descriptor)["tick"]

    # -- HTTP ----------------------------------------------------------------------------

    def _request(self, method, params):
        request = {"jsonrpc": "2.0", "method": method, "params": params, "id": self._next_id}
        self._next_id += 1
        return request

    def _post(self, payload):
        headers = {"Content-Type": "application/json"}
        if self.token:
            headers["Authorization"] = "Bearer " + self.token
        body = json.dumps(payload, allow_nan=False).encode()
        request = urllib.request.Request(self.url + "/rpc", body, headers, method="POST")
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as response:
                body = response.read().decode()
                return json.loads(body) if body else None  # 204: notifications only
        except urllib.error.HTTPError as e:
            raise TransportError(f"HTTP {e.code}: {e.read().decode(errors='replace')}") from e
        except (urllib.error.URLError, OSError) as e:
            raise TransportError(f"{self.url}: {e}") from e


def _result(reply):
    if "error" in reply:
        e = reply["error"]
        raise RpcError(e.get("code"), e.get("message"), e.get("data"))
    return reply["result"]
