"""The README's command table and docs/station.md say what the program accepts: every option of
every command is in its row, every [sim] hard case the simulator takes is in the station docs."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from hardware.sim import HARD_CASES
from hardware.sim.obstacles import OBSTACLE_CASES
from truckloc_gui.cli import COMMANDS, build_parser

ROOT = Path(__file__).resolve().parents[1]


def _commands(parser: argparse.ArgumentParser, words: list[str]):  # type: ignore[no-untyped-def]
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs:
        yield " ".join(words), parser
    for action in subs:
        for name, sub in action.choices.items():
            yield from _commands(sub, [*words, name])


def test_every_option_is_in_the_readme_command_table() -> None:
    rows = re.findall(r"^\| `(truckloc [^`]*)` \|", (ROOT / "README.md").read_text(), re.M)
    missing = []
    for name in COMMANDS:
        top = build_parser(name)
        sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
        for words, parser in _commands(sub.choices[name], [name]):
            row = " ".join(r for r in rows if r.startswith(f"truckloc {words} ") or
                           r == f"truckloc {words}")  # fmt: skip
            assert row, f"no README row for truckloc {words}"
            for action in parser._actions:
                for opt in action.option_strings:
                    said = opt in row or opt in ("--help", "--no-dark")
                    if opt.startswith("--") and not said:
                        missing.append(f"{words} {opt}")
    assert missing == []


def test_station_docs_list_every_hard_case() -> None:
    text = (ROOT / "docs" / "station.md").read_text()
    row = next(line for line in text.splitlines() if line.startswith("| `hard` |"))
    assert [c for c in HARD_CASES + OBSTACLE_CASES if f'`"{c}"`' not in row] == []
