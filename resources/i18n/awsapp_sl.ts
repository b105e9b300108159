<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sl" sourcelanguage="en">
<context>
    <name>AboutDialog</name>
    <message>
        <source>About AWS</source>
        <translation>O programu AWS</translation>
    </message>
    <message>
        <source>The arm-reachable workspace from the shoulder&apos;s ranges of motion.</source>
        <translation>Dosegljivi delovni prostor roke iz obsegov gibljivosti rame.</translation>
    </message>
    <message>
        <source>Build:</source>
        <translation>Gradnja:</translation>
    </message>
    <message>
        <source>Simplified model: {0}</source>
        <translation>Poenostavljeni model: {0}</translation>
    </message>
    <message>
        <source>Shoulder-complex model: {0}</source>
        <translation>Model ramenskega kompleksa: {0}</translation>
    </message>
    <message>
        <source>Models:</source>
        <translation>Modela:</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Odpri</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>Mapa s podatki:</translation>
    </message>
    <message>
        <source>on the clinic server, which makes its own backups</source>
        <translation>na strežniku klinike, ki sam dela varnostne kopije</translation>
    </message>
    <message>
        <source>Backups:</source>
        <translation>Varnostne kopije:</translation>
    </message>
    <message>
        <source>Licences…</source>
        <translation>Licence …</translation>
    </message>
</context>
<context>
    <name>ArmLine</name>
    <message>
        <source>Left shoulder</source>
        <translation>Leva rama</translation>
    </message>
    <message>
        <source>Right shoulder</source>
        <translation>Desna rama</translation>
    </message>
    <message>
        <source>The involved shoulder; the healthy row is the other arm</source>
        <translation>Prizadeta rama; vrstica zdrave roke je druga roka</translation>
    </message>
    <message>
        <source>Body height H: the patient&apos;s standing height, in cm, {lo} to {hi}; the lengths of the upper arm and forearm follow from it (Winter&apos;s proportions)</source>
        <translation>Telesna višina H: višina stoječega pacienta v cm, od {lo} do {hi}; iz nje sledita dolžini nadlahti in podlahti (Winterjeva razmerja)</translation>
    </message>
    <message>
        <source>healthy arm (Vh)</source>
        <translation>zdrava roka (Vh)</translation>
    </message>
    <message>
        <source>normal arm, AAOS (Vn)</source>
        <translation>normalna roka, AAOS (Vn)</translation>
    </message>
    <message>
        <source>What % and deficit are relative to: the measured healthy arm, or a normal arm (AAOS average ranges of motion at this height, on the involved side) when neither arm is healthy</source>
        <translation>Na kaj se nanašata % in primanjkljaj: na izmerjeno zdravo roko ali, kadar nobena roka ni zdrava, na normalno roko (povprečni obsegi gibljivosti po AAOS pri tej višini, na prizadeti strani)</translation>
    </message>
    <message>
        <source>The normal arm: flexion 180°, extension 60°, abduction 180°, adduction 10°, external rotation 90°, internal rotation 70°, elbow 150°/0° (American Academy of Orthopaedic Surgeons, after Norkin &amp; White; adduction as in the papers&apos; healthy rows)</source>
        <translation>Normalna roka: fleksija 180°, ekstenzija 60°, abdukcija 180°, addukcija 10°, zunanja rotacija 90°, notranja rotacija 70°, komolec 150°/0° (American Academy of Orthopaedic Surgeons, po Norkin &amp; White; addukcija kot v vrsticah zdrave roke iz člankov)</translation>
    </message>
    <message>
        <source>Simplified, 2004</source>
        <translation>Poenostavljen, 2004</translation>
    </message>
    <message>
        <source>Shoulder complex, 2007</source>
        <translation>Ramenski kompleks, 2007</translation>
    </message>
    <message>
        <source>The model every row and the reference arm are computed with: the simplified model (one spherical shoulder joint; Informatica 2004) or the shoulder complex (the shoulder girdle follows the arm&apos;s elevation; J. Biomech. 2007). The user guide (F1) names the papers.</source>
        <translation>Model, s katerim se izračunajo vse vrstice in primerjalna roka: poenostavljeni model (en kroglični ramenski sklep; Informatica 2004) ali ramenski kompleks (ramenski obroč sledi dvigu roke; J. Biomech. 2007). Navodila (F1) navajajo članka.</translation>
    </message>
    <message>
        <source>Precise (ν = 1 %)</source>
        <translation>Natančno (ν = 1 %)</translation>
    </message>
    <message>
        <source>Compute every volume to within 1 % instead of the papers&apos; 10 %: for comparing visits whose volumes lie close; takes several times longer</source>
        <translation>Vsako prostornino izračuna na 1 % natančno namesto na 10 % iz člankov: za primerjavo obiskov s podobno prostornino; traja nekajkrat dlje</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Model izračuna:</translation>
    </message>
    <message>
        <source>% of:</source>
        <translation>% od:</translation>
    </message>
</context>
<context>
    <name>CohortWindow</name>
    <message>
        <source>Cohort</source>
        <translation>Skupina</translation>
    </message>
    <message>
        <source>Patients in the database</source>
        <translation>Pacienti v bazi</translation>
    </message>
    <message>
        <source>Open a batch output…</source>
        <translation>Odpri izhod paketnega izračuna …</translation>
    </message>
    <message>
        <source>Diagnosis contains…</source>
        <translation>Diagnoza vsebuje …</translation>
    </message>
    <message>
        <source>Both sides</source>
        <translation>Obe strani</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Leva</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Desna</translation>
    </message>
    <message>
        <source>any date</source>
        <translation>kadarkoli</translation>
    </message>
    <message>
        <source>V / H³ (volume per height cubed)</source>
        <translation>V / H³ (prostornina na kub višine)</translation>
    </message>
    <message>
        <source>% of the normal arm (AAOS)</source>
        <translation>% normalne roke (AAOS)</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnoza</translation>
    </message>
    <message>
        <source>from</source>
        <translation>od</translation>
    </message>
    <message>
        <source>to</source>
        <translation>do</translation>
    </message>
    <message>
        <source>Plot</source>
        <translation>Graf</translation>
    </message>
    <message>
        <source>Export table…</source>
        <translation>Izvozi tabelo …</translation>
    </message>
    <message>
        <source>Export plot…</source>
        <translation>Izvozi graf …</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zapri</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Pacient</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Ime</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Stran</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Height (cm)</source>
        <translation>Višina (cm)</translation>
    </message>
    <message>
        <source>Volume (dm³)</source>
        <translation>Prostornina (dm³)</translation>
    </message>
    <message>
        <source>± (dm³)</source>
        <translation>± (dm³)</translation>
    </message>
    <message>
        <source>V / H³</source>
        <translation>V / H³</translation>
    </message>
    <message>
        <source>% of normal</source>
        <translation>% normalne</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Težava</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Model izračuna</translation>
    </message>
    <message>
        <source>{path} cannot be read: {reason}</source>
        <translation>{path} ni mogoče prebrati: {reason}</translation>
    </message>
    <message>
        <source>Open a batch output</source>
        <translation>Odpri izhod paketnega izračuna</translation>
    </message>
    <message>
        <source>Batch outputs (*.csv *.xlsx)</source>
        <translation>Izhodi paketnega izračuna (*.csv *.xlsx)</translation>
    </message>
    <message>
        <source>{n} rows written to {path}</source>
        <translation>Zapisanih vrstic: {n}, v {path}</translation>
    </message>
    <message>
        <source>The plot was written to {path}</source>
        <translation>Graf je zapisan v {path}</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Datoteke CSV (*.csv)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>leva</translation>
    </message>
    <message>
        <source>right</source>
        <translation>desna</translation>
    </message>
    <message>
        <source>Days since the first visit</source>
        <translation>Dnevi od prvega obiska</translation>
    </message>
    <message>
        <source>No volumes to plot yet</source>
        <translation>Še ni prostornin za graf</translation>
    </message>
    <message>
        <source>{shown} of {total} measurements, {patients} patients</source>
        <translation>{shown} od {total} meritev, pacientov: {patients}</translation>
    </message>
    <message>
        <source>; computing {n}…</source>
        <translation>; računam še {n} …</translation>
    </message>
    <message>
        <source>Export table</source>
        <translation>Izvozi tabelo</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Izvozi graf</translation>
    </message>
    <message>
        <source>Images (*.png *.svg)</source>
        <translation>Slike (*.png *.svg)</translation>
    </message>
    <message>
        <source>The plot could not be saved to {path}</source>
        <translation>Grafa ni bilo mogoče shraniti v {path}</translation>
    </message>
</context>
<context>
    <name>ComparisonBox</name>
    <message>
        <source>against</source>
        <translation>proti</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Primerjaj</translation>
    </message>
    <message>
        <source>Pick two different rows ({0} is compared with itself).</source>
        <translation>Izberite dve različni vrstici ({0} se primerja sama s seboj).</translation>
    </message>
    <message>
        <source>Waiting for a current result of {0}.</source>
        <translation>Čaka na ažuren rezultat: {0}.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> in </translation>
    </message>
    <message>
        <source>± {0} dm³ (sum of both errors)</source>
        <translation>± {0} dm³ (vsota obeh napak)</translation>
    </message>
    <message>
        <source>Deficit of {row}: {pct} % of {ref}</source>
        <translation>Primanjkljaj {row}: {pct} % od {ref}</translation>
    </message>
    <message>
        <source>Not reached by {row}: {dm3} dm³ of {ref}</source>
        <translation>{row} ne doseže: {dm3} dm³ od {ref}</translation>
    </message>
    <message>
        <source>Overlap: {0} dm³</source>
        <translation>Prekrivanje: {0} dm³</translation>
    </message>
    <message>
        <source>Only {row} reaches: {dm3} dm³</source>
        <translation>Samo {row} doseže: {dm3} dm³</translation>
    </message>
