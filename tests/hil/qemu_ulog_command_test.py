#!/usr/bin/env python3
"""The mps2-an386 image's `ulog` console command under QEMU with semihosting on: absent unless in
HIL lockstep (a semihosting call would stop a board with nothing behind it); in lockstep, its
refusals (no log to stop, a word that is not KEY=VALUE, a file the host cannot write, a second
start), then a log written into a file of QEMU's directory: the ULog magic and version, the
information given on the command line as typed values ("uint32_t sim_seed" for digits, a
"char[5] note" string), and exactly the bytes and writes `ulog stop` reports (one write a full
128-byte buffer, the rest at the stop). Exit 0 pass, 1 fail, 77 skipped (image not built)."""
import os
import re
import sys
import tempfile

from qemu_board import Qemu, board_test_main
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

BUFFER_BYTES = 128  # kUlogBufferBytes in boards/mps2-an386/main.cpp


def answer(q, line, pattern, timeout):
    q.send(line)
    text, m = q.expect(pattern, timeout)
    q.expect(r"nsh> ", timeout)
    return m


def run_test(args):
    if not os.path.exists(args.elf):
        return missing("%s not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)" % args.elf)
    with tempfile.TemporaryDirectory() as d:
        q = Qemu(args.qemu, args.elf, sys.stdout, extra=["-semihosting-config", "enable=on,target=native"], cwd=d)
        try:
            t = args.timeout
            q.expect(r"dronecourse.*mps2-an386", t)
            q.expect(r"nsh> ", t)
            answer(q, "ulog", r"error: unknown command 'ulog'", t)
            for command in ("param set HIL_LOCKSTEP 1", "param save"):
                q.send(command)
                q.expect(r"nsh> ", t)
            q.send("reboot")
            q.expect(r"HIL lockstep: one tick per time message", t)
            q.expect(r"nsh> ", t)

            answer(q, "ulog stop", r"ulog: not logging", t)
            answer(q, "ulog start a.ulg nokey", r"ulog: 'nokey' is not KEY=VALUE", t)
            answer(q, "ulog start nodir/a.ulg", r"ulog: the host cannot write 'nodir/a.ulg'", t)
            assert os.listdir(d) == [], "files left by the refused starts: %s" % os.listdir(d)
            answer(q, "ulog start a.ulg sim_seed=12 note=hello", r"ulog: logging to a.ulg", t)
            answer(q, "ulog start b.ulg", r"ulog: already logging", t)
            answer(q, "ulog", r"ulog: running: ", t)
            m = answer(q, "ulog stop", r"ulog: stopped: (\d+) data messages, (\d+) dropped, (\d+) missed, "
                                        r"(\d+) bytes in (\d+) writes", t)
            written, dropped, missed, nbytes, writes = map(int, m.groups())
            data = open(os.path.join(d, "a.ulg"), "rb").read()
            assert data[:7] == b"ULog\x01\x12\x35" and data[7] == 1, "not a ULog version 1: %r" % data[:8]
            assert len(data) == nbytes, "the file has %d bytes, the board reports %d" % (len(data), nbytes)
            assert writes == -(-nbytes // BUFFER_BYTES), "%d writes for %d bytes" % (writes, nbytes)
            assert dropped == 0 and missed == 0, "dropped %d, missed %d" % (dropped, missed)
            for key in (b"uint32_t sim_seed", b"char[5] note", b"char[10] ver_hw"):
                assert key in data, "no information %r" % key
            assert re.search(rb"uint32_t sim_seed\x0c\x00\x00\x00", data), "sim_seed is not 12 as uint32_t"
            assert re.search(rb"char\[5\] notehello", data), "note is not 'hello'"
            print("\nPASS: %d bytes (%d data messages) in %d writes, refusals as expected" % (nbytes, written, writes))
            return 0
        finally:
            q.close()


if __name__ == "__main__":
    sys.exit(board_test_main(__doc__, run_test))
