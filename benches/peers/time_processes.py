#!/usr/bin/env python3
"""Whole-process wall times of several commands, run in turn (interleaved), N rounds.

  python time_processes.py N 'cmd one' 'cmd two' ...

Each command is split on spaces (no shell). Prints the best and the median of the N runs of
each; its output goes to /dev/null. Used by BENCHMARKS.md (issue 17) to time `exactdq run`
against a Python route's `--once` process in the same rounds.
"""
import statistics
import subprocess
import sys
import time


def main() -> None:
    rounds = int(sys.argv[1])
    commands = [c.split() for c in sys.argv[2:]]
    times: list[list[float]] = [[] for _ in commands]
    for _ in range(rounds):
        for i, cmd in enumerate(commands):
            start = time.perf_counter()
            subprocess.run(cmd, stdout=subprocess.DEVNULL, check=True)
            times[i].append(time.perf_counter() - start)
    for cmd, ts in zip(commands, times):
        print(f"best {min(ts) * 1e3:8.2f} ms  median {statistics.median(ts) * 1e3:8.2f} ms  {' '.join(cmd)}")


if __name__ == "__main__":
    main()