</context>
<context>
    <name>ConflictDialog</name>
    <message>
        <source>Changed on both sides: {0}</source>
        <translation>Spremenjeno na obeh straneh: {0}</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(brez imena)</translation>
    </message>
    <message>
        <source>This patient was changed on this laptop and at the clinic since the last synchronisation. Choose what to keep; the clinic&apos;s version then stays in the trash.</source>
        <translation>Ta pacient je bil od zadnje uskladitve spremenjen na tem prenosniku in v ambulanti. Izberite, kaj naj ostane; različica ambulante nato ostane v košu.</translation>
    </message>
    <message>
        <source>Patient&apos;s header, settings and healthy row</source>
        <translation>Glava pacienta, nastavitve in vrstica zdrave roke</translation>
    </message>
    <message>
        <source>This laptop&apos;s</source>
        <translation>S tega prenosnika</translation>
    </message>
    <message>
        <source>The clinic&apos;s</source>
        <translation>Iz ambulante</translation>
    </message>
    <message>
        <source>Visits to keep</source>
        <translation>Obiski, ki naj ostanejo</translation>
    </message>
    <message>
        <source>Keep this</source>
        <translation>Obdrži to</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Polje</translation>
    </message>
    <message>
        <source>This laptop</source>
        <translation>Ta prenosnik</translation>
    </message>
    <message>
        <source>The clinic</source>
        <translation>Ambulanta</translation>
    </message>
    <message>
        <source>{name}, born {born}, {number}, {diagnosis}; H = {height} cm</source>
        <translation>{name}, rojen(a) {born}, {number}, {diagnosis}; H = {height} cm</translation>
    </message>
    <message>
        <source>both</source>
        <translation>na obeh</translation>
    </message>
    <message>
        <source>this laptop</source>
        <translation>ta prenosnik</translation>
    </message>
    <message>
        <source>the clinic</source>
        <translation>ambulanta</translation>
    </message>
</context>
<context>
    <name>ConflictFields</name>
    <message>
        <source>Patient</source>
        <translation>Pacient</translation>
    </message>
    <message>
        <source>Visit {0}</source>
        <translation>Obisk {0}</translation>
    </message>
    <message>
        <source>Healthy row</source>
        <translation>Vrstica zdrave roke</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Opombe</translation>
    </message>
    <message>
        <source>Typed texts</source>
        <translation>Vpisana besedila</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Ime</translation>
    </message>
    <message>
        <source>Birth date</source>
        <translation>Datum rojstva</translation>
    </message>
    <message>
        <source>Register number</source>
        <translation>Matična številka</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnoza</translation>
    </message>
    <message>
        <source>Involved side</source>
        <translation>Prizadeta stran</translation>
    </message>
    <message>
        <source>Height cm</source>
        <translation>Višina cm</translation>
    </message>
    <message>
        <source>Segment lengths cm</source>
        <translation>Dolžine segmentov cm</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Primerjava</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Model izračuna</translation>
    </message>
    <message>
        <source>Rows drawn</source>
        <translation>Narisane vrstice</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Način</translation>
    </message>
    <message>
        <source>Fl.</source>
        <translation>Fl.</translation>
    </message>
    <message>
        <source>R.Fl.</source>
        <translation>R.fl.</translation>
    </message>
    <message>
        <source>Abd.</source>
        <translation>Abd.</translation>
    </message>
    <message>
        <source>Add.</source>
        <translation>Add.</translation>
    </message>
    <message>
        <source>Ext.r.</source>
        <translation>Zun.r.</translation>
    </message>
    <message>
        <source>Int.r.</source>
        <translation>Not.r.</translation>
    </message>
    <message>
        <source>Elb.fl.</source>
        <translation>Fl.k.</translation>
    </message>
    <message>
        <source>Elb.ext.</source>
        <translation>Ekst.k.</translation>
    </message>
    <message>
        <source>Measured reach</source>
        <translation>Izmerjeni doseg</translation>
    </message>
</context>
<context>
    <name>DatabaseAction</name>
    <message>
        <source>The patient could not be saved</source>
        <translation>Pacienta ni bilo mogoče shraniti</translation>
    </message>
    <message>
        <source>The patient could not be updated from the file</source>
        <translation>Pacienta ni bilo mogoče posodobiti iz datoteke</translation>
    </message>
    <message>
        <source>The patient could not be looked up</source>
        <translation>Pacienta ni bilo mogoče poiskati</translation>
    </message>
    <message>
        <source>The changes could not be read</source>
        <translation>Sprememb ni bilo mogoče prebrati</translation>
    </message>
    <message>
        <source>The patient could not be opened</source>
        <translation>Pacienta ni bilo mogoče odpreti</translation>
    </message>
    <message>
        <source>The patient could not be moved to the trash</source>
        <translation>Pacienta ni bilo mogoče premakniti v koš</translation>
    </message>
    <message>
        <source>The patient could not be restored from the trash</source>
        <translation>Pacienta ni bilo mogoče obnoviti iz koša</translation>
    </message>
    <message>
        <source>The trash could not be emptied</source>
        <translation>Koša ni bilo mogoče izprazniti</translation>
    </message>
    <message>
        <source>The database&apos;s identity could not be read</source>
        <translation>Istovetnosti baze ni bilo mogoče prebrati</translation>
    </message>
    <message>
        <source>Today&apos;s backup could not be made</source>
        <translation>Današnje varnostne kopije ni bilo mogoče narediti</translation>
    </message>
    <message>
        <source>The database could not be checked</source>
        <translation>Baze ni bilo mogoče preveriti</translation>
    </message>
    <message>
        <source>The server&apos;s identity could not be read</source>
        <translation>Istovetnosti strežnika ni bilo mogoče prebrati</translation>
    </message>
    <message>
        <source>The patient list could not be read</source>
        <translation>Seznama pacientov ni bilo mogoče prebrati</translation>
    </message>
    <message>
        <source>The trash could not be read</source>
        <translation>Koša ni bilo mogoče prebrati</translation>
    </message>
    <message>
        <source>The file could not be compared with the database</source>
        <translation>Datoteke ni bilo mogoče primerjati z bazo</translation>
    </message>
    <message>
        <source>The file could not be imported</source>
        <translation>Datoteke ni bilo mogoče uvoziti</translation>
    </message>
    <message>
        <source>The conflicts could not be read</source>
        <translation>Sporov ni bilo mogoče prebrati</translation>
    </message>
    <message>
        <source>The conflict could not be resolved</source>
        <translation>Spora ni bilo mogoče razrešiti</translation>
    </message>
</context>
<context>
    <name>DatabaseReason</name>
    <message>
        <source>the disk is full</source>
        <translation>disk je poln</translation>
    </message>
    <message>
        <source>this patient was changed meanwhile in another window or on another computer (revision {stored}, this form has {expected})</source>
        <translation>tega pacienta je medtem spremenilo drugo okno ali drug računalnik (različica {stored}, ta obrazec ima {expected})</translation>
    </message>
    <message>
        <source>The patient could not be saved: it was moved to the trash meanwhile, in another window or program. Restore it from the trash, then save again.</source>
        <translation>Pacienta ni bilo mogoče shraniti: medtem je bil premaknjen v koš, v drugem oknu ali programu. Obnovite ga iz koša in ga znova shranite.</translation>
    </message>
    <message>
        <source>The patient could not be saved: this is the server&apos;s version of a patient in conflict, read-only until the conflict is settled (Sync, Settle conflicts); settling keeps what you choose of either version.</source>
        <translation>Pacienta ni bilo mogoče shraniti: to je različica pacienta s strežnika, ki je v sporu, samo za branje, dokler spor ni razrešen (Uskladi z ambulanto…, Razreši spore…); razrešitev obdrži, kar izberete iz obeh različic.</translation>
    </message>
    <message>
        <source>the database file is read-only</source>
        <translation>datoteka baze je samo za branje</translation>
    </message>
    <message>
        <source>another program holds the database (tried for {seconds} s)</source>
        <translation>bazo zaseda drug program (poskušano {seconds} s)</translation>
    </message>
    <message>
        <source>the disk could not be read or written (disk I/O error)</source>
        <translation>diska ni bilo mogoče brati ali pisati (napaka V/I diska)</translation>
    </message>
    <message>
        <source>the database file is damaged ({text})</source>
        <translation>datoteka baze je poškodovana ({text})</translation>
    </message>
    <message>
        <source>the database file cannot be reached; is its disk still there? ({text})</source>
        <translation>datoteka baze ni dosegljiva; ali je njen disk še priključen? ({text})</translation>
    </message>
    <message>
        <source>the database reported an error ({text})</source>
        <translation>baza je javila napako ({text})</translation>
    </message>
    <message>
        <source>the server does not allow your role this ({text})</source>
        <translation>strežnik tega vaši vlogi ne dovoli ({text})</translation>
    </message>
    <message>
        <source>the server&apos;s disk is full</source>
        <translation>disk strežnika je poln</translation>
    </message>
    <message>
        <source>the server is read-only ({text})</source>
        <translation>strežnik je samo za branje ({text})</translation>
    </message>
    <message>
        <source>the server did not answer in time ({text})</source>
        <translation>strežnik ni odgovoril pravočasno ({text})</translation>
    </message>
    <message>
        <source>the connection to the server was lost ({text})</source>
        <translation>povezava s strežnikom je prekinjena ({text})</translation>
    </message>
    <message>
        <source>the server reported an error ({text})</source>
        <translation>strežnik je javil napako ({text})</translation>
    </message>
