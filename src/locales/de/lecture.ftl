## Vorlesungsdateien, wieder eingelesen (src/lecture/format.js, pack.js, edit.js): was an einem Dokument nicht stimmt.
## Feldnamen in Anführungszeichen ("format", "steps", title, controls.hidden) sind die JSON-Namen der Datei
## und bleiben in jeder Sprache, wie sie sind.

# Der Titel einer neuen Vorlesung, der ins Dokument geschrieben wird
lecture-default-title = Meine Vorlesung
# Der Titel eines Vorlesungsdokuments, das keinen hat
lecture-untitled = Eine Vorlesung
# Der Titel eines Schritts, der keinen hat, wird ins Dokument geschrieben
lecture-untitled-step = Unbenannter Schritt
# Der Titel eines neuen Schritts, bevor die Autorin einen eintippt
lecture-new-step = Ein neuer Schritt
# $size: eine schon formatierte Größe, z. B. 1,2
lecture-size-mb = { $size } MB
lecture-size-kb = { $size } kB

# Wie die Meldungen eine Vorlesung nennen, wenn nichts sie benennt
lecture-name-default = die Vorlesung
lecture-name-kept = die in diesem Browser gespeicherte Vorlesung
lecture-name-editing = die Vorlesung, die gerade bearbeitet wird
lecture-name-edit = Vorlesung
lecture-name-link = die Vorlesung im Link
lecture-name-other-window = die Vorlesung des anderen Fensters
# $name: der Dateiname, wie ihn die Leserin angegeben hat
lecture-name-file = die Datei „{ $name }“
# $name: die Adresse, die ?lecture= angegeben hat
lecture-name-url = die Vorlesung „{ $name }“

# Jede Meldung zu einem Dokument: $name ist eine der lecture-name-…-Meldungen, $message das Problem
lecture-read-about = { $name }: { $message }
# Ein fehlerhafter Schritt: $number seine Nummer (1, 2, …), $title sein Titel, wie er dasteht, $message das Problem
lecture-read-step = Schritt { $number } („{ $title }“): { $message }
lecture-read-step-untitled = Schritt { $number }: { $message }
# $size, $limit: Größen wie „10,0 MB“
lecture-read-too-big = ist { $size } groß, mehr als die { $limit }, die eine Vorlesung haben darf; nicht geöffnet
# $error: die Worte des Browsers, auf Englisch
lecture-read-not-json = ist kein JSON ({ $error }); nicht geöffnet. Eine Vorlesung ist die .json-Datei, die „Vorlesung speichern“ schreibt.
# $format: der Name des Formats, phong-lecture
lecture-read-not-lecture = ist keine Vorlesung (in einer Vorlesungsdatei steht "format": "{ $format }"); nicht geöffnet
# $version: was in der Datei steht; $newest: das neueste Format, das diese Seite liest
lecture-read-bad-version = "version": { $version } ist keine Version des Vorlesungsformats (1 bis { $newest }); nicht geöffnet
lecture-read-newer = wurde mit einer neueren Version dieser Seite geschrieben (Vorlesungsformat { $version }; diese Seite liest die Formate 1 bis { $newest }); nicht geöffnet. Öffne sie in der Seite, mit der sie erstellt wurde, oder aktualisiere diese hier.
# $field: der Name eines Felds in der Datei
lecture-read-unknown-field = unbekanntes Feld "{ $field }" ignoriert
lecture-read-no-steps = hat keine Liste "steps"; nicht geöffnet
# $count: die Schritte in der Datei; $limit: die Höchstzahl einer Vorlesung
lecture-read-too-many-steps = hat { $count } Schritte, mehr als die erlaubten { $limit }; die ersten { $limit } geöffnet
lecture-read-no-step-opened = hat keinen Schritt, der sich öffnen ließ
# $field: der Name des Felds in der Datei; $kind: der gefundene JSON-Typ (number, object, boolean)
lecture-read-not-text = { $field }: kein Text ({ $kind }); ignoriert
# $length: die Zeichen des Texts; $max: die Höchstzahl des Felds
lecture-read-text-too-long = { $field }: { $length } Zeichen, mehr als die erlaubten { $max }; dort abgeschnitten
lecture-read-rules-not-object = { $field }: kein Objekt mit den Listen "hidden" und "locked"; ignoriert
lecture-read-rules-not-list = { $field }: keine Liste; ignoriert
# $group: was in der Datei steht; $groups: die Namen, die eine Datei verwenden darf
lecture-read-rules-unknown-group = { $field }: "{ $group }" ist keines der Bedienelemente der Seite ({ $groups }); ignoriert
# $key: der Name eines Felds innerhalb von $field
lecture-read-unknown-subfield = { $field }: unbekanntes Feld "{ $key }" ignoriert
lecture-read-step-not-object = kein Objekt; weggelassen
lecture-read-scene-missing = scene: fehlt (die Szene eines Schritts ist der Hash eines Links, etwa "v=3&preset=lecture"); weggelassen
# $reason: warum die Seite den Link der Szene nicht öffnen kann
lecture-read-scene-bad = scene: { $reason }; weggelassen
# $title: der stattdessen vergebene Titel (lecture-untitled-step)
lecture-read-title-missing = title: fehlt; „{ $title }“ genannt
# $panel: was in der Datei steht; $panels: die Namen, die eine Datei verwenden darf
lecture-read-bad-panel = panel: "{ $panel }" ist kein Panel ({ $panels }); ignoriert
lecture-read-bad-values = values: gezeigt werden nur Pfade im Zustand der Szene (etwa "material.shininess"); die anderen ignoriert
# $activity: was in der Datei steht; $activities: die Namen, die eine Datei verwenden darf
lecture-read-bad-activity = activity: "{ $activity }" ist keine Aktivität ({ $activities }); ignoriert
lecture-read-predict-unknown = activity: "predict" fragt nach einem Schritt der eingebauten Tour, so wie ihr Preset ihn zeigt; ignoriert

