#!/usr/bin/env python3
"""The Python client and the two examples of docs/examples against real `sot run` servers.

Usage: python_client_test.py SOT_EXECUTABLE SOURCE_DIR. Each server runs on a free loopback port
with a token; the examples get them through SOT_URL and SOT_TOKEN, as a user would.
"""

import os
import subprocess
import sys
import unittest

SOT, ROOT = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(ROOT, "web", "python"))
from sotclient import Client, RpcError, TransportError  # noqa: E402

TOKEN = "py-test-token"


class Server:
    """`sot run DEPLOYMENT --port 0` until stopped; url read from its `listening:` line."""

    def __init__(self, deployment):
        self.process = subprocess.Popen(
            [SOT, "run", os.path.join(ROOT, "deploy", deployment), "--port", "0", "--token", TOKEN,
             "--duration", "60"],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.url = None
        for line in self.process.stdout:
            if line.startswith("listening: "):
                self.url = line.split()[1].rstrip("/")
                break
        if self.url is None:
            raise RuntimeError("the server did not start")

    def stop(self):
        self.process.terminate()
        self.process.wait(timeout=10)
        self.process.stdout.close()


class ClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = Server("pendulum.json")

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_reads_writes_and_errors(self):
        sot = Client(self.server.url, token=TOKEN)
        self.assertEqual(sot.info()["deployment"], "pendulum")
        self.assertEqual(sot.entities(), {"robot": "InvertedPendulum", "controller": "FeedbackController"})
        sot.set("controller.gain", [0.0, 0.0, 0.0, 0.0])
        self.assertEqual(sot.get("controller.gain"), [0.0, 0.0, 0.0, 0.0])
        self.assertEqual(sot.command("robot", "getCartMass"), 1.0)
        with self.assertRaises(RpcError) as e:
            sot.call("no.such.method")
        self.assertEqual(e.exception.code, -32601)
        with self.assertRaises(RpcError) as e:
            sot.describe("ghost")
        self.assertEqual(e.exception.code, -32002)
        self.assertIn("ghost", e.exception.message)
        with self.assertRaises(ValueError):
            sot.set("controller.gain", [float("nan")] * 4)  # never sent: not JSON

    def test_the_token_is_needed_for_writes_only(self):
        anonymous = Client(self.server.url, token="")
        self.assertEqual(anonymous.info()["state"], "running")
        with self.assertRaises(RpcError) as e:
            anonymous.set("controller.gain", [0.0, 0.0, 0.0, 0.0])
        self.assertEqual(e.exception.code, -32001)
        # A read-only command is a read; any other command is a write.
        self.assertEqual(anonymous.command("robot", "getCartMass"), 1.0)
        with self.assertRaises(RpcError) as e:
            anonymous.command("robot", "setCartMass", 2.0)
        self.assertEqual(e.exception.code, -32001)
        with self.assertRaises(TransportError):
            Client(self.server.url, token="wrong").info()

    def test_batches_keep_the_order_and_errors_in_place(self):
        sot = Client(self.server.url, token=TOKEN)
        info, missing, entities = sot.batch([("runtime.info", {}), ("entity.describe", {"name": "x"}),
                                             ("entity.list", {})])
        self.assertEqual(info["deployment"], "pendulum")
        self.assertIsInstance(missing, RpcError)
        self.assertEqual(len(entities), 2)

    def test_an_absent_server_is_a_transport_error(self):
        with self.assertRaises(TransportError):
            Client("http://127.0.0.1:9", timeout=2).info()


class ExamplesTest(unittest.TestCase):
    def run_example(self, deployment, script):
        server = Server(deployment)
        try:
            env = dict(os.environ, SOT_URL=server.url, SOT_TOKEN=TOKEN)
            r = subprocess.run([sys.executable, os.path.join(ROOT, "docs", "examples", script)],
                               env=env, capture_output=True, text=True, timeout=60)
        finally:
            server.stop()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r.stdout

    def test_tune_gain_measures_the_decay_rate_of_the_discrete_loop(self):
        out = self.run_example("small_humanoid.json", "tune_gain.py")
        self.assertIn("decay rate: measured", out)

    def test_push_task_meets_the_new_task(self):
        out = self.run_example("humanoid.json", "push_task.py")
        self.assertIn("left_hand", out)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