</context>
<context>
    <name>DateEdit</name>
    <message>
        <source>d.m.yyyy</source>
        <translation>d.m.llll</translation>
    </message>
    <message>
        <source>Pick the date in a calendar</source>
        <translation>Izberite datum v koledarju</translation>
    </message>
</context>
<context>
    <name>DateError</name>
    <message>
        <source>{date} is in the future</source>
        <translation>{date} je v prihodnosti</translation>
    </message>
    <message>
        <source>The visit date {date} is in the future</source>
        <translation>Datum obiska {date} je v prihodnosti</translation>
    </message>
    <message>
        <source>{date} is more than {years} years ago</source>
        <translation>{date} je pred več kot {years} leti</translation>
    </message>
    <message>
        <source>The visit {date} is before the birth date {birth}</source>
        <translation>Obisk {date} je pred datumom rojstva {birth}</translation>
    </message>
    <message>
        <source>&apos;{name}&apos; is not a month</source>
        <translation>»{name}« ni mesec</translation>
    </message>
    <message>
        <source>&apos;{text}&apos; can be read as {dates}: write it with dots, e.g. {example}</source>
        <translation>»{text}« je lahko {dates}: napišite ga s pikami, npr. {example}</translation>
    </message>
    <message>
        <source>The year {year} is not plausible</source>
        <translation>Leto {year} ni verjetno</translation>
    </message>
    <message>
        <source>There is no month {month}</source>
        <translation>Meseca {month} ni</translation>
    </message>
    <message>
        <source>There is no {day}.{month}.{year}: that month has {days} days</source>
        <translation>Datuma {day}.{month}.{year} ni: ta mesec ima {days} dni</translation>
    </message>
    <message>
        <source>&apos;{text}&apos; is not a date (write it like 12.3.1968)</source>
        <translation>»{text}« ni datum (napišite ga kot 12.3.1968)</translation>
    </message>
</context>
<context>
    <name>DeletedPatientsDialog</name>
    <message>
        <source>Deleted patients</source>
        <translation>Izbrisani pacienti</translation>
    </message>
    <message>
        <source>Deleted patients stay here until they are restored.</source>
        <translation>Izbrisani pacienti ostanejo tu, dokler jih ne obnovite.</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Obnovi</translation>
    </message>
    <message>
        <source>{name}   {number}   — deleted {when}</source>
        <translation>{name}   {number}   — izbrisan {when}</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(brez imena)</translation>
    </message>
    <message>
        <source>(the clinic&apos;s version, kept when the conflict was settled; restored, it becomes a patient of its own)</source>
        <translation>(različica ambulante, shranjena ob razrešitvi spora; obnovljena postane samostojen pacient)</translation>
    </message>
</context>
<context>
    <name>EnginePreparation</name>
    <message>
        <source>Preparing the engine (first start only)…</source>
        <translation>Pripravljam računski del (samo ob prvem zagonu)…</translation>
    </message>
    <message>
        <source>The engine is ready</source>
        <translation>Računski del je pripravljen</translation>
    </message>
</context>
<context>
    <name>GraphicsControls</name>
    <message>
        <source>Anterior</source>
        <translation>Spredaj</translation>
    </message>
    <message>
        <source>Posterior</source>
        <translation>Zadaj</translation>
    </message>
    <message>
        <source>Lateral</source>
        <translation>Od strani</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Od zgoraj</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Ponastavi</translation>
    </message>
    <message>
        <source>arm down</source>
        <translation>roka spuščena</translation>
    </message>
    <message>
        <source>forward 90°</source>
        <translation>naprej 90°</translation>
    </message>
    <message>
        <source>sideways 90°</source>
        <translation>vstran 90°</translation>
    </message>
    <message>
        <source>highest forward</source>
        <translation>najvišje naprej</translation>
    </message>
    <message>
        <source>Rows:</source>
        <translation>Vrstice:</translation>
    </message>
    <message>
        <source>Follow the sheet</source>
        <translation>Sledi listu</translation>
    </message>
    <message>
        <source>Draw the first and the newest complete visit with the reference, and compare the newest with the reference, as visits are typed. Ticking a row or picking a comparison yourself turns this off; your choice is kept with the patient.</source>
        <translation>Med vpisovanjem obiskov nariši prvi in najnovejši popolni obisk s primerjalno roko in primerjaj najnovejšega s primerjalno roko. Če sami označite vrstico ali izberete primerjavo, se to izklopi; vaša izbira se shrani s pacientom.</translation>
    </message>
    <message>
        <source>Smoothed</source>
        <translation>Zglajeno</translation>
    </message>
    <message>
        <source>The interpolated (smoothed) envelope</source>
        <translation>Interpolirana (zglajena) ovojnica</translation>
    </message>
    <message>
        <source>Raw cubes</source>
        <translation>Surove kocke</translation>
    </message>
    <message>
        <source>Surface:</source>
        <translation>Površina:</translation>
    </message>
    <message>
        <source>Body</source>
        <translation>Telo</translation>
    </message>
    <message>
        <source>Shoulder complex</source>
        <translation>Ramenski kompleks</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Točke</translation>
    </message>
    <message>
        <source>Targets</source>
        <translation>Cilji</translation>
    </message>
    <message>
        <source>Daily-living targets: a marker where the wrist must be for each task: a green sphere (✓) where the row reaches it, a red-orange diamond (✗) where it does not. The row is the one compared under Comparison if it is drawn, else the first one drawn.</source>
        <translation>Cilji vsakodnevnih opravil: oznaka, kjer mora biti zapestje za vsako opravilo: zelena krogla (✓), kjer ga vrstica doseže, rdeče-oranžen romb (✗), kjer ga ne doseže. Vrstica je tista, ki je prva izbrana pod Primerjava, če je narisana, sicer prva narisana.</translation>
    </message>
    <message>
        <source>Add:</source>
        <translation>Dodaj:</translation>
    </message>
    <message>
        <source>Pose of the drawn shoulder complex (within the patient&apos;s ranges)</source>
        <translation>Drža narisanega ramenskega kompleksa (v mejah pacientovih obsegov gibljivosti)</translation>
    </message>
    <message>
        <source>View:</source>
        <translation>Pogled:</translation>
    </message>
</context>
<context>
    <name>HeaderForm</name>
    <message>
        <source>Name and surname</source>
        <translation>Ime in priimek</translation>
    </message>
    <message>
        <source>Birth date, e.g. 12.3.1968</source>
        <translation>Datum rojstva, npr. 12.3.1968</translation>
    </message>
    <message>
        <source>The patient&apos;s number in the clinic&apos;s register, as on the sheet; two patients with the same name are told apart by it</source>
        <translation>Pacientova številka v registru ustanove, kot na listu; po njej ločimo dva pacienta z enakim imenom</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnoza</translation>
    </message>
    <message>
        <source>Name and surname:</source>
        <translation>Ime in priimek:</translation>
    </message>
    <message>
        <source>Birth date:</source>
        <translation>Datum rojstva:</translation>
    </message>
    <message>
        <source>Register number:</source>
        <translation>Št. kartoteke:</translation>
    </message>
    <message>
        <source>Notes about the patient</source>
        <translation>Opombe o pacientu</translation>
    </message>
    <message>
        <source>Diagnosis:</source>
        <translation>Diagnoza:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Opombe:</translation>
    </message>
</context>
<context>
    <name>HelpDialog</name>
    <message>
        <source>AWS — User guide</source>
        <translation>AWS — Navodila za uporabo</translation>
    </message>
</context>
<context>
    <name>ImportDialog</name>
    <message>
        <source>Import measured reach</source>
        <translation>Uvoz izmerjenega dosega</translation>
    </message>
    <message>
        <source>Row</source>
        <translation>Vrstica</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Prebrskaj …</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Posnetek</translation>
    </message>
    <message>
        <source>e.g. RSTY,USTY (empty: the file&apos;s only point)</source>
        <translation>npr. RSTY,USTY (prazno: edina točka v datoteki)</translation>
    </message>
    <message>
        <source>Wrist marker(s)</source>
        <translation>Označevalec zapestja</translation>
    </message>
    <message>
        <source>empty: points already in the model&apos;s frame</source>
        <translation>prazno: točke so že v koordinatah modela</translation>
    </message>
    <message>
        <source>Shoulder marker</source>
        <translation>Označevalec rame</translation>
    </message>
    <message>
        <source>or the shoulder at X,Y,Z in the file, cm</source>
        <translation>ali rama pri X,Y,Z v datoteki, cm</translation>
    </message>
    <message>
        <source>Shoulder offset</source>
        <translation>Položaj rame</translation>
    </message>
    <message>
        <source>empty: from the file (e.g. +Z, Y)</source>
        <translation>prazno: iz datoteke (npr. +Z, Y)</translation>
    </message>
    <message>
        <source>Vertical axis</source>
        <translation>Navpična os</translation>
    </message>
    <message>
        <source>empty: from the shoulders or the pelvis, °</source>
        <translation>prazno: iz ramen ali medenice, °</translation>
    </message>
    <message>
        <source>Subject faces</source>
        <translation>Smer pogleda preiskovanca</translation>
    </message>
    <message>
        <source>Measured reach</source>
        <translation>Izmerjeni doseg</translation>
    </message>
    <message>
        <source>Measured reach (*.c3d *.trc *.csv)</source>
        <translation>Izmerjeni doseg (*.c3d *.trc *.csv)</translation>
    </message>