# $length: die Zeichen des Links; $max: die Höchstzahl, die ein Link trägt
lecture-pack-too-long = ist { $length } Zeichen lang, mehr als die { $max }, die ein Link trägt; nicht geöffnet
lecture-pack-unreadable = konnte nicht gelesen werden (wurde der Link abgeschnitten oder verändert?); nicht geöffnet. Lass dir den Link noch einmal schicken oder die Datei der Vorlesung.

# Bearbeitungen, die der Editor ablehnt (src/lecture/edit.js). $max: Zeichen
lecture-edit-too-big = diese Änderung würde die Vorlesung länger machen als die { $max } Zeichen, die eine Vorlesung haben darf; nicht ausgeführt
lecture-edit-not-made = die Änderung wurde nicht ausgeführt
lecture-edit-keeps-scene = der Schritt behält seine Szene
# $number: die Nummer eines Schritts, 1, 2, …
lecture-edit-no-step = es gibt keinen Schritt { $number }
# $max: die Höchstzahl an Schritten einer Vorlesung
lecture-edit-too-many = eine Vorlesung hat höchstens { $max } Schritte; kein Schritt hinzugefügt
# $field: was der Code verlangt hat
lecture-edit-no-field = ein Schritt hat kein Feld "{ $field }", das der Editor setzt
lecture-edit-not-text = Schritt { $number }: { $field }: kein Text; nicht geändert
lecture-edit-bad-panel = Schritt { $number }: panel: "{ $panel }" ist kein Panel ({ $panels }); nicht geändert
lecture-edit-title-not-text = title: kein Text; nicht geändert

