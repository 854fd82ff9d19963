#!/usr/bin/env python3
"""Drives a robot to random in-limit targets with `robosandbox sim` and counts how many settle.

usage: drive_targets.py URDF [SEED] [SIM OPTIONS...]   (run from the repository's root, after building)
Each target lies within the middle 96% of every joint's limits (continuous joints: -3.1 to 3.1 rad); a target
passes when `sim --json` says so (every link within 1e-6 m and rad of FK at the target). Prints the count and the
joint report of the first failures.
"""
import json
import random
import subprocess
import sys

CLI = "./build/tools/robosandbox"


def joint_ranges(robot):
    text = subprocess.run([CLI, "check", robot], capture_output=True, text=True, check=True).stdout
    ranges = []
    for line in text.splitlines():
        line = line.strip()
        if not (line.startswith("q") and ": " in line):
            continue
        if "[" in line:
            lo, hi = line[line.index("[") + 1 : line.index("]")].split(",")
            ranges.append((float(lo), float(hi)))
        else:
            ranges.append((-3.1, 3.1))
    return ranges


def main():
    robot = sys.argv[1]
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    extra = sys.argv[3:]
    rng = random.Random(seed)
    ranges = joint_ranges(robot)
    passed, failures, steps = 0, [], 0
    for _ in range(20):
        q = [rng.uniform(lo + 0.02 * (hi - lo), hi - 0.02 * (hi - lo)) for lo, hi in ranges]
        out = subprocess.run([CLI, "sim", "--robot", robot, "--qpos", ",".join("%.6f" % v for v in q), "--json"] + extra,
                             capture_output=True, text=True).stdout
        result = json.loads(out)
        steps = result["steps"]
        if result["passed"]:
            passed += 1
        else:
            failures.append([r for r in result["joint_report"] if not r["settled"]])
    print("%s: %d of 20 settle (last run %d steps)" % (robot, passed, steps))
    for f in failures[:3]:
        print("  ", json.dumps(f))


if __name__ == "__main__":
    main()
