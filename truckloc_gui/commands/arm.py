"""``truckloc arm``: talk to the sampling arm's controller from the command line: show its
registers, send a located result's plan and follow it, or run the simulated controller so the
link can be tried without the machine."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from core.errors import DeviceError, InputError
from hardware.arm.plan import plan_depths, plan_points

NAME = "arm"
HELP = "Sampling arm link: status, send a result's plan, or run the simulated controller."
MAX_BAUD = 12_000_000  # the fastest USB serial adapters (FT232H); beyond it is a typo


def _line_options(p: argparse.ArgumentParser, port_required: bool) -> None:
    p.add_argument(
        "--port",
        required=port_required,
        default=None,
        help="serial port: device path, COM name or pyserial URL (default: station file)",
    )
    p.add_argument("--baud", type=int, default=None, help="baud rate (station file: 19200)")
    p.add_argument(
        "--parity",
        choices=("N", "E", "O"),
        default=None,
        help="parity (station file: E; a Linux pseudo-terminal needs N)",
    )
    p.add_argument("--unit", type=int, default=None, help="Modbus unit id (station file: 1)")
    p.add_argument("--station", type=Path, default=None, help="station file (default: built-in)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="arm_command", metavar="ACTION", parser_class=type(parser))
    sub.required = True
    p = sub.add_parser("status", help="show the controller's registers")
    _line_options(p, port_required=False)
    p = sub.add_parser("send", help="send a result's sampling points and follow the plan")
    p.add_argument("result", type=Path, help="result JSON written by 'truckloc locate --json'")
    _line_options(p, port_required=False)
    p = sub.add_parser("simulate", help="run the simulated arm controller on a serial port")
    _line_options(p, port_required=False)
    p.add_argument(
        "--seconds-per-point",
        type=float,
        default=3.0,
        help="simulated time per sampling point (default 3)",
    )
    p.add_argument(
        "--truth",
        type=Path,
        default=None,
        help="truth.json of a simulated truck: every probe is checked against it first "
        "(a path through a bow, a panel or a person, or a depth past the floor, is a fault)",
    )
    p.add_argument(
        "--site",
        type=Path,
        default=None,
        help="the site file with --truth (default: site.toml beside the truth file)",
    )
    p.add_argument(
        "--without-depth-block",
        action="store_true",
        help="an older controller whose register map ends before 300: the DEPTH block's "
        "registers answer 'illegal data address'",
    )
    p.add_argument(
        "--fault-hold",
        type=float,
        default=10.0,
        help="seconds a fault lasts before the simulated controller clears it",
    )


def _arm_table(args: argparse.Namespace) -> Any:
    from hardware.station import default_station_path, load_station

    station = load_station(args.station or default_station_path())
    arm = station.arm
    changes = {
        k: v
        for k, v in (
            ("port", args.port),
            ("baud", args.baud),
            ("parity", args.parity),
            ("unit", args.unit),
        )
        if v is not None
    }
    if args.baud is not None and not 0 < args.baud <= MAX_BAUD:
        raise InputError(f"--baud must be 1..{MAX_BAUD}, got {args.baud}")
    if args.unit is not None and not 1 <= args.unit <= 247:
        raise InputError(
            f"--unit must be 1..247, got {args.unit} (0 is Modbus broadcast: nothing answers it)"
        )
    return dataclasses.replace(arm, **changes), station


def _open_link(args: argparse.Namespace) -> Any:
    from hardware.arm.factory import arm_from_settings

    arm, station = _arm_table(args)
    link = arm_from_settings(arm, station.sim)
    link.connect()
    return link


def _where(link: Any) -> str:
    """The port, and a plain warning when it is the station's built-in simulated controller, so
    nobody takes a simulated plan for a sampled truck."""
    port = link.settings.line.port
    from hardware.arm.factory import SimulatedArm

    if isinstance(link, SimulatedArm):
        return (
            f"the SIMULATED arm controller ({port}; the station's [arm] port is 'sim': use --port)"
        )
    return port


def run(args: argparse.Namespace) -> int:
    return {"status": _status, "send": _send, "simulate": _simulate}[args.arm_command](args)


def _status(args: argparse.Namespace) -> int:
    from hardware.arm.link import status_names

    link = _open_link(args)
    try:
        regs = link.read_status()
        held = link.holds_depth_block()
    finally:
        link.disconnect()
    print(f"arm controller on {_where(link)}: {status_names(regs)}")
    for name, value in regs.items():
        print(f"  {name:<11} {value}")
    depth = "held" if held else "not held (registers 300..303 answer 'illegal data address')"
    print(f"  {'DEPTH':<11} {depth}")
    return 0


def load_plan(path: Path) -> np.ndarray:
    """The points to send from a result JSON: refused (InputError) unless ok with points."""
    return load_plan_with_depths(path)[0]


def load_plan_with_depths(path: Path) -> tuple[np.ndarray, np.ndarray | None]:
    """The points to send and their DEPTH block (None for a result made before it)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError as err:
        raise InputError(f"result file {path} does not exist") from err
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise InputError(f"result file {path} cannot be read as JSON: {err}") from err
    if not isinstance(data, dict):
        raise InputError(f"result file {path} is not a truckloc result")
    points = plan_points(data, f"result {path}")
    return points, plan_depths(data, len(points), f"result {path}")


