#!/usr/bin/env python3
"""Push a new task on the running stack and watch it being met.

Against `sot run deploy/humanoid.json` (start it first; it prints the URL and the token):

    SOT_URL=http://127.0.0.1:8080 SOT_TOKEN=... python3 docs/examples/push_task.py

Creates a 3D task on the left wrist (a FeaturePoint6d plugged into the Dynamic entity, and its
Task), pushes it on the SOT, raises it above the posture, and samples its error for two seconds.
Exits 1 unless the error fell below a fifth of where it started. The entities stay; remove them
with `sot call --token T entity.delete '{"name": "left_hand"}'` (and left_hand_feature), after
`sot call --token T command.call '{"entity": "sot", "command": "remove", "args": ["left_hand"]}'`.
"""

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "web", "python"))
from sotclient import Client  # noqa: E402


def show_stack(sot):
    names = sot.command("sot", "list")
    residuals = sot.get("sot.residuals", recompute=True)
    for name, r in zip(names, residuals):
        print(f"  {name:12s} residual {r:.3g}")


def main():
    sot = Client()
    print("stack before:")
    show_stack(sot)

    target = sot.get("dynamic.left-wrist", recompute=True)
    target[0][3] += 0.05  # 5 cm forward
    sot.create("FeaturePoint6d", "left_hand_feature")
    sot.plug("dynamic.left-wrist", "left_hand_feature.position")
    sot.plug("dynamic.Jleft-wrist", "left_hand_feature.Jq")
    sot.set("left_hand_feature.reference", target)
    sot.set("left_hand_feature.selec", "111000")
    sot.create("Task", "left_hand", features=["left_hand_feature"])
    sot.set("left_hand.controlGain", 5.0)
    sot.command("sot", "push", "left_hand")  # lowest priority: below the posture
    sot.command("sot", "up", "left_hand")    # above it

    print("stack after push and up:")
    show_stack(sot)
    errors = []
    for _ in range(11):
        errors.append(sot.get("left_hand.errorNorm", recompute=True))
        print(f"  left_hand error {errors[-1]:.4f} m")
        time.sleep(0.2)
    return 0 if errors[-1] < 0.2 * errors[0] else 1


if __name__ == "__main__":
    sys.exit(main())
