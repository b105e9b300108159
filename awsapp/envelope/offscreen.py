"""Off-screen plotters that need no X server where VTK can draw without one.

A picture for the report or a file is drawn in a window of its own. On Linux VTK's default
window is an X one (GLX) even off screen, so every picture opens a connection to the X
server. When that connection fails, VTK only warns ("bad X server connection") and goes on,
and the X error that follows ends the whole process in Xlib's default error handler:
`exit(1)`, without Python's exit or a traceback. CI saw exactly that twice, a test worker
that vanished while it built a report (issue 31; the log of 2026-12-22 has VTK's warning and
`BadAccess` in `X_GLXMakeCurrent`), and a clinic's print process would die the same way.

VTK's Linux wheel also carries an EGL window, which renders off screen through Mesa with no
X server and draws the same pixels (tests/test_envelope_offscreen.py). It is chosen
per window by VTK's `VTK_DEFAULT_OPENGL_WINDOW`, read when a render window is created, so
the on-screen window of the GUI keeps its X window. Where EGL cannot give a context (no
libEGL, another platform), the plotter is VTK's default one, as before.
"""

from __future__ import annotations

import functools
import os
import sys

import pyvista as pv

EGL_WINDOW = "vtkEGLRenderWindow"
_CHOICE = "VTK_DEFAULT_OPENGL_WINDOW"


@functools.cache
def egl_works() -> bool:
    """True where an EGL window can make an OpenGL context here (Linux with libEGL)."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        from vtkmodules.vtkRenderingOpenGL2 import vtkEGLRenderWindow
    except ImportError:
        return False
    probe = vtkEGLRenderWindow()
    probe.SetOffScreenRendering(1)
    try:
        return bool(probe.SupportsOpenGL())
    finally:
        probe.Finalize()


def plotter(window_size) -> pv.Plotter:
    """An off-screen pyvista plotter of `window_size` pixels, on EGL when egl_works().

    Only the GUI thread (or a process of its own) makes VTK windows, so setting the
    process's environment for the moment of the window's creation races with nothing."""
    if not egl_works():
        return pv.Plotter(off_screen=True, window_size=list(window_size))
    before = os.environ.get(_CHOICE)
    os.environ[_CHOICE] = EGL_WINDOW
    try:
        return pv.Plotter(off_screen=True, window_size=list(window_size))
    finally:
        if before is None:
            del os.environ[_CHOICE]
        else:
            os.environ[_CHOICE] = before
