"""Hostile input to the ``truckloc`` command line, run as a user runs it (a subprocess): every bad
file or argument gets one line on stderr, exit 2 (bad input) or 3 (not localized), never a
traceback, never a half-written or clobbered file, and never a wrong result that is not refused.

Cases marked xfail(strict=True) are open findings of the QA pass in the files of other owners
(core, the locate/calibrate-ground/demo commands, the CLI dispatcher): they turn into a failure
("XPASS(strict)") the moment the finding is fixed, so the owner sees it and drops the mark.
"""

from __future__ import annotations

import re
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from clihelpers import (
    CORNERS,
    Case,
    Scene,
    cli,
    make_scene,
    one_line,
    site_regex,
    write_file,
)


@pytest.fixture(scope="module")
def scene(tmp_path_factory: pytest.TempPathFactory) -> Scene:
    return make_scene(tmp_path_factory)


# ------------------------------------------------------------------ scan files


def _locate(scan: Path, s: Scene, tmp: Path) -> list[str]:
    return ["locate", str(scan), "--site", str(s.site), "--json", str(tmp / "out.json")]


def scan_case(name: str, make: Callable[[Scene], bytes | str]) -> Case:
    return lambda tmp, s: _locate(write_file(tmp / name, make(s)), s, tmp)


def _header(s: Scene, *subs: tuple[str, str], body: bytes | None = None) -> bytes:
    text = s.header
    for old, new in subs:
        assert old in text
        text = text.replace(old, new)
    return text.encode() + (s.raw[s.data_offset :] if body is None else body)


def _n(s: Scene) -> str:
    return re.search(r"POINTS (\d+)", s.header).group(1)  # type: ignore[union-attr]


def _compressed(s: Scene, words: tuple[int, int], payload: bytes, points: int) -> bytes:
    n = _n(s)
    return _header(
        s,
        ("DATA binary", "DATA binary_compressed"),
        (f"POINTS {n}", f"POINTS {points}"),
        (f"WIDTH {n}", f"WIDTH {points}"),
        body=np.array(words, dtype="<u4").tobytes() + payload,
    )


PLY = "ply\nformat {fmt} 1.0\nelement vertex {n}\n" + "".join(
    f"property float {a}\n" for a in "xyz"
)
ASCII_PCD = (
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH {n}\nHEIGHT 1\n"
    "POINTS {n}\nDATA ascii\n"
)
ITEM = 4 * 4 + 2 + 8  # x y z intensity (f4), ring (u2), time (f8)


def _npy(arr: np.ndarray) -> bytes:
    import io

    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def _npz(**arrays: np.ndarray) -> bytes:
    import io

    buf = io.BytesIO()
    np.savez(buf, **arrays)  # type: ignore[arg-type]
    return buf.getvalue()


