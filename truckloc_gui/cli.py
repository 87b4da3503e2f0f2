"""The ``truckloc`` command line: one entry point, sub-commands in ``truckloc_gui.commands``.

Every sub-command module exposes ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``. Errors from the lower layers become one line on stderr and an exit code:
2 bad input, 3 localization failed, 4 device failure; no traceback reaches the user.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from types import ModuleType

from core.errors import TruckLocError

COMMAND_MODULES: tuple[str, ...] = (
    "demo",
    "simulate",
    "locate",
    "calibrate_ground",
    "ports",
    "arm",
    "history",
    "report",
)

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_LOCALIZATION_FAILED = 3
EXIT_DEVICE = 4
EXIT_INTERRUPTED = 130


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line and exit 2, as the contract asks."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, f"truckloc: error: {message}\n")


def _load_commands() -> list[ModuleType]:
    modules = []
    for name in COMMAND_MODULES:
        try:
            modules.append(importlib.import_module(f"truckloc_gui.commands.{name}"))
        except ModuleNotFoundError as err:
            if err.name != f"truckloc_gui.commands.{name}":
                raise
    return modules


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("truckloc")
    except Exception:
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    """Build the full parser; separated so tests and docs can inspect it."""
    parser = _Parser(
        prog="truckloc",
        description="Grain-truck compartment localization and sampling station.",
    )
    parser.add_argument("--version", action="version", version=f"truckloc {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for module in _load_commands():
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one sub-command and return its exit code; never lets a traceback reach the user."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args._run(args))
    except TruckLocError as err:
        print(f"truckloc: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("truckloc: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as err:
        where = f": {err.filename}" if getattr(err, "filename", None) else ""
        print(f"truckloc: {err.strerror or err}{where}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except MemoryError:
        print("truckloc: out of memory; try a scan with fewer points", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
