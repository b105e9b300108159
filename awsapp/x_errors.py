"""An X protocol error is reported on stderr and the program goes on, instead of ending.

VTK draws the window's 3-D view, and the report's pictures where there is a display,
through Xlib and GLX. Xlib's default handler of an X error prints the request and calls
`exit(1)`: the whole program ends at once, unsaved work and all, without Python's exit or
a traceback. CI saw exactly that, test processes that ended with "X Error of failed
request: BadAccess ... X_GLXMakeCurrent" (issue 31): libglvnd refuses a GLX context to a
thread whose current context is an EGL one, and VTK makes its window an EGL one when its
connection to the X server fails. A failed X request spoils at most one picture or one
clean-up, so the handler installed here writes one line and returns. Qt's own connection
(xcb) has handlers of its own and is not affected; a lost connection to the X server
(Xlib's I/O error handler) still ends the program, as it must.
"""

from __future__ import annotations

import ctypes
import os
import sys


class _XErrorEvent(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("display", ctypes.c_void_p),
                ("resourceid", ctypes.c_ulong), ("serial", ctypes.c_ulong),
                ("error_code", ctypes.c_ubyte), ("request_code", ctypes.c_ubyte),
                ("minor_code", ctypes.c_ubyte)]


_HANDLER_TYPE = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(_XErrorEvent))
_installed = None  # the ctypes callback, kept alive for as long as Xlib may call it
seen: list[tuple[int, int, int]] = []
"""(error code, request code, minor code) of the first 100 X errors the handler took."""


def _report(_display, event) -> int:
    e = event.contents
    if len(seen) < 100:
        seen.append((e.error_code, e.request_code, e.minor_code))
    try:
        sys.stderr.write(f"awsapp: X error {e.error_code} in request {e.request_code}."
                         f"{e.minor_code} (reported and ignored)\n")
    except Exception:  # noqa: BLE001  (never raise into Xlib)
        pass
    return 0


def keep_running_on_x_errors() -> bool:
    """Install the handler in this process's Xlib (the one VTK uses); True if installed.
    Nothing to do without an X display or without libX11."""
    global _installed
    if _installed is not None:
        return True
    if not sys.platform.startswith("linux") or not os.environ.get("DISPLAY"):
        return False
    try:
        xlib = ctypes.CDLL("libX11.so.6")
    except OSError:
        return False
    xlib.XSetErrorHandler.restype = ctypes.c_void_p
    xlib.XSetErrorHandler.argtypes = [_HANDLER_TYPE]
    _installed = _HANDLER_TYPE(_report)
    xlib.XSetErrorHandler(_installed)
    return True
