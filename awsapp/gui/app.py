"""Start the desktop program: `awsapp` (no command) or `python -m awsapp`."""

from __future__ import annotations

import os
import sys


def start_patient(db):
    """The patient to open: the demo patient the first time (no stored patient yet),
    afterwards the most recently seen one."""
    from awsapp.records.demo import demo_patient
    from awsapp.records.store import DatabaseError

    if db is not None:
        try:
            stored = db.list_patients()
            if stored:
                return db.load_patient(stored[0].id)
        except (DatabaseError, LookupError):
            pass  # the window says what is wrong with the database at its first save
    return demo_patient()


def open_window(db, problem: str = "", path=None):
    """The main window as `awsapp` starts it: on the last patient (or the demo), or on the
    .aws file `path` opened as File ▸ Open opens it (the identity rules of `awsapp
    import`), with the cursor at the end of the Name field to go on typing."""
    from .main_window import MainWindow

    window = MainWindow(start_patient(db), db=db, no_database=problem)
    if problem:
        window.statusBar().showMessage(problem)
    window.resize(1400, 900)
    window.show()
    if path is not None:
        window.open_file(path)  # a file that cannot be opened says why and changes nothing
    window.activateWindow()
    window.header.name.setFocus()
    window.header.name.end(False)
    return window


def run(argv: list[str] | None = None, path=None) -> int:
    """Open the main window (on the .aws file `path`, if given) and run the Qt event loop;
    returns the exit status."""
    os.environ.setdefault("QT_API", "pyside6")
    from PySide6.QtGui import QIcon
    from PySide6.QtWidgets import QApplication

    from awsapp import x_errors
    from awsapp.paths import resource

    from . import i18n
    from .engine_prep import EnginePreparation
    from .main_window import open_database
    from .report_job import remove_stale_folders

    app = QApplication.instance() or QApplication(list(argv or sys.argv[:1]))
    x_errors.keep_running_on_x_errors()  # before the first 3-D view draws
    app.setApplicationName("AWS")
    app.setWindowIcon(QIcon(str(resource("icons", "awsapp.png"))))
    i18n.install(i18n.start_language())  # the setting, or AWS_LANG for this start
    remove_stale_folders()  # print folders of a program that died hold patients' data
    db, problem = open_database()
    window = open_window(db, problem, path)
    EnginePreparation(window).start()  # compiles the kernels on a fresh install, with progress
    try:
        return app.exec()
    finally:
        if db is not None:
            db.close()
