"""The ``truckloc`` command line: one entry point, sub-commands in ``truckloc_gui.commands``.

Every sub-command module exposes ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``, and is named in ``COMMANDS``. Errors from the lower layers become one line
on stderr and an exit code: 2 bad input, 3 localization failed, 4 device failure; no traceback
reaches the user.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading
import warnings
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

from core.errors import TruckLocError

# command name -> (module in truckloc_gui.commands, one-line help). Only the module of the command
# being run is imported, so `truckloc locate` does not pay for the GUI, the arm or the PDF report.
COMMANDS: dict[str, tuple[str, str]] = {
    "demo": ("demo", "the simulated station end to end (window, or headless without a display)"),
    "simulate": ("simulate", "simulate a scan of a truck; write scan, site and truth files"),
    "locate": ("locate", "localize the compartment in a scan file and write the result JSON"),
    "scan": ("scan", "one headless scan from the station's scanner: scan, recording, result"),
    "replay": ("replay", "assemble a raw recording into its scan again, bit for bit"),
    "station": ("station", "station file tools: check each device of a station"),
    "calibrate-ground": ("calibrate_ground", "fit the ground plane and write it into the site"),
    "calibrate-mount": ("calibrate_mount", "the LiDAR's mount from a recording, into [mount]"),
    "ports": ("ports", "list the serial ports of this computer"),
    "arm": ("arm", "sampling arm link: status, send a plan, simulated controller"),
    "history": ("history", "list recorded runs, verifications and calibration changes"),
    "report": ("report", "write the PDF report of one recorded run"),
}

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_LOCALIZATION_FAILED = 3
EXIT_DEVICE = 4
EXIT_INTERNAL = 1
EXIT_INTERRUPTED = 130


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line and exit 2, as the contract asks."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, f"truckloc: error: {message}\n")


def _load_command(name: str) -> ModuleType | None:
    module_name = f"truckloc_gui.commands.{COMMANDS[name][0]}"
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name != module_name:
            raise
        return None


def _chosen_command(argv: Sequence[str]) -> str | None:
    return next((a for a in argv if not a.startswith("-")), None)


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("truckloc")
    except Exception:
        return "unknown"


class _VersionAction(argparse.Action):
    """Look the version up only when asked: importlib.metadata costs 40 ms of every start."""

    def __init__(self, option_strings: Sequence[str], dest: str, **kwargs: object) -> None:
        super().__init__(option_strings, dest, nargs=0, help=str(kwargs.get("help", "")))

    def __call__(self, parser: argparse.ArgumentParser, *_: object) -> None:
        print(f"truckloc {_version()}")
        parser.exit(0)


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """Build the parser; with ``only`` set, import just that command's module; without it
    (``truckloc --help``, ``--version``) import none: the list needs only the one-line helps."""
    parser = _Parser(
        prog="truckloc",
        description="Grain-truck compartment localization and sampling station.",
    )
    parser.add_argument("--version", action=_VersionAction, help="print the version and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name, (_, short_help) in COMMANDS.items():
        module = _load_command(name) if only == name else None
        if only == name and module is None:
            continue
        p = sub.add_parser(name, help=short_help, description=getattr(module, "HELP", short_help))
        if module is not None:
            module.add_arguments(p)
            p.set_defaults(_run=module.run)
    return parser


def _restore_ctrl_c() -> None:
    """Ctrl-C aborts a plan and stops a simulator even when truckloc was started from a
    background job, which inherits SIGINT ignored."""
    main_thread = threading.current_thread() is threading.main_thread()
    if main_thread and signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def main(argv: Sequence[str] | None = None) -> int:
    """Run one sub-command and return its exit code; never lets a traceback reach the user."""
    _restore_ctrl_c()
    argv = list(sys.argv[1:] if argv is None else argv)
    chosen = _chosen_command(argv)
    parser = build_parser(chosen if chosen in COMMANDS else None)
    args = parser.parse_args(argv)
    try:
        with warnings.catch_warnings():
            # numpy's overflow/invalid-value notes on absurd input are not for the user: the
            # command's own checks say what is wrong, in one line
            warnings.simplefilter("ignore", RuntimeWarning)
            code = int(args._run(args))
            sys.stdout.flush()  # a closed pipe is found here, not at exit
            return code
    except BrokenPipeError:  # `truckloc history | head`: the reader has all it wanted
        _quiet_stdout()
        return EXIT_OK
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
    except Exception as err:  # a defect of ours: one line for the user, the traceback to a file
        where = _write_crash_report(err)
        first = (str(err).splitlines() or [""])[0]
        print(
            f"truckloc: internal error ({type(err).__name__}: {first}). "
            f"Please report it with {where}",
            file=sys.stderr,
        )
        return EXIT_INTERNAL


def _quiet_stdout() -> None:
    """Point stdout at /dev/null so Python's flush at exit does not report the closed pipe."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _write_crash_report(err: BaseException) -> str:
    """Keep the traceback for the developers where the user can find and send it."""
    import os
    import time
    import traceback

    try:
        from platformdirs import user_log_dir

        folder = Path(user_log_dir("truckloc", appauthor=False))
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"crash-{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.txt"
        path.write_text("".join(traceback.format_exception(err)), encoding="utf-8")
        return str(path)
    except OSError:
        return "the command line you ran"


if __name__ == "__main__":
    sys.exit(main())
