#!/usr/bin/env python3
"""The mps2-an386 image's CAN link on Ethernet (CAN_LINK 1): the board's LAN9118 on QEMU's UDP
socket network backend, one Ethernet frame a datagram. The packets are built and read here from
the format's description (drivers/ethcan/ethcan_codec.hpp: EtherType 0x88B5, version, count,
sequence, 16-byte records), not with the project's codec.

  1. After `param set CAN_LINK 1`, `param save`, `reboot`, the board's uavcan.node.Heartbeat.1.0
     arrives in its packets (identifier and payload decoded from the Cyphal/CAN specification):
     once a second of guest time, uptime counting up; the packets' sequence numbers count up by one.
  2. A heartbeat of a node played here (node 20), in a packet built here, reaches the board:
     `can` lists node 20 online with the uptime sent.
  3. Bad input is counted and dropped (`board`): a packet of another EtherType, one of another
     version, one whose count promises more records than it holds, a record with length 9, and
     a jump in the sequence numbers; the board keeps publishing heartbeats.

Waits are bounded (hang guards). Exit 0 pass, 1 fail, 77 skipped (no image; a failure under CI=true and scripts/test.sh).
"""
import os
import re
import socket
import sys
import time

from qemu_board import Qemu, board_test_main
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

HEARTBEAT_SUBJECT = 7509
ETHERTYPE = 0x88B5
BOARD_MAC = bytes([2, 0, 0, 0, 0, 1])
HOST_MAC = bytes([2, 0, 0, 0, 0, 2])


def packet(records, sequence, version=1, count=None, ethertype=ETHERTYPE):
    """An Ethernet frame to the board: header, then the given 16-byte records."""
    n = len(records) if count is None else count
    header = BOARD_MAC + HOST_MAC + ethertype.to_bytes(2, "big") + bytes([version, n]) + sequence.to_bytes(2, "little")
    return header + b"".join(records)


def record(can_id, data, length=None):
    """One frame: identifier with bit 31 (extended), length, three zero bytes, data padded to 8."""
    return ((can_id | (1 << 31)).to_bytes(4, "little") + bytes([len(data) if length is None else length, 0, 0, 0]) +
            data.ljust(8, b"\0"))


def frames_of(datagram):
    """(sequence, [(can_id, data)]) of a packet from the board, or None when it is not ours."""
    if len(datagram) < 18 or int.from_bytes(datagram[12:14], "big") != ETHERTYPE or datagram[14] != 1:
        return None
    count, sequence = datagram[15], int.from_bytes(datagram[16:18], "little")
    assert len(datagram) >= 18 + 16 * count, "packet of %d bytes announces %d records" % (len(datagram), count)
    out = []
    for k in range(count):
        r = datagram[18 + 16 * k:34 + 16 * k]
        word = int.from_bytes(r[0:4], "little")
        assert word & (1 << 31), "Cyphal frames are extended: identifier word 0x%08x" % word
        assert r[4] <= 8 and r[5:8] == b"\0\0\0", "bad record from the board: %s" % r.hex()
        out.append((word & 0x1FFFFFFF, r[8:8 + r[4]]))
    return sequence, out


def heartbeats(sock, node_id, count, timeout_s):
    """count heartbeats of node_id: [(uptime, tail)]; checks that sequence numbers count up by one."""
    seen, last_seq = [], None
    deadline = time.monotonic() + timeout_s
    while len(seen) < count:
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError("only %d of %d heartbeats from node %d within %.0f s" % (len(seen), count, node_id, timeout_s))
        sock.settimeout(min(left, 0.5))
        try:
            datagram = sock.recv(2048)
        except socket.timeout:
            continue
        parsed = frames_of(datagram)
        if parsed is None:
            continue
        sequence, frames = parsed
        if last_seq is not None:
            assert sequence == (last_seq + 1) % 65536, "sequence %d after %d" % (sequence, last_seq)
        last_seq = sequence
        for can_id, data in frames:
            is_message = not (can_id >> 25) & 1
            if is_message and (can_id >> 8) & 0x1FFF == HEARTBEAT_SUBJECT and can_id & 0x7F == node_id:
                assert len(data) == 8 and data[7] & 0xE0 == 0xE0, "heartbeat: 7 bytes and a single-frame tail"
                seen.append((int.from_bytes(data[0:4], "little"), data[7]))
    for a, b in zip(seen, seen[1:]):
        assert b[0] == a[0] + 1, "uptime must count whole seconds: %d then %d" % (a[0], b[0])
    return seen


def run_test(args):
    if not os.path.exists(args.elf):
        return missing("%s not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)" % args.elf)
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    qemu_port = probe.getsockname()[1]
    probe.close()
    nic = "socket,model=lan9118,udp=127.0.0.1:%d,localaddr=127.0.0.1:%d" % (sock.getsockname()[1], qemu_port)
    q = Qemu(args.qemu, args.elf, sys.stdout, extra=["-nic", nic])
    try:
        q.expect(r"dronecourse.*mps2-an386", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        for command in ("param set CAN_LINK 1", "param save"):
            q.send(command)
            q.expect(r"nsh> ", args.timeout)
        q.send("reboot")
        q.expect(r"dronecourse.*mps2-an386", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        beats = heartbeats(sock, 1, 3, args.timeout)
        print("\nheartbeats from node 1 on Ethernet: uptimes %s" % [b[0] for b in beats])

        to_board = ("127.0.0.1", qemu_port)
        peer = 20
        peer_id = (4 << 26) | (3 << 21) | (HEARTBEAT_SUBJECT << 8) | peer
        beat = (4242).to_bytes(4, "little") + bytes([0, 0, 0, 0xE0 | 5])
        sock.sendto(packet([record(peer_id, beat)], 0), to_board)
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

        good = record(peer_id, (4243).to_bytes(4, "little") + bytes([0, 0, 0, 0xE0 | 6]))
        sock.sendto(packet([good], 1, ethertype=0x0800), to_board)  # another protocol
        sock.sendto(packet([good], 1, version=2), to_board)  # another version
        sock.sendto(packet([good], 1, count=3), to_board)  # 3 records announced, 1 there
        # Sequence 10 after 0: 9 packets lost; its first record has length 9, its second is good.
        sock.sendto(packet([record(peer_id, bytes(8), length=9), good], 10), to_board)
        heartbeats(sock, 1, 2, args.timeout)
        q.send("board")
        text, m = q.expect(r"CAN link: Ethernet \(LAN9118\), (\d+) packets in, (\d+) out \(at most (\d+) of (\d+) frames\), "
                           r"(\d+) bad, (\d+) of another protocol, (\d+) lost, (\d+) bad frames", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        received, bad, other, lost, bad_frames = (int(m.group(i)) for i in (1, 5, 6, 7, 8))
        assert received == 5, "5 packets sent to the board, it counted %d" % received
        assert (bad, other, lost, bad_frames) == (2, 1, 9, 1), \
            "expected 2 bad, 1 of another protocol, 9 lost, 1 bad frame; the board counted %s" % (
                (bad, other, lost, bad_frames),)
        print("\nPASS: heartbeats in the board's packets, a peer's packet heard, bad packets counted and dropped")
        return 0
    finally:
        q.close()
        sock.close()


if __name__ == "__main__":
    sys.exit(board_test_main(__doc__, run_test))