</context>
<context>
    <name>InputError</name>
    <message>
        <source>Fl.</source>
        <translation>Fl.</translation>
    </message>
    <message>
        <source>R.Fl.</source>
        <translation>R.fl.</translation>
    </message>
    <message>
        <source>Abd.</source>
        <translation>Abd.</translation>
    </message>
    <message>
        <source>Add.</source>
        <translation>Add.</translation>
    </message>
    <message>
        <source>Ext.r.</source>
        <translation>Zun.r.</translation>
    </message>
    <message>
        <source>Int.r.</source>
        <translation>Not.r.</translation>
    </message>
    <message>
        <source>Elb.fl.</source>
        <translation>Fl.k.</translation>
    </message>
    <message>
        <source>Elb.ext.</source>
        <translation>Ekst.k.</translation>
    </message>
    <message>
        <source>shoulder girdle</source>
        <translation>ramenski obroč</translation>
    </message>
    <message>
        <source>Shoulder girdle length</source>
        <translation>Dolžina ramenskega obroča</translation>
    </message>
    <message>
        <source>upper arm</source>
        <translation>nadlaket</translation>
    </message>
    <message>
        <source>Upper arm length</source>
        <translation>Dolžina nadlakti</translation>
    </message>
    <message>
        <source>forearm</source>
        <translation>podlaket</translation>
    </message>
    <message>
        <source>Forearm length</source>
        <translation>Dolžina podlakti</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Telesna višina</translation>
    </message>
    <message>
        <source>{label} is empty</source>
        <translation>{label}: ni vpisano</translation>
    </message>
    <message>
        <source>{label} is not a number: &apos;{text}&apos;</source>
        <translation>{label}: »{text}« ni število</translation>
    </message>
    <message>
        <source>{label} is not a finite number</source>
        <translation>{label}: ni končno število</translation>
    </message>
    <message>
        <source>Height {value} cm is not a human height ({lo}-{hi} cm)</source>
        <translation>Telesna višina {value} cm ni mogoča ({lo}–{hi} cm)</translation>
    </message>
    <message>
        <source>Side must be left or right</source>
        <translation>Stran mora biti leva ali desna</translation>
    </message>
    <message>
        <source>Mode must be active or passive</source>
        <translation>Obseg gibljivosti mora biti aktivni ali pasivni</translation>
    </message>
    <message>
        <source>{label} must be a positive magnitude in degrees, not {value}</source>
        <translation>{label}: vpišite pozitivno vrednost v stopinjah, ne {value}</translation>
    </message>
    <message>
        <source>{label} cannot be below {smallest}°</source>
        <translation>{label}: ne more biti manj kot {smallest}°</translation>
    </message>
    <message>
        <source>{label} {value}° is beyond what the joint can do (max {largest}°)</source>
        <translation>{label} {value}°: več, kot zmore sklep (največ {largest}°)</translation>
    </message>
    <message>
        <source>Elbow extension deficit leaves no elbow motion</source>
        <translation>Primanjkljaj ekstenzije komolca ne pušča nobenega giba komolca</translation>
    </message>
    <message>
        <source>Give all three segment lengths or none ({label} is missing)</source>
        <translation>Vpišite vse tri dolžine segmentov ali nobene (manjka: {label})</translation>
    </message>
    <message>
        <source>{label} {value} cm is outside {lo}-{hi} cm</source>
        <translation>{label} {value} cm je zunaj meja {lo}–{hi} cm</translation>
    </message>
</context>
<context>
    <name>LanguageSwitch</name>
    <message>
        <source>Language: {0}</source>
        <translation>Jezik: {0}</translation>
    </message>
    <message>
        <source>Language: {0} (not kept for the next start: {1})</source>
        <translation>Jezik: {0} (ni shranjen za naslednji zagon: {1})</translation>
    </message>
</context>
<context>
    <name>LicencesDialog</name>
    <message>
        <source>Licences of the libraries AWS uses</source>
        <translation>Licence knjižnic, ki jih uporablja AWS</translation>
    </message>
</context>
<context>
    <name>Limit</name>
    <message>
        <source>flexion</source>
        <translation>Fleksija</translation>
    </message>
    <message>
        <source>retroflexion</source>
        <translation>Retrofleksija</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation>Abdukcija</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation>Addukcija</translation>
    </message>
    <message>
        <source>external rotation</source>
        <translation>Zunanja rotacija</translation>
    </message>
    <message>
        <source>internal rotation</source>
        <translation>Notranja rotacija</translation>
    </message>
    <message>
        <source>elbow flexion</source>
        <translation>Fleksija komolca</translation>
    </message>
    <message>
        <source>elbow extension</source>
        <translation>Ekstenzija komolca</translation>
    </message>
</context>
<context>
    <name>LimitAfterMore</name>
    <message>
        <source>flexion</source>
        <translation>fleksije</translation>
    </message>
    <message>
        <source>retroflexion</source>
        <translation>retrofleksije</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation>abdukcije</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation>addukcije</translation>
    </message>
    <message>
        <source>external rotation</source>
        <translation>zunanje rotacije</translation>
    </message>
    <message>
        <source>internal rotation</source>
        <translation>notranje rotacije</translation>
    </message>
    <message>
        <source>elbow flexion</source>
        <translation>fleksije komolca</translation>
    </message>
    <message>
        <source>elbow extension</source>
        <translation>ekstenzije komolca</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Patients cannot be saved: {0}</source>
        <translation>Pacientov ni mogoče shraniti: {0}</translation>
    </message>
    <message>
        <source>the patient database could not be opened</source>
        <translation>baze pacientov ni bilo mogoče odpreti</translation>
    </message>
    <message>
        <source>NOT SAVED — {0}</source>
        <translation>NI SHRANJENO — {0}</translation>
    </message>
    <message>
        <source>AWS — arm-reachable workspace</source>
        <translation>AWS — delovni prostor roke</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Pacient</translation>
    </message>
    <message>
        <source>Range of motion measurements</source>
        <translation>Meritve obsega gibljivosti</translation>
    </message>
    <message>
        <source>Add row</source>
        <translation>Dodaj vrstico</translation>
    </message>
    <message>
        <source>Add a dated row below the last one (the form scrolls)</source>
        <translation>Dodaj datirano vrstico pod zadnjo (obrazec se pomakne)</translation>
    </message>
    <message>
        <source>Graphics</source>
        <translation>Grafika</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>Primerjava</translation>
    </message>
    <message>
        <source>Which motion to train</source>
        <translation>Kateri gib vaditi</translation>
    </message>
    <message>
        <source>For the row picked first under Comparison: the workspace 10° more of each limit would add</source>
        <translation>Za vrstico, izbrano prvo pod Primerjava: koliko delovnega prostora bi dodalo 10° več pri vsakem gibu</translation>
    </message>
    <message>
        <source>RSA</source>
        <translation>RSA</translation>
    </message>
    <message>
        <source>Relative surface area per quadrant (Kurillo et al.), for comparison with camera-based studies</source>
        <translation>Relativna površina po kvadrantih (Kurillo in sod.), za primerjavo s študijami, merjenimi s kamero</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Izmerjeno</translation>
    </message>
    <message>
        <source>Measured reach of a row against its calculated workspace (File, Import measured reach)</source>
        <translation>Izmerjeni doseg vrstice ob njenem izračunanem delovnem prostoru (Datoteka, Uvozi izmerjeni doseg)</translation>
    </message>
    <message>
        <source>Put the cursor in the row to clear first</source>
        <translation>Najprej postavite kazalec v vrstico, ki jo želite počistiti</translation>
    </message>
    <message>
        <source>{name} — {title}</source>
        <translation>{name} — {title}</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nov pacient</translation>
    </message>
</context>
<context>
    <name>MeasuredBox</name>
    <message>
        <source>In</source>
        <translation>Zn.</translation>
    </message>
    <message>
        <source>Cov.</source>
        <translation>Pokr.</translation>
    </message>
    <message>
        <source>Fr.</source>
        <translation>Fr.</translation>
    </message>
    <message>
        <source>Sag.</source>
        <translation>Sag.</translation>
    </message>
    <message>
        <source>Hor.</source>
        <translation>Hor.</translation>
    </message>
    <message>
        <source>RSA</source>
        <translation>RSA</translation>
    </message>
    <message>
        <source>Hull</source>
        <translation>Ovojnica</translation>
    </message>
    <message>
        <source>Share of measured points inside the calculated workspace</source>
        <translation>Delež izmerjenih točk znotraj izračunanega delovnega prostora</translation>
    </message>
    <message>
        <source>Share of the calculated volume near a measured point</source>
        <translation>Delež izračunane prostornine blizu izmerjene točke</translation>
    </message>
    <message>
        <source>Frontal plane: Dice (1: the same outline)</source>
        <translation>Frontalna ravnina: Dice (1: enak obris)</translation>
    </message>
    <message>
        <source>Sagittal plane: Dice (1: the same outline)</source>
        <translation>Sagitalna ravnina: Dice (1: enak obris)</translation>
    </message>
    <message>
        <source>Horizontal plane: Dice (1: the same outline)</source>
        <translation>Horizontalna ravnina: Dice (1: enak obris)</translation>
    </message>
    <message>
        <source>Relative surface area of the measured points (the model&apos;s: RSA tab)</source>
        <translation>Relativna površina izmerjenih točk (površina modela: zavihek RSA)</translation>
    </message>
    <message>
        <source>Convex hull of the measured points beside the calculated envelope, dm³</source>
        <translation>Konveksna ovojnica izmerjenih točk ob izračunanem delovnem prostoru, dm³</translation>
    </message>
    <message>
        <source>File ▸ Import measured reach… adds a recording to a row; the report shows the three planes.</source>
        <translation>Datoteka ▸ Uvozi izmerjeni doseg … doda posnetek vrstici; poročilo pokaže tri ravnine.</translation>
    </message>
    <message>
        <source>the file&apos;s own axes (a CSV file, or a recording placed before frames were found)</source>
        <translation>osi datoteke (datoteka CSV ali posnetek, umeščen pred iskanjem koordinatnega sistema)</translation>
    </message>
    <message>
        <source>{key}: {frame}; inside within {tolerance} mm</source>
        <translation>{key}: {frame}; znotraj z dopustnim odstopanjem {tolerance} mm</translation>
    </message>
