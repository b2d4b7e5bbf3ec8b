"""QEMU mps2-an386 board under test: UART0 (the console) on pipes, and optionally UART1 (the
SLCAN CAN link) as a TCP server on localhost. Used by the tests in this folder."""
import os
import re
import select
import socket
import subprocess
import time


def free_tcp_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def board_test_main(doc, run_test):
    """The command line every QEMU board test takes (--qemu, --timeout, the image), then its run."""
    import argparse
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("--qemu", default="qemu-system-arm")
    p.add_argument("--timeout", type=float, default=20.0, help="bound on each wait, seconds")
    p.add_argument("elf")
    # A failed check or a wait that ran out ends the test as a failure, saying which.
    try:
        return run_test(p.parse_args())
    except (AssertionError, TimeoutError) as e:
        print("\nFAIL: %s" % e)
        return 1


class Qemu:
    def __init__(self, qemu, elf, log, can_port=None, extra=(), cwd=None):
        """can_port: when given, UART1 listens on 127.0.0.1:can_port (TCP, SLCAN lines); extra:
        more QEMU options; cwd: QEMU's directory (where semihosting opens files)."""
        self.log = log
        cmd = [qemu, "-M", "mps2-an386", "-display", "none", "-monitor", "none", "-serial", "stdio"]
        if can_port is not None:
            cmd += ["-serial", "tcp:127.0.0.1:%d,server=on,wait=off,nodelay=on" % can_port]
        self.proc = subprocess.Popen(cmd + list(extra) + ["-kernel", os.path.abspath(elf)], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, bufsize=0, cwd=cwd)
        self.buffer = ""

    def send(self, line):
        self.log.write(">>> %s\n" % line)
        # Typed one character at a time, as a terminal would, with CR as the line end.
        self.proc.stdin.write((line + "\r").encode())
        self.proc.stdin.flush()

    def expect(self, pattern, timeout_s):
        """Reads until pattern (regex) matches the output since the last expect; returns the
        text up to and including the match."""
        rx = re.compile(pattern, re.M)
        deadline = time.monotonic() + timeout_s
        while True:
            m = rx.search(self.buffer)
            if m:
                text = self.buffer[:m.end()]
                self.buffer = self.buffer[m.end():]
                return text, m
            left = deadline - time.monotonic()
            if left <= 0 or self.proc.poll() is not None:
                raise TimeoutError("no %r within %.0f s; got:\n%s" % (pattern, timeout_s, self.buffer))
            ready, _, _ = select.select([self.proc.stdout], [], [], min(left, 0.5))
            if ready:
                chunk = os.read(self.proc.stdout.fileno(), 4096).decode(errors="replace")
                if not chunk:
                    continue
                self.log.write(chunk)
                self.log.flush()
                self.buffer += chunk.replace("\r\n", "\n")

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(timeout=10)


