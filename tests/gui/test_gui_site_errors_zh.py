"""A site file with a typo or a non-whole number, loaded in the Chinese window: the dialog says it
in Chinese, naming the file's key and line (no English sentence left), and says it again in
English after a switch while it is open; the CLI's English stays word for word. Other site and
scan file errors read in Chinese too. A screenshot of the Chinese dialog goes to artifacts/."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from guihelpers import ARTIFACTS, switch_language

from core.errors import InputError
from core.formats import load_cloud
from core.site import GroundConfig, RoiConfig, Site, load_site, save_site
from hardware.station import default_station_path, load_station
from truckloc_gui.errors_ui import user_message
from truckloc_gui.i18n_zh import ZH_CN

CJK = re.compile(r"[\u4e00-\u9fff]")
KEPT_WORDS = {"truckloc", "TOML", "PLY", "PCD"}  # names a Chinese technician reads as they are


def _site_file(folder: Path) -> Path:
    patch = np.array([[0.0, 0.0, -4.5], [2.0, 0.0, -4.5], [2.0, 15.0, -4.4], [0.0, 15.0, -4.4]])
    corners = np.array([[3.0, 0.7, -4.6], [7.5, 0.7, -4.8], [7.6, 19.7, -4.4], [3.2, 19.7, -4.2]])
    path = folder / "site.toml"
    save_site(Site(ground=GroundConfig(patch=patch), roi=RoiConfig(corners=corners)), path)
    return path


def _bad(folder: Path, name: str, old: str, new: str) -> tuple[Path, int]:
    """A copy of the good site with one edit, and the line the edit is on."""
    text = _site_file(folder).read_text()
    assert old in text, old
    path = folder / name
    path.write_text(text.replace(old, new, 1))
    line = text[: text.index(old)].count("\n") + 1
    return path, line


def _english_words(message: str, *quoted: str) -> list[str]:
    """Latin words left once the file's own words (its path, key names, quoted values) are out."""
    for q in quoted:
        message = message.replace(q, " ")
    message = re.sub(r"'[^']*'", " ", message)
    return [w for w in re.findall(r"[A-Za-z]{2,}", message) if w not in KEPT_WORDS]


def _open_dialog_text(window, qtbot, path: Path) -> tuple[str, str]:  # type: ignore[no-untyped-def]
    window.reporter.dialogs = True
    before = len(window.reporter.boxes)
    window.load_site(path)
    qtbot.waitUntil(lambda: len(window.reporter.boxes) > before, timeout=5000)
    box = window.reporter.boxes[-1][0]
    qtbot.waitExposed(box)
    return box.windowTitle(), box.text()


