"""The operator's whole flow through the window's buttons: simulated scanner, the real arm link
to the simulated controller over a pty pair; the refuse path; devices that drop mid-step."""

from __future__ import annotations

import numpy as np
import pytest
from guihelpers import ArmRig, PacedSimScanner

from core.cloud import Cloud
from hardware.protocols import DeviceState
from truckloc_gui.controllers.arm import RefusedPlanError
from truckloc_gui.controllers.flow import Step

DENSITY = 0.05


@pytest.fixture(scope="module")
def sim():  # type: ignore[no-untyped-def]
    from hardware.sim import make_scene, simulate_scan

    scene = make_scene("table1-1", seed=2)
    return simulate_scan(scene, density=DENSITY, seed=1)


@pytest.fixture
def rig():  # type: ignore[no-untyped-def]
    r = ArmRig()
    yield r
    r.close()


def _assemble(slices, meta):  # type: ignore[no-untyped-def]
    return Cloud(
        xyz=np.concatenate([s.xyz for s in slices]),
        fields={"intensity": np.concatenate([s.intensity for s in slices])},
        metadata=meta,
    )


def _setup(window, sim, rig, *, fail_at=None, site=None):  # type: ignore[no-untyped-def]
    import copy

    site = copy.deepcopy(site or sim.site)
    site.arm.transform = np.eye(4)
    scanner = PacedSimScanner(sim.scene, density=DENSITY, fail_at=fail_at)
    window.set_devices(scanner, rig.link)
    window.scan_ctl.assemble = _assemble
    window.set_site(site)
    return scanner


def _scan(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    op = window.operator
    assert op.scan_button.isEnabled() and not op.send_button.isEnabled()
    op.scan_button.click()
    assert window.flow.step == Step.SCANNING and op.abort_button.isEnabled()
    qtbot.waitUntil(lambda: window.view.live_points > 0, timeout=10_000)
    qtbot.waitUntil(lambda: window.flow.step != Step.SCANNING, timeout=30_000)


def test_scan_locate_send_to_last_point(window, qtbot, sim, rig):  # type: ignore[no-untyped-def]
    _setup(window, sim, rig)
    _scan(window, qtbot)
    assert window.flow.step == Step.SCANNED
    assert len(window.flow.cloud) == len(sim.cloud)
    assert window.operator.scan_progress.value() == 1000
    window.operator.locate_button.click()
    qtbot.waitUntil(lambda: window.flow.step not in (Step.LOCATING,), timeout=60_000)
    result = window.flow.result
    assert window.flow.step == Step.PASSED, result.error
    assert "PASS" in window.operator.verdict.text()
    assert {"outline", "corners", "sampling"} <= window.view.overlay_names
    assert window.operator.send_button.isEnabled()
    window.operator.send_button.click()
    assert window.flow.step == Step.SENDING
    qtbot.waitUntil(lambda: window.flow.step != Step.SENDING, timeout=30_000)
    assert window.flow.step == Step.DONE
    n = len(result.sampling_points_arm)
    assert window.flow.done_count == n
    sampled = [p for p in rig.controller.model.sampled]
    assert len(sampled) == n
    sent_mm = np.round(np.asarray(result.sampling_points_arm) * 1000.0).astype(int)
    assert [tuple(p.mm) for p in sampled] == [tuple(r) for r in sent_mm]
    table = window.operator.points_table
    assert [table.item(i, 4).text() for i in range(n)] == ["sampled"] * n
    window.operator.next_button.click()
    assert window.flow.step == Step.READY and window.flow.cloud is None


def test_refused_result_cannot_be_sent(window, qtbot, sim, rig):  # type: ignore[no-untyped-def]
    import copy

    site = copy.deepcopy(sim.site)
    site.method.max_length = 5.0  # the 13 m truck is now out of range: refused
    _setup(window, sim, rig, site=site)
    window.show_cloud(sim.cloud)
    window.flow.set_cloud(sim.cloud)
    window.operator.locate_button.click()
    qtbot.waitUntil(lambda: window.flow.step != Step.LOCATING, timeout=60_000)
    assert window.flow.step == Step.REFUSED
    result = window.flow.result
    assert not result.ok and result.error
    assert "REFUSED" in window.operator.verdict.text()
    assert result.error in window.operator.verdict.text()
    assert not window.operator.send_button.isEnabled()
    with pytest.raises(RefusedPlanError):
        window.send_to_arm()
    with pytest.raises(RefusedPlanError):
        window.arm_ctl.send(result)
    assert rig.controller.model.starts == []


def test_scanner_disconnects_mid_scan(window, qtbot, sim, rig):  # type: ignore[no-untyped-def]
    _setup(window, sim, rig, fail_at=60)
    _scan(window, qtbot)
    assert window.flow.step == Step.STOPPED
    assert window.scan_ctl.state == DeviceState.DISCONNECTED
    title, message = window.reporter.history[-1]
    assert title == "Device disconnected" and "cable" in message.lower()
    assert "Traceback" not in message
    assert window.operator.next_button.isEnabled() and window.operator.scan_button.isEnabled()
    assert not window.operator.send_button.isEnabled()


def test_scan_abort(window, qtbot, sim, rig):  # type: ignore[no-untyped-def]
    _setup(window, sim, rig)
    window.operator.scan_button.click()
    qtbot.waitUntil(lambda: window.view.live_points > 0, timeout=10_000)
    window.operator.abort_button.click()
    qtbot.waitUntil(lambda: window.flow.step != Step.SCANNING, timeout=10_000)
    assert window.flow.step == Step.STOPPED and window.flow.cloud is None


def test_arm_disconnects_mid_plan(window, qtbot, sim, rig):  # type: ignore[no-untyped-def]
    _setup(window, sim, rig)
    window.show_cloud(sim.cloud)
    window.flow.set_cloud(sim.cloud)
    window.operator.locate_button.click()
    qtbot.waitUntil(lambda: window.flow.step != Step.LOCATING, timeout=60_000)
    assert window.flow.step == Step.PASSED, window.flow.result.error
    window.operator.send_button.click()
    qtbot.waitUntil(lambda: window.flow.done_count >= 1, timeout=10_000)
    rig.cable.pull()
    qtbot.waitUntil(lambda: window.flow.step != Step.SENDING, timeout=20_000)
    assert window.flow.step == Step.STOPPED
    title, message = window.reporter.history[-1]
    assert "Traceback" not in message
    assert window.arm_ctl.state in (DeviceState.DISCONNECTED, DeviceState.FAULT)
    assert window.operator.next_button.isEnabled() and not window.operator.send_button.isEnabled()
