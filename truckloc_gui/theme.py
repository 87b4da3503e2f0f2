"""A dark, high-contrast look for a control room: Fusion style with a dark palette."""

from __future__ import annotations

from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication

STYLE_SHEET = """
QGroupBox { font-weight: bold; border: 1px solid #4a5260; border-radius: 4px; margin-top: 10px; }
QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 4px; color: #9ecbff; }
QPushButton { padding: 6px 10px; border: 1px solid #5a6270; border-radius: 3px;
              background: #3a414c; }
QPushButton:hover:enabled { background: #465060; }
QPushButton:disabled { color: #6f7682; background: #2c3139; border-color: #3a414c; }
QProgressBar { border: 1px solid #4a5260; border-radius: 3px; text-align: center; height: 18px; }
QProgressBar::chunk { background: #1f6feb; }
QDockWidget::title { background: #2a3038; padding: 4px; font-weight: bold; }
QToolBar { spacing: 4px; border-bottom: 1px solid #3a414c; }
QStatusBar QLabel { padding: 1px 6px; }
"""


def apply_theme(app: QApplication) -> None:
    app.setStyle("Fusion")
    p = QPalette()
    roles = {
        QPalette.ColorRole.Window: "#23272e",
        QPalette.ColorRole.WindowText: "#e6e6e6",
        QPalette.ColorRole.Base: "#1b1f24",
        QPalette.ColorRole.AlternateBase: "#2a2f37",
        QPalette.ColorRole.ToolTipBase: "#2a2f37",
        QPalette.ColorRole.ToolTipText: "#e6e6e6",
        QPalette.ColorRole.Text: "#e6e6e6",
        QPalette.ColorRole.Button: "#343a44",
        QPalette.ColorRole.ButtonText: "#e6e6e6",
        QPalette.ColorRole.Highlight: "#1f6feb",
        QPalette.ColorRole.HighlightedText: "#ffffff",
        QPalette.ColorRole.Link: "#58a6ff",
    }
    for role, color in roles.items():
        p.setColor(role, QColor(color))
    for role in (
        QPalette.ColorRole.WindowText,
        QPalette.ColorRole.Text,
        QPalette.ColorRole.ButtonText,
    ):
        p.setColor(QPalette.ColorGroup.Disabled, role, QColor("#6f7682"))
    # a field's hint (the truck id's "registration or ticket number") readable on the dark base:
    # about 6:1 (4.5:1 when disabled), still apart from typed text
    for group in (QPalette.ColorGroup.Active, QPalette.ColorGroup.Inactive):
        p.setColor(group, QPalette.ColorRole.PlaceholderText, QColor("#9aa3ad"))
    p.setColor(QPalette.ColorGroup.Disabled, QPalette.ColorRole.PlaceholderText, QColor("#80889a"))
    app.setPalette(p)
    app.setStyleSheet(STYLE_SHEET)
