"""Translations: the UI's strings go through tr(); a compiled .qm per language ships in
resources/i18n, chosen by the language preference (or the system locale)."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QLibraryInfo, QLocale, QTranslator
from PySide6.QtGui import QFont, QFontDatabase
from PySide6.QtWidgets import QApplication

I18N_DIR = Path(__file__).resolve().parent.parent / "resources" / "i18n"
LANGUAGES = {"en": "English", "zh_CN": "简体中文"}
CJK_FONTS = ("WenQuanYi Micro Hei", "Noto Sans CJK SC", "Source Han Sans SC", "Microsoft YaHei")


def resolve_language(preference: str) -> str:
    """The preference when set, else the system locale when we ship it, else English."""
    if preference in LANGUAGES:
        return preference
    system = QLocale.system().name()
    return system if system in LANGUAGES else "en"


def install_translators(app: QApplication, code: str) -> list[QTranslator]:
    """Install truckloc's and Qt's own translators for ``code``; returns them (keep them alive)."""
    if code == "en":
        return []
    installed = []
    ours = QTranslator(app)
    if ours.load(str(I18N_DIR / f"truckloc_{code}.qm")):
        app.installTranslator(ours)
        installed.append(ours)
    qt = QTranslator(app)
    if qt.load(f"qtbase_{code}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
        app.installTranslator(qt)
        installed.append(qt)
    if code.startswith("zh"):
        families = set(QFontDatabase.families())
        for name in CJK_FONTS:
            if name in families:
                font = QFont(name)
                font.setPointSize(app.font().pointSize())
                app.setFont(font)
                break
    return installed
