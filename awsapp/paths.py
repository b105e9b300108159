"""Where AWS finds its files: bundled resources, the user's data folder, the cache.

One helper for every path, so the same code works from a source checkout and from the
frozen (PyInstaller) bundle, where resources sit beside the executable in sys._MEIPASS.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path


def resources_dir() -> Path:
    """The `resources/` folder: in the bundle, or at the top of the source checkout."""
    frozen = getattr(sys, "_MEIPASS", None)
    if frozen:
        return Path(frozen) / "resources"
    return Path(__file__).resolve().parent.parent / "resources"


def resource(*parts: str) -> Path:
    """Path of a bundled resource, e.g. resource("fonts", "DejaVuSans.ttf")."""
    return resources_dir().joinpath(*parts)


def data_dir() -> Path:
    """The user's AWS data folder (database, backups); AWS_DATA_DIR overrides it."""
    env = os.environ.get("AWS_DATA_DIR")
    if env:
        path = Path(env)
    else:
        import platformdirs

        path = Path(platformdirs.user_data_dir("aws", "aws"))
    path.mkdir(parents=True, exist_ok=True, mode=0o700)
    return path


def has_display() -> bool:
    """Whether a window can open here: off Linux always; on Linux only with an X or Wayland
    display (an IT person's ssh session, a server, CI without xvfb-run have none)."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
