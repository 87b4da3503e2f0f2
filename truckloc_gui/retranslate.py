"""The language switched while the window runs: every text a widget shows (labels, buttons,
actions, menus, tabs, titles, tooltips, combo items, table headers) is found in the one
catalogue per language as what it was in the old language and set to what it is in the new
one, figures in formatted texts (``%s``, ``%d``, ``%.1f``, ``%n``) carried over. Texts that are
not in the catalogue (numbers, file names, ports) stay as they are."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import cache, partial
from pathlib import Path

from PySide6.QtCore import QModelIndex, QObject, Qt
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractItemView,
    QAbstractSpinBox,
    QComboBox,
    QGroupBox,
    QLabel,
    QLineEdit,
    QMenu,
    QTableWidget,
    QTabWidget,
    QWidget,
)

from truckloc_gui.i18n import I18N_DIR

PLACEHOLDER = re.compile(r"%(?:\d+|n|[-+ #0]*\d*(?:\.\d+)?[sdifgeEx])")


@dataclass
class Entry:
    """One catalogue message: its context and its text in every language (``en`` the source)."""

    context: str
    texts: dict[str, str] = field(default_factory=dict)


@dataclass
class Catalogue:
    """Every language's texts, indexed by each language's rendering for the reverse lookup."""

    exact: dict[tuple[str, str], list[Entry]] = field(default_factory=dict)
    patterns: dict[str, list[tuple[re.Pattern[str], Entry]]] = field(default_factory=dict)

    def add(self, entry: Entry) -> None:
        for lang, text in entry.texts.items():
            if not text:
                continue
            if PLACEHOLDER.search(text):
                if _literal(text):  # a bare "%s" would match every text
                    self.patterns.setdefault(lang, []).append((_pattern(text), entry))
            else:
                self.exact.setdefault((lang, text), []).append(entry)


def _literal(template: str) -> int:
    """How much of a template is its own words (the longer, the more specific the match)."""
    return len(PLACEHOLDER.sub("", template).strip(" :%()"))


def _pattern(template: str) -> re.Pattern[str]:
    parts = PLACEHOLDER.split(template)
    return re.compile("(.+?)".join(re.escape(p) for p in parts) + r"\Z", re.DOTALL)


def _fill(template: str, figures: tuple[str, ...]) -> str:
    it = iter(figures)
    return PLACEHOLDER.sub(lambda _m: next(it, ""), template)


@cache
def catalogue(i18n_dir: Path = I18N_DIR) -> Catalogue:
    """The shipped catalogues (truckloc_<lang>.ts), read once."""
    entries: dict[tuple[str, str], Entry] = {}
    for ts in sorted(i18n_dir.glob("truckloc_*.ts")):
        lang = ts.stem.removeprefix("truckloc_")
        for ctx in ET.parse(ts).getroot().iter("context"):
            name = ctx.findtext("name") or ""
            for m in ctx.iter("message"):
                source = m.findtext("source") or ""
                tr = m.find("translation")
                if tr is None or tr.get("type") in ("unfinished", "obsolete", "vanished"):
                    continue
                text = tr.findtext("numerusform") if m.get("numerus") == "yes" else tr.text
                entry = entries.setdefault((name, source), Entry(name, {"en": source}))
                entry.texts[lang] = text or ""
    cat = Catalogue()
    for entry in entries.values():
        cat.add(entry)
    for lang, found in cat.patterns.items():
        found.sort(key=lambda pe, lang=lang: -_literal(pe[1].texts[lang]))
    return cat


def say_again(text: str, old: str, new: str, contexts: tuple[str, ...] = ()) -> str:
    """``text`` shown in language ``old``, in language ``new``; unchanged when not known.
    ``contexts`` (the classes around the widget) choose between entries that read alike."""
    if not text or old == new:
        return text
    cat = catalogue()

    def best(entries: list[Entry]) -> Entry:
        return next((e for e in entries if e.context in contexts), entries[0])

    found = cat.exact.get((old, text))
    if found:
        return best(found).texts.get(new) or text
    for pattern, entry in cat.patterns.get(old, ()):
        m = pattern.match(text)
        if m is not None and new in entry.texts:
            figures = tuple(say_again(g, old, new, contexts) for g in m.groups())
            return _fill(entry.texts[new], figures)
    return text


def _contexts(obj: QObject) -> tuple[str, ...]:
    names: list[str] = []
    o: QObject | None = obj
    while o is not None:
        names.extend(c.__name__ for c in type(o).__mro__)
        o = o.parent()
    return tuple(dict.fromkeys(names))


def retranslate_tree(root: QWidget, old: str, new: str) -> int:
    """Say every text under ``root`` (itself included) again in ``new``; returns how many
    texts changed."""
    changed = 0

    def swap(get: object, put: object, ctx: tuple[str, ...]) -> None:
        nonlocal changed
        before = get()  # type: ignore[operator]
        after = say_again(before, old, new, ctx)
        if after != before:
            put(after)  # type: ignore[operator]
            changed += 1

    for obj in [root, *root.findChildren(QObject)]:
        ctx = _contexts(obj)
        if isinstance(obj, QAction):
            swap(obj.text, obj.setText, ctx)
            swap(obj.toolTip, obj.setToolTip, ctx)
            continue
        if not isinstance(obj, QWidget):
            continue
        swap(obj.windowTitle, obj.setWindowTitle, ctx)
        swap(obj.toolTip, obj.setToolTip, ctx)
        if isinstance(obj, QMenu):
            swap(obj.title, obj.setTitle, ctx)
        elif isinstance(obj, QAbstractButton | QLabel):
            swap(obj.text, obj.setText, ctx)
        elif isinstance(obj, QGroupBox):
            swap(obj.title, obj.setTitle, ctx)
        elif isinstance(obj, QLineEdit):
            swap(obj.placeholderText, obj.setPlaceholderText, ctx)
        elif isinstance(obj, QAbstractSpinBox):
            swap(obj.specialValueText, obj.setSpecialValueText, ctx)
            if hasattr(obj, "suffix"):
                swap(obj.suffix, obj.setSuffix, ctx)  # type: ignore[attr-defined]
        if isinstance(obj, QTabWidget):
            tabs = obj
            for i in range(tabs.count()):
                swap(partial(tabs.tabText, i), partial(tabs.setTabText, i), ctx)
        elif isinstance(obj, QComboBox):
            combo = obj
            for i in range(combo.count()):
                swap(partial(combo.itemText, i), partial(combo.setItemText, i), ctx)
        elif isinstance(obj, QTableWidget):
            for i in range(obj.columnCount()):
                item = obj.horizontalHeaderItem(i)
                if item is not None:
                    swap(item.text, item.setText, ctx)
        elif isinstance(obj, QAbstractItemView) and obj.model() is not None:
            model = obj.model()
            try:
                columns = model.columnCount(QModelIndex())
            except TypeError:  # a list model's columnCount is not public
                columns = 0
            if columns:  # a model that says its headers with tr() says them again
                model.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, columns - 1)
            obj.viewport().update()
    return changed
