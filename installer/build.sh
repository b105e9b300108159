#!/usr/bin/env bash
# Build the offline bundle: dist/awsapp/ (one folder, runs without Python) and the archive
# dist/awsapp-<version>-linux-x86_64.tar.gz that a clinic's IT person unpacks and installs
# with awsapp/install.sh.
#
#   bash installer/build.sh                # fresh virtual environment in build/installer/venv
#   bash installer/build.sh --python PY    # use PY's environment as it is (no venv, no pip)
#   bash installer/build.sh --gzip-level N # the archive's gzip level, 1-9 (default 6)
#
# The fresh environment gets exactly the lock file's versions and bytes
# (installer/requirements-linux-py311.txt, `pip install --require-hashes`; refresh it with
# `bash installer/lock.sh`), so two builds from one commit carry the same libraries and
# nothing from the developer's own environment ends up in the bundle. The bundle records
# them: resources/build.json (version, build id, commit, lock hash, every distribution's
# version, every file), resources/licences/ and sbom.cdx.json (CycloneDX, from the lock).
# PyInstaller's work files go to build/installer/pyinstaller; build/ and dist/ are ignored.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD="$ROOT/build/installer"
DIST="$ROOT/dist"
PYTHON=""
LOCK=installer/requirements-linux-py311.txt
LOCKED=no  # --python: that environment as it is, recorded as not installed from the lock
# gzip -6 makes the 790 MB folder a 269 MB archive in 76 s of CPU, -1 a 299 MB one in 29 s
# (measured 2026-12-22): a release keeps 6, the test suite's build (tests/test_installer.py)
# takes 1, since the archive's format and what unpacks it are the same
GZIP_LEVEL=6

while [ $# -gt 0 ]; do
  case "$1" in
    --python) PYTHON="$2"; shift 2 ;;
    --gzip-level)
      case "$2" in [1-9]) GZIP_LEVEL="$2" ;;
        *) echo "build.sh: --gzip-level takes 1 to 9, not '$2'" >&2; exit 2 ;; esac
      shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "build.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

start=$(date +%s)
# the commit it is built from, read before anything is built; a checkout with uncommitted
# changes is not that commit
COMMIT=$(git -C "$ROOT" rev-parse HEAD 2>/dev/null || echo unknown)
[ -z "$(git -C "$ROOT" status --porcelain 2>/dev/null)" ] || COMMIT="$COMMIT-dirty"
mkdir -p "$BUILD"
if [ -z "$PYTHON" ]; then
  rm -rf "$BUILD/venv"
  "${BASE_PYTHON:-python3}" -m venv "$BUILD/venv"
  PYTHON="$BUILD/venv/bin/python"
  "$PYTHON" -m pip install -q --require-hashes --no-deps -r "$ROOT/$LOCK"
  # AWS itself, for its metadata (which distributions it needs, awsapp/licences.py); its
  # build backend, setuptools, comes from the lock
  "$PYTHON" -m pip install -q --no-deps --no-index --no-build-isolation "$ROOT"
  LOCKED=yes
fi
if ! "$PYTHON" -c "import PyInstaller" 2>/dev/null; then
  echo "build.sh: PyInstaller is not installed for $PYTHON (pyproject.toml's 'installer'" \
       "extra: pyinstaller>=6)" >&2
  exit 1
fi
VERSION=$(cd "$ROOT" && "$PYTHON" -c "import awsapp; print(awsapp.__version__)")

rm -rf "$DIST/awsapp"
(cd "$ROOT" && "$PYTHON" -m PyInstaller --noconfirm --clean --log-level WARN \
    --workpath "$BUILD/pyinstaller" --distpath "$DIST" installer/awsapp.spec)

# VTK's and llvmlite's libraries come with their symbol tables (a third of their size);
# the program never needs them. Only these two: other wheels' libraries (numpy's OpenBLAS)
# are patched in ways `strip` breaks, which is why the spec keeps strip=False.
find "$DIST/awsapp/_internal/vtkmodules" "$DIST/awsapp/_internal/llvmlite" -type f \
    -name "*.so*" -exec strip --strip-unneeded {} +

# what installs the bundle goes into it, so the archive is all the IT person needs
install -m 755 "$ROOT/installer/linux/install.sh" "$DIST/awsapp/install.sh"
install -m 644 "$ROOT/installer/linux/awsapp.desktop" "$DIST/awsapp/awsapp.desktop"
install -m 644 "$ROOT/resources/icons/awsapp.png" "$DIST/awsapp/awsapp.png"
install -m 644 "$ROOT/installer/sbom-linux-py311.cdx.json" "$DIST/awsapp/sbom.cdx.json"
# what the bundle is made of, written last so its file list is complete: licences, then
# resources/build.json (versions, build id, every file)
"$PYTHON" "$ROOT/installer/manifest.py" --bundle "$DIST/awsapp" --lock "$ROOT/$LOCK" \
    --commit "$COMMIT" --locked "$LOCKED"

PLATFORM="$(uname -s | tr "[:upper:]" "[:lower:]")-$(uname -m)"  # linux-x86_64
ARCHIVE="$DIST/awsapp-$VERSION-$PLATFORM.tar.gz"
tar -C "$DIST" -cf - awsapp | gzip -"$GZIP_LEVEL" > "$ARCHIVE"
echo "bundle  $DIST/awsapp ($(du -sh "$DIST/awsapp" | cut -f1))"
echo "archive $ARCHIVE ($(du -sh "$ARCHIVE" | cut -f1))"
echo "built in $(( $(date +%s) - start )) s"
