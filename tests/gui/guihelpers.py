"""Helpers shared by the GUI tests: small constructed clouds and clicks at 3-D points."""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
from PySide6.QtCore import QPoint, Qt

ARTIFACTS = Path(__file__).resolve().parents[2] / "artifacts"


def ground_and_box(spacing: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """A flat ground grid at z = -3 m (scanner frame) with a 10 x 2.5 x 2 m box on it."""
    gx, gy = np.meshgrid(np.arange(-4.0, 12.0, spacing), np.arange(-6.0, 10.0, spacing))
    ground = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, -3.0)])
    bx, bz = np.meshgrid(np.arange(2.0, 4.5, spacing), np.arange(-3.0, -1.0, spacing))
    box = np.column_stack([bx.ravel(), np.full(bx.size, -2.0), bz.ravel()])
    return np.vstack([ground, box]).astype(np.float32), ground.astype(np.float32)


def click_world(qtbot, view, point: np.ndarray) -> QPoint:  # type: ignore[no-untyped-def]
    """Click the rendered view where the 3-D ``point`` is drawn (VTK's own projection)."""
    view.render_now()
    ren = view.plotter.renderer
    ren.SetWorldPoint(float(point[0]), float(point[1]), float(point[2]), 1.0)
    ren.WorldToDisplay()
    x, y, _ = ren.GetDisplayPoint()
    height = view.plotter.GetRenderWindow().GetSize()[1]
    dpr = view.plotter.devicePixelRatioF()
    pos = QPoint(round(x / dpr), round((height - y) / dpr))
    qtbot.mouseClick(view.plotter, Qt.MouseButton.LeftButton, pos=pos)
    return pos


@functools.lru_cache(maxsize=4)
def passing_sim(truck: str = "table1-1", density: float = 0.3):  # type: ignore[no-untyped-def]
    """The first simulator seed whose 30 %-density scan (the lowest density the method is
    validated at) the method passes, within 0.3 m of the truth (the GUI tests are about the
    window, not the method's tuning, which moves while the method is worked on)."""
    from core.locate import locate
    from hardware.sim import make_scene, simulate_scan
    from hardware.sim.scene import LEGACY  # the flat load and old parking: a window test

    for seed in range(12):
        scene = make_scene(truck, seed=seed, **LEGACY)
        sim = simulate_scan(scene, density=density, seed=seed)
        r = locate(sim.cloud, sim.site)
        if r.ok and abs(r.length - sim.truth.length) < 0.3 and abs(r.width - sim.truth.width) < 0.2:
            return seed, sim
    raise AssertionError(f"the method passes none of 12 {truck} scans at density {density}")


def fast_station(seed: int = 0, density: float = 0.3):  # type: ignore[no-untyped-def]
    """The default simulated station, sped up for tests: 40x real time, low density, a fast arm."""
    from hardware.station import default_station_path, load_station

    st = load_station(default_station_path())
    st.sim.realtime = 40.0
    st.sim.density = density
    st.sim.seed = seed
    st.sim.load, st.sim.dark, st.sim.parking = "flat", "no", "legacy"  # as passing_sim pins
    st.sim.seconds_per_point = 0.1
    st.arm.poll_s = 0.02
    st.arm.heartbeat_s = 0.2
    st.arm.timeout = 0.15
    st.arm.backoff = 0.05
    st.arm.link_lost_timeout = 1.0
    return st


def dropping_scanner(station, after: int):  # type: ignore[no-untyped-def]
    """The simulated scanner whose link drops after ``after`` slices (a pulled LiDAR cable):
    the simulator has no such switch, so this subclass adds one."""
    from core.errors import DeviceDisconnected
    from hardware.protocols import DeviceState
    from hardware.sim.sim_scanner import SimScanner

    class DroppingScanner(SimScanner):
        def scan_slices(self, stop):  # type: ignore[no-untyped-def]
            for s in super().scan_slices(stop):
                if s.index >= after:
                    self._state = DeviceState.DISCONNECTED
                    raise DeviceDisconnected("the LiDAR stopped sending data (cable unplugged?)")
                yield s

    return DroppingScanner(station)


def switch_language(window, qtbot, code: str) -> None:  # type: ignore[no-untyped-def]
    """Pick ``code`` from the window's Language menu and wait until it is in force."""
    from truckloc_gui.i18n import current_language

    action = next(a for a in window.language_actions if a.data() == code)
    action.trigger()
    qtbot.waitUntil(lambda: window.language == code, timeout=5000)
    assert current_language() == code


def locate_passed(window, qtbot, cloud) -> None:  # type: ignore[no-untyped-def]
    """Show the cloud, press Locate and wait until the truck has passed its checks."""
    from truckloc_gui.controllers.flow import Step

    window.show_cloud(cloud)
    window.flow.set_cloud(cloud)
    window.operator.locate_button.click()
    qtbot.waitUntil(lambda: window.flow.step != Step.LOCATING, timeout=60_000)
    assert window.flow.step == Step.PASSED, window.flow.result.error