</context>
<context>
    <name>PatientListDialog</name>
    <message>
        <source>AWS patient files (*.aws)</source>
        <translation>Datoteke pacientov AWS (*.aws)</translation>
    </message>
    <message>
        <source>Open a patient</source>
        <translation>Odpri pacienta</translation>
    </message>
    <message>
        <source>Search name or register number</source>
        <translation>Iskanje po imenu ali številki kartoteke</translation>
    </message>
    <message>
        <source>Open a .aws file…</source>
        <translation>Odpri datoteko .aws …</translation>
    </message>
    <message>
        <source>Delete…</source>
        <translation>Izbriši…</translation>
    </message>
    <message>
        <source>Move the patient to the trash (File ▸ Deleted patients… restores it)</source>
        <translation>Premakni pacienta v koš (Datoteka ▸ Izbrisani pacienti… ga obnovi)</translation>
    </message>
    <message>
        <source>{name}   {number}   — last visit {last}</source>
        <translation>{name}   {number}   — zadnji obisk {last}</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(brez imena)</translation>
    </message>
    <message>
        <source>{name}   {number}   — no visit yet</source>
        <translation>{name}   {number}   — še brez obiska</translation>
    </message>
    <message>
        <source>(the clinic&apos;s version, in conflict)</source>
        <translation>(različica ambulante, v sporu)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Izbriši</translation>
    </message>
    <message>
        <source>Move {0} to the trash? File ▸ Deleted patients… restores it.</source>
        <translation>Premaknem {0} v koš? Datoteka ▸ Izbrisani pacienti… ga obnovi.</translation>
    </message>
    <message>
        <source>{0} is the clinic&apos;s version of a patient changed here and at the clinic, kept until the conflict is settled: it is not deleted. Open it and press Settle… (or File ▸ Synchronise with clinic…, Settle conflicts…); the version you do not keep then goes to the trash by itself.</source>
        <translation>{0} je različica ambulante za pacienta, ki je bil spremenjen tu in v ambulanti, shranjena, dokler spor ni razrešen: ni izbrisana. Odprite jo in pritisnite Razreši… (ali Datoteka ▸ Uskladi z ambulanto…, Razreši spore…); različica, ki je ne obdržite, gre nato sama v koš.</translation>
    </message>
    <message>
        <source>Open a patient file</source>
        <translation>Odpri datoteko pacienta</translation>
    </message>
</context>
<context>
    <name>PatientOpening</name>
    <message>
        <source>Open</source>
        <translation>Odpri</translation>
    </message>
    <message>
        <source>Opened {0}</source>
        <translation>Odprto: {0}</translation>
    </message>
    <message>
        <source>This file cannot be opened; nothing was changed.

Details: {0}</source>
        <translation>Te datoteke ni mogoče odpreti; nič ni bilo spremenjeno.

Podrobnosti: {0}</translation>
    </message>
    <message>
        <source>This patient was updated from the clinic</source>
        <translation>Ta pacient je bil posodobljen iz ambulante</translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <source>OK</source>
        <translation>V redu</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Odpri</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Shrani</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Prekliči</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Zapri</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Uveljavi</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Pomoč</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Da</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Ne</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Zavrzi</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Ponastavi</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Poskusi znova</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Prekini</translation>
    </message>
    <message>
        <source>Ignore</source>
        <translation>Prezri</translation>
    </message>
</context>
<context>
    <name>Questions</name>
    <message>
        <source>Unsaved changes</source>
        <translation>Neshranjene spremembe</translation>
    </message>
    <message>
        <source>This patient&apos;s latest changes are not saved.</source>
        <translation>Zadnje spremembe tega pacienta niso shranjene.</translation>
    </message>
    <message>
        <source>Reason: {0}</source>
        <translation>Razlog: {0}</translation>
    </message>
    <message>
        <source>Save again</source>
        <translation>Shrani znova</translation>
    </message>
    <message>
        <source>Keep mine as a copy</source>
        <translation>Moje obdrži kot kopijo</translation>
    </message>
    <message>
        <source>Save to file…</source>
        <translation>Shrani v datoteko…</translation>
    </message>
    <message>
        <source>Discard them</source>
        <translation>Zavrzi jih</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Prekliči</translation>
    </message>
    <message>
        <source>Changed meanwhile</source>
        <translation>Medtem spremenjeno</translation>
    </message>
    <message>
        <source>This patient was saved meanwhile somewhere else, so your changes were not saved over it.</source>
        <translation>Ta pacient je bil medtem shranjen drugje, zato vaše spremembe niso bile shranjene čezenj.</translation>
    </message>
    <message>
        <source>{0}.

Reload shows the saved version (your changes since are dropped); Keep mine as a copy stores your version as a new patient beside it.</source>
        <translation>{0}.

Naloži znova pokaže shranjeno različico (vaše spremembe od takrat se zavržejo); Moje obdrži kot kopijo shrani vašo različico kot novega pacienta poleg nje.</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Naloži znova</translation>
    </message>
    <message>
        <source>Decide later</source>
        <translation>Odloči pozneje</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Odpri</translation>
    </message>
    <message>
        <source>{file} holds {name}, who is already stored here, with other values.</source>
        <translation>{file} vsebuje pacienta {name}, ki je tu že shranjen, z drugimi vrednostmi.</translation>
    </message>
    <message>
        <source>a patient</source>
        <translation>pacienta</translation>
    </message>
    <message>
        <source>Update replaces the stored patient with the file&apos;s version; Keep both stores the file as a second patient.</source>
        <translation>Posodobi nadomesti shranjenega pacienta z različico iz datoteke; Obdrži oba shrani datoteko kot drugega pacienta.</translation>
    </message>
    <message>
        <source>Update</source>
        <translation>Posodobi</translation>
    </message>
    <message>
        <source>Keep both</source>
        <translation>Obdrži oba</translation>
    </message>
</context>
<context>
    <name>ReadOnlyCopy</name>
    <message>
        <source>Read-only: this is the clinic server&apos;s version of the patient, kept until the conflict is settled (File ▸ Synchronise with clinic…, Settle conflicts).</source>
        <translation>Samo za branje: to je različica pacienta s strežnika ambulante, shranjena, dokler spor ni razrešen (Datoteka ▸ Uskladi z ambulanto…, Razreši spore).</translation>
    </message>
    <message>
        <source>Still not checked: {0}</source>
        <translation>Še vedno ni preverjeno: {0}</translation>
    </message>
    <message>
        <source>Checked: this patient is not a conflict copy and can be edited</source>
        <translation>Preverjeno: ta pacient ni različica ambulante v sporu in ga lahko urejate</translation>
    </message>
    <message>
        <source>The clinic changed this patient again: its newest version is shown</source>
        <translation>Ambulanta je tega pacienta znova spremenila: prikazana je njena najnovejša različica</translation>
    </message>
    <message>
        <source>The conflict is settled: this is the patient as kept</source>
        <translation>Spor je razrešen: to je pacient, kot je bil ohranjen</translation>
    </message>
    <message>
        <source>The clinic server&apos;s version of this patient, kept by a sync beside this laptop&apos;s: read-only until settled.</source>
        <translation>Različica tega pacienta s strežnika ambulante, ki jo je uskladitev shranila poleg različice s tega prenosnika: samo za branje, dokler spor ni razrešen.</translation>
    </message>
    <message>
        <source>Check again</source>
        <translation>Preveri znova</translation>
    </message>
    <message>
        <source>Ask the database again whether this patient is the clinic&apos;s conflict copy</source>
        <translation>Znova vprašaj bazo, ali je ta pacient različica ambulante v sporu</translation>
    </message>
    <message>
        <source>Could not check whether this is the clinic&apos;s conflict copy ({0}): read-only until it can be checked; trying again.</source>
        <translation>Ni bilo mogoče preveriti, ali je to različica ambulante v sporu ({0}): samo za branje, poskušam znova.</translation>
    </message>
    <message>
        <source>Settle…</source>
        <translation>Razreši…</translation>
    </message>
    <message>
        <source>Read-only for now: the program could not check whether this is the clinic server&apos;s conflict copy of a patient ({0}); it tries again by itself, and Check again does so now.</source>
        <translation>Zaenkrat samo za branje: program ni mogel preveriti, ali je to različica pacienta s strežnika ambulante v sporu ({0}); znova poskusi sam, Preveri znova pa to stori takoj.</translation>
    </message>
    <message>
        <source>Synchronise with the clinic and settle the conflict</source>
        <translation>Uskladi z ambulanto in razreši spor</translation>
    </message>
</context>
<context>
    <name>ReportPreview</name>
    <message>
        <source>Report preview</source>
        <translation>Predogled poročila</translation>
    </message>
    <message>
        <source>&amp;Print…</source>
        <translation>Na&amp;tisni …</translation>
    </message>
    <message>
        <source>&amp;Save as PDF…</source>
        <translation>&amp;Shrani kot PDF …</translation>
    </message>
    <message>
        <source>Print</source>
        <translation>Tiskanje</translation>
    </message>
    <message>
        <source>The printer could not be started.</source>
        <translation>Tiskalnika ni bilo mogoče zagnati.</translation>
    </message>
    <message>
        <source>Save report as PDF</source>
        <translation>Shrani poročilo kot PDF</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>Dokumenti PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Save as PDF</source>
        <translation>Shrani kot PDF</translation>
    </message>
    <message>
        <source>The report could not be saved: {0}</source>
        <translation>Poročila ni bilo mogoče shraniti: {0}</translation>
    </message>
    <message>
        <source>The report was saved as
{0}</source>
        <translation>Poročilo je shranjeno kot
{0}</translation>
    </message>
    <message>
        <source>Open folder</source>
        <translation>Odpri mapo</translation>
    </message>
