# PyInstaller spec: the one-folder bundle dist/awsapp/ (run `bash installer/build.sh`).
#
# What PyInstaller cannot see by itself and this file adds:
# - resources/ (fonts, schema, help, icons, i18n translations), found through
#   awsapp.paths; Qt's own qt_sl.qm comes with PyInstaller's QtCore hook;
# - the VTK extension modules that other VTK modules load from C++ (object factories for
#   OpenGL rendering, text, interaction) and the Qt bridge pyvistaqt uses;
# - a runtime hook that picks the Qt binding (and explains where numba caches its kernels).
# And what it leaves out although PyInstaller's hooks would collect it (measured: docs/releases.md's
# "Bundle size"): Qt modules and plugins AWS never loads, Qt's translations other than
# Slovenian, pillow's AVIF codec, and VTK's parallel and flow-path filters.
import re
import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_submodules

HERE = Path(SPECPATH).resolve()
ROOT = HERE.parent
VERSION = re.search(r'__version__ = "(.+?)"', (ROOT / "awsapp" / "__init__.py").read_text())[1]


def awsapp_modules() -> list[str]:
    """Every module of the package, read from the source tree: the CLI imports its commands
    by name (importlib), which PyInstaller's analysis cannot follow."""
    package = ROOT / "awsapp"
    return [".".join(("awsapp", *path.relative_to(package).with_suffix("").parts))
            .removesuffix(".__init__") for path in sorted(package.rglob("*.py"))]


def pyvista_vtk_modules() -> list[str]:
    """The VTK modules pyvista imports lazily, by name (pyvista._vtk's tables), less the
    readers of foreign file formats AWS never opens. pyvista's own `from vtk import *`
    (for type checkers only) would otherwise pull in all of VTK, twice the bundle."""
    from pyvista import _vtk

    tables = (_vtk._CORE_MODULES | _vtk._PLOTTING_MODULES | _vtk._OPENGL_MODULES)
    return [f"vtkmodules.{name}" for name in sorted(tables)
            if f"vtkmodules.{name}" not in FOREIGN_VTK]


FOREIGN_VTK = [f"vtkmodules.{name}" for name in (
    "vtkIOCGNSReader", "vtkIOChemistry", "vtkIOEnSight", "vtkIOExodus", "vtkIOFLUENTCFF",
    "vtkIOHDF", "vtkIOInfovis", "vtkIOMINC", "vtkIOParallel", "vtkIOParallelExodus",
    "vtkIOSegY", "vtkIOXdmf2", "vtkIOIOSS", "vtkIONetCDF", "vtkDomainsChemistry",
    "vtkAcceleratorsVTKmCore", "vtkAcceleratorsVTKmDataModel", "vtkAcceleratorsVTKmFilters",
    "vtkGeovisCore", "vtkTestingRendering", "vtkWebCore", "vtkRenderingMatplotlib",
    "vtkFiltersParallel", "vtkFiltersParallelDIY2", "vtkFiltersParallelImaging",
    "vtkFiltersFlowPaths")]
"""VTK modules AWS does not use: foreign file formats, GPU accelerators, map projections,
testing, web serving, parallel (MPI-style) and flow-path filters."""

VTK_HIDDEN = [
    "vtkmodules.vtkRenderingOpenGL2",  # factory overrides: the actual render windows
    "vtkmodules.vtkRenderingFreeType",  # legend and label text
    "vtkmodules.vtkRenderingContextOpenGL2",
    "vtkmodules.vtkRenderingVolumeOpenGL2",
    "vtkmodules.vtkRenderingUI",  # the platform's render window interactor
    "vtkmodules.vtkInteractionStyle",  # the default trackball camera style
    "vtkmodules.vtkRenderingAnnotation",
    "vtkmodules.qt.QVTKRenderWindowInteractor",  # pyvistaqt's QtInteractor
    # numpy bridges; VTK registers Python overrides for some arrays here (the implicit
    # arrays of vtkConnectivityFilter come back as vtk_implicit_array classes), and
    # without them an array has no buffer and numpy_support fails
    *collect_submodules("vtkmodules.util"),
    *collect_submodules("vtkmodules.numpy_interface"),
]

