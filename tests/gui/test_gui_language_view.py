"""A language switch on a located truck: the 3-D camera stays where it was, the status bar and
every figure-built text (quality line, plan progress, status column, method parameter names,
the sampling pattern in a refusal) are said again in the new language, and the sampling table's
headers and status words are shown whole at 1600x960."""

from __future__ import annotations

import copy
import re

import numpy as np
import pytest
from guihelpers import ARTIFACTS, locate_passed, passing_sim, switch_language
from PySide6.QtWidgets import QApplication, QFormLayout, QLabel

from core.reasons import REASONS
from truckloc_gui.i18n import translate_message
from truckloc_gui.i18n_zh import ZH_CN, ZH_CN_REASONS

# words a Chinese operator reads as they are: units, abbreviations, names of things
KEPT_WORDS = {"ROI", "RANSAC", "mm", "m", "x", "y", "z", "RMS", "cm"}  # unit symbols stay symbols


def _located(window, qtbot):  # type: ignore[no-untyped-def]
    _, sim = passing_sim(density=0.3)
    site = copy.deepcopy(sim.site)
    site.arm.transform = np.eye(4)
    window.resize(1600, 960)
    window.set_site(site)
    locate_passed(window, qtbot, sim.cloud)
    window.view.render_now()
    return window.flow.result


def _camera(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    cam = window.view.plotter.renderer.GetActiveCamera()
    return np.array(
        [
            *cam.GetPosition(),
            *cam.GetFocalPoint(),
            *cam.GetViewUp(),
            cam.GetParallelScale(),
            cam.GetViewAngle(),
        ]
    )


def _english_words(text: str) -> list[str]:
    return [w for w in re.findall(r"[A-Za-z]+", text) if w not in KEPT_WORDS]


def test_language_switch_keeps_the_camera(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    _located(window, qtbot)
    before = _camera(window)
    switch_language(window, qtbot, "zh_CN")
    window.view.render_now()
    assert np.allclose(_camera(window), before), "the language switch moved the 3-D camera"
    assert "scale" in window.view.plotter.actors  # the ruler was drawn again, in Chinese
    ARTIFACTS.mkdir(exist_ok=True)
    assert window.grab().save(str(ARTIFACTS / "gui_located_zh.png"))
    switch_language(window, qtbot, "en")
    window.view.render_now()
    assert np.allclose(_camera(window), before)


def test_status_bar_said_again(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    english = "Not signed in: technician mode stays locked."
    window.statusBar().showMessage(window.tr(english), 5000)
    switch_language(window, qtbot, "zh_CN")
    assert window.statusBar().currentMessage() == ZH_CN[english]
    switch_language(window, qtbot, "en")
    assert window.statusBar().currentMessage() == english


def test_no_english_left_in_chinese(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    _located(window, qtbot)
    switch_language(window, qtbot, "zh_CN")
    op = window.operator
    settings = window.technician.settings
    form: QFormLayout = settings.method_form
    labels = [
        form.itemAt(r, QFormLayout.ItemRole.LabelRole).widget()
        for r in range(form.rowCount())
        if form.itemAt(r, QFormLayout.ItemRole.LabelRole) is not None
    ]
    assert len(labels) == len(settings.method_fields)
    shown = {
        "quality": op.quality_label.text(),
        "progress": op.arm_progress.text(),
        "pattern": settings.pattern.currentText(),
        **{f"status {i}": op.points_table.item(i, op.STATUS_COLUMN).text() for i in range(2)},
        **{f"header {c}": op.points_table.horizontalHeaderItem(c).text() for c in range(6)},
        **{f"method {lab.text()}": lab.text() for lab in labels if isinstance(lab, QLabel)},
    }
    left = {k: v for k, v in shown.items() if _english_words(v)}
    assert left == {}, f"still in English in zh_CN: {left}"
    assert op.arm_progress.text() == "0 / 5 个点"
    switch_language(window, qtbot, "en")
    assert op.arm_progress.text() == "0 of 5 points"
    assert op.points_table.item(0, op.STATUS_COLUMN).text() == "waiting"
    assert "side line RMS" in op.quality_label.text()


def test_pattern_in_a_refusal_said_in_chinese(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    import core.sampling_plan  # noqa: F401  (registers the sampling reasons)

    template = REASONS["sampling.no_surface"]
    english = template.format(point=5, pattern="stratified")
    switch_language(window, qtbot, "zh_CN")
    said = translate_message("sampling.no_surface", {"point": 5, "pattern": "stratified"}, english)
    assert said == ZH_CN_REASONS[template].format(point=5, pattern="分层随机")
    assert not _english_words(said)


@pytest.mark.parametrize("code", ["en", "zh_CN"])
def test_sampling_table_shown_whole(window, qtbot, english_after, code):  # type: ignore[no-untyped-def]
    _located(window, qtbot)
    if code != "en":
        switch_language(window, qtbot, code)
    QApplication.processEvents()
    table = window.operator.points_table
    header = table.horizontalHeader()
    metrics = header.fontMetrics()
    for c in range(table.columnCount()):
        text = table.horizontalHeaderItem(c).text()
        assert metrics.horizontalAdvance(text) + 6 <= header.sectionSize(c), f"{text!r} is cut"
        assert "z" not in text.split(" ")[0], "the ground z column is gone"
    assert header.length() <= table.viewport().width() + 1, "the table scrolls sideways"
    cells = table.fontMetrics()
    for r in range(table.rowCount()):
        for c in range(table.columnCount()):
            text = table.item(r, c).text()
            assert cells.horizontalAdvance(text) + 4 <= table.columnWidth(c), f"{text!r} elided"
    ARTIFACTS.mkdir(exist_ok=True)
    assert table.grab().save(str(ARTIFACTS / f"gui_sampling_table_{code}.png"))
