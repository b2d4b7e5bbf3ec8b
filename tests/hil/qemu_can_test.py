#!/usr/bin/env python3
"""HIL-style CAN test of the mps2-an386 image: the board's CAN link is UART1 carrying SLCAN,
which QEMU exposes as a TCP socket; python-can's slcan interface (an independent SLCAN and frame
implementation) reads and writes it.

  1. The board's uavcan.node.Heartbeat.1.0 appears on the bus: decoded here from the identifier
     and payload layout of the Cyphal/CAN specification, from the node-ID that `param show
     CAN_NODE_ID` reports, once a second of guest time, uptime counting up, transfer-ID
     incrementing, single-frame tail bits.
  2. A heartbeat sent by a node played here (node 20) reaches the board: the console's `can`
     lists node 20 online with the uptime we sent.
  3. Garbage on the link (bad hex, a wrong length, an overlong line, binary noise) is counted
     (the console's `board` shows the counts) and dropped: the board keeps publishing
     heartbeats and answering.
  4. A parameter set over the console takes effect: CAN_NODE_ID 42, `param save`, `reboot`;
     after the reboot heartbeats come from node 42 and no longer from the old node-ID.

Waits are bounded (hang guards). Exit 0 pass, 1 fail, 77 skipped (no image or no python-can; a failure under CI=true and scripts/test.sh).
"""
import os
import re
import sys
import time

from qemu_board import Qemu, free_tcp_port, board_test_main
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

HEARTBEAT_SUBJECT = 7509


def parse_cyphal_message_id(can_id):
    """(priority, subject_id, source_node) of a Cyphal/CAN message frame, or None."""
    if (can_id >> 25) & 1:  # service frame
        return None
    if (can_id >> 21) & 3 != 3 or (can_id >> 23) & 1 or (can_id >> 7) & 1:
        return None
    return (can_id >> 26) & 7, (can_id >> 8) & 0x1FFF, can_id & 0x7F


def heartbeat_frames(bus, node_id, count, timeout_s):
    """Collects count heartbeats of node_id: list of (uptime, health, mode, tail)."""
    seen = []
    deadline = time.monotonic() + timeout_s
    while len(seen) < count:
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError("only %d of %d heartbeats from node %d within %.0f s" % (len(seen), count, node_id, timeout_s))
        msg = bus.recv(min(left, 0.5))
        if msg is None or not msg.is_extended_id:
            continue
        fields = parse_cyphal_message_id(msg.arbitration_id)
        if fields is None or fields[1] != HEARTBEAT_SUBJECT or fields[2] != node_id:
            continue
        data = bytes(msg.data)
        assert len(data) == 8, "Heartbeat.1.0 is 7 bytes + tail, got %d" % len(data)
        seen.append((int.from_bytes(data[0:4], "little"), data[4], data[5], data[7]))
    return seen


def check_heartbeats(beats):
    for (uptime, health, mode, tail) in beats:
        assert tail & 0xE0 == 0xE0, "single-frame transfer needs start, end and toggle set: tail 0x%02x" % tail
        assert health <= 3 and mode <= 3, "health %d / mode %d out of range" % (health, mode)
    for (a, b) in zip(beats, beats[1:]):
        assert b[0] == a[0] + 1, "uptime must count whole seconds: %d then %d" % (a[0], b[0])
        assert (b[3] & 0x1F) == ((a[3] & 0x1F) + 1) % 32, "transfer-ID must increment: %d then %d" % (a[3] & 0x1F, b[3] & 0x1F)


def show_int(q, name, timeout):
    q.send("param show %s" % name)
    text, _ = q.expect(r"\d+ of \d+ parameters", timeout)
    q.expect(r"nsh> ", timeout)
    m = re.search(r"^\*?\s*%s\s+=\s+(-?\d+)" % name, text, re.M)
    assert m, "param show %s printed no value:\n%s" % (name, text)
    return int(m.group(1))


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
        bus = can.interface.Bus(interface="slcan", channel="socket://127.0.0.1:%d" % port, sleep_after_open=0)

        node_id = show_int(q, "CAN_NODE_ID", args.timeout)
        beats = heartbeat_frames(bus, node_id, 3, args.timeout)
        check_heartbeats(beats)
        print("\nheartbeats from node %d: uptimes %s" % (node_id, [b[0] for b in beats]))

        # A peer node's heartbeat, encoded here: priority 4 (nominal), subject 7509, node 20;
        # uptime 4242, health nominal, mode operational, vendor status 0; tail: single frame,
        # transfer-ID 5.
        peer = 20
        peer_id = (4 << 26) | (3 << 21) | (HEARTBEAT_SUBJECT << 8) | peer
        payload = (4242).to_bytes(4, "little") + bytes([0, 0, 0, 0xE0 | 5])
        bus.send(can.Message(arbitration_id=peer_id, is_extended_id=True, data=payload))
        deadline = time.monotonic() + args.timeout
        while True:
            q.send("can")
            text, _ = q.expect(r"nsh> ", args.timeout)
            row = re.search(r"^%d\s+online\s+\d+\s+\d+\s+(\d+)" % peer, text, re.M)
            if row:
                assert int(row.group(1)) == 4242, "node %d uptime shown as %s, sent 4242" % (peer, row.group(1))
                break
            assert time.monotonic() < deadline, "node %d never appeared in the board's node table:\n%s" % (peer, text)
            time.sleep(0.2)

        # Bad input on the CAN link: raw bytes past python-can's encoder.
        raw = bus.serialPortOrig
        raw.write(b"T1234ZZZZ8\r" + b"T107D552A9" + b"00" * 9 + b"\r" + b"t" + b"7" * 300 + b"\r" +
                  bytes(range(256)) + b"\r")
        raw.flush()
        beats_after = heartbeat_frames(bus, node_id, 2, args.timeout)
        check_heartbeats(beats_after)
        q.send("board")
        text, m = q.expect(r"CAN link: .*, (\d+) bad lines, (\d+) overlong lines", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        bad, overlong = int(m.group(1)), int(m.group(2))
        # Bad hex and DLC 9 are bad lines; the 300-character line is overlong; the noise adds more.
        assert bad >= 2 and overlong >= 1, "garbage not counted: %d bad, %d overlong" % (bad, overlong)

        new_id = 42 if node_id != 42 else 43
        for command in ("param set CAN_NODE_ID %d" % new_id, "param save"):
            q.send(command)
            q.expect(r"nsh> ", args.timeout)
        q.send("reboot")
        q.expect(r"dronecourse.*mps2-an386", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        assert show_int(q, "CAN_NODE_ID", args.timeout) == new_id, "the saved CAN_NODE_ID did not survive the reboot"
        # Drop what was queued before the reboot, then only the new node-ID may speak.
        while bus.recv(0) is not None:
            pass
        beats = heartbeat_frames(bus, new_id, 2, args.timeout)
        check_heartbeats(beats)
        assert beats[0][0] <= 2, "uptime %d after a reboot: the board did not restart" % beats[0][0]
        print("\nPASS: heartbeats on the bus, peer node seen by the board, CAN_NODE_ID %d -> %d applied at reboot"
              % (node_id, new_id))
        return 0
    finally:
        if bus is not None:
            bus.shutdown()
        q.close()


if __name__ == "__main__":
    sys.exit(board_test_main(__doc__, run_test))