SCAN_CASES: dict[str, Case] = {
    "missing file": lambda tmp, s: _locate(tmp / "missing.pcd", s, tmp),
    "folder": lambda tmp, s: (tmp / "d.pcd").mkdir() or _locate(tmp / "d.pcd", s, tmp),
    "unknown extension": scan_case("scan.txt", lambda s: s.raw),
    "empty pcd": scan_case("e.pcd", lambda s: b""),
    "pcd cut in the header": scan_case("c1.pcd", lambda s: s.raw[:100]),
    "pcd cut after DATA": scan_case("c2.pcd", lambda s: s.raw[: s.data_offset]),
    "pcd cut mid-record": scan_case("c3.pcd", lambda s: s.raw[: s.data_offset + 27]),
    "pcd one byte short": scan_case("c4.pcd", lambda s: s.raw[:-1]),
    "pcd random bytes": scan_case("r.pcd", lambda s: np.random.default_rng(0).bytes(5000)),
    "pcd POINTS negative": scan_case(
        "p1.pcd", lambda s: _header(s, (f"POINTS {_n(s)}", "POINTS -5"))
    ),
    "pcd POINTS not a number": scan_case(
        "p2.pcd", lambda s: _header(s, (f"POINTS {_n(s)}", "POINTS many"))
    ),
    "pcd SIZE short": scan_case(
        "h1.pcd", lambda s: _header(s, ("SIZE 4 4 4 4 2 8", "SIZE 4 4 4 4 2"))
    ),
    "pcd TYPE unknown": scan_case(
        "h2.pcd", lambda s: _header(s, ("TYPE F F F F U F", "TYPE F F F F X F"))
    ),
    "pcd COUNT huge": scan_case(
        "h5.pcd", lambda s: _header(s, ("COUNT 1 1 1 1 1 1", "COUNT 1 1 1 1 1 99999999999"))
    ),
    "pcd no x field": scan_case(
        "h6.pcd",
        lambda s: _header(
            s, ("FIELDS x y z intensity ring time", "FIELDS a y z intensity ring time")
        ),
    ),
    "pcd binary read as ascii": scan_case(
        "h8.pcd", lambda s: _header(s, ("DATA binary", "DATA ascii"))
    ),
    "pcd compressed, size word wrong": scan_case(
        "z1.pcd", lambda s: _compressed(s, (10, 0xFFFFFFF0), b"x" * 10, int(_n(s)))
    ),
    "pcd compressed, data short": scan_case(
        "z2.pcd", lambda s: _compressed(s, (2000, ITEM * 10), b"\xff" * 20, 10)
    ),
    "pcd compressed, not lzf": scan_case(
        "z3.pcd", lambda s: _compressed(s, (20, ITEM * 10), b"\xff" * 20, 10)
    ),
    "pcd ascii short": scan_case("a1.pcd", lambda s: ASCII_PCD.format(n=5) + "1 2 3\n4 5 6\n"),
    "pcd ascii text": scan_case("a2.pcd", lambda s: ASCII_PCD.format(n=2) + "1 2 x\n4 5 6\n"),
    "pcd ascii all NaN and inf": scan_case(
        "a3.pcd", lambda s: ASCII_PCD.format(n=2) + "nan nan nan\ninf 1 2\n"
    ),
    "ply empty": scan_case("e.ply", lambda s: b""),
    "ply short": scan_case(
        "p1.ply", lambda s: PLY.format(fmt="ascii", n=5) + "end_header\n1 2 3\n"
    ),
    "ply count not a number": scan_case(
        "p2.ply", lambda s: PLY.format(fmt="ascii", n="x") + "end_header\n1 2 3\n"
    ),
    "ply binary short": scan_case(
        "p3.ply",
        lambda s: (
            (PLY.format(fmt="binary_little_endian", n=100) + "end_header\n").encode() + b"\0" * 20
        ),
    ),
    "las empty": scan_case("e.las", lambda s: b""),
    "las random bytes": scan_case("r.las", lambda s: np.random.default_rng(1).bytes(400)),
    "laz zeros": scan_case("z.laz", lambda s: b"LASF" + b"\0" * 400),
    "npy 1-D": scan_case("a.npy", lambda s: _npy(np.zeros(10))),
    "npy 2 columns": scan_case("b.npy", lambda s: _npy(np.zeros((10, 2)))),
    "npy empty": scan_case("c.npy", lambda s: _npy(np.zeros((0, 3)))),
    "npy all NaN": scan_case("d.npy", lambda s: _npy(np.full((1000, 3), np.nan))),
    "npy cut": scan_case("g.npy", lambda s: _npy(np.random.rand(1000, 3))[:500]),
    "npz no xyz": scan_case("a.npz", lambda s: _npz(foo=np.zeros((3, 3)))),
    "npz cut": scan_case("b.npz", lambda s: _npz(xyz=np.random.rand(1000, 3))[:3000]),
    "npz object array": scan_case(
        "c.npz", lambda s: _npz(xyz=np.array([[1, 2, None]], dtype=object))
    ),
}

# ------------------------------------------------------------------ site files


def site_case(edit: Callable[[str], str], command: str = "locate") -> Case:
    def make(tmp: Path, s: Scene) -> list[str]:
        site = write_file(tmp / "site.toml", edit(s.site_text))
        if command == "calibrate-ground":
            return ["calibrate-ground", str(s.scan), "--site", str(site)]
        return ["locate", str(s.scan), "--site", str(site), "--json", str(tmp / "out.json")]

    return make


def _sub(old: str, new: str) -> Callable[[str], str]:
    def edit(text: str) -> str:
        assert old in text, old
        return text.replace(old, new, 1)

    return edit


PATCH = r"patch = \[.*?\n\]\n"

