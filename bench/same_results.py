"""Whether a change left ``truckloc locate``'s results as they were: runs locate on a fixed set
of scans (the external ones and simulated ones of every load kind and a few hard cases) and
writes or compares each result JSON, bit for bit, the timings left out. Run:

    .venv/bin/python bench/same_results.py --save before/   # on the old code
    .venv/bin/python bench/same_results.py --compare before/
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXTERNAL = ROOT.parent.parent / "shared" / "data" / "external"
CACHE = Path(tempfile.gettempdir()) / "truckloc-same-results"
# name: truckloc simulate arguments (full density unless given)
SIMULATED: dict[str, list[str]] = {
    "heaps-7001": ["--truck", "table1-1", "--seed", "7001"],
    "dark-7007": ["--truck", "table1-7", "--seed", "7007"],
    "above-rim-7004": ["--truck", "table1-4", "--seed", "7004"],
    "part-7114": ["--truck", "random", "--seed", "7114"],
    "empty-7129": ["--truck", "random", "--seed", "7129", "--density", "0.5"],
    "person-7120": ["--truck", "random", "--seed", "7120", "--density", "0.5"],
    "flat-legacy": ["--truck", "table1-3", "--seed", "11", "--load", "flat", "--parking", "legacy"],
    "person-on-load": ["--truck", "random", "--seed", "21", "--hard", "person-on-load"],
    "tarp-bows": ["--truck", "random", "--seed", "22", "--hard", "tarp-bows", "--density", "0.5"],
    "ladder": ["--truck", "random", "--seed", "23", "--hard", "ladder", "--density", "0.5"],
    "sparse-heaps": ["--truck", "random", "--seed", "24", "--load", "heaps", "--density", "0.3"],
}


def scans() -> dict[str, tuple[Path, Path]]:
    """name -> (scan, site), simulating the missing ones into CACHE."""
    out = {}
    for case in sorted(EXTERNAL.glob("ext_*")):
        out[case.name] = (case / "scan.laz", case / "site.toml")
    for name, args in SIMULATED.items():
        folder = CACHE / name
        if not (folder / "scan.pcd").exists():
            cli = [sys.executable, "-m", "truckloc_gui.cli", "simulate", *args, "--force"]
            subprocess.run([*cli, "--out", str(folder)], check=True, capture_output=True)
        out[name] = (folder / "scan.pcd", folder / "site.toml")
    return out


def locate(scan: Path, site: Path, out: Path) -> dict:
    cmd = [sys.executable, "-m", "truckloc_gui.cli", "locate", str(scan), "--site", str(site)]
    proc = subprocess.run([*cmd, "--json", str(out), "--quiet"], capture_output=True, text=True)
    if proc.returncode not in (0, 3):
        raise SystemExit(f"truckloc locate {scan} failed: {proc.stderr.strip()}")
    result = json.loads(out.read_text())
    result.pop("timings", None)
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--save", type=Path, help="write the results into this folder")
    mode.add_argument("--compare", type=Path, help="compare with the results in this folder")
    args = parser.parse_args(argv)
    changed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, (scan, site) in scans().items():
            result = locate(scan, site, Path(tmp) / "r.json")
            text = json.dumps(result, indent=1, sort_keys=True)
            if args.save:
                args.save.mkdir(parents=True, exist_ok=True)
                (args.save / f"{name}.json").write_text(text)
                print(f"{name:16s} ok={result['ok']} saved")
                continue
            same = (args.compare / f"{name}.json").read_text() == text
            changed += not same
            print(f"{name:16s} ok={result['ok']} {'same' if same else 'CHANGED'}")
    if args.compare:
        print(f"{changed} of the results changed")
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main())
