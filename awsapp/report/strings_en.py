"""The report's English strings: every key a language must have (awsapp/report/strings.py).

The conventions come first (decimal separator, month names, date style), then the strings
by the part of the report they belong to. A new key goes here and into every other
language's table (strings_sl.py); tests/test_report_strings.py checks that they agree.
"""

from __future__ import annotations

from awsapp.engine.target_names import TARGET_NAMES

EN = {
    # conventions
    "decimal": ".",
    "months": ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov",
               "Dec"),
    "date_format": "{day} {mon} {year}",
    # header
    "title": "Arm-reachable workspace",
    "subtitle": "Shoulder range of motion and workspace volume report",
    "printed_on": "Printed {date}",
    "name": "Name and surname",
    "birth_date": "Birth date",
    "register_number": "Register number",
    "diagnosis": "Diagnosis",
    "side": "Involved shoulder",
    "height": "Body height",
    "segments": "Segment lengths",
    "segments_measured": "shoulder girdle {sg} cm, upper arm {ua} cm, forearm {fa} cm "
                         "(measured)",
    "segments_winter": "from body height (Winter)",
    "left": "left",
    "right": "right",
    "side_of": {"left": "left", "right": "right"},  # "the {side_of} arm's workspace"
    "side_onto": {"left": "left", "right": "right"},  # "mirrored onto the {side_onto} side"
    "cm": "{value} cm",
    "missing": "—",
    # RoM table
    "rom_heading": "Range of motion (degrees)",
    "col_visit": "Visit",
    "col_date": "Date",
    "col_mode": "RoM",
    "active": "active",
    "passive": "passive",
    "healthy_row": "Healthy ({side})",
    "rom_note": "Positive magnitudes as measured with the goniometer. An empty elbow value "
                "means a healthy elbow (150° flexion, 0° extension).",
    # a cell kept as typed because it held no valid value (Visit.typed, Patient.typed)
    "typed_invalid": "{text} (invalid)",
    "typed_note": "A cell marked (invalid) shows what was typed where no valid value was "
                  "given; it is not a measurement and no result uses it.",
    "rom_labels": {"flexion": "Fl.", "retroflexion": "R.Fl.", "abduction": "Abd.",
                   "adduction": "Add.", "external_rotation": "Ext.r.",
                   "internal_rotation": "Int.r.", "elbow_flexion": "Elb.fl.",
                   "elbow_extension": "Elb.ext."},
    # volume table
    "volume_heading": "Workspace volume",
    "col_volume": "Volume\n(dm³)",
    "col_error": "± error\n(dm³)",
    "col_rel_error": "Rel.\nerror",
    "col_pct_healthy": "% of\nhealthy",
    "col_deficit": "Deficit\n(dm³)",
    "col_deficit_pct": "Deficit\n(%)",
    "col_change_first": "Change since\nfirst (dm³)",
    "col_change_previous": "Change since\nprevious (dm³)",
    "healthy_label": "Healthy",
    "not_computed": "Visit {label}: not computed ({reason}).",
    "no_healthy": "No healthy arm was measured, so there is no % of healthy or deficit.",
    "healthy_not_computed": "Healthy arm: not computed ({reason}).",
    "model_names": {"simplified": "the simplified model of Klopčar & Lenarčič, Informatica "
                                  "2004",
                    "shoulder-complex": "the shoulder complex of Klopčar, Tomšič & Lenarčič, "
                                        "J. Biomech. 2007"},
    # why a visit was not computed: the sheet's fields, and the engine's input messages and
    # labels (InputError.details of awsapp.engine.inputs), English -> this language
    "field_names": {"height_cm": "height cm", "side": "side", "mode": "mode",
                    "flexion": "flexion", "retroflexion": "retroflexion",
                    "abduction": "abduction", "adduction": "adduction",
                    "external_rotation": "external rotation",
                    "internal_rotation": "internal rotation",
                    "elbow_flexion": "elbow flexion", "elbow_extension": "elbow extension",
                    "shoulder_girdle_cm": "shoulder girdle cm", "upper_arm_cm": "upper arm cm",
                    "forearm_cm": "forearm cm"},
    "input_labels": {"Height": "Height", "Fl.": "Fl.", "R.Fl.": "R.Fl.", "Abd.": "Abd.",
                     "Add.": "Add.", "Ext.r.": "Ext.r.", "Int.r.": "Int.r.",
                     "Elb.fl.": "Elb.fl.", "Elb.ext.": "Elb.ext.",
                     "shoulder girdle": "shoulder girdle", "upper arm": "upper arm",
                     "forearm": "forearm",
                     "Shoulder girdle length": "Shoulder girdle length",
                     "Upper arm length": "Upper arm length",
                     "Forearm length": "Forearm length"},
    "input_messages": {
        "{label} is empty": "{label} is empty",
        "{label} is not a number: '{text}'": "{label} is not a number: '{text}'",
        "{label} is not a finite number": "{label} is not a finite number",
        "Height {value} cm is not a human height ({lo}-{hi} cm)":
            "Height {value} cm is not a human height ({lo}-{hi} cm)",
        "Side must be left or right": "Side must be left or right",
        "Mode must be active or passive": "Mode must be active or passive",
        "{label} must be a positive magnitude in degrees, not {value}":
            "{label} must be a positive magnitude in degrees, not {value}",
        "{label} cannot be below {smallest}°": "{label} cannot be below {smallest}°",
        "{label} {value}° is beyond what the joint can do (max {largest}°)":
            "{label} {value}° is beyond what the joint can do (max {largest}°)",
        "Elbow extension deficit leaves no elbow motion":
            "Elbow extension deficit leaves no elbow motion",
        "Give all three segment lengths or none ({label} is missing)":
            "Give all three segment lengths or none ({label} is missing)",
        "{label} {value} cm is outside {lo}-{hi} cm": "{label} {value} cm is outside {lo}-{hi} cm",
    },
    # the normal arm as the reference
    "col_pct_normal": "% of\nnormal",
    "normal_label": "Normal arm (AAOS)",
    "normal_note": "Reference: a normal arm, the AAOS average ranges of motion (flexion 180°, "
                   "extension 60°, abduction 180°, adduction 10°, external rotation 90°, "
                   "internal rotation 70°, elbow 150°/0°) at the patient's height {height}, "
                   "{side} side, in the same model. Source: {source}",
    "normative_sources": {  # awsapp.engine.normative.NORMATIVE_SOURCES, printed as {source}
        "AAOS": "American Academy of Orthopaedic Surgeons, as tabulated by Norkin CC, White "
                "DJ. Measurement of Joint Motion: A Guide to Goniometry, 5th ed. F.A. Davis, "
                "2016; after Greene WB, Heckman JD. The Clinical Measurement of Joint Motion. "
                "AAOS, 1994. Adduction 10° (not in AAOS) as in the healthy row of Klopčar & "
                "Lenarčič, Informatica 28 (2004), Table 1.",
    },
    "no_normal": "The normal arm needs a valid body height, so there is no % of normal or "
                 "deficit.",
    # relative surface area
    "rsa_heading": "Relative surface area (RSA)",
    "col_rsa_total": "Total",
    "col_rsa_q1": "Q1 upper\nmedial",
    "col_rsa_q2": "Q2 lower\nmedial",
    "col_rsa_q3": "Q3 upper\nlateral",
    "col_rsa_q4": "Q4 lower\nlateral",
    "rsa_note": "For comparison with camera-based studies (Kurillo et al., PLoS ONE 2012; Han "
                "et al., PLoS Currents 2013): the share of the frontal hemisphere around the "
                "shoulder, radius = arm length, that the wrist reaches; per quadrant at most "
                "0.25, the whole hemisphere 1. Taken from the model at 0.95 × arm length "
                "(elbow nearly straight), not measured with a camera, so it shows what the "
                "measured ranges allow.",
    # pictures
    "chart_heading": "Volume over time",
    "chart_y": "Volume (dm³)",
    "chart_x_dates": "Date of visit",
    "chart_x_numbers": "Visit",
    "measured_heading": "Measured reach against the calculated workspace, {visit}",
    "measured_source": "Recording {file} (SHA-256 {sha}...), wrist points in the model's frame.",
    "measured_label": "Measured",
    "measured_model": "{visit}, calculated",
    "measured_col_figure": "Agreement",
    "measured_col_value": "Value",
    "measured_points": "Points",
    "measured_points_value": "{points} (of {frames} frames)",
    "measured_inside": "Measured points inside the calculated workspace",
    "measured_coverage": "Calculated volume within {distance} cm of a measured point",
    "measured_rsa": "Relative surface area (RSA)",
    "measured_rsa_value": "measured {measured}, model {model}",
    "measured_plane_value": "Dice {dice}; largest gap {gap} cm, {direction} ({kind})",
    "measured_no_points": "no measured points in this plane",
    "measured_note": "Outlines: in each 10° sector around the shoulder the farthest measured "
                     "point (black) and the farthest calculated section cell. Dice is the "
                     "overlap of the two areas (1: the same). The largest gap is where one "
                     "outline lies farthest beyond the other, as the 2007 paper reports its "
                     "disagreement by direction.",
    "direction_words": {"superior": "superior", "inferior": "inferior",
                        "anterior": "anterior", "posterior": "posterior",
                        "medial": "medial", "lateral": "lateral"},
    "gap_kinds": {"measured beyond": "measured beyond the model",
                  "model beyond": "model beyond the measured"},
    "sections_heading": "Cross-sections through the shoulder",
    "frontal": "Frontal plane",
    "sagittal": "Sagittal plane",
    "horizontal": "Horizontal plane",
    "axis_lateral": "medial  ←  cm  →  lateral",
    "axis_anterior": "posterior  ←  cm  →  anterior",
    "axis_superior": "inferior  ←  cm  →  superior",
    "healthy_mirrored": "Healthy {side} (mirrored)",
    # which motion to train (limit ids of awsapp.engine.training.LABELS)
    "training_heading": "Which motion to train",
    "training_lead": "At {visit}: {text}",
    "training_none": "no measured limit would add measurable workspace with 10° more.",
    "training_gain": "+{gain} dm³ for {step}° more {limit}",
    "training_note": "Each limit raised on its own by 10° (up to the joint's maximum), the "
                     "others as measured; gain = the new workspace − this visit's. A gain "
                     "within ± of the two volumes' combined error is shown as 0. Only limits "
                     "measured at this visit are ranked (an empty elbow is not).",
    "training_at_max": "{deg} (maximum)",
    "limit_names": {"flexion": "flexion", "retroflexion": "retroflexion",
                    "abduction": "abduction", "adduction": "adduction",
                    "external_rotation": "external rotation",
                    "internal_rotation": "internal rotation",
                    "elbow_flexion": "elbow flexion", "elbow_extension": "elbow extension"},
    "limit_names_more": {"flexion": "flexion", "retroflexion": "retroflexion",
                         "abduction": "abduction", "adduction": "adduction",
                         "external_rotation": "external rotation",
                         "internal_rotation": "internal rotation",
                         "elbow_flexion": "elbow flexion",
                         "elbow_extension": "elbow extension"},  # "10° more {limit}"
    "col_rank": "#",
    "col_limit": "Limit",
    "col_from_to": "From → to (°)",
    "col_gain": "Gain\n(dm³)",
    "col_gain_error": "± error\n(dm³)",
    # daily-living targets (ids of awsapp.engine.targets.TARGETS: the task, without sources)
    "targets_heading": "Daily-living targets",
    "col_target": "Can the wrist get there?",
    "yes": "yes",
    "no": "no",
    "targets_note": "Whether the measured ranges allow the task's pose: the wrist where the "
                    "model puts it for the arm and elbow angles published for the task "
                    "(Pearl et al. 1992; Safaee-Rad et al. 1990; Morrey et al. 1981; own "
                    "estimates where no source gives one), tested with the same model and "
                    "body as the volume. Not a test of strength or coordination.",
    # page 1: the model in words and what the numbers mean, one sentence each
    "reading_heading": "How to read the numbers",
    "reading_model": "Model: {model}. The volumes are computed from the measured ranges of "
                     "motion with this kinematic model of the arm; its settings are under "
                     "Technical details at the end.",
    "model_short": {"simplified": "simplified model, Klopčar & Lenarčič 2004",
                    "shoulder-complex": "shoulder complex, Klopčar et al. 2007",
                    "no-girdle": "shoulder without girdle, Savić 1990 (baseline of Klopčar "
                                 "et al. 2007)",
                    "constant-girdle": "constant girdle, Lenarčič & Umek 1994 (baseline of "
                                       "Klopčar et al. 2007)"},
    "reading_volume": "Volume: the space the wrist can reach with the measured ranges of "
                      "motion, in dm³ (1 dm³ is one litre).",
    "reading_pct_healthy": "% of healthy: the visit's volume as a share of the healthy "
                           "arm's volume.",
    "reading_pct_normal": "% of normal: the visit's volume as a share of the volume of a "
                          "normal arm of the patient's height (AAOS ranges of motion).",
    "reading_deficit_healthy": "Deficit = healthy − visit. It is the volume the involved "
                               "arm still lacks, in dm³ and in % of the healthy arm.",
    "reading_deficit_normal": "Deficit = normal arm − visit. It is the volume the involved "
                              "arm lacks against a normal arm, in dm³ and in % of it.",
    "reading_bound": "±: a bound on the error of the calculated volume, not of the "
                     "goniometer's measurement; the model's exact volume lies within it.",
    # rows that are not visits
    "not_computed_heading": "Not computed",
    "not_computed_note": "These rows have no valid result, so they are not visits of this "
                         "report: they are in none of its volumes, comparisons or charts. "
                         "They show what was typed; each says why there is no result.",
    # the visits, one panel each
    "envelopes_heading": "The workspace at each visit",
    "envelopes_note": "The {side_of} arm's workspace at each visit, in the visit's colour, "
                      "with the healthy {other_of} arm's workspace mirrored onto the "
                      "{side_onto} side as a grey outline; seen from the front, from the "
                      "{side_of} side and from above, the same view and scale in every panel.",
    "envelopes_note_normal": "The {side_of} arm's workspace at each visit, in the visit's "
                             "colour, with a normal {side_of} arm's workspace (AAOS) as a "
                             "black outline; seen from the front, from the {side_of} side "
                             "and from above, the same view and scale in every panel.",
    "envelopes_note_alone": "The {side_of} arm's workspace at each visit, seen from the front, "
                            "from the {side_of} side and from above, the same view and scale "
                            "in every panel.",
    "deficit_panel": "{visit} against the {reference}",
    "reference_words": {"healthy": "healthy arm", "normal": "normal arm"},
    "part_involved": "{visit} reaches",
    "part_deficit": "deficit {volume} dm³: the {reference} reaches, {visit} does not",
    "part_excess": "{visit} beyond the {reference}",
    "sections_note": "Planes through the glenohumeral centre; distances in cm from it. Each "
                     "visit's section in its colour, the {reference} as an outline; the same "
                     "scale in every panel.",
    "sections_note_alone": "Planes through the glenohumeral centre; distances in cm from it. "
                           "Each visit's section in its colour; the same scale in every panel.",
    "sections_outline": {"healthy": "healthy arm (mirrored)", "normal": "normal arm (AAOS)"},
    # the trend
    "chart_pct_y": {"healthy": "% of healthy", "normal": "% of normal"},
    "chart_note": "Error bars: the bound ± of each volume; for the %, the bounds of the "
                  "visit's and the reference arm's volume together.",
    # targets: the task each target stands for (the names: awsapp.engine.target_names)
    "target_names": TARGET_NAMES["en"],
    "target_tasks": {
        "mouth": "eating, drinking",
        "top_of_head": "combing the hair",
        "back_of_head": "washing the hair",
        "opposite_shoulder": "washing the armpit, dressing",
        "small_of_back": "perineal care, dressing",
        "shelf": "an object at head height in front",
        "table": "an object on a table in front",
    },
    # the last section
    "technical_heading": "Technical details",
    "technical_note": "What every figure of this report was computed with, so that any of "
                      "them can be reproduced.",
    "tech_model": "Model",
    "tech_method": "Method",
    "tech_bound": "Error bound (±)",
    "tech_settings": "Settings",
    "tech_program": "Program",
    "tech_program_value": "AWS {version}, build {build}",
    "method_texts": {
        "continuum": "converged volume: an exact test of whether the wrist reaches a point "
                     "refines the cubes at the surface of the workspace, and stratified Monte "
                     "Carlo sampling with that test measures them (seeded: the same input "
                     "gives the same number).",
        "paper": "the papers' cube method: every joint swept in steps of {resolution}°, the "
                 "wrist points counted in cubes, the surface cubes split into eight until "
                 "the volume changes by less than ν = {nu}.",
    },
    "bound_texts": {
        "continuum": "three standard errors of the Monte Carlo estimate (99.7 %); more "
                     "points are drawn until it is below ν = {nu} of the volume.",
        "half-surface": "half the volume of the surface cubes, V_S/2 (Klopčar & Lenarčič "
                        "2004, eq. 14).",
        "every-cube": "the volume of the surface cubes, V_S (Klopčar et al. 2007, section "
                      "2.2).",
    },
    # closing
    "signature": "Examined by",
    "signature_date": "Date",
    "footer_program": "AWS {version}",
    "footer_patient": "{patient} · printed {date}",
    "footer_page": "Page {page} of {pages}",
    # the settings in the footer (awsapp.engine.settings): names, and values that are words
    "setting_pair": "{name} {value}",
    "setting_names": {"model": "model", "rotation_order": "rotation_order",
                      "girdle": "girdle", "counting": "counting", "stop_rule": "stop_rule",
                      "method": "method",
                      "resolution_deg": "resolution_deg", "rel_error": "rel_error",
                      "max_level": "max_level"},
    "body_names": {"enabled": "body.enabled", "trunk_width": "body.trunk_width",
                   "trunk_depth": "body.trunk_depth", "trunk_center_y": "body.trunk_center_y",
                   "trunk_top": "body.trunk_top", "trunk_bottom": "body.trunk_bottom",
                   "neck_radius": "body.neck_radius", "neck_top": "body.neck_top",
                   "head_radius": "body.head_radius", "head_center_z": "body.head_center_z",
                   "head_center_y": "body.head_center_y"},
    "setting_values": {"simplified": "simplified", "shoulder-complex": "shoulder-complex",
                       "no-girdle": "no-girdle", "constant-girdle": "constant-girdle",
                       "sweep": "sweep", "extremes": "extremes", "middle": "middle",
                       "half-surface": "half-surface", "every-cube": "every-cube",
                       "change": "change", "surface-share": "surface-share",
                       "adaptive": "adaptive", "paper": "paper"},
}
