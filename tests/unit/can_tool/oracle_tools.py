#!/usr/bin/env python3
"""Real tools as oracles for the CAN captures: tshark, can-utils log2asc, python-can.

usage: oracle_tools.py {tshark|log2asc|python_can|tool|tool_errors} PCAP LOG LISTING [TOOL]
Exit 0 pass, 1 fail, 77 skip (tool missing; a failure under CI=true or scripts/test.sh).
"""
import re
import shutil
import subprocess
import sys
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../.."))
from skip_policy import missing  # noqa: E402


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def skip(msg):
    sys.exit(missing(msg))


def listing(path):
    frames = []
    with open(path) as f:
        for line in f:
            t, ident, ext, length, data = (line.split() + [""])[:5]
            frames.append((t, int(ident, 16), ext == "1", int(length), bytes.fromhex(data)))
    return frames


def crc16_ccitt_false(data):
    """A second, independent implementation of the transfer CRC."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def check_tshark(pcap, log, ref, *_):
    if not shutil.which("tshark"):
        skip("tshark not installed")
    fields = ["frame.number", "uavcan_can.subject_id", "uavcan_can.src_addr", "uavcan_dsdl.Heartbeat.uptime",
              "uavcan_can.start_of_transfer", "uavcan_can.end_of_transfer", "uavcan_can.toggle",
              "uavcan_can.transfer_id", "uavcan_can.payload"]
    cmd = ["tshark", "-r", pcap, "-d", "can.subdissector=uavcan_can", "-T", "fields"]
    for f in fields:
        cmd += ["-e", f]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    rows = [dict(zip(fields, l.split("\t"))) for l in out.splitlines()]
    if len(rows) != len(listing(ref)):
        fail(f"tshark read {len(rows)} frames, the capture has {len(listing(ref))}")
    uptimes = {}
    for r in rows:
        if r["uavcan_can.subject_id"] == "7509":
            uptimes.setdefault(int(r["uavcan_can.src_addr"]), []).append(int(r["uavcan_dsdl.Heartbeat.uptime"]))
    # Every node publishes its heartbeat at 1 Hz from t = 0: uptimes 0, 1, 2, 3 over 3.5 s.
    if sorted(uptimes) != [1, 20, 21]:
        fail(f"heartbeat node-IDs {sorted(uptimes)}, expected [1, 20, 21]")
    for node, ups in uptimes.items():
        if ups != [0, 1, 2, 3]:
            fail(f"node {node} heartbeat uptimes {ups}, expected [0, 1, 2, 3]")
    # The sonar's 11-byte range transfers as tshark splits them: start/toggle 1, then end/toggle 0,
    # one transfer-ID incremented per transfer, and 11 + 2 bytes whose CRC residue is 0.
    sonar = [r for r in rows if r["uavcan_can.subject_id"] == "1100"]
    if len(sonar) % 2:
        fail("odd number of range frames")
    for k in range(0, len(sonar), 2):
        a, b = sonar[k], sonar[k + 1]
        flags = [(r["uavcan_can.start_of_transfer"], r["uavcan_can.end_of_transfer"], r["uavcan_can.toggle"]) for r in (a, b)]
        if flags != [("1", "0", "1"), ("0", "1", "0")]:
            fail(f"range transfer {k // 2}: start/end/toggle {flags}")
        tid = int(a["uavcan_can.transfer_id"])
        if tid != int(b["uavcan_can.transfer_id"]) or tid != (k // 2) % 32:
            fail(f"range transfer {k // 2}: transfer-IDs {a['uavcan_can.transfer_id']}, {b['uavcan_can.transfer_id']}")
        body = bytes.fromhex(a["uavcan_can.payload"] + b["uavcan_can.payload"])
        if len(body) != 13 or crc16_ccitt_false(body) != 0:
            fail(f"range transfer {k // 2}: {body.hex()} fails the CRC")
    if not 69 <= len(sonar) // 2 <= 71:
        fail(f"{len(sonar) // 2} range transfers, expected about 70")
    print(f"tshark: {len(rows)} frames, heartbeats {uptimes}, {len(sonar) // 2} range transfers with good CRC")


def check_log2asc(pcap, log, ref, *_):
    if not shutil.which("log2asc"):
        skip("log2asc (can-utils) not installed")
    out = subprocess.run(["log2asc", "-I", log, "vcan0"], capture_output=True, text=True, check=True).stdout
    # ASC data lines: "   0.000160 1  107D5501x       Rx   d 8 00 00 ..."
    pat = re.compile(r"^\s*(\d+\.\d+)\s+1\s+([0-9A-Fa-f]+)(x?)\s+Rx\s+d\s+(\d)\s*((?:[0-9A-Fa-f]{2}\s*)*)$")
    got = []
    for line in out.splitlines():
        m = pat.match(line)
        if m:
            got.append((int(m.group(2), 16), m.group(3) == "x", int(m.group(4)), bytes.fromhex(m.group(5))))
    want = [(i, e, n, d) for _, i, e, n, d in listing(ref)]
    if got != want:
        for k, (a, b) in enumerate(zip(got, want)):
            if a != b:
                fail(f"log2asc frame {k}: {a} != {b}")
        fail(f"log2asc gave {len(got)} frames, expected {len(want)}")
    print(f"log2asc: {len(got)} frames identical to the reference")


def check_python_can(pcap, log, ref, *_):
    try:
        import can
    except ImportError:
        skip("python-can not importable by " + sys.executable)
    want = listing(ref)
    got = list(can.LogReader(log))
    if len(got) != len(want):
        fail(f"python-can read {len(got)} frames, expected {len(want)}")
    for k, (m, (t, ident, ext, length, data)) in enumerate(zip(got, want)):
        if (m.arbitration_id, m.is_extended_id, m.dlc, bytes(m.data)) != (ident, ext, length, data):
            fail(f"frame {k}: python-can {m} != reference {t} {ident:X} {data.hex()}")
        if abs(m.timestamp - float(t)) > 1e-6:
            fail(f"frame {k}: time {m.timestamp} != {t}")
        if m.channel != "vcan0":
            fail(f"frame {k}: channel {m.channel}")
    print(f"python-can: {len(got)} frames identical to the reference")


def check_tool(pcap, log, ref, tool):
    a = subprocess.run([tool, pcap], capture_output=True, text=True)
    b = subprocess.run([tool, log], capture_output=True, text=True)
    if a.returncode != 0 or b.returncode != 0:
        fail(f"dronecourse-can failed: {a.stderr} {b.stderr}")
    if a.stdout != b.stdout:
        fail("pcap and candump decodings differ")
    lines = a.stdout.splitlines()
    hb = [l for l in lines if "uavcan.node.Heartbeat.1.0" in l]
    for node in (1, 20, 21):
        mine = [l for l in hb if re.search(rf"node +{node} ", l)]
        if len(mine) != 4 or "uptime=3 s health=NOMINAL mode=OPERATIONAL" not in mine[-1]:
            fail(f"node {node} heartbeats: {mine}")
    ranges = [l for l in lines if "uavcan.si.sample.length.Scalar.1.0" in l]
    # The range published at t carries meter = 1 + t[s] and timestamp = t (mission time).
    for l in ranges:
        m = re.search(r"timestamp=(\d+) us meter=([0-9.]+) m", l)
        if not m or abs(float(m.group(2)) - (1.0 + int(m.group(1)) * 1e-6)) > 1e-3:
            fail(f"bad range line: {l}")
    if not 69 <= len(ranges) <= 71:
        fail(f"{len(ranges)} range transfers")
    raw = [l for l in lines if "subject 4000" in l]
    if len(raw) != 8 or not raw[0].endswith("raw: DE AD 00"):
        fail(f"unknown subject lines: {raw[:2]}")
    cmd = [l for l in lines if "dronecourse.gimbal.AngularCommand.1.0" in l]
    if not cmd or "pitch=-0.5000 rad yaw=0.2500 rad" not in cmd[0]:
        fail(f"gimbal command lines: {cmd[:2]}")
    s = subprocess.run([tool, "--stats", pcap], capture_output=True, text=True).stdout
    m = re.search(r"uavcan.si.sample.length.Scalar.1.0\s+1100\s+(\d+)\s+([0-9.]+) Hz\s+20", s)
    if not m or abs(float(m.group(2)) - 20.0) > 0.5:
        fail(f"--stats sonar rate: {s}")
    m = re.search(r"bus load ([0-9.]+) %", s)
    if not m or not 1.0 < float(m.group(1)) < 15.0:
        fail(f"--stats bus load: {s}")
    if "errors: none" not in s:
        fail(f"--stats errors on a clean capture: {s}")
    print(s)


def check_tool_errors(pcap, log, ref, tool):
    import os
    import tempfile
    data = open(pcap, "rb").read()
    with tempfile.TemporaryDirectory() as d:
        cut = os.path.join(d, "cut.pcap")
        # 24-byte header + 10 whole 32-byte records + half of the 11th.
        open(cut, "wb").write(data[:24 + 10 * 32 + 20])
        r = subprocess.run([tool, cut], capture_output=True, text=True)
        if r.returncode != 1 or "truncated pcap record at offset 344 (10 frames read before it)" not in r.stderr:
            fail(f"truncated pcap: rc {r.returncode} stderr {r.stderr!r}")
        if not r.stdout.strip():
            fail("the frames before the truncation were not shown")
        bad = os.path.join(d, "bad.log")
        lines = open(log).read().splitlines(True)
        lines[5] = "(1767225600.000800) vcan0 107D55#XYZ\n"
        open(bad, "w").write("".join(lines))
        offset = sum(len(l) for l in lines[:5])
        r = subprocess.run([tool, bad], capture_output=True, text=True)
        if r.returncode != 1 or f"at offset {offset} (5 frames read before it)" not in r.stderr:
            fail(f"corrupt candump: rc {r.returncode} stderr {r.stderr!r}")
        r = subprocess.run([tool, os.path.join(d, "missing.pcap")], capture_output=True, text=True)
        if r.returncode != 1 or "cannot open" not in r.stderr:
            fail(f"missing file: {r.stderr!r}")
    print("errors reported with offsets")


if __name__ == "__main__":
    what = sys.argv[1]
    args = sys.argv[2:]
    {"tshark": check_tshark, "log2asc": check_log2asc, "python_can": check_python_can,
     "tool": check_tool, "tool_errors": check_tool_errors}[what](*args)
