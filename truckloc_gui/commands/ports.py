"""``truckloc ports``: the serial ports this computer has, so a technician finds the arm's and
the motor drive's adapters."""

from __future__ import annotations

import argparse

NAME = "ports"
HELP = "List the serial ports (RS-485/RS-232 adapters) this computer has."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--all", action="store_true", help="also list ports without a hardware id")


def run(args: argparse.Namespace) -> int:
    from serial.tools import list_ports

    ports = sorted(list_ports.comports(include_links=False), key=lambda p: p.device)
    if not args.all:
        ports = [p for p in ports if p.hwid and p.hwid != "n/a"] or ports
    if not ports:
        print(
            "no serial ports found (plug in the adapter; a pyserial URL such as "
            "socket://HOST:PORT also works as --port)"
        )
        return 0
    for p in ports:
        desc = p.description if p.description and p.description != "n/a" else ""
        hwid = p.hwid if p.hwid and p.hwid != "n/a" else ""
        print("  ".join(x for x in (p.device, desc, hwid) if x))
    return 0
