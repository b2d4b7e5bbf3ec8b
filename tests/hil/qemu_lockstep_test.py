#!/usr/bin/env python3
"""HIL lockstep test of the mps2-an386 image: with HIL_LOCKSTEP set, the board's mission time is
the simulator's, delivered as uavcan.time.SynchronizedTimestamp.1.0 messages over the SLCAN CAN
link (python-can plays the simulator here), one scheduler tick per message:

  1. With no time messages, time stands still: no heartbeat beyond uptime 0 for 1.5 s of wall
     time (free-running, one would come every second).
  2. 750 time messages, 4 ms apart (3.000 s of simulated time at the 250 Hz base rate), each
     sent after the board's step-done answer to the previous one (its time echoed on
     HIL_DONE_SUBJ), as the HIL simulator does: heartbeats with uptimes 1, 2 and 3, each exactly
     once; then silence again.
  3. The console's `top` counts exactly 750 scheduler ticks: one per message, none lost or
     added, independent of how fast QEMU ran.

Waits are bounded (hang guards). Exit 0 pass, 1 fail, 77 skipped (no image or no python-can; a failure under CI=true and scripts/test.sh).
"""
import os
import re
import sys
import time

from qemu_board import Qemu, free_tcp_port, board_test_main
from qemu_can_test import HEARTBEAT_SUBJECT, parse_cyphal_message_id, show_int
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

STEP_US = 4000
STEPS = 750
SIM_NODE = 22


def heartbeat_uptimes(bus, node_id, wall_s):
    """Uptimes of node_id's heartbeats received within wall_s seconds."""
    uptimes = []
    deadline = time.monotonic() + wall_s
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            return uptimes
        msg = bus.recv(min(left, 0.2))
        if msg is None or not msg.is_extended_id:
            continue
        f = parse_cyphal_message_id(msg.arbitration_id)
        if f and f[1] == HEARTBEAT_SUBJECT and f[2] == node_id:
            uptimes.append(int.from_bytes(bytes(msg.data[0:4]), "little"))


def wait_step_done(bus, node_id, done_subject, t_us, timeout_s):
    """Waits for the board's step-done message for time t_us; returns the heartbeat uptimes
    seen meanwhile."""
    uptimes = []
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError("no step-done for t = %d us within %.0f s" % (t_us, timeout_s))
        msg = bus.recv(min(left, 0.2))
        if msg is None or not msg.is_extended_id:
            continue
        f = parse_cyphal_message_id(msg.arbitration_id)
        if f is None or f[2] != node_id:
            continue
        if f[1] == HEARTBEAT_SUBJECT:
            uptimes.append(int.from_bytes(bytes(msg.data[0:4]), "little"))
        elif f[1] == done_subject:
            done = int.from_bytes(bytes(msg.data[0:7]), "little")
            assert done == t_us, "step done for %d us while %d us was sent" % (done, t_us)
            return uptimes


def run_test(args):
    if not os.path.exists(args.elf):
        return missing("%s not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)" % args.elf)
    try:
        import can
    except ImportError:
        return missing("python-can is not installed for %s (Debian: python3-can)" % sys.executable)

    port = free_tcp_port()
    q = Qemu(args.qemu, args.elf, sys.stdout, can_port=port)
    bus = None
    try:
        q.expect(r"dronecourse.*mps2-an386", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        subject = show_int(q, "HIL_TIME_SUBJ", args.timeout)
        done_subject = show_int(q, "HIL_DONE_SUBJ", args.timeout)
        for command in ("param set HIL_LOCKSTEP 1", "param save"):
            q.send(command)
            q.expect(r"nsh> ", args.timeout)
        q.send("reboot")
        q.expect(r"HIL lockstep: one tick per time message on subject %d" % subject, args.timeout)
        q.expect(r"nsh> ", args.timeout)
        node_id = show_int(q, "CAN_NODE_ID", args.timeout)
        bus = can.interface.Bus(interface="slcan", channel="socket://127.0.0.1:%d" % port, sleep_after_open=0)

        frozen = heartbeat_uptimes(bus, node_id, 1.5)
        assert all(u == 0 for u in frozen), "time moved without time messages: uptimes %s" % frozen

        can_id = (4 << 26) | (3 << 21) | (subject << 8) | SIM_NODE
        uptimes = []
        for k in range(1, STEPS + 1):
            t = k * STEP_US
            payload = t.to_bytes(7, "little") + bytes([0xE0 | (k % 32)])
            bus.send(can.Message(arbitration_id=can_id, is_extended_id=True, data=payload))
            uptimes += wait_step_done(bus, node_id, done_subject, t, args.timeout)
        uptimes = [u for u in uptimes + heartbeat_uptimes(bus, node_id, 0.5) if u > 0]
        assert uptimes == [1, 2, 3], "expected one heartbeat per simulated second (1, 2, 3), got %s" % uptimes
        after = [u for u in heartbeat_uptimes(bus, node_id, 1.0) if u > 0]
        assert not after, "heartbeats after the simulator stopped: %s" % after

        q.send("top")
        text, m = q.expect(r"(\d+) ticks at (\d+) Hz over ([\d.]+) s", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        ticks = int(m.group(1))
        assert ticks == STEPS, "%d time messages but %d scheduler ticks" % (STEPS, ticks)
        q.send("board")
        text, m = q.expect(r"HIL lockstep: (\d+) steps, (\d+) time messages rejected, (\d+) lost", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        assert (int(m.group(1)), int(m.group(2)), int(m.group(3))) == (STEPS, 0, 0), \
            "board counts %s steps / %s rejected / %s lost" % m.groups()
        print("\nPASS: frozen without time, heartbeats at simulated seconds %s, %d ticks for %d messages"
              % (uptimes, ticks, STEPS))
        return 0
    finally:
        if bus is not None:
            bus.shutdown()
        q.close()


if __name__ == "__main__":
    sys.exit(board_test_main(__doc__, run_test))