SITE_CASES: dict[str, Case] = {
    "site missing": lambda tmp, s: ["locate", str(s.scan), "--site", str(tmp / "none.toml")],
    "site is a folder": lambda tmp, s: (
        (tmp / "d.toml").mkdir() or ["locate", str(s.scan), "--site", str(tmp / "d.toml")]
    ),
    "site not TOML": site_case(lambda t: "this is [[[ not toml"),
    "site not UTF-8": lambda tmp, s: [
        "locate",
        str(s.scan),
        "--site",
        str(write_file(tmp / "l.toml", s.site_text.encode() + b"# \xe9\n")),
    ],
    "table typo": site_case(_sub("[roi]", "[roii]")),
    "key typo": site_case(_sub("min_height", "min_heigth")),
    "missing ground table": site_case(site_regex(r"\[ground\]\n" + PATCH, "")),
    "missing patch": site_case(site_regex(PATCH, "")),
    "missing corners": site_case(site_regex(CORNERS, "")),
    "patch a string": site_case(site_regex(PATCH, 'patch = "abc"\n')),
    "two ground points": site_case(site_regex(PATCH, "patch = [[0, 0, -5.8], [1, 0, -5.8]]\n")),
    "ground points off the scan": site_case(
        site_regex(PATCH, "patch = [[100, 100, 0], [101, 100, 0], [100, 101, 0]]\n")
    ),
    "ground point of 2 numbers": site_case(site_regex(PATCH, "patch = [[0, 0], [1, 0], [0, 1]]\n")),
    "three ROI corners": site_case(
        site_regex(CORNERS, "corners = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n")
    ),
    "ROI corners all the same": site_case(
        site_regex(
            CORNERS,
            "corners = [[2.8, 1.0, -5.6], [2.8, 1.0, -5.6], [2.8, 1.0, -5.6], [2.8, 1.0, -5.6]]\n",
        )
    ),
    "ROI corners collinear": site_case(
        site_regex(CORNERS, "corners = [[0, 0, -5.6], [1, 1, -5.6], [2, 2, -5.6], [3, 3, -5.6]]\n")
    ),
    "ROI away from the scan": site_case(
        site_regex(
            CORNERS,
            "corners = [[100, 100, -5.8], [110, 100, -5.8], [110, 120, -5.8], [100, 120, -5.8]]\n",
        )
    ),
    "layout side unknown": site_case(_sub('side = "right"', 'side = "up"')),
    "layout rear unknown": site_case(_sub('rear = "far"', 'rear = "middle"')),
    "layout contradicts the scanner": site_case(_sub('side = "right"', 'side = "left"')),
    "negative margin": site_case(_sub("margin = 0.2", "margin = -0.1")),
    "margin inf": site_case(_sub("margin = 0.2", "margin = inf")),
    "margin wider than the truck": site_case(_sub("margin = 0.2", "margin = 5.0")),
    "count 0": site_case(_sub("count = 5", "count = 0")),
    "count 1000": site_case(_sub("count = 5", "count = 1000")),
    "count a float": site_case(_sub("count = 5", "count = 5.0")),
    "min_height above the truck": site_case(_sub("min_height = 0.3", "min_height = 50")),
    "newer schema": site_case(_sub("schema_version = 1", "schema_version = 2")),
    "duplicate key": site_case(_sub("count = 5", "count = 5\ncount = 6")),
    "arm transform not rigid": site_case(
        lambda t: t + "\n[arm]\ntransform = [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n"
    ),
    "method key typo": site_case(lambda t: t + "\n[method]\ncel = 0.3\n"),
    "ground normal without offset": site_case(_sub("[ground]\n", "[ground]\nnormal = [0,0,1]\n")),
    "calibrate-ground, key typo": site_case(_sub("min_height", "min_heigth"), "calibrate-ground"),
    "calibrate-ground, two points": site_case(
        site_regex(PATCH, "patch = [[0, 0, -5.8], [1, 0, -5.8]]\n"), "calibrate-ground"
    ),
}

# ------------------------------------------------------------------ arguments and outputs

