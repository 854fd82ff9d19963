#!/usr/bin/env python3
"""Peak memory of `robosandbox run DIR` against the number of scenes in the batch.

usage: batch_memory.py [COUNT...] [--jobs N] [--keep DIR] [--cli PATH] [--files]
(run from the repository's root, after building)
For each COUNT (default: 1000 10000 100000) writes COUNT one-case toy-arm scenes (one kinematic step, nothing
drawn) into one folder, runs `robosandbox run FOLDER --out OUT -j N` on them (N: 2 by default) and prints the
run's peak resident set size (the child's own ru_maxrss, from wait4), its wall time and the peak's ratio to that
of the smallest COUNT. Outputs are written to a temporary folder (or --keep DIR) and removed after each COUNT.
The run's own printout goes to a file there; only the last line (the verdict) is shown. --cli measures another
build's executable; --files gives it the scene files one by one instead of the folder (as a build without
`run DIR` needs; up to the system's argument limit, some 40,000 of these names).
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

CLI = "./build/tools/robosandbox"

SCENE = "robot:\n  urdf: toy_arm\ncases:\n  - {name: c, set: [%.6f, 0, 0], steps: 1}\n"


def write_scenes(folder, count):
    os.makedirs(folder)
    for i in range(count):
        with open(os.path.join(folder, "s%06d.yaml" % i), "w") as f:
            f.write(SCENE % ((i % 1000) * 0.001))


def measure(cli, count, jobs, root, files):
    scenes = os.path.join(root, "scenes_%d" % count)
    out = os.path.join(root, "out_%d" % count)
    write_scenes(scenes, count)
    log_path = os.path.join(root, "log_%d.txt" % count)
    with open(log_path, "w") as log:
        t0 = time.monotonic()
        given = sorted(os.path.join(scenes, n) for n in os.listdir(scenes)) if files else [scenes]
        child = subprocess.Popen([cli, "run", *given, "--out", out, "-j", str(jobs)], stdout=log,
                                 stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.monotonic() - t0
        child.returncode = os.waitstatus_to_exitcode(status)
    with open(log_path) as log:
        verdict = log.read().rstrip("\n").rsplit("\n", 1)[-1]
    shutil.rmtree(scenes)
    shutil.rmtree(out, ignore_errors=True)
    return usage.ru_maxrss, wall, child.returncode, verdict  # ru_maxrss: KiB on Linux


def main(argv):
    counts, jobs, keep, cli, files = [], 2, None, CLI, False
    args = iter(argv)
    for a in args:
        if a == "--jobs":
            jobs = int(next(args))
        elif a == "--keep":
            keep = next(args)
        elif a == "--cli":
            cli = next(args)
        elif a == "--files":
            files = True
        else:
            counts.append(int(a))
    counts = counts or [1000, 10000, 100000]
    root = keep or tempfile.mkdtemp(prefix="robosandbox_batch_memory_")
    os.makedirs(root, exist_ok=True)
    base = None
    print("%8s %14s %10s %7s  %s" % ("scenes", "peak RSS (MB)", "wall (s)", "ratio", "verdict"))
    try:
        for count in counts:
            rss, wall, code, verdict = measure(cli, count, jobs, root, files)
            base = base or rss
            print("%8d %14.1f %10.1f %7.3f  %s (exit %d)" % (count, rss / 1024, wall, rss / base, verdict, code),
                  flush=True)
    finally:
        if not keep:
            shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main(sys.argv[1:])
