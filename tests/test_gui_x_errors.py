"""An X protocol error is a line on stderr, not the end of the program (awsapp/x_errors.py:
Xlib's default handler calls exit(1), which ended CI's test processes while VTK drew)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from awsapp import x_errors

ROOT = Path(__file__).resolve().parent.parent
# a real X error: destroying a window that does not exist (BadWindow), then waiting for the
# server's answer, as VTK's GLX calls do
PROVOKE = """
import ctypes, sys
from awsapp import x_errors
installed = x_errors.keep_running_on_x_errors() if sys.argv[1] == "handler" else None
x = ctypes.CDLL("libX11.so.6")
x.XOpenDisplay.restype = ctypes.c_void_p
x.XOpenDisplay.argtypes = [ctypes.c_char_p]
x.XDestroyWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
x.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
display = x.XOpenDisplay(None)
x.XDestroyWindow(display, 0x7fffff)
x.XSync(display, 0)
print("went on", installed, x_errors.seen)
"""


def _provoke(mode: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-c", PROVOKE, mode], capture_output=True,
                          text=True, cwd=ROOT, env=env, timeout=120)


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of xvfb-run")
def test_an_x_error_is_reported_and_the_program_goes_on():
    proc = _provoke("handler")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["went", "on", "True", "[(3,", "4,", "0)]"]  # BadWindow
    assert proc.stderr == "awsapp: X error 3 in request 4.0 (reported and ignored)\n"


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of xvfb-run")
def test_without_the_handler_xlib_ends_the_process_as_ci_saw():
    proc = _provoke("none")
    assert proc.returncode == 1 and proc.stdout == ""
    assert "X Error of failed request:  BadWindow" in proc.stderr


def test_the_window_the_print_process_and_every_test_process_install_it():
    from awsapp.cli import report
    from awsapp.gui import app

    for module in (app, report):
        assert "keep_running_on_x_errors()" in Path(module.__file__).read_text(), module
    assert x_errors.keep_running_on_x_errors() == bool(os.environ.get("DISPLAY"))
