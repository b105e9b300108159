"""Off-screen pictures are drawn on EGL, without the X server, and look as they did on X
(awsapp/envelope/offscreen.py: a failed X connection once ended a test worker in Xlib)."""

import os
import sys

import numpy as np
import pytest
import pyvista as pv

from awsapp.envelope import offscreen
from awsapp.envelope.scene import render_pixels


def _sockets() -> int:
    found = 0
    for fd in os.listdir("/proc/self/fd"):
        try:
            found += os.readlink(f"/proc/self/fd/{fd}").startswith("socket:")
        except OSError:  # the listing's own descriptor
            pass
    return found


def _draw(plotter) -> np.ndarray:
    try:
        plotter.set_background("white")
        plotter.add_mesh(pv.Sphere(radius=0.4), color="#0072B2", specular=0.3)
        plotter.add_mesh(pv.Cube(center=(0.5, 0.3, 0)), color="#E69F00", opacity=0.6)
        plotter.camera_position = [(2, 1.5, 3), (0, 0, 0), (0, 1, 0)]
        return render_pixels(plotter)
    finally:
        plotter.close()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="EGL is VTK's Linux window")
def test_the_picture_is_drawn_on_egl_with_no_x_connection():
    assert offscreen.egl_works()  # dev-setup.sh installs libegl1 and libegl-mesa0
    before = _sockets()
    plotter = offscreen.plotter((120, 90))
    assert plotter.ren_win.GetClassName() == offscreen.EGL_WINDOW
    assert "VTK_DEFAULT_OPENGL_WINDOW" not in os.environ  # only for that window's creation
    pixels = _draw(plotter)
    assert pixels.shape == (90, 120, 3) and (pixels < 200).any()  # something is drawn
    assert _sockets() == before  # no connection to an X server was opened on the way


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="compares with VTK's X window")
def test_egl_draws_the_pixels_the_x_window_drew():
    on_egl = _draw(offscreen.plotter((160, 120)))
    on_x = _draw(pv.Plotter(off_screen=True, window_size=[160, 120]))
    assert on_x.shape == on_egl.shape
    differs = np.abs(on_x.astype(int) - on_egl.astype(int)).max(axis=2) > 8
    assert differs.mean() < 0.002  # the same renderer (Mesa llvmpipe) behind both