def _point_text(points: np.ndarray, depths: np.ndarray | None, sent: bool, k: int) -> str:
    """Where point ``k`` went in (x, y, arm frame), the grain surface under it when the result
    has it, and its depth limit when that was sent; else that no depth limit was sent (the
    ground-plane z under the point tells a person nothing)."""
    x, y, _z = points[k]
    where = f"x={x:.3f} y={y:.3f} m"
    if depths is None:
        return f"{where}; no depth limit sent (the result has none)"
    surface, limit = depths[k]
    if not sent:
        return f"{where}, surface {surface:.3f} m; no depth limit sent"
    return f"{where}, surface {surface:.3f} m, depth limit {limit:.3f} m"


def _send(args: argparse.Namespace) -> int:
    from hardware.arm import registers as rm
    from hardware.arm.depth_block import SENT, note_text
    from hardware.protocols import PlanOutcome, PlanProgress

    points, depths = load_plan_with_depths(args.result)
    link = _open_link(args)
    stop = threading.Event()
    result: dict[str, Any] = {}
    printed = [0]

    said: list[bool] = []  # whether the plan's depth limits went with it

    lost_said = [False]

    def progress(p: PlanProgress) -> None:
        if p.link_lost:  # once per loss, so a long wait does not look hung
            if not lost_said[0]:
                lost_said[0] = True
                print(
                    f"truckloc: arm link lost after {p.done_count} of {p.count} points; "
                    f"waiting up to {p.link_wait_s:g} s for it to come back...",
                    file=sys.stderr,
                    flush=True,
                )
            return
        if lost_said[0]:
            lost_said[0] = False
            print("truckloc: arm link back; following the plan", file=sys.stderr, flush=True)
        if not said:  # the plan has started: say once whether its depth limits went with it
            said.append(link.depth_status == SENT)
            if note_text(link.depth_status):
                print(note_text(link.depth_status), flush=True)
        for k in range(printed[0], p.done_count):
            print(
                f"point {k + 1}/{p.count} sampled: {_point_text(points, depths, said[0], k)}",
                flush=True,
            )
        printed[0] = max(printed[0], p.done_count)

    finished = threading.Event()

    def work() -> None:
        try:
            result["outcome"] = link.send_plan(
                points, on_progress=progress, stop=stop, depths_arm=depths
            )
        except BaseException as err:  # handed to the main thread
            result["error"] = err
        finally:
            finished.set()

    print(f"sending {len(points)} points to {_where(link)}", flush=True)
    worker = threading.Thread(target=work, daemon=True)
    worker.start()
    try:
        while not finished.wait(0.2):
            pass
    except KeyboardInterrupt:
        print("interrupted: aborting the plan", flush=True)
        stop.set()
        finished.wait(link.settings.plan_timeout)
    finally:
        link.disconnect()
    if "error" in result:
        raise result["error"]
    out: PlanOutcome = result["outcome"]
    name = rm.STATE_NAMES.get(out.state, str(out.state))
    if out.done:
        print(f"plan {out.plan_id} done: {out.done_count} of {out.count} points sampled")
        return 0
    raise DeviceError(
        f"plan {out.plan_id} {name} after {out.done_count} of {out.count} points"
        + (f" (controller fault {out.fault})" if out.fault else "")
    )


