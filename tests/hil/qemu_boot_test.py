#!/usr/bin/env python3
"""QEMU boot test of the mps2-an386 image: boots it under qemu-system-arm with UART0 on the
process's stdin/stdout, waits for the banner and the prompt, then talks to the console:

  param show              -> a listing whose rows parse as "NAME = VALUE [MIN .. MAX] ..." and
                             whose summary line counts exactly those rows
  param set NAME MAX+1    -> refused, naming the allowed range
  param set NAME OTHER    -> accepted; param show NAME then shows OTHER, marked changed
  param save, param reset, param load -> the default comes back, then the saved value
  board                   -> stack high-water mark above 0 and below 75 % of the stack
  no_such_command         -> a one-line error

Every wait has a bound (a hang guard, not a performance assertion); QEMU is killed at the end
whatever happens. Exit 0 pass, 1 fail, 77 skipped (image not built; a failure under CI=true and scripts/test.sh).
"""
import os
import re
import sys

from qemu_board import Qemu, board_test_main
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

PARAM_ROW = re.compile(r"^(\*)?\s*([A-Z0-9_]+)\s+=\s+(\S+)\s+\[(\S+) \.\. (\S+)\]")
SUMMARY = re.compile(r"(\d+) of (\d+) parameters")


def pick_other_value(value, lo, hi):
    """A legal value different from the current one, in the parameter's own notation."""
    is_int = all(re.fullmatch(r"-?\d+", v) for v in (value, lo, hi))
    num = float(value)
    target = float(hi) if num != float(hi) else float(lo)
    return str(int(target)) if is_int else repr(target), target


def above_max(hi):
    return str(int(hi) + 1) if re.fullmatch(r"-?\d+", hi) else repr(float(hi) * 2 + 1)


def show_value(q, name, timeout):
    """(value, mark) of one parameter as param show prints it."""
    q.send("param show %s" % name)
    text, _ = q.expect(SUMMARY.pattern, timeout)
    q.expect(r"nsh> ", timeout)
    row = next((PARAM_ROW.match(l) for l in text.splitlines() if PARAM_ROW.match(l)), None)
    assert row is not None and row.group(2) == name, "param show %s printed no row for it:\n%s" % (name, text)
    return float(row.group(3)), row.group(1)


def run_test(args):
    if not os.path.exists(args.elf):
        return missing("%s not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)" % args.elf)
    log = sys.stdout
    q = Qemu(args.qemu, args.elf, log)
    try:
        q.expect(r"dronecourse.*mps2-an386", args.timeout)
        q.expect(r"nsh> ", args.timeout)

        q.send("param show")
        text, m = q.expect(SUMMARY.pattern, args.timeout)
        rows = [PARAM_ROW.match(l) for l in text.splitlines()]
        rows = [r for r in rows if r]
        shown, total = int(m.group(1)), int(m.group(2))
        assert total > 0, "the board has no parameters"
        assert shown == total, "param show without a pattern listed %d of %d" % (shown, total)
        assert len(rows) == shown, "summary says %d parameters but %d rows parse" % (shown, len(rows))
        q.expect(r"nsh> ", args.timeout)

        _, name, value, lo, hi = rows[0].groups()
        q.send("param set %s %s" % (name, above_max(hi)))
        refusal, _ = q.expect(r"nsh> ", args.timeout)
        assert lo in refusal and hi in refusal, "refusal does not name the range [%s .. %s]:\n%s" % (lo, hi, refusal)

        other_text, other = pick_other_value(value, lo, hi)
        q.send("param set %s %s" % (name, other_text))
        q.expect(r"nsh> ", args.timeout)
        q.send("param show %s" % name)
        text, m = q.expect(SUMMARY.pattern, args.timeout)
        row = next((PARAM_ROW.match(l) for l in text.splitlines() if PARAM_ROW.match(l)), None)
        assert row is not None, "param show %s printed no row:\n%s" % (name, text)
        assert row.group(2) == name and float(row.group(3)) == other, \
            "after param set %s %s, param show says %s = %s" % (name, other_text, row.group(2), row.group(3))
        assert row.group(1) == "*", "a changed value is not marked with '*'"
        q.expect(r"nsh> ", args.timeout)

        # Round trip through the board's hal::ParamStore: save, reset to defaults, load.
        for command in ("param save", "param reset"):
            q.send(command)
            q.expect(r"nsh> ", args.timeout)
        assert show_value(q, name, args.timeout)[0] == float(value), "param reset did not restore the default"
        q.send("param load")
        q.expect(r"nsh> ", args.timeout)
        assert show_value(q, name, args.timeout) == (other, "*"), "param load did not bring back the saved value"

        # Stack budget: after the listings above (the deepest console paths), the painted stack
        # must show real use and keep a quarter of it untouched.
        q.send("board")
        text, m = q.expect(r"main stack: high water (\d+) of (\d+) bytes", args.timeout)
        q.expect(r"nsh> ", args.timeout)
        high, size = int(m.group(1)), int(m.group(2))
        assert 0 < high < size * 3 // 4, "stack high water %d of %d bytes is outside (0, 75 %%)" % (high, size)
        stack_note = "stack high water %d of %d bytes" % (high, size)

        q.send("no_such_command")
        text, _ = q.expect(r"nsh> ", args.timeout)
        assert "unknown command" in text, "no error for an unknown command:\n" + text
        print("\nPASS: booted, %d parameters listed, %s range enforced, set took effect, save/reset/load round trip, "
              "errors reported, %s" % (total, name, stack_note))
        return 0
    finally:
        q.close()


if __name__ == "__main__":
    sys.exit(board_test_main(__doc__, run_test))
