"""Fuzz the measured-reach readers: mutated C3D, TRC and CSV files must each be read or
refused with a MeasuredFileError of one line, never a traceback, in bounded memory.

    python -m tests.fuzz.fuzz_readers --count 10000 [--seed 1] [--show 5]

Seeds are recordings written here (float C3D with and without analog, NUL-padded labels, a
scalar ANALOG:SCALE; TRC as OpenSim, OpenCap and comma-separated writers leave them; CSV)
and the public recordings committed in tests/data/recordings. Each case mutates one seed a
few times (bytes flipped or set to extremes, header words and parameter bytes set to 0 /
0xFFFF / 0x7FFF, spans cut, repeated or inserted, lines and cells of a text file replaced,
dropped or repeated, header values made absurd) and runs the reader, the placement (once
with the markers found from the file, once with a heading given) and the segment
measurement over it. tests/test_measured_fuzz.py runs a small count in CI.
"""

from __future__ import annotations

import argparse
import random
import resource
import sys
import tempfile
import time
import traceback
from pathlib import Path

import numpy as np

from awsapp.measured.placement import load_measured, segments_from_markers
from awsapp.measured.readers import MeasuredFileError, read_recording
from tests.measured_files import lab_subject, recordings_dir, write_c3d, write_trc

EXTREMES = (b"\x00\x00", b"\xff\xff", b"\xff\x7f", b"\x00\x80", b"\x01\x00", b"\x00\x01")
CELLS = ("", "nan", "NaN", "inf", "-inf", "1e999", "-1e308", "abc", "\x00", "9" * 400, "1,5",
         "\t", "0", "-0", "1e-320", " ", "🙂", "Frame#")
UNITS = ("mm", "furlong", "", "\x00\x00", "M", "metres", "-1", "mm" * 200)


def seeds(folder: Path, public: bool = True) -> list[Path]:
    """The files mutations start from: written here, and the committed public recordings
    under 200 kB unless `public` is False."""
    rng = np.random.default_rng(0)
    wrist = rng.normal([-30.0, 30.0, -10.0], 8.0, (40, 3))
    m = lab_subject(wrist, 21.0, 37.0)
    names = ["LWRA", "LWRB", "LSHO", "RSHO", "LELB", "LASI", "RASI"]
    body = np.stack([m["wrist"] + 1, m["wrist"] - 1, m["LSHO"], m["RSHO"],
                     (m["wrist"] + m["LSHO"]) / 2, m["LASI"], m["RASI"]], axis=1) * 10
    out = []
    for name, kw in (("plain.c3d", {}), ("analog.c3d", {"analog": 3}),
                     ("nul.c3d", {"nul_labels": True, "scalar_scale": True, "analog": 2}),
                     ("yup.c3d", {"up": "+Y"})):
        write_c3d(folder / name, names, body, **kw)
        out.append(folder / name)
    metres = body / 1000
    for name, kw in (("opensim.trc", {}), ("gaps.trc", {"gaps": 4}),
                     ("opencap.trc", {"first_line": "PathFileType  4\t(X/Y/Z) x.trc",
                                      "blank_after_axes": True}),
                     ("comma.trc", {"sep": ",", "first_line": "PathFileType,4,(X/Y/Z),x"})):
        write_trc(folder / name, names, metres, **kw)
        out.append(folder / name)
    csv = folder / "named.csv"
    header = ",".join(f"{n}_{a}_mm" for n in names for a in "xyz")
    csv.write_text(header + "\n" + "\n".join(",".join(f"{v:.2f}" for v in row.ravel())
                                             for row in body) + "\n")
    out.append(csv)
    if public:
        out += sorted(p for p in recordings_dir().iterdir()
                      if p.suffix in (".c3d", ".trc") and p.stat().st_size < 200_000)
    return out