ARG_CASES: dict[str, Case] = {
    "no command": lambda tmp, s: [],
    "locate without --site": lambda tmp, s: ["locate", str(s.scan)],
    "--json in a missing folder": lambda tmp, s: [
        "locate",
        str(s.scan),
        "--site",
        str(s.site),
        "--json",
        str(tmp / "no" / "r.json"),
    ],
    "--json is a folder": lambda tmp, s: [
        "locate",
        str(s.scan),
        "--site",
        str(s.site),
        "--json",
        str(tmp),
    ],
    "--json under a file": lambda tmp, s: [
        "locate",
        str(s.scan),
        "--site",
        str(s.site),
        "--json",
        str(s.site / "r.json"),
    ],
    "simulate --density 0": lambda tmp, s: ["simulate", "--out", str(tmp / "o"), "--density", "0"],
    "simulate --density nan": lambda tmp, s: [
        "simulate",
        "--out",
        str(tmp / "o"),
        "--density",
        "nan",
    ],
    "simulate --seed -1": lambda tmp, s: ["simulate", "--out", str(tmp / "o"), "--seed", "-1"],
    "simulate --out a file": lambda tmp, s: ["simulate", "--out", str(s.site)],
    "demo --density 0": lambda tmp, s: ["demo", "--headless", "--density", "0"],
    "arm send, result not ok": lambda tmp, s: [
        "arm",
        "send",
        str(write_file(tmp / "r.json", '{"ok": false, "error": "x"}')),
        "--port",
        str(tmp / "ttyNONE"),
    ],
}


def _xfail(reason: str) -> pytest.MarkDecorator:
    return pytest.mark.xfail(strict=True, reason=reason)


# Open findings (owner: core unless said otherwise). Each xfail(strict) goes green when fixed.
OPEN_CASES = [
    pytest.param(
        "las header with billions of VLRs",
        scan_case("v.las", lambda s: b"LASF" + np.random.default_rng(0).bytes(400)),
        (2,),
        None,
        id="las header with billions of VLRs",
    ),
    pytest.param(
        "pcd POINTS far beyond the file",
        scan_case("big.pcd", lambda s: _header(s, (f"POINTS {_n(s)}", "POINTS 1000000000000"))),
        (2,),
        "out of memory",
        id="pcd POINTS far beyond the file",
    ),
    pytest.param(
        "ply vertex count far beyond the file",
        scan_case(
            "big.ply",
            lambda s: (
                (PLY.format(fmt="binary_little_endian", n=10**12) + "end_header\n").encode()
                + b"\0" * 24
            ),
        ),
        (2,),
        "out of memory",
        id="ply vertex count far beyond the file",
    ),
    pytest.param(
        "npy that is not an npy",
        scan_case("x.npy", lambda s: np.random.default_rng(2).bytes(300)),
        (2,),
        "pickle",
        id="npy that is not an npy",
    ),
    pytest.param(
        "method cell 1e-9",
        site_case(lambda t: t + "\n[method]\ncell = 1e-9\n"),
        (2,),
        "out of memory",
        id="method cell 1e-9",
    ),
    pytest.param(
        "method ransac_iterations 1e20",
        site_case(lambda t: t + "\n[method]\nransac_iterations = 100000000000000000000\n"),
        (2, 3),
        None,
        id="method ransac_iterations 1e20",
    ),
    pytest.param(
        "method cell 1e300",
        site_case(lambda t: t + "\n[method]\ncell = 1e300\n"),
        (2, 3),
        None,
        id="method cell 1e300",
    ),
    pytest.param(
        "method max_height 1e300",
        site_case(lambda t: t + "\n[method]\nmax_height = 1e300\n"),
        (2, 3),
        None,
        id="method max_height 1e300",
    ),
    pytest.param(
        "ROI corners at 1e300",
        site_case(
            site_regex(
                CORNERS,
                "corners = [[-1e300, -1e300, -5.8], [1e300, -1e300, -5.8], "
                "[1e300, 1e300, -5.8], [-1e300, 1e300, -5.8]]\n",
            )
        ),
        (2, 3),
        None,
        id="ROI corners at 1e300",
    ),
]


ALL_CASES = [
    pytest.param(name, case, (2, 3), None, id=name)
    for name, case in {**SCAN_CASES, **SITE_CASES, **ARG_CASES}.items()
]


@pytest.mark.parametrize(("name", "case", "codes", "forbid"), [*ALL_CASES, *OPEN_CASES])
def test_bad_input_is_one_line_and_exit_2_or_3(
    scene: Scene,
    tmp_path: Path,
    name: str,
    case: Case,
    codes: tuple[int, ...],
    forbid: str | None,
) -> None:
    """One line, exit 2/3, no traceback, no result or temp file left; ``forbid``: words a
    misleading message holds."""
    argv = case(tmp_path, scene)
    try:
        proc = cli(*argv, timeout=30)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{name}: no answer in 30 s")
    one_line(proc, codes)
    assert forbid is None or forbid not in proc.stderr, proc.stderr
    assert not (tmp_path / "out.json").exists() or proc.returncode == 3
    assert not list(tmp_path.glob(".*.tmp")), "a temp file was left behind"