## ?lecture= in der Adresse (src/app/lectures.js). „URL: lecture:“ nennt den Parameter der Adresse und
## bleibt, wie es ist; $name ist lecture-name-url.
lecture-url-no-draft = URL: lecture=draft: in diesem Browser wird keine Vorlesung bearbeitet (ein Entwurf lebt in dem Browser, in dem er entstand); die eingebaute Tour gezeigt
lecture-url-empty = URL: lecture: { $name } ist leer (?lecture= erwartet die Adresse der .json-Datei einer Vorlesung neben der Seite); die eingebaute Tour gezeigt
lecture-url-not-beside = URL: lecture: { $name } ist keine Adresse neben der Seite: ?lecture= erwartet eine relative Adresse wie lectures/week3.json (oder eine im Link gepackte Vorlesung); die eingebaute Tour gezeigt
lecture-url-from-file = URL: lecture: { $name } kann von einer Seite, die als Datei geöffnet ist, nicht geladen werden: öffne sie stattdessen mit „Vorlesung öffnen“; die eingebaute Tour gezeigt
lecture-url-other-origin = URL: lecture: { $name } liegt nicht neben der Seite; die eingebaute Tour gezeigt
# $error: die Worte des Browsers, auf Englisch
lecture-url-fetch-failed = URL: lecture: { $name } konnte nicht geladen werden ({ $error }); die eingebaute Tour gezeigt
lecture-url-not-found = URL: lecture: { $name } wurde nicht gefunden (HTTP 404); die eingebaute Tour gezeigt
# $status: der HTTP-Status des Servers, z. B. 500
lecture-url-http-error = URL: lecture: { $name } konnte nicht geladen werden (HTTP { $status }); die eingebaute Tour gezeigt
lecture-url-too-big = URL: lecture: { $name } ist { $size } groß, mehr als die { $limit }, die eine Vorlesung haben darf; die eingebaute Tour gezeigt
# $message: was mit dem Dokument nicht stimmt (lecture-read-about)
lecture-url-message = URL: lecture: { $message }
lecture-url-showed-tour = URL: lecture: die eingebaute Tour gezeigt

## „Deine Vorlesung“: der Vorlesungseditor in „Erkunden“ (src/ui/lecture-editor.js).

