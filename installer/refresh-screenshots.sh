#!/usr/bin/env bash
# Refresh docs/screenshots/: the main window (the demo patient in English and Slovenian, a
# new patient's empty view; installer/window_screenshots.py grabs it with QScreen) and every
# page of the report (installer/report-screenshots.sh, pdftoppm). docs/window.md and
# docs/report.md show them. Run after a change to the window or the report; look at every
# PNG before committing it.
# Usage: bash installer/refresh-screenshots.sh
#   PYTHON=.venv/bin/python picks the interpreter; needs xvfb-run (xvfb) and pdftoppm
#   (poppler-utils). The window is grabbed on a 1440 x 960 virtual screen.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"
xvfb-run -a -s "-screen 0 1440x960x24" "$PYTHON" installer/window_screenshots.py docs/screenshots
PYTHON="$PYTHON" xvfb-run -a -s "-screen 0 1440x960x24" bash installer/report-screenshots.sh
