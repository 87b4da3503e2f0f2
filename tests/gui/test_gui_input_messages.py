"""Bad input said in the operator's language: an empty parking rectangle after Locate says what
an operator can act on (a technician sets the ROI) and lights no operator button; scan and site
file errors carry message ids, so a Chinese window says them in Chinese while the CLI's English
stays word for word."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
from guihelpers import passing_sim, switch_language

from core.errors import ScanError, SiteError
from core.formats import load_cloud
from core.reasons import M_ROI_EMPTY
from core.site import load_site, save_site
from truckloc_gui.controllers.flow import Step
from truckloc_gui.errors_ui import user_message
from truckloc_gui.i18n_zh import ZH_CN
from truckloc_gui.widgets.operator_panel import PRIMARY_STYLE


def _empty_roi_window(window):  # type: ignore[no-untyped-def]
    _seed, sim = passing_sim()
    site = copy.deepcopy(sim.site)
    site.roi.corners = np.asarray(site.roi.corners, dtype=np.float64) + np.array([50.0, 50.0, 0.0])
    window.set_site(site)
    window.show_cloud(sim.cloud)
    window.flow.set_cloud(sim.cloud)
    return window


def _buttons(w):  # type: ignore[no-untyped-def]
    return [w.operator.scan_button, w.operator.locate_button, w.operator.next_button]


def test_empty_roi_after_locate_says_the_rectangle_and_who_sets_it(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    w = _empty_roi_window(window)
    w.operator.locate_button.click()
    qtbot.waitUntil(lambda: w.flow.step == Step.STOPPED, timeout=20_000)
    title, message = w.reporter.history[-1]
    assert title == "The parking rectangle does not cover this scan"
    assert "Technician mode → ROI" in message and "Correct the file" not in message
    assert "Technician mode → ROI" in w.operator.status_line.text()
    assert all(b.styleSheet() != PRIMARY_STYLE for b in _buttons(w))  # not "Next truck"
    switch_language(w, qtbot, "zh_CN")
    line = w.operator.status_line.text()
    assert line.startswith("定位失败：停车区域没有覆盖此次扫描"), line
    title, message = user_message(w.reporter.history and _roi_error(w))
    assert title == ZH_CN["The parking rectangle does not cover this scan"]
    assert "min_height" not in message and "高出地面 0.3 m 以上" in message, message
    switch_language(w, qtbot, "en")
    assert "parking rectangle does not cover this scan" in w.operator.status_line.text()


def _roi_error(w):  # type: ignore[no-untyped-def]
    from core.errors import InputError
    from core.locate import locate

    try:
        locate(w.flow.cloud, w.site)
    except InputError as err:
        assert err.msg_id == M_ROI_EMPTY
        assert str(err).startswith("the ROI holds no scan points higher than min_height = 0.3 m")
        return err
    raise AssertionError("the empty ROI was not refused")


def _bad_scans(tmp_path: Path) -> dict[str, Path]:
    header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 10\n"
    files = {
        "truncated": header + "HEIGHT 1\nPOINTS 10\nDATA ascii\n1 2 3\n",
        "garbage": "garbage not a cloud\n",
        "empty": "",
    }
    out = {}
    for name, text in files.items():
        out[name] = tmp_path / f"{name}.pcd"
        out[name].write_text(text)
    out["missing"] = tmp_path / "missing.pcd"
    return out


def _error(call):  # type: ignore[no-untyped-def]
    try:
        call()
    except (ScanError, SiteError) as err:
        return err
    raise AssertionError("no error")


def test_scan_file_errors_in_chinese_and_cli_english_kept(window, qtbot, tmp_path, english_after):  # type: ignore[no-untyped-def]
    scans = _bad_scans(tmp_path)
    errs = {k: _error(lambda p=p: load_cloud(p)) for k, p in scans.items()}
    english = {
        "truncated": f"{scans['truncated']}: truncated PCD: header says 10 points, file holds 1",
        "garbage": f"{scans['garbage']} is not a PCD file (it starts with 'garbage not a cloud')",
        "empty": f"{scans['empty']} is not a PCD file (it is empty)",
        "missing": f"{scans['missing']}: scan file not found",
    }
    assert {k: str(e) for k, e in errs.items()} == english
    switch_language(window, qtbot, "zh_CN")
    chinese = {
        "truncated": "PCD 文件不完整：文件头写明 10 个点，文件中只有 1 个",
        "garbage": "不是 PCD 文件（文件开头为 'garbage not a cloud'）",
        "empty": "不是 PCD 文件（文件为空）",
        "missing": "找不到扫描文件",
    }
    for key, err in errs.items():
        title, message = user_message(err)
        assert title == ZH_CN["Cannot use this input"]
        assert chinese[key] in message and english[key] not in message, message
    window.open_scan(scans["garbage"])  # the window's own Open: the dialog in Chinese
    qtbot.waitUntil(lambda: bool(window.reporter.history), timeout=10_000)
    assert chinese["garbage"] in window.reporter.history[-1][1]


def test_site_file_errors_in_chinese_and_cli_english_kept(window, qtbot, tmp_path, english_after):  # type: ignore[no-untyped-def]
    _seed, sim = passing_sim()
    good = tmp_path / "site.toml"
    save_site(sim.site, good)
    text = good.read_text()
    typo = tmp_path / "typo.toml"
    typo.write_text(text.replace("margin = ", "margn = ", 1))
    pattern = tmp_path / "pattern.toml"
    pattern.write_text(text.replace('pattern = "', 'pattern = "x', 1))
    err_typo = _error(lambda: load_site(typo))
    err_pattern = _error(lambda: load_site(pattern))
    assert str(err_typo).endswith(": sampling.margn: unknown key; did you mean 'margin'?")
    assert ", line " in str(err_typo)
    assert "sampling.pattern: must be one of 'random', 'stratified'" in str(err_pattern)
    switch_language(window, qtbot, "zh_CN")
    message = user_message(err_typo)[1]
    assert "行：sampling.margn：未知的键；是否应为 'margin'？" in message, message
    assert "unknown key" not in message
    assert "必须是 'random', 'stratified'" in user_message(err_pattern)[1]
    window.load_site(typo)  # no site in use: the next-action line says why, in Chinese
    assert "未知的键" in window.operator.status_line.text()
    switch_language(window, qtbot, "en")
    assert "unknown key" in window.operator.status_line.text()


def test_pyserial_text_comes_after_a_chinese_sentence(window, qtbot, english_after):  # type: ignore[no-untyped-def]
    from core.errors import DeviceDisconnected
    from hardware.modbus_line import M_PORT_FAILED

    detail = "[Errno 13] could not open port /dev/ttyUSB0: [Errno 13] Permission denied"
    err = DeviceDisconnected.of(
        M_PORT_FAILED, device="arm controller", port="/dev/ttyUSB0", detail=detail
    )
    assert str(err).startswith("arm controller: cannot open /dev/ttyUSB0: [Errno 13]")  # CLI
    switch_language(window, qtbot, "zh_CN")
    message = user_message(err, "机械臂")[1]
    lead, _, os_text = message.partition("系统信息：")
    assert "无法打开串口 /dev/ttyUSB0。请检查电缆和端口名称" in lead, message
    assert "Errno" not in lead and os_text.startswith(detail), message
