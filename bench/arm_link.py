"""How long truckloc takes to write and read back (verify) a 32-point plan on the arm link, at
19200 and 115200 baud: the real ArmLink against the simulated controller over a pty pair whose
bridge takes a real RS-485 line's time per character (8E1: 11 bits). Prints numbers."""

from __future__ import annotations

import statistics
import time

import numpy as np

from hardware.arm import registers as rm
from hardware.arm.link import ArmLink, ArmSettings
from hardware.modbus_line import LineSettings
from hardware.ptycable import PtyCable
from hardware.sim.controller import ControllerSettings, SimController

RUNS = 5


def wire_bytes(count: int) -> int:
    """Bytes on the line for write + verify of ``count`` points (requests and responses)."""
    words = rm.POINT_WORDS * count
    total = 0
    for n in [min(120, words - i) for i in range(0, words, 120)] + [2]:  # points, PLAN_ID+COUNT
        total += (9 + 2 * n) + 8  # FC16 request + response
    for n in [2] + [min(120, words - i) for i in range(0, words, 120)]:  # read-backs
        total += 8 + (5 + 2 * n)  # FC3 request + response
    return total


def bench(baud: int) -> tuple[float, float, float]:
    with PtyCable(baud=baud, bits_per_char=11) as cable:
        ctl = SimController(
            cable.b_path, baudrate=baud, settings=ControllerSettings(seconds_per_point=0.01)
        ).start()
        line = LineSettings(cable.a_path, baudrate=baud, parity="N", timeout=1.0)
        link = ArmLink(ArmSettings(line, heartbeat_s=10.0))
        link.connect()
        mm = rm.points_to_mm(np.random.default_rng(0).uniform(-20, 20, (32, 3)))
        times = []
        for k in range(RUNS):
            t0 = time.perf_counter()
            link._write_verified(k + 1, mm)
            times.append(time.perf_counter() - t0)
        link.disconnect()
        ctl.stop()
    wire = wire_bytes(32) * 11 / baud
    return statistics.median(times), min(times), wire


def main() -> None:
    print(
        f"arm link: write + read-back verify of a 32-point plan ({wire_bytes(32)} bytes on "
        f"the line, {RUNS} runs, 11-bit characters)"
    )
    for baud in (19200, 115200):
        med, best, wire = bench(baud)
        print(
            f"  {baud:>6} baud: median {med * 1000:7.1f} ms  best {best * 1000:7.1f} ms  "
            f"(pure wire time {wire * 1000:6.1f} ms)"
        )


if __name__ == "__main__":
    main()
