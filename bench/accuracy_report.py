"""The tables bench/accuracy.py prints: per group, per load kind, per parking stop, and the
refusals by check and group (so a check that refuses good trucks shows at once)."""

from __future__ import annotations

from collections import Counter

import numpy as np

NORMAL = ("table1", "random")
HARD = ("cab-gap", "tarp-bows", "bulged-side", "person", "dust", "dark", "layouts", "rotated-roi")
STOP_BINS = ((-0.6, 0.0, "past the scanner"), (0.0, 0.75, "0-0.75 m short"),
             (0.75, 3.1, "0.75-3 m short"))  # fmt: skip


def summarise(label: str, rows: list[dict], tolerance: float) -> str:
    ok = [r for r in rows if r["ok"]]
    right = [r for r in ok if r["corner_err"].max() <= tolerance]
    wrong = len(ok) - len(right)
    n = len(rows)
    empty = sum(bool(r.get("found_empty")) for r in rows)
    refused = n - len(ok) - empty
    late = [r for r in rows if not r["ok"] and not r.get("found_empty")
            and r.get("refused_corner_err") is not None]  # fmt: skip
    late_right = sum(r["refused_corner_err"].max() <= tolerance for r in late)
    if ok:
        errs = np.concatenate([r["corner_err"] for r in ok])
        text = (
            f"max corner {100 * errs.max():5.1f} cm  mean {100 * errs.mean():4.1f} cm  "
            f"max dL {100 * max(r['length_err'] for r in ok):5.1f} cm  "
            f"max dW {100 * max(r['width_err'] for r in ok):4.1f} cm  "
            f"outside safe zone {sum(r['outside'] for r in ok)}"
        )
    else:
        text = "no result"
    good = len(right) + empty
    return (
        f"{label:22s} n={n:3d} right {good:3d} ({100 * good / n:3.0f}%; empty {empty:d}) "
        f"refused {refused:3d} ({100 * refused / n:3.0f}%; "
        f"corners right {late_right:2d}) wrong {wrong:2d} | {text}"
    )


def _refusal_table(rows: dict[str, list[dict]], title: str, key) -> list[str]:  # type: ignore[no-untyped-def]
    """Rows: checks; columns: groups; cells: how many trucks key(row) named that check."""
    groups = list(rows)
    counts: dict[str, Counter] = {}
    for g in groups:
        for r in rows[g]:
            for name in key(r):
                counts.setdefault(name, Counter())[g] += 1
    if not counts:
        return [f"{title}: none"]
    width = max(len(g) for g in groups)
    head = f"{title:52s} " + " ".join(f"{g[:width]:>{width}s}" for g in groups) + "  total"
    lines = [head]
    for name, c in sorted(counts.items(), key=lambda kv: -sum(kv[1].values())):
        cells = " ".join(f"{c.get(g, 0) or '.':>{width}}" for g in groups)
        lines.append(f"{name[:52]:52s} {cells}  {sum(c.values()):5d}")
    return lines


def print_report(rows: dict[str, list[dict]], tolerance: float) -> None:
    for group, group_rows in rows.items():
        print(summarise(group, group_rows, tolerance))
    normal = [r for g in NORMAL for r in rows.get(g, [])]
    hard = [r for g in HARD for r in rows.get(g, [])]
    if normal and hard:
        print(summarise("ALL normal", normal, tolerance))
        print(summarise("ALL hard", hard, tolerance))
    sim_rows = [r for g, rs in rows.items() if g != "external" for r in rs]
    if sim_rows:
        print("\nby load (every simulated group):")
        for kind in sorted({r["load"] for r in sim_rows}):
            print(summarise(f"  load {kind}", [r for r in sim_rows if r["load"] == kind],
                            tolerance))  # fmt: skip
        dark = [r for r in sim_rows if r["dark"]]
        if dark:
            print(summarise("  any load, dark panels", dark, tolerance))
        print("by where the near end stopped (normal trucks):")
        for lo, hi, label in STOP_BINS:
            these = [r for r in normal if r["stop"] is not None and lo <= r["stop"] < hi]
            if these:
                print(summarise(f"  {label}", these, tolerance))
    print()

    def refusing(r: dict) -> list[str]:
        return [] if r["ok"] or r.get("found_empty") else [r["refused_by"]]

    for line in _refusal_table(rows, "refusals by check", refusing):
        print(line)
    if any(r["checks"] for rs in rows.values() for r in rs):
        print()
        fired = _refusal_table(rows, "checks fired (right or not)",
                               lambda r: [n for n, f in r["checks"] if f])  # fmt: skip
        for line in fired:
            print(line)