def mutate_bytes(data: bytes, rng: random.Random) -> bytes:
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        if not b:
            b = bytearray(rng.randbytes(rng.randint(1, 600)))
        kind = rng.randrange(7)
        at = rng.randrange(len(b))
        if kind == 0:  # flip bytes anywhere
            for _ in range(rng.randint(1, 8)):
                b[rng.randrange(len(b))] = rng.randrange(256)
        elif kind == 1:  # a header word, or one of the parameter section's, to an extreme
            word = rng.randrange(min(len(b), 256 if rng.random() < 0.5 else 2048) // 2) * 2
            b[word:word + 2] = rng.choice(EXTREMES)
        elif kind == 2:  # truncate
            del b[rng.randrange(len(b)):]
        elif kind == 3:  # cut a span
            del b[at:at + rng.randint(1, 600)]
        elif kind == 4:  # repeat a span
            b[at:at] = b[at:at + rng.randint(1, 600)]
        elif kind == 5:  # insert noise
            b[at:at] = rng.randbytes(rng.randint(1, 64))
        else:  # a float of the data to NaN, inf or huge
            b[at:at + 4] = rng.choice([b"\x00\x00\xc0\x7f", b"\x00\x00\x80\x7f",
                                       b"\xff\xff\x7f\x7f", b"\x00\x00\x80\xbf"])
    return bytes(b)


def mutate_text(data: bytes, rng: random.Random) -> bytes:
    text = data.decode("utf-8", errors="replace")
    lines = text.split("\n")
    for _ in range(rng.randint(1, 4)):
        if not lines:
            lines = [""]
        kind = rng.randrange(6)
        i = rng.randrange(len(lines))
        sep = "\t" if "\t" in lines[i] else ","
        if kind == 0:  # a cell replaced
            cells = lines[i].split(sep)
            cells[rng.randrange(len(cells))] = rng.choice(CELLS)
            lines[i] = sep.join(cells)
        elif kind == 1:  # a line dropped or repeated
            if rng.random() < 0.5:
                del lines[i]
            else:
                lines[i:i] = [lines[i]] * rng.randint(1, 5)
        elif kind == 2:  # a header value made absurd
            j = rng.randrange(min(5, len(lines)))
            cells = lines[j].split(sep)
            cells[rng.randrange(len(cells))] = rng.choice(CELLS + UNITS + ("-1", "10000000"))
            lines[j] = sep.join(cells)
        elif kind == 3:  # cells added or removed in a line
            cells = lines[i].split(sep)
            if rng.random() < 0.5 and len(cells) > 1:
                del cells[rng.randrange(len(cells))]
            else:
                cells.insert(rng.randrange(len(cells) + 1), rng.choice(CELLS))
            lines[i] = sep.join(cells)
        elif kind == 4:  # the separator swapped
            lines[i] = lines[i].replace(sep, "," if sep == "\t" else "\t")
        else:
            return mutate_bytes("\n".join(lines).encode("utf-8"), rng)
    return "\n".join(lines).encode("utf-8")


def run_one(path: Path) -> str:
    """'read' or 'refused'; anything else raised propagates (a failure of the harness)."""
    outcome = "refused"
    for call in (lambda: read_recording(path),
                 lambda: load_measured(path, "left", 21.0, 60.0),
                 lambda: load_measured(path, "left", 21.0, 60.0, heading=12.0, up="+Z",
                                       per_frame=True),
                 lambda: segments_from_markers(path, "left")):
        try:
            call()
            outcome = "read"
        except MeasuredFileError as exc:
            message = str(exc)
            if "\n" in message or not message.strip():
                raise AssertionError(f"a refusal of more than one line: {message!r}") from None
    return outcome


def fuzz(count: int, seed: int = 1, public: bool = True) -> dict:
    """Run `count` cases; the tracebacks (at most 20 kept) and what the run cost.
    `public`: the public recordings join the written seeds."""
    rng = random.Random(seed)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    start = time.perf_counter()  # clock: not asserted (reported)
    tally = {"read": 0, "refused": 0}
    failures: list[str] = []
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        sources = [(p, p.read_bytes()) for p in seeds(folder, public)]
        case = folder / "case"
        for n in range(count):
            source, data = sources[n % len(sources)]
            text = source.suffix.lower() in (".trc", ".csv")
            mutated = mutate_text(data, rng) if text and rng.random() < 0.8 else \
                mutate_bytes(data, rng)
            path = case.with_suffix(source.suffix)
            path.write_bytes(mutated)
            try:
                tally[run_one(path)] += 1
            except Exception:  # noqa: BLE001 - what the harness is here to find
                failed += 1
                if len(failures) < 20:
                    failures.append(f"case {n} from {source.name}:\n{traceback.format_exc()}")
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {"cases": count, "tracebacks": failed, "failures": failures, **tally,
            "seconds": time.perf_counter() - start,  # clock: not asserted
            "peak_rss_mb": rss1 / 1024,
            "rss_growth_mb": (rss1 - rss0) / 1024, "seeds": len(sources)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--count", type=int, default=10_000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--show", type=int, default=3, help="tracebacks to print")
    args = p.parse_args(argv)
    out = fuzz(args.count, args.seed)
    for text in out["failures"][:args.show]:
        print(text, file=sys.stderr)
    print(f"{out['cases']} cases from {out['seeds']} seeds: {out['tracebacks']} tracebacks, "
          f"{out['read']} read, {out['refused']} refused; {out['seconds']:.0f} s; peak RSS "
          f"{out['peak_rss_mb']:.0f} MB (grew {out['rss_growth_mb']:.0f} MB)")
    return 1 if out["tracebacks"] else 0


if __name__ == "__main__":
    sys.exit(main())