# Hinter dem Titel des Panels: wie viele Schritte die Vorlesung hat
lecture-count = ({ $count ->
    [one] { $count } Schritt
   *[other] { $count } Schritte
})
lecture-no-storage = dieser Browser gibt der Seite keinen Speicher
# $reason: warum der Browser es abgelehnt hat, in seinen eigenen Worten (oft Englisch)
lecture-storage-refused = Vorlesung: dieser Browser hat sich geweigert, den Entwurf zu speichern ({ $reason }): Speichere die Vorlesung in eine Datei, bevor du die Seite verlässt, sonst ist sie verloren
lecture-playing-empty = Die Vorlesung hat keine Schritte: Die Tour zeigt die eingebaute Tour.
lecture-undone = Rückgängig gemacht.
lecture-nothing-to-undo = Nichts rückgängig zu machen.
lecture-redone = Wiederhergestellt.
lecture-nothing-to-redo = Nichts wiederherzustellen.
# $number: die Nummer des neuen Schritts, 1, 2, …
lecture-added = Die Szene als Schritt { $number } hinzugefügt.
# $from, $to: die Nummern des Schritts vorher und nachher, 1, 2, …
lecture-moved = Schritt { $from } an Stelle { $to } verschoben.
# $title: der Titel des Schritts, wie die Autorin ihn geschrieben hat
lecture-deleted = Schritt { $number } („{ $title }“) gelöscht: „Rückgängig“ holt ihn zurück.
lecture-play-empty = Die Vorlesung hat noch keine Schritte: Füge zuerst die Szene auf der Seite als Schritt hinzu.
# $title: der Titel der Vorlesung, wie die Autorin ihn geschrieben hat
lecture-playing = „{ $title }“ läuft im Feld der Tour: „Weiter“ und „Zurück“ (oder Bild ab und Bild auf) gehen durch die Schritte.
lecture-builtin-again = Das Feld der Tour spielt wieder die eingebaute Tour; deine Vorlesung bleibt hier.
# $file: der Name der gespeicherten Datei; ?lecture= ist der Parameter der Adresse und bleibt, wie er ist
lecture-saved = Als { $file } gespeichert: Leg die Datei neben die Seite und öffne sie mit ?lecture={ $file } oder hier mit „Vorlesung öffnen…“.
lecture-file-too-big = ist { $size } groß, mehr als die { $limit }, die eine Vorlesung haben darf; nicht gelesen, nicht geöffnet
# $error: die Worte des Browsers, oft Englisch
lecture-file-unreadable = konnte nicht gelesen werden ({ $error }); nicht geöffnet
# $file: der Name der Datei; $count: ihre Schritte; $replaced: yes, wenn der Editor vorher eine Vorlesung hatte
lecture-opened = { $replaced ->
    [yes] { $file } geöffnet ({ $count ->
        [one] { $count } Schritt
       *[other] { $count } Schritte
    }); deine vorherige Vorlesung ist einen Klick auf „Rückgängig“ entfernt (in „Deine Vorlesung“).
   *[no] { $file } geöffnet ({ $count ->
        [one] { $count } Schritt
       *[other] { $count } Schritte
    }).
}
lecture-link-empty = Die Vorlesung hat noch keine Schritte: Es gibt nichts, worauf ein Link zeigen könnte.
# $file: der Dateiname, den „Vorlesung speichern“ vergibt
lecture-link-too-long = Diese Vorlesung ist zu lang für einen Link. Speichere sie („Vorlesung speichern“), leg { $file } neben die Seite und teile die Adresse der Seite mit ?lecture={ $file }.
# $length: die Zeichen des Links
lecture-link-copied = Link kopiert: Er enthält die Vorlesung selbst ({ $length } Zeichen) und öffnet sich bei der Szene auf der Seite.

lecture-intro = Eine eigene Vorlesung: die Szenen in deiner Reihenfolge, mit deinen Worten. Sie wird beim Arbeiten in diesem Browser gespeichert; speichere sie als Datei, um sie überallhin mitzunehmen.
lecture-title = Titel der Vorlesung
lecture-add = Diese Szene als Schritt hinzufügen
lecture-from-tour = Mit der eingebauten Tour beginnen
# $count: die Schritte der eingebauten Tour
lecture-copied-tour = Die { $count } Schritte der eingebauten Tour kopiert: „Rückgängig“ holt die vorherige Vorlesung zurück.
lecture-new = Neue leere Vorlesung
lecture-new-done = Eine neue, leere Vorlesung: „Rückgängig“ holt die vorherige zurück.
lecture-undo = ↶ Rückgängig
    .title = Die letzte Änderung an der Vorlesung rückgängig machen (Strg+Z in diesem Panel)
lecture-redo = ↷ Wiederherstellen
    .title = Wiederherstellen (Strg+Umschalt+Z in diesem Panel)
lecture-play = Diese Vorlesung abspielen
lecture-builtin = Zurück zur eingebauten Tour
lecture-save = Vorlesung speichern
lecture-open = Vorlesung öffnen…
lecture-file =
    .aria-label = Vorlesungsdatei zum Öffnen
lecture-link = Link zur Vorlesung kopieren
lecture-steps =
    .aria-label = Die Schritte der Vorlesung (Alt+↑ und Alt+↓ verschieben den fokussierten Schritt)
lecture-empty = Noch keine Schritte: Wähle eine Szene (über das Schrittmenü oder die Schieberegler) und füge sie hinzu, oder beginne mit der eingebauten Tour.

