#!/usr/bin/env bash
# Extract the translatable strings into resources/i18n/awsapp_sl.ts and compile the .qm.
#
# Sources: every module of awsapp/gui (self.tr, QCoreApplication.translate,
# QT_TRANSLATE_NOOP) and the engine and records modules whose messages, labels and database
# reasons the GUI shows (marked with awsapp.engine.translatable.QT_TRANSLATE_NOOP). New
# strings arrive in the .ts as unfinished; translate them (Qt Linguist: pyside6-linguist, or any text editor), then
# run this again. Strings no longer in the code are dropped (-no-obsolete).
# Usage: bash installer/update-translations.sh
#   PYTHON=.venv/bin/python, or PYSIDE_BIN=<folder of pyside6-lupdate>, picks the tools;
#   I18N_DIR=<folder> works on the .ts files there instead (the tests check a copy).
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
BIN="${PYSIDE_BIN:-$(dirname "$("$PYTHON" -c 'import sys; print(sys.executable)')")}"
SOURCES=(awsapp/gui/*.py awsapp/engine/inputs.py awsapp/engine/targets.py awsapp/records/dates.py
         awsapp/records/conflict_fields.py awsapp/records/store.py awsapp/records/sqlite_driver.py
         awsapp/records/server.py)
OUT="${I18N_DIR:-resources/i18n}"
for lang in sl; do
    ts="$OUT/awsapp_${lang}.ts"
    "$BIN/pyside6-lupdate" -no-obsolete -locations none -source-language en \
        -target-language "$lang" "${SOURCES[@]}" -ts "$ts"
    "$BIN/pyside6-lrelease" "$ts" -qm "$OUT/awsapp_${lang}.qm"
done
