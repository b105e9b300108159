"""The demo patient's report read back: name, volumes, % of healthy, pictures, footer."""

from __future__ import annotations

import re

import pytest
from pypdf import PdfReader
from report_helpers import NAME, pdf_images, pdf_text

from awsapp import __version__, build_info
from awsapp.report.build import build_report
from awsapp.report.strings import UnknownLanguage

pytest_plugins = ("report_fixtures",)  # the session-wide demo_report fixture


def _line(text: str, start: str) -> str:
    """The volume table's row: it starts with the label and holds percentages."""
    lines = [ln for ln in text.splitlines() if ln.startswith(start) and " %" in ln]
    assert len(lines) == 1, f"no single volume row starting with {start!r}: {lines}"
    return lines[0]


@pytest.mark.slow(cpu_s=59)
def test_the_pdf_is_private_and_its_picture_folder_is_gone(demo_report):
    import os
    import stat
    import tempfile
    from pathlib import Path

    assert stat.S_IMODE(os.stat(demo_report["path"]).st_mode) == 0o600
    mine = [p for p in Path(tempfile.gettempdir()).glob("aws-report-*")
            if (p / "owner.pid").is_file() and (p / "owner.pid").read_text() == str(os.getpid())]
    assert mine == []  # removed when the report was done


def test_name_with_diacritics_round_trips(demo_report):
    assert NAME in demo_report["text"]
    assert "inštitut" in demo_report["text"]


def test_every_visit_volume_and_percent_of_healthy(demo_report):
    vh = demo_report["healthy"].volume_dm3
    for i, result in demo_report["results"].items():
        row = _line(demo_report["text"], f"V{i + 1} ")
        assert f" {result.volume_dm3:.1f} " in row
        assert f" {result.error_dm3:.2f} " in row
        assert f" {100 * result.volume_dm3 / vh:.0f} % " in row
        assert f" {vh - result.volume_dm3:.1f} " in row  # deficit in dm³
    healthy_row = _line(demo_report["text"], "Healthy ")
    assert f"{vh:.1f}" in healthy_row


def test_changes_since_first_and_previous(demo_report):
    v = [demo_report["results"][i].volume_dm3 for i in range(3)]
    row = _line(demo_report["text"], "V3 ")
    assert f"+{v[2] - v[0]:.1f} (+{100 * (v[2] - v[0]) / v[0]:.0f} %)" in row
    assert f"+{v[2] - v[1]:.1f} (+{100 * (v[2] - v[1]) / v[1]:.0f} %)" in row


def test_rom_table_has_every_visit_with_date_and_mode(demo_report):
    for i, visit in enumerate(demo_report["patient"].visits):
        row = [ln for ln in demo_report["text"].splitlines()
               if ln.startswith(f"V{i + 1} ") and " active " in ln][0]
        values = f"{visit.flexion} {visit.retroflexion} {visit.abduction} {visit.adduction}"
        assert values in row
        assert str(visit.date.year) in row


def test_footer_is_short_and_the_settings_are_in_the_technical_details(demo_report):
    """Every page: version, patient and date, page n of m, and nothing else; the settings
    and the build once, in the last section."""
    pages = PdfReader(str(demo_report["path"])).pages
    settings = demo_report["healthy"].settings.to_dict()
    build = build_info.current().build_id
    for n, page in enumerate(pages, start=1):
        text = page.extract_text()
        assert f"Page {n} of {len(pages)}" in text
        assert f"AWS {__version__}" in text
        assert f"{NAME} · DEMO-2004 · printed " in text
        if n < len(pages):
            assert "rotation_order" not in text and build not in text
            assert "What every figure of this report was computed with" not in text
    last = " ".join(pages[-1].extract_text().split())
    assert "Technical details" in last and f"AWS {__version__}, build {build}" in last
    for key, value in settings.items():
        if key != "body":
            assert f"{key} {value}" in last
    for key, value in settings["body"].items():
        shown = ("yes" if value else "no") if isinstance(value, bool) else value
        assert f"body.{key} {shown}" in last


