"""Issue 30: the report's pages as a reader sees them, in both languages. The demo patient
with a fourth row that holds only typed text (as a row typed into the window and left
invalid: dated today, no value) is rendered to PNG with pdftoppm and read back with pypdf:
one 3-D panel per visit and the deficit panel, the footer without settings, the technical
section last, the page count, nothing drawn outside the page's margins; the typed row is
never a visit."""

from __future__ import annotations

import dataclasses
import datetime as dt
import io
import subprocess

import numpy as np
import pytest
from PIL import Image
from pypdf import PdfReader
from report_helpers import pdf_text

from awsapp import __version__, build_info
from awsapp.records.patient import Visit
from awsapp.report.build import MARGIN, build_report
from awsapp.report.footer import FOOTER_HEIGHT
from awsapp.report.strings import STRINGS

pytest_plugins = ("report_fixtures",)  # the session-wide demo_report fixture

LANGS = ("en", "sl")
DPI = 50
TYPED = {"flexion": "abc", "abduction": "9o"}


def _flat(text: str) -> str:
    return " ".join(text.split())


@pytest.fixture(scope="module")
def reports(demo_report):
    """lang -> the PDF, its pages' PNGs and its texts, for the demo patient with the typed
    row, built with the demo report's results and cache."""
    patient = demo_report["patient"]
    patient = dataclasses.replace(patient, visits=patient.visits + [
        Visit(date=dt.date(2026, 12, 21), typed=dict(TYPED))])
    out = {}
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("AWS_CACHE_DIR", str(demo_report["base"] / "cache"))
        for lang in LANGS:
            pdf = build_report(patient, demo_report["base"] / f"pages-{lang}.pdf", lang=lang,
                               results={**demo_report["results"],
                                        "healthy": demo_report["healthy"]},
                               today=dt.date(2026, 12, 22))
            prefix = demo_report["base"] / f"pages-{lang}"
            subprocess.run(["pdftoppm", "-r", str(DPI), "-png", str(pdf), str(prefix)],
                           check=True, timeout=120)
            pngs = sorted(demo_report["base"].glob(f"pages-{lang}-*.png"))
            out[lang] = {"pdf": pdf, "pages": PdfReader(str(pdf)).pages, "pngs": pngs,
                         "text": pdf_text(pdf), "s": STRINGS[lang]}
    return out


def _placed_texts(page) -> list[tuple[float, float, str]]:
    """(x, y) in points of every text pypdf reads on the page, and the text."""
    found = []

    def visit(text, cm, tm, _font, _size):
        if text.strip():
            a, b, c, d, e, f = cm
            x = tm[4] * a + tm[5] * c + e
            y = tm[4] * b + tm[5] * d + f
            found.append((x, y, text.strip()))

    page.extract_text(visitor_text=visit)
    return found


@pytest.mark.slow(cpu_s=25)
@pytest.mark.parametrize("lang", LANGS)
def test_page_count_is_the_footers_and_the_rendered_pages(reports, lang):
    r = reports[lang]
    pages = len(r["pages"])
    assert len(r["pngs"]) == pages
    assert 3 <= pages <= 4  # page 1 tables and trend, the panels and sections, the rest
    for n, page in enumerate(r["pages"], start=1):
        assert r["s"]["footer_page"].format(page=n, pages=pages) in page.extract_text()


@pytest.mark.parametrize("lang", LANGS)
def test_the_footer_is_version_patient_date_and_page_only(reports, lang):
    r, s = reports[lang], reports[lang]["s"]
    pages = len(r["pages"])
    printed = "22 Dec 2026" if lang == "en" else "22. dec. 2026"
    for n, page in enumerate(r["pages"], start=1):
        footer = sorted(t for x, y, t in _placed_texts(page) if y < FOOTER_HEIGHT)
        assert footer == sorted([f"AWS {__version__}",
                                 s["footer_patient"].format(patient="Žiga Čebašek-Šuštar "
                                                            "Müller Øre · DEMO-2004",
                                                            date=printed),
                                 s["footer_page"].format(page=n, pages=pages)]), n


@pytest.mark.parametrize("lang", LANGS)
def test_settings_and_build_only_in_the_last_section(reports, lang):
    r, s = reports[lang], reports[lang]["s"]
    build = build_info.current().build_id
    *rest, last = [_flat(p.extract_text()) for p in r["pages"]]
    for text in rest:
        assert build not in text and s["technical_note"] not in text
        assert s["setting_names"]["rotation_order"] not in text
        assert s["body_names"]["trunk_width"] not in text
    after = last[last.index(s["technical_heading"]):]
    for key in ("tech_model", "tech_method", "tech_bound", "tech_settings", "tech_program"):
        assert s[key] in after, key
    assert s["model_names"]["simplified"] in after
    assert s["method_texts"]["continuum"] in after
    assert s["bound_texts"]["continuum"].format(nu=s["decimal"].join(("0", "10"))) in after
    assert build in after and s["body_names"]["head_center_y"] in after
    assert s["signature"] not in after  # the technical section comes after the signature


