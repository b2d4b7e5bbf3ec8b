#!/usr/bin/env python3
"""QEMU watchdog test of the mps2-an386 image (its CMSDK APB watchdog, which QEMU models):
boots it, changes a parameter and saves it, then types `hang`, which never returns from the
console task. The board must reset by itself (the watchdog's 2 s), say so at boot, come back
disarmed with the saved parameter (kept in RAM over the warm reset), and answer again. Before
the hang, the console is used for longer than the timeout, so feeding is shown to work too.

Every wait has a bound (a hang guard, not a performance assertion). Exit 0 pass, 1 fail,
77 skipped (image not built; a failure under CI=true and scripts/test.sh)."""
import os
import re
import sys
import time

from qemu_board import Qemu, board_test_main
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

BANNER = r"dronecourse firmware on mps2-an386"


def run_test(args):
    if not os.path.exists(args.elf):
        return missing("%s not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)" % args.elf)
    q = Qemu(args.qemu, args.elf, sys.stdout)
    try:
        text, _ = q.expect(BANNER, args.timeout)
        assert "reset by the watchdog" not in text, "a power-on start reported as a watchdog reset"
        q.expect(r"nsh> ", args.timeout)
        q.send("param set MIS_TKO_HEIGHT 7")
        q.expect(r"nsh> ", args.timeout)
        q.send("param save")
        q.expect(r"nsh> ", args.timeout)
        # Fed: three seconds of an idle, working board (past the 2 s timeout) and no reset.
        end = time.monotonic() + 3.0
        while time.monotonic() < end:
            q.send("help")
            text, _ = q.expect(r"nsh> ", args.timeout)
            assert "reset by the watchdog" not in text, "the watchdog reset a board that was fed"
            time.sleep(0.5)
        q.send("hang")
        q.expect(r"hanging the console task", args.timeout)
        text, _ = q.expect(BANNER, args.timeout)
        assert "reset by the watchdog" in text, "the board restarted without saying why:\n" + text
        q.expect(r"nsh> ", args.timeout)
        q.send("listener vehicle_status")
        text, _ = q.expect(r"nsh> ", args.timeout)
        assert re.search(r"armed\s+false", text), "not disarmed after the reset:\n" + text
        q.send("param show MIS_TKO_HEIGHT")
        text, _ = q.expect(r"nsh> ", args.timeout)
        assert re.search(r"MIS_TKO_HEIGHT\s+=\s+7(\.0+)?\b", text), "the saved parameter was lost:\n" + text
        print("\nPASS: fed for 3 s without a reset; `hang` -> watchdog reset, reported at boot, disarmed, "
              "saved parameter kept")
        return 0
    finally:
        q.close()


if __name__ == "__main__":
    sys.exit(board_test_main(__doc__, run_test))
