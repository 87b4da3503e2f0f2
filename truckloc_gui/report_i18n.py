"""The PDF report's translation: the texts of records.report_text in context "Report", kept in
resources/i18n/report_<lang>.ts/.qm like the window's own, and a translate function for
records.report (which knows no Qt) that needs no QApplication, so the command line uses it too.

``python -m truckloc_gui.report_i18n`` refreshes the .ts and compiles the .qm."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QTranslator

from records.report_text import all_texts
from truckloc_gui.i18n import I18N_DIR, LANGUAGES

# ruff: noqa: E501  (keys are the exact source strings)
CONTEXT = "Report"
ZH_CN: dict[str, str] = {
    "Grain truck sampling record": "粮食车辆扦样记录",
    "Run %d": "第 %d 次作业",
    "Station": "站点",
    "Time (UTC)": "时间 (UTC)",
    "Operator": "操作员",
    "Truck id": "车牌号/票号",
    "Decision": "决定",
    "Seed": "随机种子",
    "Site version": "场地文件版本",
    "Scan file": "扫描文件",
    "pruned": "已按保留期删除",
    "not kept": "未保留",
    "not given": "未填写",
    "PASS: the compartment was located and its points could be sampled": "合格：已定位车厢，可以在扦样点扦样",
    "REFUSED: %s": "拒绝：%s",
    "no result": "无结果",
    "Length": "长度",
    "Width": "宽度",
    "Top view": "俯视图",
    "site x (m)": "场地 x (m)",
    "site y (m)": "场地 y (m)",
    "height above ground (m)": "离地高度 (m)",
    "parking rectangle": "停车区",
    "compartment outline": "车厢轮廓",
    "safe zone": "安全区",
    "sampling points": "扦样点",
    "no scan file kept for this run: outline only": "此次作业未保留扫描文件：仅显示轮廓",
    "Sampling points": "扦样点",
    "x (m)": "x (m)",
    "y (m)": "y (m)",
    "surface (m)": "粮面 (m)",
    "depth limit (m)": "深度极限 (m)",
    "Arm": "机械臂",
    "no sampling points: the truck was not located": "无扦样点：未能定位车辆",
    "Station verification": "站点校验",
    "verified %s by %s against %s: deviation %.1f cm (limit %.1f cm); valid until %s": "%s 由 %s 用 %s 校验：偏差 %.1f cm（限值 %.1f cm）；有效期至 %s",
    "OVERDUE: the last passing verification (%s) expired on %s": "已过期：最近一次合格校验（%s）已于 %s 到期",
    "NOT VERIFIED: no passing verification before this run": "未校验：此次作业之前没有合格的校验",
    "not known: the report was made without the station's history": "未知：生成报告时没有站点历史记录",
    "Quality checks": "质量检查",
    "Check": "检查项",
    "Figure": "数值",
    "Limit": "限值",
    "Result": "结果",
    "ok": "通过",
    "did not pass": "未通过",
    "Quality figures": "质量数值",
    "Processing time %.2f s": "处理时间 %.2f 秒",
    "Inspector": "检验员",
    "Signature": "签名",
    "Page %d of %d": "第 %d 页，共 %d 页",
    "(continued)": "（续）",
    "sent": "已发送",
    "refused": "已拒绝",
    "aborted": "已中止",
    "failed": "未定位",
    "sampled": "已扦样",
    "not sampled": "未扦样",
    "fault %d": "故障 %d",
    "not sent": "未发送",
    "scanner returns per square degree": "扫描仪每平方度回波数",
    "side panel: points on its line": "侧板：直线上的点数",
    "side panel: share of points on its line": "侧板：直线上点的比例",
    "side panel: line RMS (m)": "侧板：直线均方根 (m)",
    "side panel: walk ends at the parking edge": "侧板：追踪止于停车区边缘",
    "side panel: covered share of its length": "侧板：长度覆盖比例",
    "side panel: bulge (m)": "侧板：鼓出 (m)",
    "rear panel: points on its line": "后板：直线上的点数",
    "rear panel: share of points on its line": "后板：直线上点的比例",
    "rear panel: line RMS (m)": "后板：直线均方根 (m)",
    "rear panel: walk ends at the parking edge": "后板：追踪止于停车区边缘",
    "rear panel: covered share of its length": "后板：长度覆盖比例",
    "rear panel: bulge (m)": "后板：鼓出 (m)",
    "corner off a right angle (degrees)": "角点偏离直角（度）",
    "length (m)": "长度 (m)",
    "width (m)": "宽度 (m)",
    "corners outside the parking rectangle (m)": "角点超出停车区 (m)",
    "side panel: points past its end": "侧板：端部之外的点",
    "rear panel: points past its end": "后板：端部之外的点",
    "front panel against the side's end (m)": "前板与侧板端部之差 (m)",
    "wall across the inside (m from the rear)": "车厢内横墙（距后板 m）",
    "wall facing the scanner inside (m from the rear)": "车厢内朝向扫描仪的墙（距后板 m）",
    "rear panel thickness (m)": "后板厚度 (m)",
    "rays through a located panel": "穿过已定位车板的射线",
}
TABLES = {"zh_CN": ZH_CN}


def window_language() -> str:
    """The language the running window shows: that of truckloc's installed translator."""
    from PySide6.QtCore import QCoreApplication

    app = QCoreApplication.instance()
    for translator in getattr(app, "_truckloc_translators", None) or []:
        if translator.language() in LANGUAGES:
            return str(translator.language())
    return "en"


def ts_path(code: str) -> Path:
    return I18N_DIR / f"report_{code}.ts"


def report_translator(code: str) -> Callable[[str], str]:
    """A translate function for records.report in ``code`` (identity for English); raises
    FileNotFoundError when the language's .qm is not shipped."""
    if code == "en":
        return lambda s: s
    if code not in LANGUAGES:
        raise ValueError(f"no report language {code!r}; use one of {', '.join(LANGUAGES)}")
    translator = QTranslator()
    qm = I18N_DIR / f"report_{code}.qm"
    if not translator.load(str(qm)):
        raise FileNotFoundError(f"the report's translation {qm} is missing")

    def translate(text: str) -> str:
        return translator.translate(CONTEXT, text) or text

    translate.translator = translator  # type: ignore[attr-defined]  (keep it alive)
    return translate


def build(code: str = "zh_CN") -> int:
    """Write report_<code>.ts from the report's texts and the table, lrelease the .qm; 1 when
    a text is untranslated."""
    from truckloc_gui.i18n_build import translate_messages
    from truckloc_gui.records_view.i18n_build import add_messages

    ts = ts_path(code)
    root = ET.Element("TS", version="2.1", language=code)
    add_messages(root, {CONTEXT: all_texts()})
    missing = translate_messages(root, TABLES[code])
    I18N_DIR.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(ts, encoding="utf-8", xml_declaration=True)
    lrelease = Path(sys.executable).parent / "pyside6-lrelease"
    subprocess.run([str(lrelease), str(ts)], check=True, capture_output=True)
    for m in missing:
        print(f"untranslated: {m!r}", file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(build())