def test_pictures_present_and_not_blank(demo_report):
    images = pdf_images(demo_report["path"])
    assert len(images) == 3 + 1  # a panel per visit and the newest against the healthy arm
    assert len({pixels.shape for pixels in images}) == 1  # one size: the same scale
    for pixels in images:
        assert min(pixels.shape[:2]) >= 300  # 4 cm at print resolution, not a thumbnail
        grey = pixels.mean(axis=2)
        assert grey.std() > 10
        assert (grey < 240).mean() > 0.05  # something drawn on the white background
        colourful = (pixels.max(axis=2).astype(int) - pixels.min(axis=2)) > 40
        assert colourful.mean() > 0.01  # the coloured envelopes, not only the grey body


def test_chart_and_sections_are_labelled(demo_report):
    text = demo_report["text"]
    assert "Volume over time" in text
    for plane in ("Frontal plane", "Sagittal plane", "Horizontal plane"):
        assert plane in text
    assert "lateral" in text and "anterior" in text and "superior" in text


def test_letter_with_chosen_visits_only_in_the_pictures(demo_report):
    path = build_report(demo_report["patient"], demo_report["base"] / "chosen.pdf", visits=[0, 2],
                        page_size="letter",
                        results={**demo_report["results"], "healthy": demo_report["healthy"]})
    box = PdfReader(str(path)).pages[0].mediabox
    assert (round(float(box.width)), round(float(box.height))) == (612, 792)
    text = pdf_text(path)
    # tables list every visit; the panels' captions only the chosen ones
    count = lambda label: len(re.findall(re.escape(label), text))  # noqa: E731
    assert count("V1 4 Jul 2002") == count("V2 19 Jul 2002") + 1
    assert count("V3 5 Aug 2002") == count("V2 19 Jul 2002") + 1
    assert "V3 against the healthy arm" in text
    assert len(pdf_images(path)) == 2 + 1


def test_unknown_language_and_bad_visit_leave_no_file(demo_report, tmp_path):
    with pytest.raises(UnknownLanguage, match="xx"):
        build_report(demo_report["patient"], tmp_path / "a.pdf", lang="xx")
    with pytest.raises(ValueError, match="no visit 4"):
        build_report(demo_report["patient"], tmp_path / "b.pdf", visits=[3])
    assert list(tmp_path.iterdir()) == []


def test_failed_report_keeps_the_old_file_and_no_temporaries(demo_report, tmp_path):
    target = tmp_path / "r.pdf"
    target.write_bytes(b"old")
    with pytest.raises(ValueError):
        build_report(demo_report["patient"], target, page_size="A3")
    assert target.read_bytes() == b"old"
    assert not [p for p in demo_report["base"].iterdir() if p.name.startswith(".report-")]


def test_a_shoulder_complex_patients_report_names_its_model(demo_report, tmp_path):
    """A patient kept with the 2007 model is reported with it, without --settings: the
    notes name the model and its paper, the footer every convention that ran."""
    patient = demo_report["patient"]
    patient = type(patient)(**{**vars(patient), "model": "shoulder-complex", "id": None})
    path = build_report(patient, tmp_path / "sc.pdf", training=False)
    text = " ".join(pdf_text(path).split())
    assert "the shoulder complex of Klopčar, Tomšič & Lenarčič, J. Biomech. 2007" in text
    for convention in ("model shoulder-complex", "rotation_order RR*RA*RF", "girdle middle",
                       "counting half-surface"):
        assert convention in text
    simplified = " ".join(demo_report["text"].split())
    assert "the simplified model of Klopčar & Lenarčič, Informatica 2004" in simplified
    # page 1 names the model in words with its paper
    first = " ".join(PdfReader(str(path)).pages[0].extract_text().split())
    assert "Model: shoulder complex, Klopčar et al. 2007." in first
    first = " ".join(PdfReader(str(demo_report["path"])).pages[0].extract_text().split())
    assert "Model: simplified model, Klopčar & Lenarčič 2004." in first
