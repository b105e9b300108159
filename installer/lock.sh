#!/usr/bin/env bash
# Refresh the lock file the bundle is built from: every distribution the program and the
# installer need (pyproject.toml's dependencies plus its 'installer' extra), each pinned to one
# version with the sha256 of every file the index offers for it, so `pip install
# --require-hashes` (installer/build.sh) installs exactly these bytes or nothing.
#
#   bash installer/lock.sh                 # installer/requirements-linux-py311.txt
#   PYTHON=.venv/bin/python bash installer/lock.sh
#
# It also makes the SBOM the bundle ships (installer/sbom-linux-py311.cdx.json, CycloneDX
# 1.6, by cyclonedx-py from the lock). Both tools are for developers, not in the bundle:
# `pip install pip-tools cyclonedx-bom`.
#
# pip-compile resolves for the interpreter it runs under, so the committed file is for Linux
# x86_64 with Python 3.11. For Windows or macOS run the same script there (Git Bash on
# Windows) with the file name as argument: `bash installer/lock.sh
# installer/requirements-windows-py311.txt` (or -macos-); it writes the matching SBOM.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
OUT=${1:-installer/requirements-linux-py311.txt}
CUSTOM_COMPILE_COMMAND="bash installer/lock.sh" "$PY" -m piptools compile --quiet \
  --generate-hashes --extra installer --strip-extras --allow-unsafe \
  --no-emit-index-url --no-emit-find-links --upgrade -o "$OUT" pyproject.toml
SBOM="${OUT%.txt}"; SBOM="installer/sbom-${SBOM#installer/requirements-}.cdx.json"
"$PY" -m cyclonedx_py requirements --pyproject pyproject.toml --mc-type application \
  --output-reproducible --of JSON -o "$SBOM" "$OUT" 2>/dev/null
echo "lock.sh: $(grep -c '^[a-zA-Z0-9].*==' "$OUT") distributions pinned in $OUT; SBOM $SBOM"
