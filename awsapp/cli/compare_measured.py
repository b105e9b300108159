"""`awsapp compare-measured`: measured wrist reach against the calculated workspace."""

from __future__ import annotations

import json

from awsapp.cli import UsageError
from awsapp.cli.compute import (
    _cache,
    _float,
    add_arm_arguments,
    inputs_from_args,
    settings_from_args,
)


def add_parser(sub) -> None:
    p = sub.add_parser(
        "compare-measured", help="compare measured reach (C3D, TRC, CSV) with the model",
        description="Read measured wrist positions, place them in the engine's frame and "
                    "compare them with the arm's calculated workspace.")
    p.add_argument("file", metavar="FILE", help="a .c3d, .trc or .csv file")
    add_arm_arguments(p)
    p.add_argument("--wrist", metavar="MARKER[,MARKER]",
                   help="the wrist marker, or two whose mid-point is the wrist")
    p.add_argument("--shoulder", metavar="MARKER", help="the shoulder's marker")
    p.add_argument("--shoulder-offset", metavar="X,Y,Z",
                   help="the shoulder's position in the file's coordinates, cm")
    p.add_argument("--distance", metavar="CM",
                   help="coverage distance (default: reach x tan 5°)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


def run(args) -> int:
    from awsapp.engine.volume import MemoryBudgetError
    from awsapp.engine.workspace import compute
    from awsapp.measured.compare import compare_measured
    from awsapp.measured.placement import load_measured, parse_markers, parse_offset
    from awsapp.measured.readers import MeasuredFileError

    inputs = inputs_from_args(args)
    settings = settings_from_args(args)
    distance = None if args.distance is None else _float(args.distance, "distance")
    if distance is not None and not distance > 0:
        raise UsageError(f"distance: must be positive, not {args.distance}")
    seg = inputs.segments
    try:
        measured = load_measured(args.file, inputs.side, seg.shoulder_girdle, seg.reach,
                                 wrist=parse_markers(args.wrist), shoulder=args.shoulder,
                                 shoulder_offset=parse_offset(args.shoulder_offset))
    except MeasuredFileError as exc:
        raise UsageError(str(exc)) from None
    cache = None if args.no_cache else _cache()
    try:
        result = compute(inputs, settings, cache=cache)
    except MemoryBudgetError as exc:
        raise UsageError(str(exc)) from None
    data = compare_measured(measured, result, distance, cache=cache)
    if args.json:
        print(json.dumps(data, ensure_ascii=False))
        return 0
    print(f"points {data['points']} (of {data['frames']} frames); inside "
          f"{100 * data['inside_share']:.0f} %; coverage {100 * data['coverage']:.0f} % "
          f"within {data['coverage_distance_cm']:.1f} cm")
    for name, plane in data["planes"].items():
        if plane["dice"] is None:
            print(f"{name}: no measured points")
            continue
        print(f"{name}: Dice {plane['dice']:.2f}, largest gap {plane['largest_gap_cm']:.1f} cm "
              f"{plane['gap_direction']} ({plane['gap_kind']}), {plane['points']} points")
    rm, rc = data["rsa_measured"], data["rsa_model"]
    print(f"RSA measured {rm['total']:.2f}, model {rc['total']:.2f}: "
          + ", ".join(f"{q} {rm['quadrants'][q]:.2f}/{rc['quadrants'][q]:.2f}"
                      for q in rm["quadrants"]))
    return 0
