#!/usr/bin/env python3
"""Tune a task's gain over the API and measure the decay rate of its error.

Against `sot run deploy/small_humanoid.json` (start it first; it prints the URL and the token):

    SOT_URL=http://127.0.0.1:8080 SOT_TOKEN=... python3 docs/examples/tune_gain.py --gain 4

The loop is paused, the right hand's reference moved by 4 cm, and the loop stepped one tick
at a time while the error norm is read. A task e' = -gain e computed at period dt makes
e(k) = (1 - gain dt)^k e(0): the measured rate should be -ln(1 - gain dt) / dt. Exits 1 when the
two differ by more than 3 %.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "web", "python"))
from sotclient import Client  # noqa: E402


def fit_rate(samples, period):
    """Least-squares slope of log(e) against time, negated: the decay rate in 1/s."""
    ts = [k * period for k, _ in samples]
    ys = [math.log(e) for _, e in samples]
    n = len(ts)
    mt, my = sum(ts) / n, sum(ys) / n
    slope = sum((t - mt) * (y - my) for t, y in zip(ts, ys)) / sum((t - mt) ** 2 for t in ts)
    return -slope


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gain", type=float, default=4.0, help="the new controlGain, 1/s")
    parser.add_argument("--task", default="right_hand")
    parser.add_argument("--ticks", type=int, default=40)
    args = parser.parse_args()

    sot = Client()
    period = sot.info()["period"]
    old_gain = sot.get(f"{args.task}.controlGain")
    sot.pause()
    try:
        pose = sot.get("dynamic.right-wrist", recompute=True)
        pose[2][3] += 0.04  # 4 cm up
        sot.set(f"{args.task}_feature.reference", pose)
        sot.set(f"{args.task}.controlGain", args.gain)
        samples = []
        for k in range(args.ticks):
            _, error = sot.batch([("runtime.step", {"ticks": 1}),
                                  ("signal.get", {"signal": f"{args.task}.errorNorm", "recompute": True})])
            samples.append((k, error["value"]))
    finally:
        sot.set(f"{args.task}.controlGain", old_gain)
        sot.start()

    measured = fit_rate(samples, period)
    expected = -math.log(1.0 - args.gain * period) / period
    print(f"task {args.task}: gain {args.gain:g} 1/s, period {period:g} s")
    print(f"error {samples[0][1]:.4g} m -> {samples[-1][1]:.4g} m over {args.ticks} ticks")
    print(f"decay rate: measured {measured:.4f} 1/s, expected {expected:.4f} 1/s "
          f"({100 * (measured / expected - 1):+.2f} %)")
    return 0 if abs(measured / expected - 1) <= 0.03 else 1


if __name__ == "__main__":
    sys.exit(main())