# Das Feld des ausgewählten Schritts; $number: seine Nummer, 1, 2, …
lecture-step-words = Schritt { $number }: seine Texte
lecture-field-title = Titel
lecture-field-caption = Bildunterschrift
lecture-field-caption-hint = (was das Publikum liest; leer: die des Presets)
lecture-field-notes = Vortragsnotizen
lecture-field-notes-hint = (nur im Fenster der Referentenansicht)
lecture-field-section = Abschnitt
lecture-field-panel = Panel, das die Aussage trägt
lecture-panel-none = keines
# $title: lecture-untitled-step
lecture-title-needed = Ein Schritt braucht einen Titel: Er heißt „{ $title }“, bis du ihm einen gibst.
lecture-use-scene = Die Szene auf der Seite übernehmen
lecture-used-scene = Schritt { $number } zeigt jetzt die Szene auf der Seite.

# Die Schaltflächen der Symbole: der Wert ist, wie ein Screenreader das Symbol nennt (der Titel der
# Schaltfläche), das aria-label, was die Schaltfläche tut.
lecture-symbols =
    .aria-label = Ein Symbol an der Schreibmarke einfügen
lecture-symbol-n-hat = n Dach, die Normale
    .aria-label = n Dach einfügen, die Normale
lecture-symbol-l-hat = l Dach, zum Licht hin
    .aria-label = l Dach einfügen, zum Licht hin
lecture-symbol-h-hat = h Dach, der Halbvektor
    .aria-label = h Dach einfügen, der Halbvektor
lecture-symbol-v-hat = v Dach, zum Auge hin
    .aria-label = v Dach einfügen, zum Auge hin
lecture-symbol-dot = Punkt
    .aria-label = Punkt einfügen
lecture-symbol-inverse = Inverse, hoch minus eins
    .aria-label = Inverse einfügen, hoch minus eins
lecture-symbol-transpose = Transponierte, hochgestelltes T
    .aria-label = Transponierte einfügen, hochgestelltes T
lecture-symbol-sum = Summe, Sigma
    .aria-label = Summe einfügen, Sigma
lecture-symbol-degrees = Grad
    .aria-label = Grad einfügen
lecture-symbol-at-most = höchstens
    .aria-label = höchstens einfügen

# Ein Schritt in der Liste. $number: seine Nummer; $title: sein Titel, wie er dasteht; $selected: yes oder no
lecture-item = { $selected ->
    [yes] Schritt { $number }. { $title }, ausgewählt
   *[no] Schritt { $number }. { $title }
}
lecture-grip = Ziehen zum Verschieben
lecture-item-open = Öffnen
    .title = Zeigen
    .aria-label = Schritt { $number } zeigen
lecture-item-up =
    .title = Nach oben
    .aria-label = Schritt { $number } nach oben
lecture-item-down =
    .title = Nach unten
    .aria-label = Schritt { $number } nach unten
lecture-item-duplicate = Duplizieren
    .title = Duplizieren
    .aria-label = Schritt { $number } duplizieren
lecture-item-delete = Löschen
    .title = Löschen
    .aria-label = Schritt { $number } löschen
# $number: der duplizierte Schritt; $copy: die Nummer der Kopie
lecture-duplicated = Schritt { $number } als Schritt { $copy } dupliziert.

