"""Every user-visible string of the report, one dict per language.

Adding a language is adding one dict to STRINGS with the same keys as "en" (the tests check
that every language has every key, nested dicts included, and the same {placeholders}).
Numbers and dates are formatted by the conventions stored here too, so a language also
brings its decimal separator and date style. The engine keeps ids (settings, limits,
targets, input messages); the words a reader sees for them are here.
"""

from __future__ import annotations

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
    "volume_note": "The volume is the set of all wrist positions the measured ranges allow "
                   "(kinematic model, {model}); ± is a bound on the error of its numerical "
                   "estimate, not on the measurement. Deficit = healthy − visit.",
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
        "{label} is not a number": "{label} is not a number",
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
    "volume_note_normal": "The volume is the set of all wrist positions the measured ranges "
                          "allow (kinematic model, {model}); ± is a bound on the error of its "
                          "numerical estimate, not on the measurement. Deficit = normal arm − "
                          "visit.",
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
    "envelopes_note_normal": "The {side_of} arm's workspace at the chosen visits, with the "
                             "workspace of a normal {side_of} arm (AAOS) behind them.",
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
    "envelopes_heading": "Workspace envelopes",
    "envelopes_note": "The {side_of} arm's workspace at the chosen visits, with the healthy "
                      "{other_of} arm's workspace mirrored onto the {side_onto} side.",
    "envelopes_note_alone": "The {side_of} arm's workspace at the chosen visits.",
    "anterior": "Anterior view",
    "posterior": "Posterior view",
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
    "sections_note": "Planes through the glenohumeral centre; distances in cm from it.",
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
                     "within ± of the two volumes' combined error is shown as 0.",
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
    "target_names": {
        "mouth": "Hand to mouth (eating, drinking)",
        "top_of_head": "Hand on the top of the head (combing the hair)",
        "back_of_head": "Hand behind the head (washing the hair)",
        "opposite_shoulder": "Hand to the opposite armpit (washing, dressing)",
        "small_of_back": "Hand behind the back, at a back pocket (perineal care, dressing)",
        "shelf": "Object on a shelf at head height in front",
        "table": "Object on a table in front",
    },
    "targets_note": "Whether the measured ranges allow the task's pose: the wrist where the "
                    "model puts it for the arm and elbow angles published for the task "
                    "(Pearl et al. 1992; Safaee-Rad et al. 1990; Morrey et al. 1981; own "
                    "estimates where no source gives one), tested with the same model and "
                    "body as the volume. Not a test of strength or coordination.",
    # closing
    "signature": "Examined by",
    "signature_date": "Date",
    "footer_program": "AWS {version} · build {build}",
    "footer_page": "Page {page} of {pages}",
    "footer_settings": "Model settings",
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