def _simulate(args: argparse.Namespace) -> int:
    from hardware.ptycable import PtyCable
    from hardware.sim.controller import ControllerSettings, SimController

    arm, _station = _arm_table(args)
    if not (math.isfinite(args.seconds_per_point) and args.seconds_per_point > 0):
        raise InputError(
            f"--seconds-per-point must be a positive number, got {args.seconds_per_point}"
        )
    if not (math.isfinite(args.fault_hold) and args.fault_hold >= 0):
        raise InputError(f"--fault-hold must be 0 or more seconds, got {args.fault_hold}")
    cable = None
    port = args.port
    if port is not None and "://" not in port and port.startswith("/") and not os.path.exists(port):
        raise DeviceError(f"cannot serve the simulated controller on {port}: no such port")
    if port is None:
        cable = PtyCable()
        port = cable.b_path
    parity = "N" if cable is not None else arm.parity
    truck = None
    if args.truth is not None:
        from hardware.sim.probe_check import load_geometry

        truck = load_geometry(args.truth, args.site or args.truth.with_name("site.toml"))
    elif args.site is not None:
        raise InputError("--site goes with --truth (the simulated truck to check probes against)")
    settings = ControllerSettings(
        seconds_per_point=args.seconds_per_point,
        fault_hold_seconds=args.fault_hold,
        truck=truck,
        depth_block=not args.without_depth_block,
    )
    ctl = SimController(port, baudrate=arm.baud, parity=parity, unit=arm.unit, settings=settings)
    # a service manager's SIGTERM stops it as Ctrl-C does, so the pty folder goes too
    previous = signal.signal(signal.SIGTERM, signal.default_int_handler)
    try:
        try:
            ctl.start()
        except Exception as err:
            hint = (
                " (a Linux pseudo-terminal refuses even parity: use --parity N)"
                if parity == "E"
                else ""
            )
            raise DeviceError(
                f"cannot serve the simulated controller on {port}: {err}{hint}"
            ) from err
        _serve(ctl, arm, parity, args.seconds_per_point, cable, port)
    except KeyboardInterrupt:
        print("simulated controller stopped", flush=True)
    finally:
        signal.signal(signal.SIGTERM, previous)
        ctl.stop()
        if cable is not None:
            cable.close()
    return 0


def _serve(ctl: Any, arm: Any, parity: str, seconds: float, cable: Any, port: str) -> None:
    """Say where to connect, then print each change of the controller's state until Ctrl-C."""
    from hardware.arm import registers as rm

    where = cable.a_path if cable is not None else f"the other end of {port}"
    older = "" if ctl.model.settings.depth_block else ", older map without the DEPTH block"
    print(
        f"simulated arm controller, unit {arm.unit}, {arm.baud} baud, parity {parity}, "
        f"{seconds:g} s per point{older}",
        flush=True,
    )
    print(f"connect truckloc to: {where}", flush=True)
    if cable is not None:
        print(f"  e.g. truckloc arm send RESULT.json --port {cable.a_path} --parity N", flush=True)
    print("Ctrl-C stops it", flush=True)
    last: tuple[int, ...] = ()
    while True:
        with ctl.model.lock:
            ctl.model.advance()
            r = ctl.model.regs
            now = (r[rm.STATE], r[rm.DONE_COUNT], r[rm.ACK_PLAN], r[rm.FAULT])
        if now != last:
            print(
                f"state {rm.STATE_NAMES.get(now[0], now[0])}, done {now[1]}, "
                f"plan {now[2]}, fault {now[3]}",
                flush=True,
            )
            last = now
        time.sleep(0.1)