EXCLUDES = [
    # other Qt bindings and GUI toolkits: PyInstaller refuses to bundle two Qt bindings
    "PyQt5", "PyQt6", "PySide2", "tkinter", "_tkinter", "wx", "gi",
    # never used by AWS, large: Qt's web engine, Qt 3D and QML/Quick
    "PySide6.QtWebEngineCore", "PySide6.QtWebEngineWidgets", "PySide6.QtWebEngineQuick",
    "PySide6.Qt3DCore", "PySide6.QtQuick", "PySide6.QtQml",
    # VTK's bridges to toolkits and servers AWS does not use
    "vtk", "vtkmodules.all", "vtkmodules.tk", "vtkmodules.wx", "vtkmodules.gtk",
    "vtkmodules.web", *FOREIGN_VTK,
    "trame", "IPython", "jupyter_client", "ipywidgets",
    # the test tools
    "pytest", "pytestqt", "_pytest",
    # Dask, pyproject's 'cluster' extra for `batch --scheduler`: researchers install it with
    # pip; the clinic's bundle says so when asked for a scheduler
    "dask", "distributed",
    # pillow's AVIF codec (5 MB of libavif): AWS reads and writes PNG only
    "PIL._avif", "PIL.AvifImagePlugin",
]

UNUSED_QT = (
    # Qt Quick/QML and the virtual keyboard that drags them in: AWS is a widgets program
    "libQt6Quick", "libQt6Qml", "libQt6VirtualKeyboard", "libqtvirtualkeyboardplugin",
    # platforms for embedded screens and VNC, input from raw devices, network status
    "libqeglfs", "libqlinuxfb", "libqvnc", "libqvkkhrdisplay", "libqminimalegl",
    "plugins/egldeviceintegrations/", "plugins/generic/", "plugins/networkinformation/",
    # image formats AWS never opens (it keeps PNG, SVG, ICO, JPEG)
    "libqtiff", "libqwebp", "libqtga", "libqwbmp", "libqicns", "libqgif",
)
"""Parts of a Qt file's path that mark it as not needed (neither the selftest nor a GUI run
loads them: LD_DEBUG=files, see docs/model.md)."""


def keep(entry) -> bool:
    """False for the Qt files of UNUSED_QT and Qt's translations other than Slovenian (the
    English texts are built into Qt)."""
    dest = entry[0].replace("\\", "/")
    if "PySide6/Qt/translations/" in dest:
        return dest.endswith("_sl.qm")
    return not any(part in dest for part in UNUSED_QT)

a = Analysis(
    [str(ROOT / "awsapp" / "__main__.py")],
    pathex=[str(ROOT)],
    datas=[(str(ROOT / "resources"), "resources")],
    hiddenimports=awsapp_modules() + pyvista_vtk_modules() + VTK_HIDDEN,
    runtime_hooks=[str(HERE / "rthook_awsapp.py")],
    excludes=EXCLUDES,
    noarchive=False,
)
a.binaries = [entry for entry in a.binaries if keep(entry)]
a.datas = [entry for entry in a.datas if keep(entry)]
pyz = PYZ(a.pure)
exe = EXE(
    pyz,
    a.scripts,
    [],
    exclude_binaries=True,
    name="awsapp",
    console=True,  # the same executable serves the command line (and --selftest)
    icon=str(ROOT / "resources" / "icons" / "awsapp.png"),
    strip=False,  # stripping breaks wheels' patchelf-ed libraries (numpy's OpenBLAS)
    upx=False,
)
coll = COLLECT(exe, a.binaries, a.datas, name="awsapp", strip=False, upx=False)

if sys.platform == "darwin":  # macOS: wrap the folder as AWS.app (see installer/macos/)
    app = BUNDLE(coll, name="AWS.app", icon=str(HERE / "macos" / "awsapp.icns"),
                 bundle_identifier="org.aws-clinic.awsapp",
                 info_plist={"CFBundleShortVersionString": VERSION,
                             "NSHighResolutionCapable": True})