SL = {
    # conventions
    "decimal": ",",
    "months": ("jan.", "feb.", "mar.", "apr.", "maj", "jun.", "jul.", "avg.", "sep.", "okt.",
               "nov.", "dec."),
    "date_format": "{day}. {mon} {year}",
    # header
    "title": "Delovni prostor roke",
    "subtitle": "Poročilo o gibljivosti ramena in prostornini delovnega prostora roke",
    "printed_on": "Natisnjeno {date}",
    "name": "Ime in priimek",
    "birth_date": "Datum rojstva",
    "register_number": "Številka kartoteke",
    "diagnosis": "Diagnoza",
    "side": "Prizadeta rama",
    "height": "Telesna višina",
    "segments": "Dolžine segmentov",
    "segments_measured": "ramenski obroč {sg} cm, nadlaket {ua} cm, podlaket {fa} cm "
                         "(izmerjeno)",
    "segments_winter": "iz telesne višine (Winter)",
    "left": "leva",
    "right": "desna",
    "side_of": {"left": "leve", "right": "desne"},
    "side_onto": {"left": "levo", "right": "desno"},
    "cm": "{value} cm",
    "missing": "—",
    # RoM table
    "rom_heading": "Obseg gibljivosti (stopinje)",
    "col_visit": "Obisk",
    "col_date": "Datum",
    "col_mode": "Obseg",
    "active": "aktivni",
    "passive": "pasivni",
    "healthy_row": "Zdrava ({side})",
    "rom_note": "Pozitivne vrednosti, kot so izmerjene z goniometrom. Prazna vrednost pri "
                "komolcu pomeni zdrav komolec (fleksija 150°, ekstenzija 0°).",
    "typed_invalid": "{text} (neveljavno)",
    "typed_note": "Celica z oznako (neveljavno) kaže, kar je bilo vpisano namesto veljavne "
                  "vrednosti; to ni meritev in noben rezultat je ne upošteva.",
    "rom_labels": {"flexion": "Fl.", "retroflexion": "R.fl.", "abduction": "Abd.",
                   "adduction": "Add.", "external_rotation": "Zun.r.",
                   "internal_rotation": "Not.r.", "elbow_flexion": "Fl.k.",
                   "elbow_extension": "Ekst.k."},
    # volume table
    "volume_heading": "Prostornina delovnega prostora",
    "col_volume": "Prostor-\nnina\n(dm³)",
    "col_error": "±\nnapaka\n(dm³)",
    "col_rel_error": "Rel.\nnapaka",
    "col_pct_healthy": "%\nzdrave\nroke",
    "col_deficit": "Primanj-\nkljaj\n(dm³)",
    "col_deficit_pct": "Primanj-\nkljaj\n(%)",
    "col_change_first": "Sprememba\nod prvega\n(dm³)",
    "col_change_previous": "Sprememba\nod prejšnjega\n(dm³)",
    "healthy_label": "Zdrava",
    "not_computed": "Obisk {label}: ni izračunan ({reason}).",
    "no_healthy": "Zdrava roka ni bila izmerjena, zato ni deleža zdrave roke in ne "
                  "primanjkljaja.",
    "healthy_not_computed": "Zdrava roka: ni izračunana ({reason}).",
    "volume_note": "Prostornina je velikost množice vseh položajev zapestja, ki jih dopuščajo "
                   "izmerjeni obsegi gibljivosti (kinematični model: {model}); ± je meja "
                   "napake njene numerične ocene, ne napake meritve. Primanjkljaj = zdrava "
                   "roka − obisk.",
    "model_names": {"simplified": "poenostavljeni model, Klopčar in Lenarčič, Informatica "
                                  "2004",
                    "shoulder-complex": "model ramenskega kompleksa, Klopčar, Tomšič in "
                                        "Lenarčič, J. Biomech. 2007"},
    "col_pct_normal": "%\nnormalne\nroke",
    "normal_label": "Normalna roka (AAOS)",
    "volume_note_normal": "Prostornina je velikost množice vseh položajev zapestja, ki jih "
                          "dopuščajo izmerjeni obsegi gibljivosti (kinematični model: "
                          "{model}); ± je meja napake njene numerične ocene, ne napake "
                          "meritve. Primanjkljaj = normalna roka − obisk.",
    "normal_note": "Referenca: normalna roka s povprečnimi obsegi gibljivosti po AAOS "
                   "(fleksija 180°, retrofleksija 60°, abdukcija 180°, addukcija 10°, zunanja "
                   "rotacija 90°, notranja rotacija 70°, komolec 150°/0°) pri pacientovi "
                   "telesni višini {height}, stran: {side}, v istem modelu. Vir: {source}",
    "normative_sources": {
        "AAOS": "American Academy of Orthopaedic Surgeons, kot jih navajata Norkin CC, White "
                "DJ. Measurement of Joint Motion: A Guide to Goniometry, 5. izd. F.A. Davis, "
                "2016; po Greene WB, Heckman JD. The Clinical Measurement of Joint Motion. "
                "AAOS, 1994. Addukcija 10° (ni v AAOS) kot v vrstici zdrave roke pri Klopčar "
                "& Lenarčič, Informatica 28 (2004), tabela 1.",
    },
    "no_normal": "Za normalno roko je potrebna veljavna telesna višina, zato ni deleža "
                 "normalne roke in ne primanjkljaja.",
    "envelopes_note_normal": "Delovni prostor {side_of} roke ob izbranih obiskih, za njim pa "
                             "delovni prostor normalne {side_of} roke (AAOS).",
    "rsa_heading": "Relativna površina (RSA)",
    "col_rsa_total": "Skupaj",
    "col_rsa_q1": "Q1 zgoraj\nmedialno",
    "col_rsa_q2": "Q2 spodaj\nmedialno",
    "col_rsa_q3": "Q3 zgoraj\nlateralno",
    "col_rsa_q4": "Q4 spodaj\nlateralno",
    "rsa_note": "Za primerjavo s študijami, merjenimi s kamero (Kurillo in sod., PLoS ONE 2012; "
                "Han in sod., PLoS Currents 2013): delež sprednje polkrogle okoli ramena s "
                "polmerom, enakim dolžini roke, ki ga doseže zapestje; na kvadrant največ "
                "0,25, cela polkrogla 1. Izračunano iz modela pri 0,95 × dolžine roke (komolec "
                "skoraj iztegnjen), ne izmerjeno s kamero, zato kaže, kaj dopuščajo izmerjeni "
                "obsegi.",
    "field_names": {"height_cm": "telesna višina", "side": "stran", "mode": "način",
                    "flexion": "fleksija", "retroflexion": "retrofleksija",
                    "abduction": "abdukcija", "adduction": "addukcija",
                    "external_rotation": "zunanja rotacija",
                    "internal_rotation": "notranja rotacija",
                    "elbow_flexion": "fleksija komolca", "elbow_extension": "ekstenzija komolca",
                    "shoulder_girdle_cm": "ramenski obroč", "upper_arm_cm": "nadlaket",
                    "forearm_cm": "podlaket"},
    "input_labels": {"Height": "Telesna višina", "Fl.": "Fl.", "R.Fl.": "R.fl.",
                     "Abd.": "Abd.", "Add.": "Add.", "Ext.r.": "Zun.r.", "Int.r.": "Not.r.",
                     "Elb.fl.": "Fl.k.", "Elb.ext.": "Ekst.k.",
                     "shoulder girdle": "ramenski obroč", "upper arm": "nadlaket",
                     "forearm": "podlaket",
                     "Shoulder girdle length": "Dolžina ramenskega obroča",
                     "Upper arm length": "Dolžina nadlakti",
                     "Forearm length": "Dolžina podlakti"},
    "input_messages": {
        "{label} is empty": "{label}: ni vpisano",
        "{label} is not a number": "{label}: ni število",
        "{label} is not a number: '{text}'": "{label}: »{text}« ni število",
        "{label} is not a finite number": "{label}: ni končno število",
        "Height {value} cm is not a human height ({lo}-{hi} cm)":
            "Telesna višina {value} cm ni človeška višina ({lo}–{hi} cm)",
        "Side must be left or right": "Stran mora biti leva ali desna",
        "Mode must be active or passive": "Obseg gibljivosti mora biti aktivni ali pasivni",
        "{label} must be a positive magnitude in degrees, not {value}":
            "{label}: vpišite pozitivno vrednost v stopinjah, ne {value}",
        "{label} cannot be below {smallest}°": "{label}: ne more biti manj kot {smallest}°",
        "{label} {value}° is beyond what the joint can do (max {largest}°)":
            "{label} {value}°: več, kot zmore sklep (največ {largest}°)",
        "Elbow extension deficit leaves no elbow motion":
            "Primanjkljaj ekstenzije komolca ne pušča nobenega giba komolca",
        "Give all three segment lengths or none ({label} is missing)":
            "Vpišite vse tri dolžine segmentov ali nobene (manjka: {label})",
        "{label} {value} cm is outside {lo}-{hi} cm":
            "{label} {value} cm je zunaj meja {lo}–{hi} cm",
    },
    # pictures
    "chart_heading": "Prostornina skozi čas",
    "chart_y": "Prostornina (dm³)",
    "chart_x_dates": "Datum obiska",
    "chart_x_numbers": "Obisk",
    "envelopes_heading": "Ovojnice delovnega prostora",
    "envelopes_note": "Delovni prostor {side_of} roke ob izbranih obiskih in delovni prostor "
                      "zdrave {other_of} roke, prezrcaljen na {side_onto} stran.",
    "envelopes_note_alone": "Delovni prostor {side_of} roke ob izbranih obiskih.",
    "anterior": "Pogled od spredaj",
    "posterior": "Pogled od zadaj",
    "measured_heading": "Izmerjeni doseg ob izračunanem delovnem prostoru, {visit}",
    "measured_source": "Posnetek {file} (SHA-256 {sha}...), točke zapestja v koordinatah "
                       "modela.",
    "measured_label": "Izmerjeno",
    "measured_model": "{visit}, izračunano",
    "measured_col_figure": "Ujemanje",
    "measured_col_value": "Vrednost",
    "measured_points": "Točke",
    "measured_points_value": "{points} (od {frames} slik)",
    "measured_inside": "Izmerjene točke znotraj izračunanega delovnega prostora",
    "measured_coverage": "Izračunana prostornina do {distance} cm od izmerjene točke",
    "measured_rsa": "Relativna površina (RSA)",
    "measured_rsa_value": "izmerjena {measured}, model {model}",
    "measured_plane_value": "Dice {dice}; največja razlika {gap} cm, {direction} ({kind})",
    "measured_no_points": "v tej ravnini ni izmerjenih točk",
    "measured_note": "Obrisi: v vsakem izseku 10° okoli rame najbolj oddaljena izmerjena "
                     "točka (črno) in najbolj oddaljena celica izračunanega prereza. Dice je "
                     "prekrivanje obeh površin (1: enaki). Največja razlika je tam, kjer en "
                     "obris najbolj sega čez drugega, kot članek iz leta 2007 poroča o "
                     "neujemanju po smeri.",
    "direction_words": {"superior": "superiorno", "inferior": "inferiorno",
                        "anterior": "anteriorno", "posterior": "posteriorno",
                        "medial": "medialno", "lateral": "lateralno"},
    "gap_kinds": {"measured beyond": "izmerjeno sega čez model",
                  "model beyond": "model sega čez izmerjeno"},
    "sections_heading": "Prerezi skozi ramo",
    "sections_note": "Ravnine skozi središče glenohumeralnega sklepa; razdalje v cm od "
                     "središča.",
    "frontal": "Frontalna ravnina",
    "sagittal": "Sagitalna ravnina",
    "horizontal": "Horizontalna ravnina",
    "axis_lateral": "medialno  ←  cm  →  lateralno",
    "axis_anterior": "posteriorno  ←  cm  →  anteriorno",
    "axis_superior": "inferiorno  ←  cm  →  superiorno",
    "healthy_mirrored": "Zdrava {side} (prezrcaljena)",
    # which motion to train
    "training_heading": "Kateri gib vaditi",
    "training_lead": "Ob obisku {visit}: {text}",
    "training_none": "noben izmerjeni gib z 10° več ne bi merljivo povečal delovnega "
                     "prostora.",
    "training_gain": "+{gain} dm³ za {step}° več {limit}",
    "training_note": "Vsak izmerjeni obseg je sam zase povečan za 10° (največ do zmožnosti "
                     "sklepa), drugi ostanejo kot izmerjeni; pridobitev = novi delovni prostor "
                     "− delovni prostor tega obiska. Pridobitev znotraj ± skupne napake obeh "
                     "prostornin je prikazana kot 0.",
    "training_at_max": "{deg} (največ)",
    "limit_names": {"flexion": "fleksija", "retroflexion": "retrofleksija",
                    "abduction": "abdukcija", "adduction": "addukcija",
                    "external_rotation": "zunanja rotacija",
                    "internal_rotation": "notranja rotacija",
                    "elbow_flexion": "fleksija komolca", "elbow_extension": "ekstenzija komolca"},
    "limit_names_more": {"flexion": "fleksije", "retroflexion": "retrofleksije",
                         "abduction": "abdukcije", "adduction": "addukcije",
                         "external_rotation": "zunanje rotacije",
                         "internal_rotation": "notranje rotacije",
                         "elbow_flexion": "fleksije komolca",
                         "elbow_extension": "ekstenzije komolca"},
    "col_rank": "#",
    "col_limit": "Gib",
    "col_from_to": "Od → do (°)",
    "col_gain": "Pridobitev\n(dm³)",
    "col_gain_error": "± napaka\n(dm³)",
    # daily-living targets
    "targets_heading": "Cilji vsakodnevnih opravil",
    "col_target": "Ali zapestje doseže ta položaj?",
    "yes": "da",
    "no": "ne",
    "target_names": {
        "mouth": "Roka do ust (hranjenje, pitje)",
        "top_of_head": "Roka na temenu (česanje las)",
        "back_of_head": "Roka za glavo (umivanje las)",
        "opposite_shoulder": "Roka do nasprotne pazduhe (umivanje, oblačenje)",
        "small_of_back": "Roka za hrbtom, pri zadnjem žepu (nega presredka, oblačenje)",
        "shelf": "Predmet na polici v višini glave spredaj",
        "table": "Predmet na mizi spredaj",
    },
    "targets_note": "Ali izmerjeni obsegi dopuščajo držo opravila: zapestje tam, kamor ga "
                    "model postavi pri kotih rame in komolca, objavljenih za opravilo (Pearl "
                    "in sod. 1992; Safaee-Rad in sod. 1990; Morrey in sod. 1981; lastne "
                    "ocene, kjer vira ni), preverjeno z istim modelom in telesom kot "
                    "prostornina. Ni preizkus moči ali koordinacije.",
    # closing
    "signature": "Pregledal(a)",
    "signature_date": "Datum",
    "footer_program": "AWS {version} · gradnja {build}",
    "footer_page": "Stran {page} od {pages}",
    "footer_settings": "Nastavitve modela",
    "setting_pair": "{name}: {value}",
    "setting_names": {"model": "model", "rotation_order": "vrstni red rotacij",
                      "girdle": "ramenski obroč", "counting": "štetje kock",
                      "stop_rule": "pogoj ustavitve", "method": "metoda",
                      "resolution_deg": "ločljivost (°)", "rel_error": "rel. napaka",
                      "max_level": "največja raven delitve"},
    "body_names": {"enabled": "telo upoštevano", "trunk_width": "širina trupa/H",
                   "trunk_depth": "globina trupa/H", "trunk_center_y": "središče trupa y/H",
                   "trunk_top": "vrh trupa/H", "trunk_bottom": "dno trupa/H",
                   "neck_radius": "polmer vratu/H", "neck_top": "vrh vratu/H",
                   "head_radius": "polmer glave/H", "head_center_z": "središče glave z/H",
                   "head_center_y": "središče glave y/H"},
    "setting_values": {"simplified": "poenostavljen", "shoulder-complex": "ramenski kompleks",
                       "no-girdle": "brez ramenskega obroča",
                       "constant-girdle": "s stalnim ramenskim obročem",
                       "sweep": "celoten razpon", "extremes": "skrajni legi",
                       "middle": "sredina razpona",
                       "half-surface": "notranje in pol površinskih",
                       "every-cube": "vse kocke s točko", "change": "sprememba",
                       "surface-share": "delež površine", "adaptive": "prilagodljiva",
                       "paper": "iz članka"},
}

STRINGS: dict[str, dict] = {"en": EN, "sl": SL}
"""Language code -> strings; every language has the keys of EN."""

LANGUAGES = {"en": "English", "sl": "slovenščina"}
"""Language code -> the language's own name, for choosing one."""


class UnknownLanguage(ValueError):
    """The report has no strings for the requested language."""


def strings_for(lang: str) -> dict:
    try:
        return STRINGS[lang]
    except KeyError:
        raise UnknownLanguage(f"unknown language '{lang}' "
                              f"(available: {', '.join(sorted(STRINGS))})") from None
