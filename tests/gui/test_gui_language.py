"""The window in the operator's language: switched from the menu while it runs (no restart),
a refusal said in Chinese from its reason id and figures (the result JSON keeps the English),
a device error the same, and back to English."""

from __future__ import annotations

import copy
import re

from guihelpers import ARTIFACTS, switch_language

from core.errors import DeviceTimeout
from core.reasons import REASONS
from truckloc_gui.controllers.flow import Step
from truckloc_gui.i18n_zh import ZH_CN, ZH_CN_FIGURES, ZH_CN_REASONS


def test_language_switches_live_from_the_menu(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    w = window
    assert w.operator.scan_button.text() == "Scan"
    history_title = w.records.dock.windowTitle()
    switch_language(w, qtbot, "zh_CN")
    assert w.operator.scan_button.text() == ZH_CN["Scan"]
    assert w.operator.send_button.text() == ZH_CN["Send to arm"]
    assert w.tech_action.text() == ZH_CN["Technician mode"]
    assert w.records.dock.windowTitle() == ZH_CN[history_title]
    assert w.operator.verdict.text() == ZH_CN["No result yet"]
    assert [a.isChecked() for a in w.language_actions] == [False, True]
    switch_language(w, qtbot, "en")
    assert w.operator.scan_button.text() == "Scan"
    assert w.tech_action.text() == "Technician mode"
    assert w.records.dock.windowTitle() == history_title


def test_refusal_shown_in_chinese_json_keeps_english(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    from core.locate import locate
    from hardware.sim import make_scene, simulate_scan

    w = window
    sim = simulate_scan(make_scene("table1-1", seed=0), density=0.3, seed=0)
    site = copy.deepcopy(sim.site)
    site.method.max_length = 5.0  # the 13 m truck is out of range: refused
    w.set_site(site)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    result = locate(sim.cloud, site)
    assert not result.ok and result.error_id in REASONS
    english = result.error
    said = {
        k: ZH_CN_FIGURES.get(v, v) if isinstance(v, str) else v
        for k, v in result.error_args.items()
    }
    chinese = ZH_CN_REASONS[REASONS[result.error_id]].format(**said)
    switch_language(w, qtbot, "zh_CN")
    w.flow.go(Step.LOCATING)
    w.locate_ctl.result.emit(result)
    assert w.flow.step == Step.REFUSED
    assert w.operator.verdict.text() == ZH_CN["REFUSED: %s"] % chinese
    assert chinese in w.operator.status_line.text() and english not in w.operator.status_line.text()
    assert result.to_json_dict()["error"] == english  # the CLI and the JSON keep English
    w.view.render_now()
    ARTIFACTS.mkdir(exist_ok=True)
    assert w.grab().save(str(ARTIFACTS / "gui_refused_zh.png"))
    switch_language(w, qtbot, "en")  # the reason is said again in English, not left in Chinese
    assert english in w.operator.verdict.text()
    assert english in w.operator.status_line.text()


def test_device_error_said_in_chinese(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    import hardware.modbus_line  # noqa: F401  (registers the device messages)
    from truckloc_gui.errors_ui import user_message

    err = DeviceTimeout.of(
        "device_no_answer", device="arm controller", timeout=0.5, port="/dev/ttyUSB0"
    )
    assert str(err) == "arm controller: no valid answer within 0.5 s on /dev/ttyUSB0"
    switch_language(window, qtbot, "zh_CN")
    title, message = user_message(err)
    assert title == ZH_CN["Device not answering"]
    assert "机械臂控制器：在 /dev/ttyUSB0 上 0.5 秒内没有有效应答" in message
    switch_language(window, qtbot, "en")
    assert "arm controller: no valid answer within 0.5 s" in user_message(err)[1]


def test_one_unit_style_in_chinese_banner_length_quality(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    from guihelpers import passing_sim

    from core.locate import locate

    w = window
    _seed, sim = passing_sim()
    w.set_site(sim.site)
    w.show_cloud(sim.cloud)
    w.flow.set_cloud(sim.cloud)
    switch_language(w, qtbot, "zh_CN")
    passed = locate(sim.cloud, sim.site)
    refusing = copy.deepcopy(sim.site)
    refusing.method.max_length = round(passed.length - 0.5, 1)
    refused = locate(sim.cloud, refusing)
    assert passed.ok and not refused.ok
    for result in (passed, refused):
        w.flow.go(Step.LOCATING)
        w.locate_ctl.result.emit(result)
        shown = [w.operator.verdict.text(), w.operator.length_label.text()]
        shown += [w.operator.width_label.text(), w.operator.quality_label.text()]
        assert not any("米" in t for t in shown), shown  # m, as the reasons and tables say
        assert re.match(r"^\d+\.\d\d m", w.operator.length_label.text())
    assert re.search(r"\d+\.\d\d m ", w.operator.verdict.text())