@pytest.mark.parametrize("lang", LANGS)
def test_one_panel_per_visit_and_the_deficit_one_all_the_same_size(reports, lang):
    r, s = reports[lang], reports[lang]["s"]
    images = [(n, image) for n, page in enumerate(r["pages"]) for image in page.images]
    assert len(images) == 3 + 1  # V1-V3 and V3 against the healthy arm; no V4
    assert len({n for n, _ in images}) == 1  # side by side on one page
    sizes = {Image.open(io.BytesIO(im.data)).size for _, im in images}
    assert len(sizes) == 1
    text = _flat(r["text"])
    captions = [f"V1 {'4 Jul 2002' if lang == 'en' else '4. jul. 2002'}",
                f"V2 {'19 Jul 2002' if lang == 'en' else '19. jul. 2002'}",
                f"V3 {'5 Aug 2002' if lang == 'en' else '5. avg. 2002'}",
                s["deficit_panel"].format(visit="V3",
                                          reference=s["reference_words"]["healthy"])]
    places = [text.index(c) for c in captions]
    assert places == sorted(places)


@pytest.mark.parametrize("lang", LANGS)
def test_nothing_is_drawn_outside_the_page_margins(reports, lang):
    r = reports[lang]
    margin_px = int(MARGIN / 72 * DPI) - 2
    bottom_px = int(4 / 25.4 * DPI)  # below the footer's text
    for png in r["pngs"]:
        pixels = np.asarray(Image.open(png).convert("L"))
        h, w = pixels.shape
        for band in (pixels[:, :margin_px], pixels[:, w - margin_px:],
                     pixels[:margin_px // 2, :], pixels[h - bottom_px:, :]):
            assert band.min() > 240, png.name  # white: nothing ran over the edge
        assert (pixels < 200).mean() > 0.01  # and the page is not blank
    for page in r["pages"]:
        width, height = float(page.mediabox.width), float(page.mediabox.height)
        for x, y, text in _placed_texts(page):
            assert MARGIN - 1 <= x <= width - MARGIN and 0 < y < height, text


@pytest.mark.parametrize("lang", LANGS)
def test_a_row_of_typed_text_only_is_not_a_visit(reports, lang):
    r, s = reports[lang], reports[lang]["s"]
    text, flat = r["text"], _flat(r["text"])
    v4 = [line for line in text.splitlines() if line.startswith("V4 ")]
    assert len(v4) == 1 and v4[0].startswith("V4 21")  # its typed row, nothing else
    invalid = s["typed_invalid"].format
    assert invalid(text="abc") in v4[0] and invalid(text="9o") in v4[0]
    assert text.index(s["not_computed_heading"]) < text.index("V4 21")
    assert s["not_computed"].format(label="V4", reason="").split("(")[0] in flat
    assert s["training_lead"].format(visit="V3", text="").split(":")[0] in flat
    assert s["deficit_panel"].format(visit="V4", reference="")[:6] not in flat


@pytest.mark.parametrize("lang", LANGS)
def test_page_one_names_the_model_and_what_the_numbers_mean(reports, lang):
    r, s = reports[lang], reports[lang]["s"]
    first = _flat(r["pages"][0].extract_text())
    assert s["reading_model"].format(model=s["model_short"]["simplified"]) in first
    for key in ("reading_volume", "reading_pct_healthy", "reading_deficit_healthy",
                "reading_bound"):
        assert s[key] in first, key


@pytest.mark.parametrize("lang", LANGS)
def test_training_ranks_only_the_measured_limits(reports, lang):
    r, s = reports[lang], reports[lang]["s"]
    lines = r["text"].splitlines()
    start = lines.index(s["training_heading"])
    end = next(i for i, line in enumerate(lines) if i > start and
               line.startswith(s["training_note"][:20]))
    table = lines[start:end]
    for field in ("flexion", "retroflexion", "abduction", "adduction", "external_rotation",
                  "internal_rotation"):
        assert any(f" {s['limit_names'][field]} " in f" {line} " for line in table), field
    for field in ("elbow_flexion", "elbow_extension"):  # the demo's elbow was not measured
        assert not any(s["limit_names"][field] in line for line in table), field