# Was das Publikum sieht: die Regeln
lecture-rules = Was das Publikum sieht
lecture-rules-hint = Solange dieser Teil offen ist, zeigt die Seite diese Regeln an, damit du siehst, was das Publikum sehen wird.
lecture-rules-for = Regeln für
lecture-rules-all = die ganze Vorlesung
lecture-rules-step = nur den ausgewählten Schritt
lecture-scope-all = Jeder Schritt ohne eigene Regeln.
lecture-scope-own = Schritt { $number } hat eigene Regeln.
lecture-scope-follows = Schritt { $number } folgt den Regeln der Vorlesung; eine Änderung gibt ihm eigene.
lecture-rules-follow = Dieser Schritt folgt den Regeln der Vorlesung
lecture-follows-rules = Schritt { $number } folgt den Regeln der Vorlesung.
lecture-rule-shown = Sichtbar
lecture-rule-hidden = Ausgeblendet
lecture-rule-locked = Gesperrt
# Die Gruppen, die eine Regel ausblendet oder sperrt: die Abschnitte des Bedienfelds und die Panels der Seite
lecture-group-scene = Szene
lecture-group-object = Objekt
lecture-group-normals = Normalen und Achsen
lecture-group-transform = Transformation (MV = V·T·Rx·Ry·Rz·S·R₂)
lecture-group-camera = Kamera (V)
lecture-group-material = Material
lecture-group-ambient = Globales ambientes Licht
lecture-group-lights = Lichtquellen
lecture-group-equation = Das Panel der Gleichung
lecture-group-matrices = Matrizen-Panel
lecture-group-stack = Matrix-Stack-Panel
lecture-group-inspector = Pixel-Inspektor
# Der Hinweis unter dem Titel einer gesperrten Gruppe (src/ui/control-rules.js)
lecture-locked-note = In diesem Schritt der Vorlesung gesperrt: sichtbar, aber nicht veränderbar.

## Die Referentenansicht (src/ui/presenter.js): Uhr, Notizen und nächster Schritt im zweiten Fenster, und ihre Schaltfläche.

# Der Titel des Fensters der Referentenansicht; $title: der eigene Titel der Seite
lecture-presenter-window-title = Referentenansicht · { $title }
lecture-presenter-bar =
    .aria-label = Referentenansicht: Uhr und Schritte
# Vor der Uhrzeit
lecture-presenter-time = Uhrzeit
# Vor der Zeit seit Beginn der Vorlesung (m:ss)
lecture-presenter-elapsed = Vergangen
    .aria-label = Zeit seit Beginn der Vorlesung
lecture-presenter-restart = Uhr neu starten
lecture-presenter-previous = ← Zurück
lecture-presenter-next = Weiter →
lecture-presenter-connected = Das Fenster des Publikums folgt diesem hier.
lecture-presenter-alone = Kein Fenster für das Publikum ist offen: Öffne diese Seite in einem anderen Fenster, um sie zu präsentieren.
lecture-presenter-notes = Notizen
lecture-presenter-no-notes = Keine Notizen zu diesem Schritt.
lecture-presenter-coming = Nächster Schritt
lecture-presenter-last = Das ist der letzte Schritt.
# N ist die Taste, die sie öffnet
lecture-presenter-open = Referentenansicht (N)
    .title = Referentenansicht: ein zweites Fenster für dich, mit diesem und dem nächsten Schritt, deinen Notizen und einer Uhr; dieses Fenster folgt ihm
lecture-presenter-no-channel = Referentenansicht: Dieser Browser kann zwei Fenster nicht im Gleichschritt halten (er hat keinen BroadcastChannel)
# $url: die Adresse des Fensters der Referentenansicht
lecture-presenter-blocked = Referentenansicht: Der Browser hat das neue Fenster blockiert; erlaube Pop-ups für diese Seite oder öffne { $url } in einem neuen Fenster

## Der QR-Code für den Hörsaal: welche Adresse er trägt (src/app/share-address.js). Adressen und Schemata
## ($host: ein Host wie localhost oder 127.0.0.1, oder ein Schema wie blob:) bleiben, wie sie sind.

