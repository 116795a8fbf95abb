## Üben: die Ansicht, ihre Antwortformulare, getippte Zahlen, der Punktestand und der Link der Aufgabe.

practice-heading = Üben
practice-intro = Aufgaben aus der Vorlesung, von dieser Seite geprüft. Jede hat ihren eigenen Link: Kopiere ihn, um dieselbe Aufgabe an jemand anderen weiterzugeben. Dein Punktestand bleibt in diesem Browser.
practice-kinds = Arten von Aufgaben
practice-hints-none = Keine weiteren Tipps
# $count: the hints not yet shown
practice-hint-button = Tipp (noch { $count })
practice-show = Lösung zeigen
practice-hints = Tipps
practice-solution = Die Lösung, Schritt für Schritt
# $practises: the lecture's slides the exercise comes from
practice-practises = Übt: { $practises }.
# $seed: the number that draws the exercise (also in its link)
practice-seed = Aufgabe { $seed }.
practice-new = Neue Aufgabe
practice-copy-link = Link kopieren
practice-check-failed = Die Seite konnte diese Antwort nicht prüfen.
# $step: the tour step's title
practice-back = Zurück zum Schritt: { $step }
practice-again = Versuch es noch einmal, hol dir einen Tipp oder lass dir die Lösung zeigen.
practice-unread = Die Antwort ließ sich nicht lesen.
practice-right = ✓ Richtig.
practice-wrong = ✗ Nicht richtig.

practice-check = Prüfen
# $name: the matrix's symbol (N, M⁻¹)
practice-cell-label = { $name } Zeile { $row }, Spalte { $column }
# $forms: practice-number-forms; $count: the matrix's entries
practice-cells-hint = Jede Zelle: { $forms }. Fügst du { $count } Zahlen in die erste Zelle ein, füllen sie das ganze Gitter.
practice-shortcuts = Oder antworte mit einer Formel
practice-shortcuts-lead = Oder antworte mit:
practice-scale-1 = 0 bis 1
practice-scale-255 = 0 bis 255
practice-rgb-red = I Rot
practice-rgb-green = I Grün
practice-rgb-blue = I Blau
practice-scale = auf der Skala
practice-channels-hint = Jeder Kanal: { $forms }.
# $name: the picture's letter (A, B, C)
practice-picture = Bild { $name }
practice-point-how = Klicke dorthin, wo du das Glanzlicht erwartest, oder fokussiere das Bild und nimm die Pfeiltasten und die Eingabetaste.
# $label: the form's label
practice-point-picture = { $label }: das Bild zum Anklicken
# $x, $y: the point in pixels from the picture's top left; $size: the picture's width (and height)
practice-point-at = Dein Punkt: x { $x }, y { $y } (von { $size } × { $size } Pixeln, von links oben). Eingabetaste oder „Prüfen“ zum Antworten.
practice-point-mark = deine Antwort
# $name: the matrix's symbol
practice-matrix-label = { $name }, { $rows } × { $columns }

# $decimal: 0.25 written in the reader's locale
practice-number-forms = eine Dezimalzahl ({ $decimal }), einen Bruch (1/4) oder eine Wurzel (√2/2)
practice-parse-answer = die Antwort
# $what: which number (practice-cell, a colour channel, practice-parse-answer), capitalized; $forms: practice-number-forms
practice-parse-empty = { $what } ist leer: Gib { $forms } ein.
# $typed: what the student typed
practice-parse-not-a-number = { $what }: „{ $typed }“ ist keine Zahl; gib { $forms } ein.
practice-parse-zero = { $what }: „{ $typed }“ teilt durch null.
practice-parse-too-large = { $what }: „{ $typed }“ ist zu groß, um hier eine Antwort zu sein.
practice-cell = Zeile { $row }, Spalte { $column }
practice-cells-none = Es wurde nichts eingegeben: Gib die { $count } Einträge Zeile für Zeile ein.
# $size: the matrix's rows (and columns)
practice-cells-not-a-row = Zeile { $row } ist keine Liste von { $size } Einträgen.
practice-cells-long-row = Zeile { $row } hat { $count } Einträge; die Matrix hat { $size } Spalten.
practice-cells-rows = Es sind { $count } Zeilen; die Matrix hat { $size }.
# $count: the things that could not be read, listed below the message
practice-unreadable = { $count ->
    [one] Eine Angabe ließ sich nicht lesen (siehe unten): Korrigiere sie; die Antwort wurde noch nicht geprüft.
   *[other] { $count } Angaben ließen sich nicht lesen (siehe unten): Korrigiere sie; die Antwort wurde noch nicht geprüft.
}

practice-score-none = In dieser Sitzung noch keine Aufgabe versucht.
# $right: exercises answered right; $tried: exercises tried; $firstTry: right on the first try
practice-score = In dieser Sitzung: { $right } von { $tried ->
    [one] { $tried } Aufgabe
   *[other] { $tried } Aufgaben
} richtig, { $firstTry } davon beim ersten Versuch.

# $key: a parameter the link has
practice-link-unreadable = Übungslink: Ein Parameter ließ sich nicht lesen und wurde ignoriert
practice-link-unknown = Übungslink: unbekannter Parameter „{ $key }“ ignoriert
practice-link-twice = Übungslink: „{ $key }“ steht zweimal da; der erste gilt
# $kind: what the link asked; $opened: the kind opened instead; $kinds: every kind's id
practice-link-no-kind = Übungslink: Es gibt keine Aufgabenart „{ $kind }“; geöffnet wurde „{ $opened }“ (Arten: { $kinds })
# $seed: what the link said; $max: the largest seed
practice-link-seed = Übungslink: Seed „{ $seed }“ ist keine ganze Zahl von 1 bis { $max }; eine neue Aufgabe wurde gezogen