</context>
<context>
    <name>ResultLabel</name>
    <message>
        <source>Out of date: the row changed; a new result follows when it is complete and valid.</source>
        <translation>Zastarelo: vrstica se je spremenila; nov rezultat sledi, ko bo popolna in veljavna.</translation>
    </message>
</context>
<context>
    <name>RomRow</name>
    <message>
        <source>Clear this row</source>
        <translation>Počisti to vrstico</translation>
    </message>
    <message>
        <source>Date of the measurement of the healthy arm</source>
        <translation>Datum meritve zdrave roke</translation>
    </message>
    <message>
        <source>Date of the measurement (today when the row&apos;s first value is typed)</source>
        <translation>Datum meritve (današnji, ko vpišete prvo vrednost vrstice)</translation>
    </message>
    <message>
        <source>notes</source>
        <translation>opombe</translation>
    </message>
    <message>
        <source>Notes of this row:</source>
        <translation>Opombe te vrstice:</translation>
    </message>
    <message>
        <source>Notes of this row (why a visit has no values, how it was measured, …)</source>
        <translation>Opombe te vrstice (zakaj obisk nima vrednosti, kako je bilo merjeno, …)</translation>
    </message>
</context>
<context>
    <name>RomTable</name>
    <message>
        <source>active</source>
        <translation>aktivni</translation>
    </message>
    <message>
        <source>passive</source>
        <translation>pasivni</translation>
    </message>
    <message>
        <source>Flexion: how far the straight arm lifts forwards and up from hanging at the side. Degrees, {lo} to {hi}.</source>
        <translation>Fleksija: kako visoko se iztegnjena roka dvigne naprej in navzgor iz položaja ob telesu. Stopinje, od {lo} do {hi}.</translation>
    </message>
    <message>
        <source>Extension (retroflexion): how far the straight arm swings backwards behind the body. Degrees, {lo} to {hi}.</source>
        <translation>Ekstenzija (retrofleksija): kako daleč iztegnjena roka zaniha nazaj za telo. Stopinje, od {lo} do {hi}.</translation>
    </message>
    <message>
        <source>Abduction: how far the straight arm lifts sideways and up. Degrees, {lo} to {hi}.</source>
        <translation>Abdukcija: kako visoko se iztegnjena roka dvigne vstran in navzgor. Stopinje, od {lo} do {hi}.</translation>
    </message>
    <message>
        <source>Adduction: how far the arm crosses in front of the body towards the other side. Degrees, {lo} to {hi}.</source>
        <translation>Addukcija: kako daleč gre roka pred telesom proti drugi strani. Stopinje, od {lo} do {hi}.</translation>
    </message>
    <message>
        <source>External rotation: how far the upper arm turns outwards about its own length (the bent forearm moves away from the belly). Degrees, {lo} to {hi}.</source>
        <translation>Zunanja rotacija: kako daleč se nadlaket zavrti navzven okoli svoje osi (pokrčena podlaket se odmakne od trebuha). Stopinje, od {lo} do {hi}.</translation>
    </message>
    <message>
        <source>Internal rotation: how far the upper arm turns inwards about its own length (the bent forearm moves towards the belly). Degrees, {lo} to {hi}.</source>
        <translation>Notranja rotacija: kako daleč se nadlaket zavrti navznoter okoli svoje osi (pokrčena podlaket se približa trebuhu). Stopinje, od {lo} do {hi}.</translation>
    </message>
    <message>
        <source>Elbow flexion: how far the elbow bends. Degrees, {lo} to {hi}; may stay empty for a healthy elbow (150°).</source>
        <translation>Fleksija komolca: kako močno se komolec upogne. Stopinje, od {lo} do {hi}; pri zdravem komolcu lahko ostane prazno (150°).</translation>
    </message>
    <message>
        <source>Elbow extension: how straight the elbow gets; 0° is straight, below 0 when it cannot straighten (-20° is 20° short). Degrees, {lo} to {hi}; may stay empty (0°).</source>
        <translation>Ekstenzija komolca: kako iztegnjen je komolec; 0° je iztegnjen, pod 0, ko se ne more iztegniti (-20° pomeni 20° premalo). Stopinje, od {lo} do {hi}; lahko ostane prazno (0°).</translation>
    </message>
    <message>
        <source>Active: the patient moved the arm alone; passive: you moved it for the patient</source>
        <translation>Aktivno: pacient je roko premaknil sam; pasivno: roko ste premaknili vi</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>RoM</source>
        <translation>Obseg</translation>
    </message>
    <message>
        <source>Volume ± abs. error (rel. error %)</source>
        <translation>Prostornina ± abs. napaka (rel. napaka %)</translation>
    </message>
    <message>
        <source>% of healthy</source>
        <translation>% zdrave</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Opombe</translation>
    </message>
    <message>
        <source>healthy</source>
        <translation>zdrava</translation>
    </message>
    <message>
        <source>% of normal</source>
        <translation>% normalne</translation>
    </message>
    <message>
        <source>% of the normal arm (AAOS ranges at this height), Vn</source>
        <translation>% normalne roke (obsegi po AAOS pri tej višini), Vn</translation>
    </message>
    <message>
        <source>% of the healthy arm, Vh</source>
        <translation>% zdrave roke, Vh</translation>
    </message>
    <message>
        <source>The healthy arm ({0}), shown mirrored</source>
        <translation>Zdrava roka ({0}), prikazana prezrcaljeno</translation>
    </message>
    <message>
        <source>Right-click: clear this row (Edit ▸ Undo brings it back)</source>
        <translation>Desni klik: počisti to vrstico (Urejanje ▸ Razveljavi jo vrne)</translation>
    </message>
</context>
<context>
    <name>RowPanels</name>
    <message>
        <source>Compute a row first: measured reach is compared with a row&apos;s workspace</source>
        <translation>Najprej izračunajte vrstico: izmerjeni doseg se primerja z delovnim prostorom vrstice</translation>
    </message>
    <message>
        <source>{key}  normal arm (AAOS)</source>
        <translation>{key}  normalna roka (AAOS)</translation>
    </message>
    <message>
        <source>{0}  healthy, mirrored</source>
        <translation>{0}  zdrava roka, prezrcaljena</translation>
    </message>
    <message>
        <source>{0} (out of date)</source>
        <translation>{0} (zastarelo)</translation>
    </message>
    <message>
        <source>Computing: {percent} % (rows: {rows})</source>
        <translation>Računanje: {percent} % (vrstic: {rows})</translation>
    </message>
</context>
<context>
    <name>RowResults</name>
    <message>
        <source>adaptive</source>
        <translation>prilagodljiva</translation>
    </message>
    <message>
        <source>paper&apos;s</source>
        <translation>iz članka</translation>
    </message>
    <message>
        <source>simplified</source>
        <translation>poenostavljen</translation>
    </message>
    <message>
        <source>shoulder-complex</source>
        <translation>ramenski kompleks</translation>
    </message>
    <message>
        <source>no-girdle</source>
        <translation>brez ramenskega obroča</translation>
    </message>
    <message>
        <source>constant-girdle</source>
        <translation>s stalnim ramenskim obročem</translation>
    </message>
    <message>
        <source>Vn: needs a valid height</source>
        <translation>Vn: potrebna je veljavna višina</translation>
    </message>
    <message>
        <source>Vn: computing …</source>
        <translation>Vn: računanje …</translation>
    </message>
    <message>
        <source>computing …</source>
        <translation>računanje …</translation>
    </message>
    <message>
        <source>{0} (+{1} more)</source>
        <translation>{0} (in še {1})</translation>
    </message>
    <message>
        <source>Row {0}: {1}</source>
        <translation>Vrstica {0}: {1}</translation>
    </message>
    <message>
        <source>Not computed: these settings need about {0} GB of memory, more than the {1} GB allowed; choose a resolution of at least {2}°</source>
        <translation>Ni izračunano: te nastavitve potrebujejo približno {0} GB pomnilnika, več od dovoljenih {1} GB; izberite ločljivost vsaj {2}°</translation>
    </message>
    <message>
        <source>No result: {0}</source>
        <translation>Ni rezultata: {0}</translation>
    </message>
    <message>
        <source>waiting for {0}</source>
        <translation>manjka še: {0}</translation>
    </message>
    <message>
        <source>{0}  (from cache)</source>
        <translation>{0}  (iz predpomnilnika)</translation>
    </message>
    <message>
        <source>Estimate by the papers&apos; procedure (5° steps, ν = 10 %), shown while the converged volume is computed; it replaces this figure when it comes</source>
        <translation>Ocena po postopku iz člankov (koraki po 5°, ν = 10 %), prikazana med izračunom konvergirane prostornine; ta jo zamenja, ko je izračunana</translation>
    </message>
    <message>
        <source>{0}: estimate, computing the converged volume …</source>
        <translation>{0}: ocena, računam konvergirano prostornino …</translation>
    </message>
    <message>
        <source>Vn: not computed</source>
        <translation>Vn: ni izračunano</translation>
    </message>
    <message>
        <source>Normal arm: {0}</source>
        <translation>Normalna roka: {0}</translation>
    </message>
    <message>
        <source>Vn: computation failed</source>
        <translation>Vn: izračun ni uspel</translation>
    </message>
    <message>
        <source>Normal arm: computation failed: {0}</source>
        <translation>Normalna roka: izračun ni uspel: {0}</translation>
    </message>
    <message>
        <source>{method} method, {model} model, converged; computed in {seconds} s</source>
        <translation>metoda: {method}, model: {model}, konvergiralo; izračunano v {seconds} s</translation>
    </message>
    <message>
        <source>{method} method, {model} model, not converged; computed in {seconds} s</source>
        <translation>metoda: {method}, model: {model}, ni konvergiralo; izračunano v {seconds} s</translation>
    </message>
    <message>
        <source>rotation R = {order}</source>
        <translation>rotacija R = {order}</translation>
    </message>
    <message>
        <source>girdle {girdle}; counting {counting}</source>
        <translation>ramenski obroč: {girdle}; štetje: {counting}</translation>
    </message>
    <message>
        <source>Computation failed: {0}</source>
        <translation>Izračun ni uspel: {0}</translation>
    </message>
    <message>
        <source>Row {0}: computation failed: {1}</source>
        <translation>Vrstica {0}: izračun ni uspel: {1}</translation>
    </message>
    <message>
        <source>Vn: cancelled (F5 computes again)</source>
        <translation>Vn: preklicano (F5 izračuna znova)</translation>
    </message>
    <message>
        <source>cancelled (F5 computes again)</source>
        <translation>preklicano (F5 izračuna znova)</translation>
    </message>
    <message>
        <source>Computation cancelled</source>
        <translation>Izračun preklican</translation>
    </message>
    <message>
        <source>the healthy arm</source>
        <translation>zdrave roke</translation>
    </message>
    <message>
        <source>the normal arm</source>
        <translation>normalne roke</translation>
    </message>
    <message>
        <source>{row} / {ref} = {pct} %; deficit {deficit} % of {whose}</source>
        <translation>{row} / {ref} = {pct} %; primanjkljaj {deficit} % {whose}</translation>
    </message>
    <message>
        <source>Out of date: this row or {ref} changed</source>
        <translation>Zastarelo: spremenila se je ta vrstica ali {ref}</translation>
    </message>
