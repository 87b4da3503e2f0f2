"""How long ``truckloc`` takes to answer ``--help`` and ``--version`` (target: about the 0.06 s
of ``truckloc locate --help``), each the median of several fresh processes.

    .venv/bin/python bench/startup.py [--runs 7]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

CASES = (
    ["--help"],
    ["--version"],
    ["locate", "--help"],
    ["history", "--help"],
    ["scan", "--help"],
)


def time_once(args: list[str], env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", *args],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        check=False,
    )
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    opts = ap.parse_args()
    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, PYTHONPATH=str(root))
    bare = statistics.median(
        time_once_python(env) for _ in range(opts.runs)
    )  # the interpreter alone, for scale
    print(f"python -c pass                {bare:6.3f} s")
    for case in CASES:
        t = statistics.median(time_once(case, env) for _ in range(opts.runs))
        print(f"truckloc {' '.join(case):20s} {t:6.3f} s")


def time_once_python(env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], env=env, check=False)
    return time.perf_counter() - t0


if __name__ == "__main__":
    main()
