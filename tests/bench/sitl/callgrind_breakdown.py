#!/usr/bin/env python3
"""Where a SITL run's instructions go: reads a callgrind output file (callgrind_annotate
--inclusive=yes) and prints the inclusive instructions of the simulator's parts and of each
firmware task, as a Markdown table with shares of the whole run. The parts do not overlap; what
none of them holds is the rest (the run loop, the bus exchange, start-up).

usage: callgrind_breakdown.py CALLGRIND_OUT"""
import re
import subprocess
import sys

# (part, function names whose inclusive cost is the part's); names as callgrind_annotate prints
# them, without the file and the arguments. The simulator's are SIM_PROFILED (sim_host/world/
# profiled.hpp): out of line even in the link-time-optimised SITL, so they are found there too.
PARTS = [
    ("physics: ODE step and collisions", ["sim::World::step"]),
    # (Its state is worked out when first asked for, by settle(), whoever asks; place_body() asks
    # after the simulation has, so the two do not overlap.)
    ("truck kinematics", ["sim::Truck::settle", "sim::Truck::place_body", "sim::Truck::withdraw_body"]),
    ("sonar rays", ["sim::SonarModel::step"]),
    ("other sensor models (IMU, fix, magnetometer, camera, battery, gimbal)",
     ["sim::ImuModel::step", "sim::PositionFixModel::step", "sim::MagnetometerModel::step", "sim::CameraModel::step",
      "sim::BatteryModel::step", "sim::GimbalModel::step"]),
    # (Quadrotor::state is read by the sensors, the referee and the run loop alike: in the rest.)
    ("vehicle model (rotor forces, drag, after-step)", ["sim::Quadrotor::apply_forces", "sim::Quadrotor::after_step"]),
    ("simulated CAN peripherals and virtual bus", ["simcan::SimGimbalNode::service", "simcan::SimSonarNode::service",
                                                   "simcan::SimNavNode::service", "simcan::SimEscNode::service",
                                                   "simcan::SimCameraNode::service", "simcan::SimBatteryNode::service",
                                                   "simcan::VirtualBus::advance_to"]),
    # (Referee::observe calls EstimationScore::observe: its inclusive cost holds the score's.)
    ("referee and estimation score (judging from truth)", ["sitl::Referee::observe"]),
]
TASK = re.compile(r"core::call_member<([\w:]+), &[\w:]+::(\w+)>")
LINE = re.compile(r"^\s*([\d,]+)\s+\([\s\d.]+%\)\s+(.*)$")


def function_name(text):
    text = re.sub(r"\s+\[[^\]]*\]$", "", text)  # the object file
    text = text.split(":", 1)[1] if re.match(r"^[^:]*\.(cpp|hpp|h|c|cc)\:", text) or text.startswith("???:") else text
    return text


def main():
    out = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", "--show=Ir", "--sort=Ir", sys.argv[1]],
                         capture_output=True, text=True, check=True).stdout
    cost = {}
    total = 0
    for line in out.splitlines():
        m = LINE.match(line)
        if not m:
            continue
        n = int(m.group(1).replace(",", ""))
        name = function_name(m.group(2))
        if name.strip() == "PROGRAM TOTALS":
            total = n
            continue
        key = name.split("(")[0] if "call_member" not in name else name
        cost[key] = max(cost.get(key, 0), n)
    rows = []
    for part, names in PARTS:
        rows.append((part, sum(cost.get(n, 0) for n in names)))
    tasks = {}
    for key, n in cost.items():
        m = TASK.search(key)
        if m:
            task = "firmware task %s::%s" % (m.group(1).split("::")[-1], m.group(2))
            tasks[task] = max(tasks.get(task, 0), n)
    rows += sorted(tasks.items(), key=lambda kv: -kv[1])
    rest = total - sum(n for _, n in rows)
    print("| part | instructions | share |")
    print("|---|---|---|")
    for part, n in rows + [("rest (run loop, bus exchange, start-up)", rest)]:
        if n > 0 or part.startswith("rest"):
            print("| %s | %.3g | %.1f %% |" % (part, n, 100.0 * n / total))
    print("| whole run | %.3g | 100 %% |" % total)


if __name__ == "__main__":
    main()
