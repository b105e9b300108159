"""Grab the main window as a therapist first sees it, for docs/screenshots/ (a developer's
tool run by installer/refresh-screenshots.sh, not part of the program): the demo patient
in English and in Slovenian once every result, the training and the figure are shown, and
a new patient's empty view. The records go to a database in a temporary folder; the result
cache is the user's, so a second run takes seconds instead of minutes.

Usage: python installer/window_screenshots.py OUT_FOLDER (under an X server, e.g.
xvfb-run -a -s "-screen 0 1440x960x24")."""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

SETTLE_S = 900


def _wait(app, done, seconds: float = SETTLE_S) -> None:
    end = time.monotonic() + seconds
    while not done():
        if time.monotonic() > end:
            raise SystemExit(f"the window did not settle within {seconds:.0f} s")
        app.processEvents()
        time.sleep(0.01)


def _grab(app, window, path: Path) -> None:
    """The window as the screen shows it (QScreen.grabWindow), after two quiet turns."""
    for _ in range(20):
        app.processEvents()
        time.sleep(0.02)
    pixmap = app.primaryScreen().grabWindow(window.winId())
    if pixmap.isNull() or not pixmap.save(str(path)):
        raise SystemExit(f"could not grab the window into {path}")
    print(f"{path}  {pixmap.width()} x {pixmap.height()}")


def main(out: Path) -> None:
    from PySide6.QtWidgets import QApplication

    from awsapp.gui import i18n
    from awsapp.gui.latency import settled
    from awsapp.gui.main_window import MainWindow
    from awsapp.records.database import Database
    from awsapp.records.demo import demo_patient

    out.mkdir(parents=True, exist_ok=True)
    app = QApplication.instance() or QApplication([])
    i18n.install("en")
    with tempfile.TemporaryDirectory(prefix="aws-screens-") as tmp:
        db = Database(Path(tmp) / "aws.sqlite3")
        window = MainWindow(demo_patient(), db=db)
        window.resize(1400, 900)  # the default size (awsapp.gui.app)
        window.show()
        try:
            def ready() -> bool:
                return settled(window) and window.training.reach_text() != ""

            _wait(app, ready)
            _grab(app, window, out / "window.png")
            window.set_language("sl")
            _wait(app, ready)
            _grab(app, window, out / "window-sl.png")
            window.set_language("en")
            window.new_patient()
            _wait(app, lambda: settled(window))
            _grab(app, window, out / "window-new-patient.png")
        finally:
            window.session.discard()
            window.close()
            db.close()


if __name__ == "__main__":
    main(Path(sys.argv[1]))
