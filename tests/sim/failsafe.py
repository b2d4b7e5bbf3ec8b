"""A failsafe flown in the SITL, judged from the JSON: the condition the case provokes is the
one that triggered, with the action its rule names, the referee's outcome is "safe" (on the
ground, disarmed, at rest, inside the geofence), and the vehicle ends where that action puts it
(for a return: within 2 m of home, the take-off point at the origin), read from the true state
in the CSV log's last row.

    failsafe.py CASE SITL [ARGS...]
CASE: geofence (a fence smaller than the waypoints), sonar (the sonar node silent, bus-off for
a minute, during the sonar landing), fix_lost (no position fix from 15 s, in the waypoints),
gimbal (the gimbal offline from 100 s, while following the truck in the full mission),
battery_low and battery_critical (the full mission on a part-charged pack), sonar_stuck (one
reading repeated for a minute in the sonar landing), mission_gave_up (the same, for good, with
the stuck-sonar check off: the search gives up)."""
import csv
import os
import subprocess
import sys
import tempfile

CASES = {
    # The first waypoint is outside a 30 m fence: return, then land at home.
    "geofence": (["--mission", "waypoints", "--set", "FS_FENCE_R=30"], "geofence", "return"),
    # The sonar node goes bus-off at 20 s, for 60 s: the landing cannot go on; back home.
    "sonar": (["--mission", "sonar_landing", "--set", "SIM_CAN_BOFF_EP=1", "--set", "SIM_CAN_BOFF_S=20",
               "--set", "SIM_CAN_BOFF_MS=60000"], "sonar", "return"),
    # The fix is gone for good: no position to fly home on; down, level, where it is.
    "fix_lost": (["--mission", "waypoints", "--set", "SIM_POS_LOST_S=15", "--set", "SIM_POS_LOST_D=10000"],
                 "navigation", "descend"),
    # The gimbal stops answering: the truck cannot be kept in view; back home.
    "gimbal": (["--mission", "full", "--set", "SIM_GMB_OFF_S=100", "--set", "SIM_GMB_OFF_D=10000"], "gimbal", "return"),
    # A pack 32 % charged (30 % of its energy): below 25 % in the waypoints; back home.
    "battery_low": (["--mission", "full", "--set", "SIM_BAT_SOC0=0.32"], "battery_low", "return"),
    # Nearly flat (12 % charged, 10.5 % of its energy): critical within seconds; down where it is.
    "battery_critical": (["--mission", "full", "--set", "SIM_BAT_SOC0=0.12"], "battery_critical", "land"),
    # The sonar keeps sending its reading of 20 s for a minute: no platform can show up in it,
    # and the landing would give up on the search and hold; caught as a lost sonar, back home.
    "sonar_stuck": (["--mission", "sonar_landing", "--set", "SIM_SON_STUCK_S=20", "--set", "SIM_SON_STUCK_D=60"],
                    "sonar", "return"),
    # The same for good with that check off: the search sees no platform, flies its pattern
    # twice and gives up; the vehicle must not hold in the air after it; back home.
    "mission_gave_up": (["--mission", "sonar_landing", "--set", "FS_SON_STUCK=0", "--set", "SIM_SON_STUCK_S=20",
                         "--set", "SIM_SON_STUCK_D=100000"], "mission", "return"),
}


def main():
    case, sitl, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
    args, condition, action = CASES[case]
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "run.csv")
        p = subprocess.run([sitl, "--json", "--seed", "1", "--log", log] + args + extra, capture_output=True, text=True)
        with open(log) as f:
            last = list(csv.DictReader(f))[-1]
    sys.path.insert(0, __file__.rsplit("/", 1)[0])
    import run_json
    r = run_json.runs(iter_text(p.stdout))[0]
    events = r["failsafes"]
    assert events, "no failsafe triggered: %s" % r["failure_reason"]
    # A lost CAN node only warns (the gimbal's own node goes silent with it): the first action taken.
    # A critical battery is a low one too, whose return triggers first; the critical's land
    # overrides it (the worst action wins), so that is the one to find.
    taken = [e for e in events if e["action"] not in ("warn", "cleared")]
    first = next((e for e in taken if e["condition"] == condition), taken[0]) if case == "battery_critical" else taken[0]
    assert (first["condition"], first["action"]) == (condition, action), \
        "first failsafe %s -> %s, expected %s -> %s" % (first["condition"], first["action"], condition, action)
    assert r["outcome"] == "safe", "outcome %s: %s" % (r["outcome"], r["outcome_reason"])
    assert not r["success"], "the mission succeeded with its failsafe triggered"
    x, y, z = float(last["x"]), float(last["y"]), float(last["z"])
    assert last["armed"] == "0", "still armed at the end"
    assert z > -0.2, "not on the ground at the end: z = %.2f m" % z
    if action == "return":
        assert (x * x + y * y) ** 0.5 < 2.0, "landed at (%.1f, %.1f), not at home" % (x, y)
    print("%s: %s -> %s at %.1f s, landed at (%.1f, %.1f)" % (case, condition, action, first["t_s"], x, y))


class iter_text:
    """run_json.runs reads a stream; this is the text as one."""
    def __init__(self, text):
        self.text = text

    def read(self):
        return self.text


if __name__ == "__main__":
    main()
