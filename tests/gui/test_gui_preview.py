"""Technician mode's live preview of the sampling settings on the last located truck: it follows
the form, shows a bad setting's reason on its row, is never sendable, and nothing reaches the
site file before Apply (which writes [sampling], comments kept) or after Cancel."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
from guihelpers import passing_sim

from core.locate import locate
from core.site import load_site, save_site
from records import list_audit

COMMENT = "# depot 7: sampling agreed with the inspectors"


@pytest.fixture
def located(window, tmp_path: Path):  # type: ignore[no-untyped-def]
    """The window with a passed truck, its site from a file with a comment, technician mode."""
    _, sim = passing_sim()
    path = tmp_path / "site.toml"
    site = copy.deepcopy(sim.site)  # the cached scene's site is shared with other tests
    site.sampling.pattern, site.sampling.count, site.sampling.seed = "stratified", 5, 11
    save_site(site, path)
    path.write_text(COMMENT + "\n" + path.read_text())
    window.set_site(load_site(path), path)
    window.show_cloud(sim.cloud)
    window.flow.set_cloud(sim.cloud)
    result = locate(sim.cloud, window.site)
    assert result.ok, result.error
    window._on_located(result)
    window.records.sign_in_with("Tess", "2468")
    window.unlock_technician = lambda: True
    window.toggle_technician()
    window.technician.setCurrentWidget(window.technician.settings)
    assert window.operator.send_button.isEnabled()
    return window, path, result


def _wait_preview(qtbot, w, rows: int) -> None:  # type: ignore[no-untyped-def]
    qtbot.waitUntil(
        lambda: (
            w.operator.previewing
            and not w.preview_ctl.busy
            and w.operator.points_table.rowCount() == rows
        ),
        timeout=15_000,
    )


def _column(table, col: int) -> list[str]:  # type: ignore[no-untyped-def]
    return [table.item(i, col).text() for i in range(table.rowCount())]


def test_the_preview_follows_the_count_and_is_never_sendable(located, qtbot):  # type: ignore[no-untyped-def]
    w, path, result = located
    before = path.read_text()
    real = _column(w.operator.points_table, 1)
    s = w.technician.settings
    s.count.setValue(8)
    _wait_preview(qtbot, w, 8)
    op = w.operator
    assert op.preview_banner.isVisible() and "PREVIEW" in op.preview_banner.text()
    assert _column(op.points_table, 0) == [f"P{i}" for i in range(1, 9)]
    assert set(_column(op.points_table, 3)) == {"preview"}
    assert not op.send_button.isEnabled()  # a preview is never sent
    assert "Apply or Cancel" in op.status_line.text()
    assert {"preview_points", "preview_zone"} <= w.view.overlay_names
    assert "sampling" not in w.view.overlay_names
    assert w.flow.result is result and len(result.sampling_points) == 5
    assert "8 point(s)" in s.preview_note.text()
    s.count.setValue(3)
    _wait_preview(qtbot, w, 3)
    assert path.read_text() == before  # nothing written before Apply
    s.cancel_button.click()
    assert s.count.value() == 5 and not op.previewing and not op.preview_banner.isVisible()
    assert _column(op.points_table, 1) == real
    assert op.send_button.isEnabled()
    assert op.status_line.text() == "Review the result, then press Send to arm."
    assert "sampling" in w.view.overlay_names and "preview_points" not in w.view.overlay_names
    assert path.read_text() == before
    assert w.reporter.history == []


def test_a_bad_fraction_is_said_on_its_row_not_in_a_dialog(located, qtbot):  # type: ignore[no-untyped-def]
    w, path, _ = located
    s = w.technician.settings
    s.pattern.setCurrentIndex(s.pattern.findData("custom"))
    problem = s.sampling.problems["positions"]
    assert problem.isVisible() and "positions" in problem.text()
    s.positions.setText("0.5 0.5; 0.2 1.4")
    assert problem.isVisible()
    assert problem.text() == "Position 2: fractions must lie within 0..1, got 0.2 1.4."
    assert not w.operator.send_button.isEnabled()
    assert "correct the setting" in s.preview_note.text()
    assert w.operator.points_table.rowCount() == 0  # no stale preview for a bad setting
    assert "preview_points" not in w.view.overlay_names
    s.positions.setText("0.5 0.5; 0.2 0.8")
    assert not problem.isVisible()
    _wait_preview(qtbot, w, 2)
    s.apply_button.click()  # a bad value is never applied: a valid one is
    assert load_site(path).sampling.positions == [(0.5, 0.5), (0.2, 0.8)]
    assert w.reporter.history == []


def test_apply_writes_the_sampling_table_keeping_the_comments(located, qtbot):  # type: ignore[no-untyped-def]
    w, path, result = located
    s = w.technician.settings
    s.probe_radius.setValue(0.5)  # wider than the margin: refused on its row
    assert s.sampling.problems["probe_radius"].isVisible()
    s.apply_button.click()
    assert load_site(path).sampling.probe_radius != 0.5 and w.site.sampling.probe_radius != 0.5
    s.probe_radius.setValue(0.06)
    s.count.setValue(7)
    _wait_preview(qtbot, w, 7)
    s.apply_button.click()
    text = path.read_text()
    assert text.startswith(COMMENT)
    saved = load_site(path).sampling
    assert (saved.count, saved.probe_radius, saved.pattern) == (7, 0.06, "stratified")
    assert w.site.sampling == saved
    changes = [(e.key, e.who) for e in list_audit(w.records.db) if e.action == "site-change"]
    assert sorted(changes) == [("sampling.count", "Tess"), ("sampling.probe_radius", "Tess")]
    assert (path.parent / "site.toml.bak").exists()
    # the located truck's own plan is back, sendable as it was planned
    assert not w.operator.previewing and w.operator.send_button.isEnabled()
    assert w.operator.points_table.rowCount() == len(result.sampling_points)
    assert "changed, not saved" not in w.site_status.text()


def test_pattern_names_are_said_in_the_language_the_form_opens_in(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    from guihelpers import switch_language

    from truckloc_gui.i18n_zh import ZH_CN_FIGURES
    from truckloc_gui.widgets.sampling_form import SamplingForm

    switch_language(window, qtbot, "zh_CN")
    form = SamplingForm()
    names = [form.pattern.itemText(i) for i in range(form.pattern.count())]
    assert names == [
        ZH_CN_FIGURES[n] for n in ("random", "stratified", "five-point", "grid", "custom")
    ]
    form.deleteLater()


def test_a_preview_on_a_refused_truck_does_not_offer_to_send_it(located, qtbot):  # type: ignore[no-untyped-def]
    import copy

    w, _path, _result = located
    refusing = copy.deepcopy(w.site)
    refusing.method.max_length = 3.0  # the compartment is out of range: refused
    refused = locate(w.flow.cloud, refusing)
    assert not refused.ok
    w._on_located(refused)
    w.technician.settings.count.setValue(8)
    _wait_preview(qtbot, w, 8)
    line = w.operator.status_line.text()
    assert "refused truck" in line and "cannot be sent" in line, line
    assert "send it" not in line
    assert not w.operator.send_button.isEnabled()


def test_every_bad_sampling_row_is_marked_at_once(located, qtbot):  # type: ignore[no-untyped-def]
    w, path, _ = located
    before = path.read_text()
    s = w.technician.settings
    rows = s.sampling.problems
    s.pattern.setCurrentIndex(s.pattern.findData("grid"))
    s.rows.setValue(8)
    s.columns.setValue(8)
    s.probe_radius.setValue(0.5)  # past the 0.2 m margin
    s.seed.setText("abc")
    shown = {k for k, label in rows.items() if label.isVisible()}
    assert shown == {"grid", "probe_radius", "seed"}, shown
    assert rows["grid"].text() == "A grid takes at most 32 points (rows x columns)."
    s.probe_radius.setValue(0.05)
    s.seed.setText("11")
    s.positions.setText("0.25 0.5; abc")  # left in a row the pattern does not use
    s.pattern.setCurrentIndex(s.pattern.findData("random"))
    s.count_table.setText("12: 5; 8: 3")
    shown = {k for k, label in rows.items() if label.isVisible()}
    assert shown == {"count_by_length", "positions"}, shown
    assert "8 m follows 12 m" in rows["count_by_length"].text()
    assert "Position 2 must be two numbers" in rows["positions"].text()
    assert "Not used by this pattern" in rows["positions"].text()
    s.count_table.setText("8: 3; 12: 5")  # the rows in use are good: the idle one does not block
    assert not rows["count_by_length"].isVisible() and rows["positions"].isVisible()
    _wait_preview(qtbot, w, 5)
    s.apply_button.click()
    applied = load_site(path).sampling
    assert applied.pattern == "random" and applied.positions is None
    assert path.read_text() != before


def test_the_preview_on_the_sites_own_settings_is_the_plan_locate_made(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Same points, outline, scan sampling and scanner position as locate's plan: a setting
    left as it is moves nothing."""
    import numpy as np

    import core.sampling_plan as plan_module
    from truckloc_gui.controllers.preview import plan_preview, roi_points

    calls: list[dict] = []
    real = plan_module.plan_sampling

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        calls.append(kwargs)
        return real(*args, **kwargs)

    _, sim = passing_sim()
    site = copy.deepcopy(sim.site)  # the cached scene's site is shared with other tests
    site.sampling.pattern, site.sampling.count, site.sampling.seed = "stratified", 6, 23
    monkeypatch.setattr("core.locate.plan_sampling", spy)
    result = locate(sim.cloud, site)
    assert result.ok, result.error
    monkeypatch.setattr(plan_module, "plan_sampling", spy)
    outcome = plan_preview(site, result, roi_points(sim.cloud, site, result))
    assert outcome.plan is not None, outcome.reason
    located = np.array([e["site"] for e in result.sampling])
    np.testing.assert_allclose(outcome.plan.points, located, atol=1e-6)
    assert outcome.plan.moved == [e["moved"] for e in result.sampling]
    by_locate, by_preview = calls
    assert by_preview["returns_per_deg2"] == by_locate["returns_per_deg2"]
    np.testing.assert_array_equal(by_preview["scanner"], by_locate["scanner"])
