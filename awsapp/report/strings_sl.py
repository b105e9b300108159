"""The report's Slovenian strings: the keys of EN (strings_en.py), in Slovenian.

Same keys, nested dicts included, and the same {placeholders} as EN
(tests/test_report_strings.py); the conventions are Slovenian ones (decimal comma,
"5. maj 2024").
"""

from __future__ import annotations

from awsapp.engine.target_names import TARGET_NAMES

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
    "model_names": {"simplified": "poenostavljeni model, Klopčar in Lenarčič, Informatica "
                                  "2004",
                    "shoulder-complex": "model ramenskega kompleksa, Klopčar, Tomšič in "
                                        "Lenarčič, J. Biomech. 2007"},
    "col_pct_normal": "%\nnormalne\nroke",
    "normal_label": "Normalna roka (AAOS)",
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
                     "prostornin je prikazana kot 0. Razvrščeni so le gibi, izmerjeni ob tem "
                     "obisku (prazen komolec ni).",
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
    "targets_note": "Ali izmerjeni obsegi dopuščajo držo opravila: zapestje tam, kamor ga "
                    "model postavi pri kotih rame in komolca, objavljenih za opravilo (Pearl "
                    "in sod. 1992; Safaee-Rad in sod. 1990; Morrey in sod. 1981; lastne "
                    "ocene, kjer vira ni), preverjeno z istim modelom in telesom kot "
                    "prostornina. Ni preizkus moči ali koordinacije.",
    "reading_heading": "Kako brati številke",
    "reading_model": "Model: {model}. Prostornine so izračunane iz izmerjenih obsegov "
                     "gibljivosti s tem kinematičnim modelom roke; njegove nastavitve so na "
                     "koncu, pod Tehnične podrobnosti.",
    "model_short": {"simplified": "poenostavljeni model, Klopčar in Lenarčič 2004",
                    "shoulder-complex": "ramenski kompleks, Klopčar in sod. 2007",
                    "no-girdle": "rama brez ramenskega obroča, Savić 1990 (primerjava pri "
                                 "Klopčar in sod. 2007)",
                    "constant-girdle": "stalni ramenski obroč, Lenarčič in Umek 1994 "
                                       "(primerjava pri Klopčar in sod. 2007)"},
    "reading_volume": "Prostornina: prostor, ki ga zapestje doseže z izmerjenimi obsegi "
                      "gibljivosti, v dm³ (1 dm³ je en liter).",
    "reading_pct_healthy": "% zdrave roke: prostornina obiska kot delež prostornine zdrave "
                           "roke.",
    "reading_pct_normal": "% normalne roke: prostornina obiska kot delež prostornine "
                          "normalne roke pacientove višine (obsegi gibljivosti po AAOS).",
    "reading_deficit_healthy": "Primanjkljaj = zdrava roka − obisk. To je prostornina, ki "
                               "prizadeti roki še manjka, v dm³ in v % zdrave roke.",
    "reading_deficit_normal": "Primanjkljaj = normalna roka − obisk. To je prostornina, ki "
                              "prizadeti roki manjka do normalne roke, v dm³ in v % te roke.",
    "reading_bound": "±: meja napake izračunane prostornine, ne napake meritve z "
                     "goniometrom; natančna prostornina modela leži znotraj nje.",
    "not_computed_heading": "Ni izračunano",
    "not_computed_note": "Te vrstice nimajo veljavnega rezultata, zato niso obiski tega "
                         "poročila: ni jih v prostorninah, primerjavah in grafih. Kažejo, kar "
                         "je bilo vpisano, in zakaj rezultata ni.",
    "envelopes_heading": "Delovni prostor ob vsakem obisku",
    "envelopes_note": "Delovni prostor {side_of} roke ob vsakem obisku v barvi obiska, z "
                      "delovnim prostorom zdrave {other_of} roke, prezrcaljenim na "
                      "{side_onto} stran, kot sivim obrisom; pogled od spredaj, z {side_of} "
                      "strani in od zgoraj, v vseh slikah enak pogled in merilo.",
    "envelopes_note_normal": "Delovni prostor {side_of} roke ob vsakem obisku v barvi obiska, "
                             "z delovnim prostorom normalne {side_of} roke (AAOS) kot črnim "
                             "obrisom; pogled od spredaj, z {side_of} strani in od zgoraj, v "
                             "vseh slikah enak pogled in merilo.",
    "envelopes_note_alone": "Delovni prostor {side_of} roke ob vsakem obisku; pogled od "
                            "spredaj, z {side_of} strani in od zgoraj, v vseh slikah enak "
                            "pogled in merilo.",
    "deficit_panel": "{visit} v primerjavi z {reference}",
    "reference_words": {"healthy": "zdravo roko", "normal": "normalno roko"},
    "part_involved": "{visit} doseže",
    "part_deficit": "primanjkljaj {volume} dm³: doseže {reference}, {visit} ne",
    "part_excess": "{visit} čez {reference}",
    "sections_note": "Ravnine skozi središče glenohumeralnega sklepa; razdalje v cm od "
                     "središča. Prerez vsakega obiska v njegovi barvi, {reference} kot obris; "
                     "v vseh slikah enako merilo.",
    "sections_note_alone": "Ravnine skozi središče glenohumeralnega sklepa; razdalje v cm od "
                           "središča. Prerez vsakega obiska v njegovi barvi; v vseh slikah "
                           "enako merilo.",
    "sections_outline": {"healthy": "zdrava roka (prezrcaljena)",
                         "normal": "normalna roka (AAOS)"},
    "chart_pct_y": {"healthy": "% zdrave roke", "normal": "% normalne roke"},
    "chart_note": "Črte napake: meja ± vsake prostornine; pri % meji prostornine obiska in "
                  "referenčne roke skupaj.",
    "target_names": TARGET_NAMES["sl"],
    "target_tasks": {
        "mouth": "hranjenje, pitje",
        "top_of_head": "česanje las",
        "back_of_head": "umivanje las",
        "opposite_shoulder": "umivanje pazduhe, oblačenje",
        "small_of_back": "nega presredka, oblačenje",
        "shelf": "predmet v višini glave spredaj",
        "table": "predmet na mizi spredaj",
    },
    "technical_heading": "Tehnične podrobnosti",
    "technical_note": "S čim je bila izračunana vsaka številka tega poročila, da jo je mogoče "
                      "ponoviti.",
    "tech_model": "Model",
    "tech_method": "Metoda",
    "tech_bound": "Meja napake (±)",
    "tech_settings": "Nastavitve",
    "tech_program": "Program",
    "tech_program_value": "AWS {version}, gradnja {build}",
    "method_texts": {
        "continuum": "konvergirana prostornina: natančen preizkus, ali zapestje doseže "
                     "točko, razdeli kocke na površini delovnega prostora, stratificirano "
                     "vzorčenje Monte Carlo s tem preizkusom pa jih izmeri (z določenim "
                     "semenom: isti vnos da isto število).",
        "paper": "metoda kock iz člankov: vsak sklep v korakih po {resolution}°, točke "
                 "zapestja, preštete v kockah, površinske kocke razdeljene na osem, dokler "
                 "se prostornina ne spremeni za manj kot ν = {nu}.",
    },
    "bound_texts": {
        "continuum": "tri standardne napake ocene Monte Carlo (99,7 %); točk se izžreba "
                     "več, dokler ni manjša od ν = {nu} prostornine.",
        "half-surface": "polovica prostornine površinskih kock, V_S/2 (Klopčar in Lenarčič "
                        "2004, enačba 14).",
        "every-cube": "prostornina površinskih kock, V_S (Klopčar in sod. 2007, razdelek "
                      "2.2).",
    },
    # closing
    "signature": "Pregledal(a)",
    "signature_date": "Datum",
    "footer_program": "AWS {version}",
    "footer_patient": "{patient} · natisnjeno {date}",
    "footer_page": "Stran {page} od {pages}",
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