def _close_dialogs(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    for box, _err, _dev in list(window.reporter.boxes):
        box.done(0)
    qtbot.waitUntil(lambda: not window.reporter.boxes, timeout=5000)
    window.reporter.dialogs = False


def test_site_typo_and_non_whole_number_in_a_chinese_dialog(window, qtbot, tmp_path, english_after):  # type: ignore[no-untyped-def]
    typo, typo_line = _bad(tmp_path, "typo.toml", "margin = ", "margn = ")
    whole, whole_line = _bad(tmp_path, "whole.toml", "count = 5", "count = 2.5")
    english = {  # what the CLI prints, word for word
        typo: f"{typo}, line {typo_line}: sampling.margn: unknown key; did you mean 'margin'?",
        whole: f"{whole}, line {whole_line}: sampling.count: must be a whole number, got float 2.5",
    }
    for path, text in english.items():
        with pytest.raises(InputError) as caught:
            load_site(path)
        assert str(caught.value) == text

    switch_language(window, qtbot, "zh_CN")
    try:
        title, message = _open_dialog_text(window, qtbot, typo)
        assert title == ZH_CN["Cannot use this input"]
        said = f"{typo}，第 {typo_line} 行：sampling.margn：未知的键；是否应为 'margin'？"
        assert said in message, message
        assert _english_words(message, str(typo), "sampling.margn") == [], message

        title, message = _open_dialog_text(window, qtbot, whole)
        assert title == ZH_CN["Cannot use this input"]
        said = f"{whole}，第 {whole_line} 行：sampling.count：必须是整数，实际为小数 2.5"
        assert said in message, message
        assert _english_words(message, str(whole), "sampling.count") == [], message
        ARTIFACTS.mkdir(exist_ok=True)
        box = window.reporter.boxes[-1][0]
        assert box.grab().save(str(ARTIFACTS / "gui_site_error_zh.png"))

        switch_language(window, qtbot, "en")  # the open dialog is said again in English
        assert english[whole] in box.text()
    finally:
        _close_dialogs(window, qtbot)


def _site_cases(folder: Path) -> list[tuple[Path, str, str]]:
    """(bad site, its key or table as the message names it, the Chinese the message says)."""
    cases = [
        ("atleast", "count = 5", "count = 0", "sampling.count", "至少应为 1，实际为 0"),
        ("finite", "margin = 0.2", "margin = inf", "sampling.margin", "必须是有限的数字"),
        ("text", "margin = 0.2", 'margin = "wide"', "sampling.margin", "必须是数字，实际为文本"),
        ("toml", "margin = 0.2", "margin = = 0.2", "not valid TOML", "不是有效的 TOML 写法"),
        ("schema", "schema_version = 1", "schema_version = 9", "schema_version", "请升级"),
        ("patch", "patch = ", "patches = ", "ground.patches", "未知的键；是否应为 'patch'"),
    ]
    out = []
    for name, old, new, key, chinese in cases:
        path, _line = _bad(folder, f"{name}.toml", old, new)
        out.append((path, key, chinese))
    text = _site_file(folder).read_text()
    no_roi = folder / "no_roi.toml"
    no_roi.write_text(re.sub(r"\[roi\].*?(?=\n\[|\Z)", "", text, count=1, flags=re.S))
    out.append((no_roi, "[roi]", "缺少表 [roi]"))
    no_patch = folder / "no_patch.toml"
    no_patch.write_text(re.sub(r"patch = \[.*?\n\]\n", "", text, count=1, flags=re.S))
    out.append((no_patch, "[ground]", "缺少必需的键 'patch'"))
    return out


def test_other_site_and_scan_file_errors_read_in_chinese(window, qtbot, tmp_path, english_after):  # type: ignore[no-untyped-def]
    errors = []
    for path, key, chinese in _site_cases(tmp_path):
        with pytest.raises(InputError) as caught:
            load_site(path)
        assert caught.value.msg_id, f"{path.name}: no message id: {caught.value}"
        errors.append((caught.value, key, chinese))
    ply = tmp_path / "cut.ply"
    ply.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n")
    with pytest.raises(InputError) as caught:
        load_cloud(ply)
    assert str(caught.value) == f"{ply}: truncated PLY: header says 3 vertices, file holds 1"
    errors.append((caught.value, "", "PLY 文件不完整：文件头写明 3 个顶点，文件中只有 1 个"))
    station = tmp_path / "station.toml"
    station.write_text(
        default_station_path().read_text().replace("[motor]\n", "[motor]\nbaud_ = 2\n")
    )
    with pytest.raises(InputError) as caught:
        load_station(station)
    assert "[motor] baud_: unknown key; did you mean 'baud'? (known: " in str(caught.value)
    errors.append((caught.value, "[motor] baud_", "未知的键；是否应为 'baud'？（可用的键："))
    switch_language(window, qtbot, "zh_CN")
    for err, key, chinese in errors:
        message = user_message(err)[1]
        assert chinese in message and CJK.search(message), message
        if "TOML" not in chinese:  # a TOML error quotes its parser's own English, after 解析器信息
            known = str(getattr(err.figures.get("detail"), "figures", {}).get("known", "~"))
            left = _english_words(message, str(err.figures.get("path")), key, known)
            assert left == [], message
