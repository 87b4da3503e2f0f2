"""Refresh the translation, the one build step: lupdate every UI source into the one .ts file
per language, add the texts lupdate cannot see (computed ones, the registered refusal reasons
and device messages), fill them from ``i18n_zh`` and compile the .qm with lrelease. Run after
changing a UI string or a message. (A subclass needs no copy of its base's texts: PySide6 looks
a text up under each class of the object's MRO.)"""

from __future__ import annotations

import importlib
import pkgutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from truckloc_gui.i18n import FIGURE_CONTEXT, I18N_DIR, REASON_CONTEXT
from truckloc_gui.i18n_zh import ZH_CN, ZH_CN_FIGURES, ZH_CN_REASONS

PACKAGE = Path(__file__).resolve().parent
SKIP = {"cli.py", "i18n_zh.py", "i18n_zh_reasons.py", "i18n_build.py"}
LANGUAGES = {"zh_CN": (ZH_CN, ZH_CN_REASONS, ZH_CN_FIGURES)}


def sources() -> list[Path]:
    files = [*PACKAGE.glob("*.py"), *PACKAGE.glob("*/*.py")]
    return sorted(p for p in files if p.name not in SKIP and p.parent.name != "commands")


def registered_messages() -> dict[str, str]:
    """Every registered message (core.reasons), from importing the modules that register them."""
    from core.reasons import REASONS

    for pkg in ("core", "hardware"):
        root = importlib.import_module(pkg)
        for info in pkgutil.walk_packages(root.__path__, pkg + "."):
            importlib.import_module(info.name)
    return dict(REASONS)


def computed_texts() -> dict[str, tuple[str, ...]]:
    """Texts the widgets pass to tr() from variables, which lupdate cannot see."""
    from records.report_text import all_texts
    from records.runs import DECISIONS
    from truckloc_gui.report_i18n import CONTEXT as REPORT
    from truckloc_gui.widgets.history_table import HistoryModel
    from truckloc_gui.widgets.settings_tab import METHOD_CONTEXT, method_labels

    return {
        METHOD_CONTEXT: method_labels(),
        "HistoryModel": tuple(HistoryModel.COLUMNS),
        "HistoryWidget": DECISIONS,
        REPORT: all_texts(),  # the PDF report's, which the records package cannot tr()
    }


def add_messages(root: ET.Element, texts: dict[str, tuple[str, ...]]) -> None:
    contexts = {c.findtext("name"): c for c in root.iter("context")}
    for name, texts_of in texts.items():
        ctx = contexts.get(name)
        if ctx is None:
            ctx = contexts[name] = ET.SubElement(root, "context")
            ET.SubElement(ctx, "name").text = name
        known = {m.findtext("source") for m in ctx.iter("message")}
        for source in texts_of:
            if source not in known:
                known.add(source)
                m = ET.SubElement(ctx, "message")
                ET.SubElement(m, "source").text = source
                ET.SubElement(m, "translation", type="unfinished")


def translate_messages(root: ET.Element, table: dict[str, str], context: str | None) -> list[str]:
    """Put ``table``'s text into every message (of ``context``, or of every other context);
    returns the sources it lacks."""
    missing = []
    for ctx in root.iter("context"):
        name = ctx.findtext("name")
        if (name == context) if context else name not in (REASON_CONTEXT, FIGURE_CONTEXT):
            for message in ctx.iter("message"):
                source = message.findtext("source") or ""
                tr = message.find("translation")
                assert tr is not None
                text = table.get(source)
                if text is None:
                    missing.append(source)
                    continue
                tr.attrib.pop("type", None)
                if message.get("numerus") == "yes":
                    for child in list(tr):
                        tr.remove(child)
                    ET.SubElement(tr, "numerusform").text = text
                    tr.text = None
                else:
                    tr.text = text
    return missing


def fill(ts: Path, code: str) -> list[str]:
    """Add the unseen texts to ``ts`` and write every known translation; returns the missing."""
    ui, reasons, figures = LANGUAGES[code]
    tree = ET.parse(ts)
    root = tree.getroot()
    add_messages(root, computed_texts())
    messages = registered_messages()
    # the table's own entries too, so reasons registered on another branch are ready
    add_messages(
        root, {REASON_CONTEXT: (*messages.values(), *reasons), FIGURE_CONTEXT: tuple(figures)}
    )
    missing = translate_messages(root, ui, None)
    missing += translate_messages(root, reasons, REASON_CONTEXT)
    missing += translate_messages(root, figures, FIGURE_CONTEXT)
    tree.write(ts, encoding="utf-8", xml_declaration=True)
    return missing


def build(code: str) -> int:
    """lupdate, fill, lrelease one language; 1 when a text is left untranslated."""
    bin_dir = Path(sys.executable).parent
    ts = I18N_DIR / f"truckloc_{code}.ts"
    I18N_DIR.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [str(bin_dir / "pyside6-lupdate"), *map(str, sources()), "-no-obsolete", "-ts", str(ts)],
        check=True,
    )
    missing = fill(ts, code)
    subprocess.run([str(bin_dir / "pyside6-lrelease"), str(ts)], check=True)
    for m in missing:
        print(f"untranslated ({code}): {m!r}", file=sys.stderr)
    return 1 if missing else 0


def main() -> int:
    return max(build(code) for code in LANGUAGES)


if __name__ == "__main__":
    sys.exit(main())
