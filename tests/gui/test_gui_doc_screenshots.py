"""The docs' screenshots are made by the window's own code: located, refused and a technician's
preview, each the window's full size, each drawing its 3-D view."""

from __future__ import annotations

from PySide6.QtGui import QImage

from truckloc_gui.doc_screenshots import NAMES, SIZE, make_screenshots


def test_the_docs_screenshots_are_made(qapp, tmp_path):  # type: ignore[no-untyped-def]
    shots = make_screenshots(tmp_path)
    assert [p.name for p in shots] == list(NAMES)
    for path in shots:
        img = QImage(str(path))
        assert (img.width(), img.height()) == SIZE
        middle = {img.pixel(x, y) for x in range(500, 1100, 9) for y in range(150, 800, 9)}
        assert len(middle) > 40, f"{path.name}: the 3-D view is not drawn"  # empty GL: a few