</context>
<context>
    <name>SurfaceBox</name>
    <message>
        <source>upper medial</source>
        <translation>zgoraj medialno</translation>
    </message>
    <message>
        <source>lower medial</source>
        <translation>spodaj medialno</translation>
    </message>
    <message>
        <source>upper lateral</source>
        <translation>zgoraj lateralno</translation>
    </message>
    <message>
        <source>lower lateral</source>
        <translation>spodaj lateralno</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Skupaj</translation>
    </message>
    <message>
        <source>Share of the frontal hemisphere (radius = arm length) the wrist reaches; 1 is all</source>
        <translation>Delež sprednje polkrogle (polmer = dolžina roke), ki ga doseže zapestje; 1 je vsa</translation>
    </message>
    <message>
        <source>{q}: {name} (at most 0.25)</source>
        <translation>{q}: {name} (največ 0,25)</translation>
    </message>
    <message>
        <source>Relative surface area as Kurillo et al. (PLoS ONE 2012) define it: Q1 upper medial, Q2 lower medial, Q3 upper lateral, Q4 lower lateral. From the model, not a camera.</source>
        <translation>Relativna površina, kot jo opredelijo Kurillo in sod. (PLoS ONE 2012): Q1 zgoraj medialno, Q2 spodaj medialno, Q3 zgoraj lateralno, Q4 spodaj lateralno. Iz modela, ne s kamero.</translation>
    </message>
</context>
<context>
    <name>SyncDialog</name>
    <message>
        <source>Synchronise with clinic</source>
        <translation>Uskladi z ambulanto</translation>
    </message>
    <message>
        <source>Clinic server:</source>
        <translation>Strežnik ambulante:</translation>
    </message>
    <message>
        <source>A PostgreSQL URL or service name; the password comes from ~/.pgpass, never from here</source>
        <translation>Naslov URL ali ime storitve PostgreSQL; geslo pride iz ~/.pgpass, nikoli od tu</translation>
    </message>
    <message>
        <source>Synchronise</source>
        <translation>Uskladi</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Prekliči</translation>
    </message>
    <message>
        <source>Settle conflicts…</source>
        <translation>Razreši spore…</translation>
    </message>
    <message>
        <source>Type the clinic server first.</source>
        <translation>Najprej vpišite strežnik ambulante.</translation>
    </message>
    <message>
        <source>Synchronising…</source>
        <translation>Usklajujem…</translation>
    </message>
    <message>
        <source>Stopping after this patient…</source>
        <translation>Ustavljam po tem pacientu…</translation>
    </message>
    <message>
        <source>Synchronising… {0} %</source>
        <translation>Usklajujem… {0} %</translation>
    </message>
    <message>
        <source>{pushed} sent, {pulled} received, {merged} merged, {conflicts} changed on both sides.</source>
        <translation>poslanih {pushed}, prejetih {pulled}, združenih {merged}, spremenjenih na obeh straneh {conflicts}.</translation>
    </message>
    <message>
        <source>{0} skipped (listed below).</source>
        <translation>{0} preskočenih (seznam spodaj).</translation>
    </message>
    <message>
        <source>Stopped early: {0} So far: {1} The next synchronisation goes on from there; this laptop keeps working.</source>
        <translation>Ustavljeno prej: {0} Do zdaj: {1} Naslednja uskladitev nadaljuje od tam; prenosnik dela naprej.</translation>
    </message>
    <message>
        <source>Cancelled. So far: {0} The next synchronisation goes on from there.</source>
        <translation>Preklicano. Do zdaj: {0} Naslednja uskladitev nadaljuje od tam.</translation>
    </message>
    <message>
        <source>Done: {0}</source>
        <translation>Končano: {0}</translation>
    </message>
    <message>
        <source>Not synchronised: {0} This laptop keeps working; nothing was lost.</source>
        <translation>Ni usklajeno: {0} Prenosnik dela naprej; nič ni izgubljeno.</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Preklicano.</translation>
    </message>
    <message>
        <source>Settle conflicts… ({0})</source>
        <translation>Razreši spore… ({0})</translation>
    </message>
    <message>
        <source>Skipped, tried again by each synchronisation:</source>
        <translation>Preskočeni, vsaka uskladitev jih poskusi znova:</translation>
    </message>
</context>
<context>
    <name>Targets</name>
    <message>
        <source>Hand to mouth (eating, drinking): the humerus in the plane 87° forward, elevated 52° (Pearl et al. 1992, eating), the elbow flexed 130° (Safaee-Rad et al. 1990); axial rotation 30° external (own estimate).</source>
        <translation>Roka do ust (hranjenje, pitje): nadlahtnica v ravnini 87° naprej, dvignjena za 52° (Pearl in sod. 1992, hranjenje), komolec upognjen za 130° (Safaee-Rad in sod. 1990); osna rotacija 30° navzven (lastna ocena).</translation>
    </message>
    <message>
        <source>Hand on the top of the head (combing the hair): the humerus in the plane 54° forward, elevated 112° (Pearl et al. 1992, combing hair); the elbow flexed 130° and axial rotation 65° external (own estimates).</source>
        <translation>Roka na temenu (česanje): nadlahtnica v ravnini 54° naprej, dvignjena za 112° (Pearl in sod. 1992, česanje); komolec upognjen za 130° in osna rotacija 65° navzven (lastni oceni).</translation>
    </message>
    <message>
        <source>Hand behind the head (washing the hair): the elbow flexed 140° (Morrey et al. 1981, reaching the occiput); the humerus out to the side, elevated 130°, axial rotation 110° external (own estimates).</source>
        <translation>Roka za glavo (umivanje las): komolec upognjen za 140° (Morrey in sod. 1981, seganje do zatilja); nadlahtnica ob strani, dvignjena za 130°, osna rotacija 110° navzven (lastne ocene).</translation>
    </message>
    <message>
        <source>Hand to the opposite armpit (washing, dressing): the humerus in the plane 104° forward, across the body, elevated 52° (Pearl et al. 1992, washing axilla); the elbow flexed 110° and axial rotation 30° external (own estimates).</source>
        <translation>Roka do nasprotne pazduhe (umivanje, oblačenje): nadlahtnica v ravnini 104° naprej, čez telo, dvignjena za 52° (Pearl in sod. 1992, umivanje pazduhe); komolec upognjen za 110° in osna rotacija 30° navzven (lastni oceni).</translation>
    </message>
    <message>
        <source>Hand behind the back, at a back pocket (perineal care, dressing): the humerus in the plane 86° behind, elevated 38° (Pearl et al. 1992, reaching perineum); the elbow flexed 80° and axial rotation 145° internal (own estimates).</source>
        <translation>Roka za hrbtom, pri zadnjem žepu (nega presredka, oblačenje): nadlahtnica v ravnini 86° nazaj, dvignjena za 38° (Pearl in sod. 1992, seganje do presredka); komolec upognjen za 80° in osna rotacija 145° navznoter (lastni oceni).</translation>
    </message>
    <message>
        <source>Object on a shelf at head height in front: the humerus forward, elevated 85°, the forearm turned up, the elbow flexed 70° (own estimates; no source found).</source>
        <translation>Predmet na polici v višini glave spredaj: nadlahtnica naprej, dvignjena za 85°, podlaket obrnjena navzgor, komolec upognjen za 70° (lastne ocene; vira nismo našli).</translation>
    </message>
    <message>
        <source>Object on a table in front: the humerus in the plane 70° forward, elevated 20°, axial rotation 60° external, the elbow flexed 70° (own estimates; no source found).</source>
        <translation>Predmet na mizi spredaj: nadlahtnica v ravnini 70° naprej, dvignjena za 20°, osna rotacija 60° navzven, komolec upognjen za 70° (lastne ocene; vira nismo našli).</translation>
    </message>