# Warum Handys die Seite nicht erreichen, als Ende eines Satzes (ohne Punkt)
lecture-share-runs-file = diese Seite läuft aus file: (einer Datei auf diesem Computer)
lecture-share-runs-scheme = diese Seite läuft aus { $host }
lecture-share-runs-own = diese Seite läuft von { $host }, der eigenen Adresse dieses Computers
lecture-share-runs-nowhere = diese Seite läuft von { $host }, was kein Handy öffnen kann
lecture-share-runs-bare = diese Seite läuft von „{ $host }“, einem Namen ohne Punkt, den Handys nicht auflösen können
# Dasselbe, gesagt über eine eingetippte öffentliche Adresse (in den Klammern von lecture-share-unreachable)
lecture-share-is-file = sie ist file: (eine Datei auf diesem Computer)
lecture-share-is-scheme = sie ist { $host }
lecture-share-is-own = sie ist { $host }, die eigene Adresse dieses Computers
lecture-share-is-nowhere = sie ist { $host }, was kein Handy öffnen kann
lecture-share-is-bare = sie ist „{ $host }“, ein Name ohne Punkt, den Handys nicht auflösen können
# $why: eine lecture-share-runs-…-Meldung, ihr erster Buchstabe groß
lecture-share-no-code = { $why }; gib die öffentliche Adresse der veröffentlichten Seite an, um einen Code zu bekommen.
# $base: die öffentliche Adresse, die der Code trägt
lecture-share-public-note = { $why }: Der Code trägt die öffentliche Adresse, { $base }, mit dieser Szene darauf.
lecture-share-draft-note = Die Vorlesung, die du bearbeitest, lebt nur in diesem Browser: Der Code öffnet nur diese Szene, ohne die Vorlesung.
# $shown: was die Leserin eingetippt hat (nach 80 Zeichen abgeschnitten)
lecture-share-not-address = öffentliche Adresse: „{ $shown }“ ist keine Webadresse; gib die der veröffentlichten Seite an, beginnend mit https://
# $scheme: das Schema der eingetippten Adresse, etwa ftp:
lecture-share-not-web = öffentliche Adresse: „{ $shown }“ ist eine { $scheme }-Adresse, nicht die einer Webseite; gib die der veröffentlichten Seite an, beginnend mit https://
# $why: eine lecture-share-is-…-Meldung
lecture-share-unreachable = öffentliche Adresse: Handys können „{ $shown }“ nicht öffnen ({ $why }); gib die der veröffentlichten Seite an

## Der Dialog mit dem QR-Code für den Hörsaal (src/ui/qr-code.js)

# Q ist die Taste, die ihn öffnet
lecture-qr-open = QR-Code (Q)
    .title = Der Link dieses Schritts als großer QR-Code, für die Handys im Hörsaal
# Dieselbe Schaltfläche in der Leiste des Präsentationsmodus: so kurz wie möglich
lecture-qr-open-short = QR (Q)
lecture-qr-title = Diese Szene auf einem Handy öffnen
lecture-qr-copy = Adresse kopieren
lecture-qr-copied = Adresse kopiert.
lecture-qr-no-clipboard = Markiere die Adresse und kopiere sie (die Zwischenablage ist hier nicht verfügbar).
lecture-qr-public = Öffentliche Adresse der veröffentlichten Seite
lecture-qr-save = Speichern
lecture-qr-public-hint = Wird verwendet, wenn diese Seite aus einer Datei oder von der eigenen Adresse dieses Computers läuft, die Handys nicht öffnen können; in diesem Browser gespeichert. Leer vergisst sie.
lecture-qr-saved = In diesem Browser gespeichert.
lecture-qr-forgotten = Vergessen.
lecture-qr-not-kept = Dieser Browser weigert sich, sie zu speichern: Sie gilt, bis die Seite geschlossen wird.
lecture-qr-close = Schließen (Esc)
# $address: die Adresse, die der Code trägt
lecture-qr-code =
    .aria-label = QR-Code der Adresse { $address }
lecture-qr-scene-only = Die Vorlesung macht den Link zu lang für einen Code: Der Code öffnet nur diese Szene, ohne die Vorlesung.
# $length: die Zeichen des Links
lecture-qr-too-long = Dieser Link ist zu lang für einen QR-Code ({ $length } Zeichen): Kopiere ihn oder teile eine kürzere Szene.
# $error: die Worte des Browsers, oft Englisch
lecture-qr-no-encoder = Der Encoder für den QR-Code konnte nicht geladen werden ({ $error }).
