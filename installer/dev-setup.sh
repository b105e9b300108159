#!/usr/bin/env bash
# Set up a development/run environment on a fresh Debian machine: the system libraries Qt's
# xcb platform and VTK need and PostgreSQL (whose throwaway cluster the clinic-server tests
# start; when root and missing), then a virtual environment .venv with AWS and its test
# tools. Safe to run again; it only installs what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

DEB_PACKAGES="xvfb xauth libxcb-icccm4 libxcb-keysyms1 libxcb-image0 libxcb-render-util0
libxcb-xinerama0 libxcb-xkb1 libxkbcommon-x11-0 libxcb-shape0 libxcb-randr0 libxcb-cursor0
poppler-utils libgl1 libegl1 fonts-dejavu-core postgresql"

missing=""
for p in $DEB_PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  if [ "$(id -u)" = "0" ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq $missing >/dev/null
  else
    echo "Please install these Debian packages first (as root):$missing" >&2
  fi
fi

PY=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# --no-compile: Python compiles a module when it is first imported; pip would compile all
# 6 951 files of the environment ahead, half of the install's 104 s of CPU (measured)
.venv/bin/python -m pip install -q --no-compile -e ".[test,installer,cluster]"
# numba compiles the engine's kernels into its cache once (116 s of one core, measured
# 2026-12-22), one process per core side by side, so the first computation of a fresh
# checkout does not wait for them
.venv/bin/python -m awsapp.engine.kernels
