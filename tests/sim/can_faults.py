#!/usr/bin/env python3
"""can_faults.py KIND SITL ARGS...: flies one SITL run with the CAN fault parameters of KIND
(SIM_CAN_*, set on the command line like any simulator parameter) and checks, from its --json
line, that the bus did what was asked and the flight controller coped.

  drop  SIM_CAN_DROP=0.01: the dropped share of the frames is 1 % within 5 binomial sigmas,
        transfers that lost a frame are abandoned (counted), and the mission still succeeds.
  flip  SIM_CAN_FLIP=0.001: the flipped share within 5 sigmas, and the multi-frame transfers
        they hit fail the transfer CRC (counted), the mission still succeeds.
  off   no SIM_CAN_* set: the JSON carries no CAN fault figures (a run without faults is unchanged).
"""
import io
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_json  # noqa: E402

RATES = {"drop": ("SIM_CAN_DROP", 0.01, "can_frames_dropped"),
         "flip": ("SIM_CAN_FLIP", 0.001, "can_frames_corrupted_delivered")}


def main():
    kind, sitl, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    cmd = [sitl] + args + ["--json"]
    if kind in RATES:
        name, rate, _ = RATES[kind]
        cmd += ["--set", "%s=%g" % (name, rate)]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, universal_newlines=True).stdout
    (r,) = run_json.runs(io.StringIO(out))
    if kind == "off":
        assert not any(k.startswith("can_") for k in r), "CAN figures without a fault plan"
        print("no CAN fault figures without faults")
        return
    name, rate, key = RATES[kind]
    assert r["success"], "the mission failed under %s=%g: %s" % (name, rate, r["failure_reason"])
    hit = run_json.num(r, key)
    # Every frame that won arbitration was either delivered or hit (a dropped one is not delivered;
    # a flipped one is delivered as well, so it is already in the count).
    n = run_json.num(r, "can_frames_delivered") + (hit if kind == "drop" else 0)
    sigma = math.sqrt(n * rate * (1 - rate))
    assert abs(hit - n * rate) <= 5 * sigma, "%d of %d frames hit, expected %.0f +- %.0f" % (hit, n, n * rate, 5 * sigma)
    counted = run_json.num(r, "fc_can_bad_crc" if kind == "flip" else "fc_can_abandoned_transfers")
    assert counted > 0, "the flight controller counted nothing"
    print("%s: %d of %d frames (%.3f %%), flight controller counted %d; mission succeeded" %
          (kind, hit, n, 100.0 * hit / n, counted))


if __name__ == "__main__":
    main()
