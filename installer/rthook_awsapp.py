"""PyInstaller runtime hook: runs in the frozen program before awsapp is imported.

pyvistaqt reads QT_API to pick the Qt binding; only PySide6 is bundled.

numba's `cache=True` kernels: nothing to set. In a frozen program numba keys its cache on
the executable (sys.frozen) and writes it to the user's own cache folder (~/.cache/numba,
%LOCALAPPDATA%\\numba, ~/Library/Caches/numba), never into the read-only bundle: the first
computation compiles the kernels once, every later start loads them. NUMBA_CACHE_DIR would
not help here: its locator needs the kernels' source file, and in the bundle a function's
file name is relative ("awsapp/engine/forward.py"), so numba skips that locator anyway.
"""

import os

os.environ.setdefault("QT_API", "pyside6")
