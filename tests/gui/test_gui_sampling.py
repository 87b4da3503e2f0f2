"""The plan's third dimension in the window: the sampling table gives each point's grain surface
and depth limit, and what stands on the load is drawn with its keep-out in the 3-D view."""

from __future__ import annotations

import numpy as np

from core.locate import locate
from hardware.sim import make_scene, simulate_scan


def test_obstacles_and_heights_are_shown(window, qtbot):  # type: ignore[no-untyped-def]
    sim = simulate_scan(make_scene("random", 9105, hard=("tarp-bows", "ladder")), density=0.3)
    window.set_site(sim.site)
    window.show_cloud(sim.cloud)
    result = locate(sim.cloud, sim.site)
    assert result.ok, result.error
    assert result.obstacles
    window._on_located(result)
    assert {"obstacles", "keep_out", "sampling"} <= window.view.overlay_names
    table = window.operator.points_table
    n = len(result.sampling)
    assert table.rowCount() == n
    headers = [table.horizontalHeaderItem(c).text() for c in range(table.columnCount())]
    assert headers[4:] == ["Surface (m)", "Limit (m)"]
    surface = [float(table.item(i, 4).text()) for i in range(n)]
    limit = [float(table.item(i, 5).text()) for i in range(n)]
    assert np.allclose(surface, result.sampling_surface_arm[:, 2], atol=1e-3)
    assert np.allclose(limit, result.sampling_depth_limit_arm[:, 2], atol=1e-3)
    assert all(d < s for s, d in zip(surface, limit, strict=True))


def test_a_past_run_shows_its_heights_too(window, qtbot, tmp_path):  # type: ignore[no-untyped-def]
    from core.site import render_site
    from records import record_run

    sim = simulate_scan(make_scene("random", 9105, hard=("tarp-bows", "ladder")), density=0.3)
    site = sim.site
    site.arm.transform = np.eye(4)
    window.set_site(site)
    result = locate(sim.cloud, site)
    assert result.ok, result.error
    db, _ = window.records.database()
    run_id = record_run(
        db, result, station="lane-7", site_text=render_site(site), decision="located",
        operator="op", keep_scan=False,
    )  # fmt: skip
    job = window.records.open_run(run_id)
    qtbot.waitUntil(job.isFinished, timeout=20_000)
    table = window.operator.points_table
    qtbot.waitUntil(lambda: table.rowCount() == len(result.sampling), timeout=10_000)
    surface = [float(table.item(i, 4).text()) for i in range(table.rowCount())]
    limit = [float(table.item(i, 5).text()) for i in range(table.rowCount())]
    assert np.allclose(surface, result.sampling_surface_arm[:, 2], atol=1e-3)
    assert np.allclose(limit, result.sampling_depth_limit_arm[:, 2], atol=1e-3)
