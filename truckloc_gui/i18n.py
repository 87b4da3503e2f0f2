"""Translations: the UI's strings go through tr(); one compiled .qm per language ships in
resources/i18n, chosen by the language preference (or the system locale) and switched while
the window runs. Refusal reasons and device errors carry a message id and figures (core.reasons)
and are said here in the operator's language; the CLI and the JSON keep the English."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QTranslator
from PySide6.QtGui import QFont, QFontDatabase
from PySide6.QtWidgets import QApplication

from core.reasons import REASONS, Reason

I18N_DIR = Path(__file__).resolve().parent.parent / "resources" / "i18n"
LANGUAGES = {"en": "English", "zh_CN": "简体中文"}
CJK_FONTS = ("WenQuanYi Micro Hei", "Noto Sans CJK SC", "Source Han Sans SC", "Microsoft YaHei")
REASON_CONTEXT = "Reasons"  # the catalogue's context of the registered messages
FIGURE_CONTEXT = "Figures"  # words quoted as figures: panel and device names
# figures quoted from a file as they stand there (a path, a key, a value, a header's word): a
# value "side" or "grid" in a site file is not the panel or the pattern of that name
VERBATIM_FIGURES = frozenset(
    {
        "path", "where", "key", "table", "value", "close", "known", "choices", "first", "got",
        "side", "rear", "file_pattern", "coords", "inside", "suffix", "error_type", "text",
        "fmt", "names", "field", "pcd_type", "data", "dtype", "keyword", "missing", "shape",
        "name", "other",
    }
)  # fmt: skip


def resolve_language(preference: str) -> str:
    """The preference when set, else the system locale when we ship it, else English."""
    if preference in LANGUAGES:
        return preference
    system = QLocale.system().name()
    return system if system in LANGUAGES else "en"


def current_language() -> str:
    """The language the application's translators say (``en`` before any is installed)."""
    app = QCoreApplication.instance()
    return str(getattr(app, "_truckloc_language", "en")) if app is not None else "en"


def install_translators(app: QApplication, code: str) -> list[QTranslator]:
    """Put ``code``'s translators (truckloc's catalogue and Qt's own) in place of the ones
    installed before; Qt then sends every widget a LanguageChange. Returns the new ones."""
    for old in getattr(app, "_truckloc_translators", None) or []:
        app.removeTranslator(old)
    installed: list[QTranslator] = []
    if code != "en":
        ours = QTranslator(app)
        if ours.load(str(I18N_DIR / f"truckloc_{code}.qm")):
            app.installTranslator(ours)
            installed.append(ours)
        qt = QTranslator(app)
        if qt.load(f"qtbase_{code}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)):
            app.installTranslator(qt)
            installed.append(qt)
    app._truckloc_translators = installed  # type: ignore[attr-defined]
    app._truckloc_language = code if installed or code == "en" else "en"  # type: ignore[attr-defined]
    _choose_font(app, code)
    return installed


def _choose_font(app: QApplication, code: str) -> None:
    """A CJK font for Chinese, the font the application started with otherwise."""
    base = getattr(app, "_truckloc_base_font", None)
    if base is None:
        base = app._truckloc_base_font = QFont(app.font())  # type: ignore[attr-defined]
    if code.startswith("zh"):
        families = set(QFontDatabase.families())
        for name in CJK_FONTS:
            if name in families:
                font = QFont(name)
                font.setPointSize(base.pointSize())
                app.setFont(font)
                return
    app.setFont(base)


def translate_message(msg_id: str | None, figures: dict[str, Any], english: str) -> str:
    """A registered message in the UI's language; ``english`` when the id is unknown, has no
    translation, or its translation does not take these figures."""
    template = REASONS.get(msg_id or "")
    if template is None:
        return english
    translated = QCoreApplication.translate(REASON_CONTEXT, template)
    if translated == template:
        return english
    said = {k: v if k in VERBATIM_FIGURES else _said_figure(v) for k, v in figures.items()}
    try:
        return translated.format(**said)
    except (KeyError, IndexError, ValueError):
        return english


def _said_figure(value: Any) -> Any:
    """A figure in the UI's language: a word from the figures' table, an error or a reason
    quoted in a message (a lost link's own cause) said in turn, several of them one by one."""
    if isinstance(value, str):
        return QCoreApplication.translate(FIGURE_CONTEXT, value)
    if isinstance(value, BaseException):
        return error_text(value)
    if isinstance(value, Reason):
        return translate_message(value.id, value.figures, value.text)
    if isinstance(value, tuple | list) and value and all(_quoted(v) for v in value):
        return QCoreApplication.translate(FIGURE_CONTEXT, "; ").join(
            str(_said_figure(v)) for v in value
        )
    return value


def _quoted(value: Any) -> bool:
    return isinstance(value, BaseException | Reason)


def refusal_text(result: Any) -> str:
    """Why a result was refused, in the UI's language (its English ``error`` as fallback)."""
    english = str(getattr(result, "error", None) or "")
    figures = getattr(result, "error_args", None) or {}
    return translate_message(getattr(result, "error_id", None), dict(figures), english)


def error_text(err: BaseException) -> str:
    """An error's message for a person, in the UI's language when it carries a message id."""
    english = str(err) or type(err).__name__
    return translate_message(getattr(err, "msg_id", None), getattr(err, "figures", {}), english)
