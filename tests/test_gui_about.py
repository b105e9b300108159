"""Help ▸ About, driven as a user would: version and build id, the models and their papers,
the data folder (its button opens it), the backups, and the licences of every library."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtGui import QDesktopServices

from awsapp import __version__, build_info, licences, paths
from awsapp.gui import i18n
from awsapp.records.database import Database
from tests.gui_support import close_window, make_window


def _about(qtbot, window):
    window.act_about.trigger()
    dialog = window.about
    qtbot.waitExposed(dialog)
    return dialog


def test_about_shows_build_models_folders_and_licences(qtbot, tmp_path, monkeypatch):
    db = Database(paths.data_dir() / "aws.sqlite3")
    window = make_window(qtbot, db=db)
    help_menu = [a.menu() for a in window.menuBar().actions() if a.text() == "&Help"][0]
    assert window.act_about in help_menu.actions()
    dialog = _about(qtbot, window)
    assert dialog.findChild(type(dialog.build), "title").text() == f"<b>AWS {__version__}</b>"
    assert dialog.build.text() == build_info.current().build_id
    models = dialog.models.text()
    assert "Informatica 28 (2004)" in models and "J. Biomech. 40 (2007) 86–91" in models
    assert dialog.folder.text() == str(paths.data_dir())
    assert dialog.backups.text() == str(db.backup_dir) == str(paths.data_dir() / "backups")

    opened = []
    monkeypatch.setattr(QDesktopServices, "openUrl", lambda url: opened.append(url) or True)
    qtbot.mouseClick(dialog.open_folder, Qt.MouseButton.LeftButton)
    assert [u.toLocalFile() for u in opened] == [str(paths.data_dir())]

    dialog.licences_button.click()
    shown = dialog.licence_dialog
    qtbot.waitExposed(shown)
    titles = [shown.list.item(i).text() for i in range(shown.list.count())]
    for name, dist in licences.bundled_distributions().items():
        assert f"{name} {dist.version}" in titles
    assert {"Qt-PySide6", "LGPL-3.0", "DejaVu fonts"} <= set(titles)
    shown.list.setCurrentRow(titles.index("Qt-PySide6"))
    assert "How to replace the Qt libraries" in shown.text.toPlainText()
    shown.reject()
    dialog.reject()
    close_window(window)
    db.close()


def test_about_in_slovenian_and_without_a_local_database(qtbot):
    i18n.install("sl")
    try:
        window = make_window(qtbot)  # no database: the backups would be in the data folder
        dialog = _about(qtbot, window)
        assert dialog.windowTitle() == "O programu AWS"
        assert "Poenostavljeni model" in dialog.models.text()
        assert dialog.backups.text() == str(paths.data_dir() / "backups")
        assert dialog.open_folder.text() == "Odpri"
        dialog.reject()
        close_window(window)
    finally:
        i18n.install("en")
