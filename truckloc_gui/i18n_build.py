"""Refresh the Simplified Chinese translation: lupdate the sources into the .ts file, fill in
the texts from ``i18n_zh`` and compile the .qm with lrelease (run after changing UI strings)."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

from truckloc_gui.i18n import I18N_DIR
from truckloc_gui.i18n_zh import ZH_CN

PACKAGE = Path(__file__).resolve().parent
SKIP = {"cli.py", "i18n_zh.py", "i18n_build.py"}


def sources() -> list[Path]:
    files = [
        *PACKAGE.glob("*.py"),
        *PACKAGE.glob("controllers/*.py"),
        *PACKAGE.glob("widgets/*.py"),
    ]
    return sorted(p for p in files if p.name not in SKIP)


def translate_messages(root: ET.Element, table: dict[str, str]) -> list[str]:
    """Put ``table``'s text into every message of a .ts tree; returns the sources it lacks."""
    missing = []
    for message in root.iter("message"):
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


def fill(ts: Path) -> list[str]:
    """Write every known translation into ``ts``; returns the sources left untranslated."""
    tree = ET.parse(ts)
    missing = translate_messages(tree.getroot(), ZH_CN)
    tree.write(ts, encoding="utf-8", xml_declaration=True)
    return missing


def build_translation(ts: Path, files: list[Path], fill_ts: Callable[[Path], list[str]]) -> int:
    """lupdate ``files`` into ``ts``, fill it, lrelease the .qm; 1 when a text is untranslated."""
    bin_dir = Path(sys.executable).parent
    I18N_DIR.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [str(bin_dir / "pyside6-lupdate"), *map(str, files), "-no-obsolete", "-ts", str(ts)],
        check=True,
    )
    missing = fill_ts(ts)
    subprocess.run([str(bin_dir / "pyside6-lrelease"), str(ts)], check=True)
    for m in missing:
        print(f"untranslated: {m!r}", file=sys.stderr)
    return 1 if missing else 0


def main() -> int:
    return build_translation(I18N_DIR / "truckloc_zh_CN.ts", sources(), fill)


if __name__ == "__main__":
    sys.exit(main())
