"""Technician Settings -> Method parameters read like the Sampling rows above them: a plain
name with its unit in the window's language, the site file's key kept as the tooltip."""

from __future__ import annotations

from guihelpers import switch_language
from PySide6.QtWidgets import QFormLayout, QLabel

from truckloc_gui.i18n_zh import ZH_CN


def _rows(settings):  # type: ignore[no-untyped-def]
    form: QFormLayout = settings.method_form
    out = {}
    for r in range(form.rowCount()):
        label = form.itemAt(r, QFormLayout.ItemRole.LabelRole)
        field = form.itemAt(r, QFormLayout.ItemRole.FieldRole)
        if label is not None and isinstance(label.widget(), QLabel):
            out[field.widget().toolTip()] = label.widget().text()
    return out


def test_method_parameters_have_names_units_and_their_key_as_tooltip(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    settings = window.technician.settings
    rows = _rows(settings)
    assert set(rows) == {f"[method] {name}" for name in settings.method_fields}
    assert rows["[method] max_height"] == "Highest point kept above the ground (m):"
    assert rows["[method] max_corner_angle_error"] == "Largest corner angle error from 90° (°):"
    assert rows["[method] min_inlier_fraction"].endswith("(0..1):")
    raw = {k: v for k, v in rows.items() if v == k.removeprefix("[method] ").replace("_", " ")}
    assert raw == {}, f"labelled with the raw key: {raw}"
    switch_language(window, qtbot, "zh_CN")
    rows_zh = _rows(settings)
    assert rows_zh["[method] max_height"] == ZH_CN["Highest point kept above the ground (m):"]
    assert rows_zh["[method] max_height"].endswith(" (m)：")
    assert rows_zh["[method] ransac_iterations"] == "RANSAC 直线尝试次数："
