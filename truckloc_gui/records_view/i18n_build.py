"""Refresh the records' Simplified Chinese translation (this package and records.widgets):
lupdate into resources/i18n/records_zh_CN.ts, fill from ``i18n_zh``, lrelease the .qm.
A separate file from the window's own translation, installed beside it by ``attach_records``."""

from __future__ import annotations

import copy
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from truckloc_gui.i18n import I18N_DIR
from truckloc_gui.i18n_build import build_translation, translate_messages
from truckloc_gui.records_view.i18n_zh import ZH_CN

PACKAGE = Path(__file__).resolve().parent.parent
TS = I18N_DIR / "records_zh_CN.ts"
# Qt looks strings up under the object's own class: a subclass needs its base's texts too.
# RecordsUi's mixins (past_runs, technician) call self.tr() as RecordsUi.
SUBCLASSES = {
    "VerificationDialog": ("WindowVerificationDialog",),
    "PastRuns": ("RecordsUi",),
    "TechnicianRecords": ("RecordsUi",),
}


def computed_texts() -> dict[str, tuple[str, ...]]:
    """Texts the widgets pass to tr() from variables, which lupdate cannot see."""
    from records.runs import DECISIONS
    from truckloc_gui.widgets.history_table import HistoryModel

    return {"HistoryModel": tuple(HistoryModel.COLUMNS), "HistoryWidget": DECISIONS}


def sources() -> list[Path]:
    files = [*PACKAGE.glob("records_view/*.py")]
    files += [PACKAGE / "widgets" / f"{n}.py" for n in ("history_table", "signin", "verification")]
    return sorted(p for p in files if not p.name.startswith("i18n"))


def fill(ts: Path) -> list[str]:
    """Write the translations into ``ts`` (and copy base contexts); returns the missing ones."""
    tree = ET.parse(ts)
    root = tree.getroot()
    add_messages(root, computed_texts())
    missing = translate_messages(root, ZH_CN)
    contexts = {c.findtext("name"): c for c in root.iter("context")}
    for base, subs in SUBCLASSES.items():
        if base not in contexts:
            continue
        for sub in subs:
            target = contexts.get(sub)
            if target is None:
                target = ET.SubElement(root, "context")
                ET.SubElement(target, "name").text = sub
            known = {m.findtext("source") for m in target.iter("message")}
            for m in contexts[base].iter("message"):
                if m.findtext("source") not in known:
                    target.append(copy.deepcopy(m))
    tree.write(ts, encoding="utf-8", xml_declaration=True)
    return missing


def add_messages(root: ET.Element, texts: dict[str, tuple[str, ...]]) -> None:
    contexts = {c.findtext("name"): c for c in root.iter("context")}
    for name, sources in texts.items():
        ctx = contexts.get(name)
        if ctx is None:
            ctx = ET.SubElement(root, "context")
            ET.SubElement(ctx, "name").text = name
        known = {m.findtext("source") for m in ctx.iter("message")}
        for source in sources:
            if source not in known:
                m = ET.SubElement(ctx, "message")
                ET.SubElement(m, "source").text = source
                ET.SubElement(m, "translation", type="unfinished")


def main() -> int:
    return build_translation(TS, sources(), fill)


if __name__ == "__main__":
    sys.exit(main())