</context>
<context>
    <name>TrainingBox</name>
    <message>
        <source>{limit} is already at its maximum</source>
        <translation>{limit} je že največja možna</translation>
    </message>
    <message>
        <source>no measurable gain for {step}° more {limit}</source>
        <translation>ni merljivega pridobitka za {step}° več {limit}</translation>
    </message>
    <message>
        <source>+{gain} dm³ for {step}° more {limit}</source>
        <translation>+{gain} dm³ za {step}° več {limit}</translation>
    </message>
    <message>
        <source>Reaches every target: {0}</source>
        <translation>Doseže vse cilje: {0}</translation>
    </message>
    <message>
        <source>Cannot reach any target: {0}</source>
        <translation>Ne doseže nobenega cilja: {0}</translation>
    </message>
    <message>
        <source>Reaches: {yes} · Cannot reach: {no}</source>
        <translation>Doseže: {yes} · Ne doseže: {no}</translation>
    </message>
    <message>
        <source>Waiting for a current result of {0}.</source>
        <translation>Čaka na ažuren rezultat: {0}.</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>računanje …</translation>
    </message>
    <message>
        <source>≈ first estimate, refining… {0} %</source>
        <translation>≈ prva ocena, natančnejši izračun … {0} %</translation>
    </message>
    <message>
        <source>computing… {0} %</source>
        <translation>računanje … {0} %</translation>
    </message>
    <message>
        <source>Not computed: {0}</source>
        <translation>Ni izračunano: {0}</translation>
    </message>
    <message>
        <source>First estimate by the papers&apos; procedure (cubes at 5°); the converged value follows</source>
        <translation>Prva ocena po postopku iz člankov (kocke pri 5°); natančna vrednost sledi</translation>
    </message>
    <message>
        <source>{limit}: {start}° → {end}°, ± {error} dm³ (error of the two volumes)</source>
        <translation>{limit}: {start}° → {end}°, ± {error} dm³ (napaka obeh prostornin)</translation>
    </message>
    <message>
        <source>{0}: which motion to train</source>
        <translation>{0}: kateri gib vaditi</translation>
    </message>
    <message>
        <source>Which motion to train</source>
        <translation>Kateri gib vaditi</translation>
    </message>
</context>
<context>
    <name>UnsavedGuard</name>
    <message>
        <source>Reload</source>
        <translation>Naloži znova</translation>
    </message>
    <message>
        <source>Reloaded the saved version</source>
        <translation>Naložena je shranjena različica</translation>
    </message>
    <message>
        <source>Saved, but no daily backup: {0}</source>
        <translation>Shranjeno, a brez dnevne varnostne kopije: {0}</translation>
    </message>
    <message>
        <source>Not saved: changed meanwhile elsewhere</source>
        <translation>Ni shranjeno: medtem spremenjeno drugje</translation>
    </message>
    <message>
        <source>Not saved: {0}</source>
        <translation>Ni shranjeno: {0}</translation>
    </message>
    <message>
        <source>Not saved: {0} (trying again)</source>
        <translation>Ni shranjeno: {0} (poskušam znova)</translation>
    </message>
    <message>
        <source>Saved {0}</source>
        <translation>Shranjeno: {0}</translation>
    </message>
    <message>
        <source>the patient</source>
        <translation>pacient</translation>
    </message>
    <message>
        <source>Nothing to save yet: the sheet is empty</source>
        <translation>Še ni česa shraniti: list je prazen</translation>
    </message>
    <message>
        <source>patient</source>
        <translation>pacient</translation>
    </message>
    <message>
        <source>Save the patient as a file</source>
        <translation>Shrani pacienta v datoteko</translation>
    </message>
    <message>
        <source>Save as file</source>
        <translation>Shrani v datoteko</translation>
    </message>
    <message>
        <source>The file was not written: {0}</source>
        <translation>Datoteka ni bila zapisana: {0}</translation>
    </message>
</context>
<context>
    <name>ViewPanel</name>
    <message>
        <source>{row} reaches</source>
        <translation>{row} doseže</translation>
    </message>
    <message>
        <source>{row} cannot reach</source>
        <translation>{row} ne doseže</translation>
    </message>
    <message>
        <source>Type a visit to see its workspace</source>
        <translation>Vpišite obisk, da vidite njegov delovni prostor</translation>
    </message>
    <message>
        <source>The figure could not be drawn: {0}</source>
        <translation>Slike ni bilo mogoče narisati: {0}</translation>
    </message>
</context>
<context>
    <name>WindowActions</name>
    <message>
        <source>This is the demo patient of the 2004 paper. File ▸ New starts a real one.</source>
        <translation>To je predstavitveni pacient iz članka iz leta 2004. Datoteka ▸ Nov začne pravega.</translation>
    </message>
    <message>
        <source>Hide this line</source>
        <translation>Skrij to vrstico</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nov</translation>
    </message>
    <message>
        <source>Start a new patient sheet</source>
        <translation>Začni nov list pacienta</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Odpri …</translation>
    </message>
    <message>
        <source>Open a patient</source>
        <translation>Odpri pacienta</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Shrani</translation>
    </message>
    <message>
        <source>Save the patient on this laptop (also saved automatically)</source>
        <translation>Shrani pacienta na tem računalniku (shranjuje se tudi samodejno)</translation>
    </message>
    <message>
        <source>Save as &amp;file…</source>
        <translation>Shrani v &amp;datoteko …</translation>
    </message>
    <message>
        <source>Save the patient as a .aws file for a colleague</source>
        <translation>Shrani pacienta v datoteko .aws za kolega</translation>
    </message>
    <message>
        <source>&amp;Print…</source>
        <translation>Na&amp;tisni …</translation>
    </message>
    <message>
        <source>Print the patient&apos;s report</source>
        <translation>Natisni pacientovo poročilo</translation>
    </message>
    <message>
        <source>&amp;Compute all</source>
        <translation>&amp;Izračunaj vse</translation>
    </message>
    <message>
        <source>Compute every complete row now</source>
        <translation>Takoj izračunaj vse izpolnjene vrstice</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>Navodila za &amp;uporabo</translation>
    </message>
    <message>
        <source>The user guide</source>
        <translation>Navodila za uporabo</translation>
    </message>
    <message>
        <source>&amp;About AWS</source>
        <translation>&amp;O programu AWS</translation>
    </message>
    <message>
        <source>Version, build, models, data folder and licences</source>
        <translation>Različica, gradnja, modela, mapa s podatki in licence</translation>
    </message>
    <message>
        <source>C&amp;lear row</source>
        <translation>&amp;Počisti vrstico</translation>
    </message>
    <message>
        <source>Empty every cell of the row the cursor is in (Undo brings it back)</source>
        <translation>Izprazni vse celice vrstice, v kateri je kazalec (Razveljavi jo vrne)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Razveljavi</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Uveljavi znova</translation>
    </message>
    <message>
        <source>E&amp;xit</source>
        <translation>Iz&amp;hod</translation>
    </message>
    <message>
        <source>Close AWS</source>
        <translation>Zapri AWS</translation>
    </message>
    <message>
        <source>&amp;Deleted patients…</source>
        <translation>&amp;Izbrisani pacienti…</translation>
    </message>
    <message>
        <source>Patients moved to the trash, to restore them</source>
        <translation>Pacienti, premaknjeni v koš, za obnovitev</translation>
    </message>
    <message>
        <source>S&amp;ynchronise with clinic…</source>
        <translation>&amp;Uskladi z ambulanto…</translation>
    </message>
    <message>
        <source>Send this laptop&apos;s changes to the clinic&apos;s server and receive everyone else&apos;s</source>
        <translation>Pošlji spremembe s tega prenosnika na strežnik ambulante in prejmi spremembe drugih</translation>
    </message>
    <message>
        <source>C&amp;ohort…</source>
        <translation>&amp;Skupina …</translation>
    </message>
    <message>
        <source>All patients at once: volumes over time, filters, exports</source>
        <translation>Vsi pacienti hkrati: prostornine skozi čas, filtri, izvozi</translation>
    </message>
    <message>
        <source>The patient database could not be opened (see the status bar)</source>
        <translation>Baze pacientov ni bilo mogoče odpreti (glejte vrstico stanja)</translation>
    </message>
    <message>
        <source>Import &amp;measured reach…</source>
        <translation>Uvozi iz&amp;merjeni doseg …</translation>
    </message>
    <message>
        <source>Add a motion-capture recording or a traced outline (C3D, TRC, CSV) to a row</source>
        <translation>Vrstici dodaj posnetek zajema gibanja ali narisan obris (C3D, TRC, CSV)</translation>
    </message>
    <message>
        <source>Open the &amp;demo patient</source>
        <translation>Odpri &amp;predstavitvenega pacienta</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datoteka</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Urejanje</translation>
    </message>
    <message>
        <source>&amp;Compute</source>
        <translation>&amp;Izračun</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jezik</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Pomoč</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Glavna orodna vrstica</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Prekliči</translation>
    </message>
    <message>
        <source>Stop the computations that are running (Esc)</source>
        <translation>Ustavi izračune, ki tečejo (Esc)</translation>
    </message>
    <message>
        <source>patient</source>
        <translation>pacient</translation>
    </message>
    <message>
        <source>-report</source>
        <translation>-poročilo</translation>
    </message>
    <message>
        <source>Making the report…</source>
        <translation>Izdelujem poročilo …</translation>
    </message>
    <message>
        <source>Making the report… {0} %</source>
        <translation>Izdelujem poročilo … {0} %</translation>
    </message>
    <message>
        <source>Print</source>
        <translation>Tiskanje</translation>
    </message>
    <message>
        <source>The report could not be made: {0}</source>
        <translation>Poročila ni bilo mogoče izdelati: {0}</translation>
    </message>
    <message>
        <source>Report ready</source>
        <translation>Poročilo je pripravljeno</translation>
    </message>
</context>
</TS>
