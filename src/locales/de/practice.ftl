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

## Shared by the kinds.

practice-damaged = Diese Aufgabe ließ sich nicht prüfen: Ihre Daten sind beschädigt. Zieh eine neue.
practice-damaged-error = Die Daten der Aufgabe sind beschädigt.

## Inverses: invert a translation, a scale or a rotation.

practice-inverse-title = Inverse
# The lecture's slides the exercise practises
practice-inverse-practises-translation = Inverse Matrizen (die Inverse einer Verschiebung)
practice-inverse-practises-scale = Beispiel: Inverse einer Skalierungsmatrix
practice-inverse-practises-rotation = Beispiel: Inverse einer Drehmatrix
# $offset: the translation, e.g. (2, −3, 1)
practice-inverse-prompt-translation = M ist die Verschiebung T{ $offset }. Gib M⁻¹ ein, die Matrix, die sie rückgängig macht: M·M⁻¹ = I.
# $distance: how far M moves along x; $side: left or right
practice-inverse-hint-translation-1 = Wenn du dich um { $distance } entlang x nach { $side ->
    [left] links
   *[right] rechts
} bewegst, wie kommst du zurück zum Ausgangspunkt?
practice-inverse-hint-translation-2 = Eine Verschiebung um (−x, −y, −z) macht eine Verschiebung um (x, y, z) rückgängig: Nur die letzte Spalte ändert sich.
# $inverse: the inverse translation, e.g. (−2, 3, −1); $column: its numbers, e.g. −2, 3, −1
practice-inverse-hint-translation-3 = M⁻¹ = T{ $inverse }: die Einheitsmatrix mit { $column } in der letzten Spalte.
practice-inverse-solution-translation = Eine Verschiebung um (−x, −y, −z) macht eine Verschiebung um (x, y, z) rückgängig, also M⁻¹ = T{ $inverse }: Negiere die letzte Spalte, der Rest bleibt.
practice-inverse-check = Probe: M·M⁻¹ = I, die Einheitsmatrix.
# $offset: the translation's numbers, e.g. 2, −3, 1
practice-inverse-solution-translation-transpose = Transponieren? Egal! Mᵀ ist nicht die Inverse einer Verschiebung: Sie schiebt { $offset } in die unterste Zeile, wo das w eines Punktes sie aufgreifen würde.
# $factors: the scale, e.g. (2, 1/2, −1)
practice-inverse-prompt-scale = M ist die Skalierung S{ $factors }. Gib M⁻¹ ein, die Matrix, die sie rückgängig macht: M·M⁻¹ = I.
practice-inverse-hint-scale-1 = Welche Zahl macht das Multiplizieren mit { $factor } rückgängig? Für jede Achse einer Skalierung gilt dasselbe.
practice-inverse-hint-scale-2 = Eine Skalierung um (1/x, 1/y, 1/z) macht eine Skalierung um (x, y, z) rückgängig; die 1 in der Ecke bleibt 1.
# $inverse: the inverse scale, e.g. (1/2, 2, −1); $diagonal: its diagonal, e.g. 1/2, 2, −1, 1
practice-inverse-hint-scale-3 = M⁻¹ = S{ $inverse }: die Diagonale { $diagonal }.
practice-inverse-solution-scale = Eine Skalierung um (1/x, 1/y, 1/z) macht eine Skalierung um (x, y, z) rückgängig: Jede Achse wird mit x skaliert, dann mit 1/x, und x·(1/x) = 1. Also M⁻¹ = S{ $inverse }.
practice-inverse-solution-scale-transpose = Beachte: Sᵀ = S. Eine Diagonalmatrix ist ihre eigene Transponierte, das Transponieren ist hier also keine Abkürzung. (Die Normalenmatrix nutzt das später.)
# $axis: x, y or z
practice-inverse-prompt-rotation = M ist eine Drehung um die { $axis }-Achse. Gib M⁻¹ ein, die Matrix, die sie rückgängig macht: M·M⁻¹ = I.
practice-inverse-hint-rotation-1 = M dreht den Raum um die { $axis }-Achse um einen Winkel θ (lies ihn an den Kosinus- und Sinuswerten ab). Was macht eine Drehung rückgängig?
practice-inverse-hint-rotation-2 = Eine Drehung um −θ macht eine Drehung um θ um dieselbe Achse rückgängig: R(θ)⁻¹ = R(−θ). Bei einer Drehung ist das auch ihre Transponierte, Rᵀ.
# $angle: M's angle, e.g. 90°; $back: the angle negated; $self: yes at 180° (M is its own inverse)
practice-inverse-hint-rotation-3 = M = R({ $angle }) um { $axis }, also M⁻¹ = R({ $back }) = Mᵀ: M mit vertauschten Zeilen und Spalten{ $self ->
    [yes] {" "}(hier ist das M selbst).
   *[no] .
}
practice-inverse-solution-rotation = M ist die Drehung um θ = { $angle } um die { $axis }-Achse. Eine Drehung um −θ um dieselbe Achse macht sie rückgängig: M⁻¹ = R({ $back }).
# $self: yes at 180°
practice-inverse-solution-rotation-transpose = Und R⁻¹ = R(−θ) = Rᵀ: cos(−θ) = cos θ und sin(−θ) = −sin θ, das Zurückdrehen verschiebt also nur die Sinuswerte über die Diagonale{ $self ->
    [yes] ; bei 180° sind die Sinuswerte 0, und R ist seine eigene Inverse
   *[no] {""}
}. Deshalb gilt (R⁻¹)ᵀ = R, was die Normalenmatrix nutzt.
practice-inverse-accuracy = Exakt geprüft: √3/2, 1/2 und −1 sind exakt, eine Dezimalzahl braucht 3 Nachkommastellen: 0,866 für √3/2 wird akzeptiert, 0,87 nicht.
# $size: 3 or 4; $count: the entries
practice-inverse-takes = Diese Aufgabe verlangt eine { $size }×{ $size }-Matrix: Gib ihre { $count } Einträge Zeile für Zeile ein.
practice-inverse-rounding = (Und eine Dezimalzahl braucht 3 Nachkommastellen: 0,866 für √3/2.)
practice-inverse-right-translation = M⁻¹ = T{ $inverse } schiebt zurück, was M verschoben hat, und M·M⁻¹ = I.
practice-inverse-right-scale = M⁻¹ = S{ $inverse } skaliert jede Achse mit dem Kehrwert des Faktors von M zurück, und M·M⁻¹ = I.
practice-inverse-right-rotation = M⁻¹ = R({ $back }) = Mᵀ dreht zurück, was M gedreht hat{ $self ->
    [yes] {" "}(bei 180° ist das M selbst)
   *[no] {""}
}, und M·M⁻¹ = I.
practice-inverse-zero = Das ist die Nullmatrix: M·0 = 0, niemals I. Die Inverse macht M rückgängig.
practice-inverse-itself-translation = Das ist M selbst: Nochmals um { $offset } zu verschieben verdoppelt die Verschiebung. Die Inverse schiebt zurück: T{ $inverse }.
practice-inverse-itself-scale = Das ist M selbst (und auch Mᵀ: Sᵀ = S). Es wendet die Skalierung { $factors } ein zweites Mal an; die Inverse skaliert mit den Kehrwerten zurück.
practice-inverse-itself-rotation = Das ist M selbst, die Drehung um denselben Winkel { $angle }: Sie dreht weiter statt zurück. Die Inverse ist die Drehung um { $back }.
# $cell: practice-cell; $value: the right entry; $typed: what was typed; $reason: one of practice-inverse-reason-*
practice-inverse-sign = Ein Vorzeichenfehler: { $cell } sollte { $value } sein, du hast { $typed } eingegeben; { $reason }. Der Rest stimmt.
practice-inverse-reason-offset = jeder Eintrag der letzten Spalte ist die negierte Verschiebung
practice-inverse-reason-identity = der Rest einer Verschiebung bleibt die Einheitsmatrix
practice-inverse-reason-corner = die 1 in der Ecke bleibt 1
practice-inverse-reason-reciprocal = eine Skalierung um x wird durch 1/x rückgängig gemacht, mit demselben Vorzeichen
practice-inverse-reason-cosine = die Kosinuswerte und die 1 der Achse behalten ihr Vorzeichen: cos(−θ) = cos θ
practice-inverse-reason-sine = sin(−θ) = −sin θ, also wechselt jeder Sinus einmal das Vorzeichen, und die beiden bleiben entgegengesetzt
practice-inverse-mistake-transpose = Das ist Mᵀ, die Transponierte: x, y, z landen in der untersten Zeile. Transponieren? Egal! – nur nicht für die Inverse einer Verschiebung: Negiere stattdessen die letzte Spalte.
practice-inverse-mistake-bottom-row = Die richtigen Zahlen am falschen Platz: Der Verschiebungsanteil gehört in die letzte Spalte, nicht in die unterste Zeile (das ist (M⁻¹)ᵀ).
practice-inverse-mistake-reciprocal = Das setzt 1/x in die letzte Spalte: Kehrwerte machen eine Skalierung rückgängig. Eine Verschiebung um x macht −x rückgängig.
practice-inverse-mistake-negated-scale = Das ist die negierte Skalierung, −x statt 1/x: Skalieren mit −2 spiegelt und streckt, es macht eine Skalierung um 2 nicht rückgängig. Eine Skalierung um (1/x, 1/y, 1/z) schon.
practice-inverse-mistake-negated-rotation = Das ist −M, jeder Eintrag negiert: Das Zurückdrehen negiert nur die Sinuswerte (R(−θ)), nicht die Kosinuswerte und nicht die 1.
# $entries: practice-entry-off notes, joined by semicolons
practice-inverse-close = Knapp, aber gerundet: { $entries }. Gib Wurzeln als Wurzeln ein (√2/2) oder mit 3 Nachkommastellen (0,707).
practice-inverse-not = Nicht M⁻¹: { $entries }.
# $why: close (rounded), negated (−x for 1/x), entry-of-m (M's own entry) or none
practice-entry-off = { $cell } sollte { $value } sein, du hast { $typed } eingegeben{ $why ->
    [close] {" "}(knapp, aber nicht auf 3 Nachkommastellen)
    [negated] {" "}(die negierte Skalierung: x macht man mit 1/x rückgängig)
    [entry-of-m] {" "}(der Eintrag von M)
   *[none] {""}
}

## Compute N: the normal matrix of M = R₁·S·R₂.

practice-normal-title = N berechnen
# The lecture's slides the exercise practises
practice-normal-practises = Einführung der Normalenmatrix N; Herleitung der Normalenmatrix
practice-normal-accuracy = Die Einträge werden auf etwa 2 Nachkommastellen geprüft: 0,33 für 1/3 wird akzeptiert.
# A rotation, R₁ or R₂: $angle e.g. 90°, $axis x, y or z
practice-normal-turn = die Drehung um { $angle } um { $axis }
practice-normal-no-turn = die Einheitsmatrix (keine Drehung)
# $det: det M; $half: 0.5 in the reader's locale
practice-normal-prompt = M ist der obere linke 3×3-Block einer Modelview-Matrix, aufgebaut aus einer oder zwei Drehungen und einer Skalierung. det M = { $det } ≠ 0, also ist M invertierbar, und seine Normalenmatrix N existiert. Gib N ein, neun Zahlen (1/2, { $half } und −1 gehen alle; jedes positive Vielfache von N wird akzeptiert), oder wähle die Formel, der N entspricht.
practice-normal-hint-1 = N = (M⁻¹)ᵀ, die inverse Transponierte von M. Eine Drehung kommt unverändert hindurch, eine Skalierung kommt invertiert heraus. Jedes positive Vielfache von N genügt: Der Shader normalisiert die Normale.
# $r1, $r2: practice-normal-turn or practice-normal-no-turn; $s: S, e.g. diag(2, 1, 1/2); $inverse: S⁻¹
practice-normal-hint-2 = M = R₁·S·R₂ mit R₁ = { $r1 }, S = { $s } und R₂ = { $r2 }. Also N = R₁·S⁻¹·R₂ mit S⁻¹ = { $inverse }.
# $mirror: yes when a factor of S is negative; $length: each column's length
practice-normal-hint-2-uniform = Beachte, dass S gleichmäßig ist{ $mirror ->
    [yes] {" "}(bis auf das Vorzeichen der Spiegelung)
   *[no] {""}
}: Jede Spalte von M hat die Länge { $length }.
# $multiple: N as a multiple of M, e.g. 1/4·M
practice-normal-hint-3-uniform = S ist gleichmäßig, also ist M das { $length }-Fache einer Drehung{ $mirror ->
    [yes] {" "}(mit Spiegelung)
   *[no] {""}
} und N = (M⁻¹)ᵀ = { $multiple }: ein positives Vielfaches von M, hier ist N = M also richtig.
practice-normal-hint-3 = M hat in jeder Zeile und jeder Spalte genau einen Eintrag ungleich null, N ebenso, an denselben Stellen: Jeder Eintrag von N ist der Kehrwert des Eintrags von M (wo M 2 hat, hat N 1/2; wo M −1/2 hat, hat N −2).
practice-normal-solution-factors = M = R₁·S·R₂: R₁ ist { $r1 }, S = { $s }, R₂ ist { $r2 }.
practice-normal-solution-order = M⁻¹ = (R₁·S·R₂)⁻¹ = R₂⁻¹·S⁻¹·R₁⁻¹ (die Reihenfolge kehrt sich um), und das Transponieren kehrt sie wieder zurück: (M⁻¹)ᵀ = (R₁⁻¹)ᵀ·(S⁻¹)ᵀ·(R₂⁻¹)ᵀ. Die Inverse einer Drehung ist ihre Transponierte, also (R⁻¹)ᵀ = R; S ist diagonal, also (S⁻¹)ᵀ = S⁻¹, jeder Eintrag invertiert:
practice-normal-solution-n = N = R₁·S⁻¹·R₂: Die Drehungen bleiben, die Skalierung wird rückgängig gemacht.
practice-normal-solution-check = Das ist gleich (M⁻¹)ᵀ: Hier ist M⁻¹, also N mit vertauschten Zeilen und Spalten, und M·M⁻¹ = I.
practice-normal-solution-uniform = S ist gleichmäßig (|a| = |b| = |c| = { $length }), also N = { $multiple }: Jedes positive Vielfache von M, M selbst eingeschlossen, ist ein richtiges N.
practice-normal-solution-mirror = det M = { $det } < 0: M spiegelt den Raum. N behält das Vorzeichen der Spiegelung (1/(−x) = −1/x); ein negatives Vielfaches von N, etwa die Kofaktormatrix det M·N, würde die Normalen nach innen drehen.
# $shortcuts: the formulas to pick, e.g. N = M, N = M⁻¹
practice-normal-takes = Diese Aufgabe verlangt eine 3×3-Matrix: Gib die neun Einträge von N ein oder wähle eine von { $shortcuts }.
# $choice: what the answer named
practice-normal-no-choice = Es gibt keine Auswahl „{ $choice }“: Gib die neun Einträge von N ein oder wähle eine von { $shortcuts }.
practice-normal-shortcut-right = N = (M⁻¹)ᵀ, die inverse Transponierte von M, für jedes invertierbare M.
practice-normal-shortcut-uniform = Hier ist S gleichmäßig, also ist M eine Zahl mal eine Drehung{ $mirror ->
    [yes] {" "}und eine Spiegelung
   *[no] {""}
}, und N = (M⁻¹)ᵀ = { $multiple }. Jedes positive Vielfache geht (der Shader normalisiert). Im Allgemeinen ist N = (M⁻¹)ᵀ.
practice-normal-shortcut-m = N = M gilt nur, wenn M jede Richtung gleich skaliert. Dieses M streckt manche Achsen stärker als andere, und seine Normalen müssen dort gestaucht werden, wo die Fläche gestreckt wird: N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂.
practice-normal-shortcut-inverse = M⁻¹ macht M rückgängig, aber N ist ihre Transponierte: N = (M⁻¹)ᵀ. Mit Drehungen in M dreht M⁻¹ in die falsche Richtung.
practice-normal-shortcut-transpose = Mᵀ ist nur die Transponierte: Sie dreht die Drehungen zurück, invertiert aber die Skalierung nicht. N = (M⁻¹)ᵀ.
practice-normal-not-n = Nicht N.
practice-normal-zero = Das sind lauter Nullen: Jede Normale würde zum Nullvektor, den der Shader nicht normalisieren kann. N = (M⁻¹)ᵀ ist invertierbar, wie M.
# $uniform: yes when S is uniform and the answer is also a multiple of M
practice-normal-right = Das ist N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂{ $uniform ->
    [yes] {" "}(S ist gleichmäßig, also ist das auch ein Vielfaches von M)
   *[no] {""}
}.
# $multiple: the answer as a multiple of (M⁻¹)ᵀ, e.g. 2·(M⁻¹)ᵀ
practice-normal-right-multiple = Dein N ist { $multiple }: Der Shader normalisiert, also geht jedes positive Vielfache{ $uniform ->
    [yes] {" "}(S ist gleichmäßig, also ist das auch ein Vielfaches von M)
   *[no] {""}
}.
practice-normal-mistake-m = Das ist M selbst, R₁·S·R₂ mit nicht invertiertem S: Eine gestreckte Fläche braucht gestauchte Normalen, also N = R₁·S⁻¹·R₂ = (M⁻¹)ᵀ.
practice-normal-mistake-inverse = Das ist M⁻¹ – N ist ihre Transponierte, (M⁻¹)ᵀ. M⁻¹ dreht die Drehungen in die falsche Richtung.
practice-normal-mistake-transpose = Das ist Mᵀ, nur die Transponierte: Sie dreht die Drehungen zurück (Rᵀ = R⁻¹), lässt aber die Skalierung uninvertiert. N = (M⁻¹)ᵀ: invertieren und transponieren.
practice-normal-mistake-order = Das ist R₂·S⁻¹·R₁: die Faktoren in der falschen Reihenfolge. N = R₁·S⁻¹·R₂, in derselben Reihenfolge wie M = R₁·S·R₂ (das Invertieren kehrt die Reihenfolge um, das Transponieren kehrt sie zurück).
practice-normal-mistake-rotations = Das ist R₁ᵀ·S⁻¹·R₂ᵀ: Die Drehungen wurden mit invertiert. In N bleiben sie, wie sie sind, denn (R⁻¹)ᵀ = R; nur S wird invertiert.
# $multiple: e.g. −(M⁻¹)ᵀ; $mirror: yes when det M < 0
practice-normal-negative = Dein N ist { $multiple }, ein negatives Vielfaches: Jede Normale zeigt nach innen, also werden beleuchtete Seiten dunkel. Nur positive Vielfache gehen{ $mirror ->
    [yes] {" "}(hier ist det M < 0: Die Kofaktormatrix det M·(M⁻¹)ᵀ hat genau diesen Vorzeichenfehler).
   *[no] .
}
# $multiple: the multiple of N the other entries fit, or none (N itself)
practice-normal-sign = Ein Vorzeichen ist falsch: { $cell } sollte { $value } sein{ $multiple ->
    [none] {""}
   *[other] {" "}(deine übrigen Einträge sind { $multiple })
}, du hast { $typed } eingegeben. Der Rest stimmt.
# $against: the multiple of N most entries fit, or none (N itself); $entries: practice-entry-off notes
practice-normal-off = Kein positives Vielfaches von N = (M⁻¹)ᵀ{ $against ->
    [none] {""}
   *[other] {" "}(verglichen mit { $against }, dem Vielfachen, zu dem die meisten deiner Einträge passen)
}: { $entries }.
practice-normal-pattern = N hat seine Einträge ungleich null an denselben Stellen wie M.

## Predict the highlight: click where (ĥ·n̂)^s peaks on a sphere drawn without its specular term.

practice-highlight-title = Glanzlicht vorhersagen
# The lecture's slides the exercise practises
practice-highlight-practises = Spekulare Reflexion: der Glanzexponent und der Halbvektor ĥ
# Where the light is: $vertical above, below or none; $horizontal right, left or none
practice-highlight-where = { $vertical ->
    [above] { $horizontal ->
        [right] rechts oberhalb
        [left] links oberhalb
       *[none] oberhalb
    }
    [below] { $horizontal ->
        [right] rechts unterhalb
        [left] links unterhalb
       *[none] unterhalb
    }
   *[none] { $horizontal ->
        [right] rechts
        [left] links
       *[none] {""}
    }
} der Kugel und vor ihr, auf der Seite des Betrachters
# Which way a point lies from another on the picture: $vertical up, down or none; $horizontal right, left or none
practice-highlight-way = { $vertical ->
    [up] { $horizontal ->
        [right] rechts oben
        [left] links oben
       *[none] oberhalb
    }
    [down] { $horizontal ->
        [right] rechts unten
        [left] links unten
       *[none] unterhalb
    }
   *[none] { $horizontal ->
       *[right] rechts
        [left] links
        [none] {""}
    }
}
# $where: practice-highlight-where; $light: l̂, e.g. (0.6, 0.48, 0.64); $distance: the camera's; $shininess: s
practice-highlight-prompt = Eine Kugel mit Radius 1 wird von einem Richtungslicht beleuchtet, { $where }: l̂ = { $light } in Augkoordinaten, die Richtung zum Licht. Der Betrachter ist an der Kamera: In Augkoordinaten liegt das Auge im Ursprung und blickt entlang −z, und der Mittelpunkt der Kugel liegt bei (0, 0, −{ $distance }). Der Glanzexponent des Materials ist s = { $shininess }.
practice-highlight-prompt-click = Das Bild zeigt nur I_a + I_d, den ambienten und den diffusen Anteil: Der spekulare Anteil ist ausgeschaltet. Klicke dorthin, wo das Glanzlicht I_s = max(ĥ·n̂, 0)^s·l_s·m_s am hellsten sein wird.
practice-highlight-form = Klicke auf den hellsten Punkt des Glanzlichts
practice-highlight-hint-1 = Das Glanzlicht ist dort am hellsten, wo ĥ·n̂ am größten ist, ĥ = normalize(l̂ + v̂): wo n̂ in Richtung ĥ zeigt. Der Glanzexponent s macht das Glanzlicht nur kleiner oder größer; er verschiebt es nicht.
practice-highlight-hint-2 = ĥ liegt genau zwischen l̂ (zum Licht) und v̂ (zum Auge). Der hellste Punkt dieses Bildes ist dort, wo n̂ = l̂; die Mitte der Scheibe ist dort, wo n̂ zum Auge zeigt. Das Glanzlicht liegt zwischen beiden – nicht auf dem hellsten Punkt.
# $half: ĥ without perspective; $way: practice-highlight-way; $share: how far out, e.g. 0.4
practice-highlight-hint-3 = In der Nähe der Kugel ist v̂ ≈ (0, 0, 1), also ĥ ≈ normalize(l̂ + (0, 0, 1)) = { $half }: Das Glanzlicht liegt dort, wo n̂ = ĥ, { $way } von der Mitte der Scheibe, etwa { $share } des Weges von der Mitte zum Rand.
practice-highlight-solution-picture = Dieselbe Kugel mit eingeschaltetem spekularem Anteil
practice-highlight-solution-mark = Maximum von (ĥ·n̂)^s
# $p, $n, $v, $h: vectors at the maximum; $value: ĥ·n̂ there; $x, $y: its pixel
practice-highlight-solution-maximum = Im Maximum ist p_eye = { $p }, n̂ = { $n } und v̂ = normalize(−p_eye) = { $v }, also ĥ = normalize(l̂ + v̂) = { $h } und ĥ·n̂ = { $value }: Dort ist n̂ = ĥ, der Punkt, an dem die Kugel das Licht ins Auge spiegelt, und überall sonst ist ĥ·n̂ < 1. (v̂ = normalize(−p_eye) ändert sich über die Kugel hinweg und ĥ mit ihm.) Es liegt bei ({ $x }, { $y }) im Bild, in Pixeln von links oben.
# $x, $y: the diffuse maximum's pixel; $distance: from the highlight, in pixels; $centreX, $centreY: the disc's centre
practice-highlight-solution-diffuse = Der diffuse Anteil ist dort am größten, wo n̂ = l̂, bei ({ $x }, { $y }): { $distance } px vom Glanzlicht entfernt. Das Glanzlicht liegt zwischen diesem Punkt und der Mitte der Scheibe ({ $centreX }, { $centreY }), wo n̂ zum Auge zeigt, weil ĥ genau zwischen l̂ und v̂ liegt.
practice-highlight-damaged = Dieser Klick ließ sich nicht prüfen.
practice-damaged-open-again = Die Aufgabe ließ sich nicht lesen: Öffne sie noch einmal.
practice-highlight-click = Klicke auf einen Punkt im Bild.
# $coordinate: x or y; $given: what the answer had, or missing
practice-highlight-click-not-a-number = Das { $coordinate } des Klicks ist keine Pixelzahl ({ $given ->
    [missing] fehlt
   *[other] { $given }
}): Klicke auf einen Punkt im Bild.
# $radius: in pixels; $share: practice-highlight-share, or the tour's predict-highlight-share
practice-highlight-within = höchstens { $radius } px, { $share }
practice-highlight-share = 8 % des Bildes
# $away: the click's distance from the maximum, in pixels
practice-highlight-off-sphere = Dieser Klick liegt neben der Kugel: Das Glanzlicht liegt auf der Oberfläche der Kugel, wo ĥ·n̂ am größten ist. Dein Klick ist { $away } px davon entfernt; klicke auf die Kugel.
# $within: practice-highlight-within
practice-highlight-right = Dein Klick ist { $away } px vom Maximum von (ĥ·n̂)^s bei ({ $x }, { $y }) entfernt ({ $within }).
practice-highlight-far = Dein Klick ist { $away } px vom Maximum von (ĥ·n̂)^s entfernt (erlaubt sind { $within }).
practice-highlight-diffuse = Das ist das diffuse Maximum, wo n̂ zum Licht zeigt und l̂·n̂ am größten ist: der hellste Punkt des Bildes. Das Glanzlicht liegt dort, wo n̂ zu ĥ = normalize(l̂ + v̂) zeigt, genau zwischen Licht und Auge: zwischen dem hellsten Punkt und der Mitte der Scheibe.
# $mirror: centre (through the disc's centre), left-right or up-down (swapped)
practice-highlight-mirror = Das ist das Spiegelbild des Glanzlichts ({ $mirror ->
    [centre] an der Mitte der Scheibe gespiegelt
    [left-right] links und rechts vertauscht
   *[up-down] oben und unten vertauscht
}): Das Glanzlicht liegt auf der Seite der Kugel, die zum Licht zeigt, auf derselben Seite wie der hellste Punkt des Bildes.
# $way: practice-highlight-way, from the click to the maximum
practice-highlight-way-off = Das Maximum liegt { $way } von deinem Klick. ĥ = normalize(l̂ + v̂) liegt genau zwischen Licht und Auge, also liegt das Glanzlicht zwischen dem hellsten Punkt des Bildes (n̂ = l̂) und der Mitte der Scheibe (n̂ zum Auge).

## Which picture is right? The same object lit with N, and with the normals transformed wrongly.

practice-which-title = Welches Bild stimmt?
# The lecture's slides the exercise practises
practice-which-practises = Normalen transformieren; Einführung der Normalenmatrix N; Warum nur, warum?
practice-which-form = Welches Bild ist richtig beleuchtet?
# Where the light is on the picture: $vertical upper, lower or none; $side left or right
practice-which-light = { $vertical ->
    [upper] oben { $side ->
        [left] links
       *[right] rechts
    }
    [lower] unten { $side ->
        [left] links
       *[right] rechts
    }
   *[none] { $side ->
        [left] links
       *[right] rechts
    }
}
# One turn of the model transform: $angle e.g. 30°; $axis x, y or z
practice-which-turn = um { $angle } um die { $axis }-Achse
# The turns, in the order they act: $count 1 to 3; $first, $second, $third: practice-which-turn
practice-which-turns = { $count ->
    [1] { $first }
    [2] { $first }, dann { $second }
   *[other] { $first }, dann { $second }, dann { $third }
}
# The model transform: $scale the scale, e.g. (1.5, 0.6, 1), or none; $turns practice-which-turns, or none
practice-which-transform = { $scale ->
    [none] gedreht { $turns }
   *[other] { $turns ->
        [none] skaliert mit { $scale }
       *[other] skaliert mit { $scale }, dann gedreht { $turns }
    }
}
# $mesh: sphere, torus, teapot or letter-f; $transform: practice-which-transform; $count: 2 or 3 pictures;
# $light: practice-which-light; $direction: the direction toward the light, e.g. (−2, 1, 2)
practice-which-prompt = { $count ->
    [2] Zweimal
   *[other] Dreimal
} { $mesh ->
    [sphere] dieselbe Kugel
    [torus] derselbe Torus
    [teapot] dieselbe Teekanne
   *[letter-f] derselbe Buchstabe F
}, { $transform }. Ein Richtungslicht scheint von { $light } und von vorn darauf (die Richtung zum Licht ist { $direction }); die Kamera blickt von vorn darauf.
practice-which-prompt-question = Jedes Bild transformiert die Normalen auf seine eigene Weise in Augkoordinaten, und nur eines mit der Normalenmatrix N = (M⁻¹)ᵀ. Welches Bild ist richtig beleuchtet?
practice-which-hint-light = Such zuerst das Licht: Es scheint von { $light } und von vorn. Im richtigen Bild sind die Teile der Fläche hell, die nach { $light } zeigen, und das Glanzlicht liegt auf dieser Seite.
practice-which-hint-stretch = Das Objekt ist gestreckt. Seine Normalen müssen senkrecht auf seiner Fläche bleiben: Wo die Skalierung die Fläche abflacht, drehen sie sich zur gestauchten Achse hin, also liegen das Glanzlicht und die Grenze zwischen Hell und Dunkel dort, wo eine Normale der gestreckten Form zum Licht zeigt – nicht mit der Streckung mitgezogen.
practice-which-hint-turn = Das Objekt ist weit gedreht. Seine Normalen müssen sich mitdrehen: Die Seite der Fläche, die jetzt zum Licht zeigt, ist die beleuchtete, egal welche Seite es vor der Drehung war. Ein Bild, dessen heller Fleck nicht darauf achtet, wo das Licht ist, hat Normalen, die nie gedreht wurden.
practice-which-hint-mirror = Das Objekt ist gespiegelt (eine Skalierung mit −1): Seine Fläche wird immer noch vom selben Licht von derselben Seite beleuchtet. Ein Bild, dessen Seite zum Licht dunkel und dessen abgewandte Seite hell ist, hat nach innen zeigende Normalen.
# $giveaways: practice-which-giveaway-* clauses, one per wrong picture
practice-which-hint-rule-out = Schließ die falschen aus: { $giveaways } das übrige ist mit N beleuchtet.
practice-which-giveaway-naive = ein Bild, dessen Glanzlicht und Hell-Dunkel-Grenze entlang der gestreckten Achse mitgezogen sind, hat mit M transformierte Normalen;
practice-which-giveaway-object = ein Bild, dessen helle Seite nicht zum Licht zeigt, hat Normalen, die in Objektkoordinaten geblieben sind;
practice-which-giveaway-unsigned = ein Bild, dessen Seite zum Licht dunkel und dessen abgewandte Seite hell ist, hat nach innen gedrehte Normalen;
# $label: the picture's letter
practice-which-right-is = { $label } ist richtig.
# $inward: yes when a picture has its normals turned inward
practice-which-error-views = Die Normalenfehler-Ansichten unten färben jedes Pixel nach dem Winkel zwischen der Normale, die das Bild verwendet hat, und der richtigen, N·n: Dunkelblau ist 0° (die richtige Normale), dann Violett (etwa 22°), Rosa (45°), Orange (etwa 67°) und Blassgelb bei 90° oder mehr.{ $inward ->
    [yes] {" "}Eine nach innen gedrehte Normale liegt 180° daneben, ist also ebenfalls blassgelb.
   *[no] {""}
}
practice-which-error-right = { $label }, der Normalenfehler: überall 0° (N selbst)
# $normals: how the picture's normals were transformed: naive, object or unsigned
practice-which-error-wrong = { $label }, der Normalenfehler ({ $normals ->
    [naive] Normalen mit M
    [object] Normalen in Objektkoordinaten belassen
   *[unsigned] N ohne das Vorzeichen von det M
})
practice-which-matrices = M ist der obere linke 3×3-Block der Modelview-Matrix (die Kamera dreht sich hier nicht, also ist es der der Modelltransformation). N = (M⁻¹)ᵀ:
# $scale: the scale; $inverse: its reciprocals
practice-which-point-stretched = M skaliert mit { $scale } und N mit dem Kehrwert, { $inverse }, entlang derselben gedrehten Achsen (M = R₁·S·R₂, N = R₁·S⁻¹·R₂): N ≠ M, und M kippt die Normalen von der Fläche weg.
practice-which-point-rotation = Ohne ungleichmäßige Skalierung ist M eine Drehung (mal einer Spiegelung oder einer gleichmäßigen Skalierung), und N = (M⁻¹)ᵀ = M: Die Normalen drehen sich genau wie das Objekt.
practice-which-point-object = Die Drehungen stecken in M und in N: Normalen, die in Objektkoordinaten bleiben, verpassen sie.
practice-which-point-mirror = det M = { $det } < 0: die Spiegelung. N = (M⁻¹)ᵀ behält dieses Vorzeichen; berechnet man N als Kofaktormatrix von M ohne das Vorzeichen von det M, zeigt jede Normale nach innen.
# $label: the picture's name, starting the sentence (A, or predict-half-left-start); $light: practice-which-light
practice-which-explain-correct = { $label } transformiert die Normalen mit N = (M⁻¹)ᵀ: Sie bleiben senkrecht auf der transformierten Fläche, also ist die Seite hell, die zum Licht zeigt (nach { $light }), und das Glanzlicht sitzt dort, wo die Fläche genau zwischen Licht und Auge zeigt.
practice-which-explain-naive = { $label } transformiert die Normalen mit M selbst: Unter der ungleichmäßigen Skalierung { $scale } kippt M sie zur gestreckten Achse hin, sodass sie nicht mehr senkrecht auf der Fläche stehen, und Schattierung und Glanzlicht rutschen entlang der Streckung. N = (M⁻¹)ᵀ skaliert sie mit dem Kehrwert, { $inverse }, was sie in die andere Richtung kippt, zurück in die Senkrechte.
practice-which-explain-object = { $label } verwendet die Normalen des Objekts, als wären es Normalen in Augkoordinaten: Sie werden nie gedreht, also dreht sich die Beleuchtung mit dem Objekt – der helle Fleck bleibt auf demselben Teil der Fläche, wie auch immer das Objekt gedreht ist, als wäre das Licht am Objekt befestigt, statt zum Licht zu zeigen (nach { $light }).
practice-which-explain-unsigned = { $label } verwendet N ohne das Vorzeichen von det M: Die Spiegelung macht det M = { $det } < 0, und ohne dieses Vorzeichen zeigen die Normalen nach innen, also ist die Seite zum Licht (nach { $light }) dunkel und die abgewandte Seite hell.
# The pictures' names for a message: $count of them; $list all but the last, joined by commas; $last the last
practice-which-labels = { $count ->
    [1] { $last }
   *[other] { $list } oder { $last }
}
# $labels: practice-which-labels, or none
practice-which-pick = Wähle eines der Bilder{ $labels ->
    [none] {""}
   *[other] : { $labels }
}.
practice-which-not-a-choice = Die Antwort ist keine Auswahl eines Bildes.
# $type: the answer's type (matrix, rgb, point…), or typed
practice-which-not-typed = Diese Aufgabe beantwortest du mit der Wahl eines Bildes, nicht mit einer { $type ->
    [typed] getippten Antwort
   *[other] Antwort vom Typ „{ $type }“
}.
practice-which-none-chosen = Es wurde kein Bild gewählt.
# $id: what the answer named
practice-which-no-picture = Es gibt kein Bild „{ $id }“.
# $why: the picture's explanation (practice-which-explain-*)
practice-which-not = Nicht { $label }: { $why }

## Light a pixel by hand: the lighting equation at one surface point, channel by channel.

practice-light-title = Ein Pixel von Hand beleuchten
# The lecture's slides the exercise practises
practice-light-practises = Phong-Beleuchtungsgleichung; ambiente, diffuse und spekulare Reflexion
# A colour channel, named in the parser's messages (capitalized there)
practice-light-channel-r = Kanal R (Rot)
practice-light-channel-g = Kanal G (Grün)
practice-light-channel-b = Kanal B (Blau)
# $count: the lights, 1 or 2
practice-light-prompt = Der Pixel-Inspektor hat an einem Punkt der Oberfläche angehalten. Alles ist in Augkoordinaten (das Auge im Ursprung, Blick entlang −z); { $count ->
    [one] ein Richtungslicht scheint auf den Punkt, und l̂₁ ist der Einheitsvektor zu ihm hin
   *[other] zwei Richtungslichter scheinen auf den Punkt, und l̂₁, l̂₂ sind die Einheitsvektoren zu ihnen hin
}. Berechne die Farbe I, die der Shader schreibt, Kanal für Kanal.
# The given vectors' labels: _a, _d, _s, _eye are written as subscripts, ^s as an exponent
practice-light-label-point = p_eye (der Oberflächenpunkt)
practice-light-label-normal = n̂ (die Einheitsnormale)
practice-light-label-view = v̂ = normalize(−p_eye) (zum Auge hin)
# $sub: the light's subscript (₁, ₂); $light: its number
practice-light-label-light = l̂{ $sub } (zu Licht { $light } hin)
practice-light-label-ambient = l_a,{ $light } (ambienter Anteil von Licht { $light })
practice-light-label-diffuse = l_d,{ $light } (diffuser Anteil von Licht { $light })
practice-light-label-specular = l_s,{ $light } (spekularer Anteil von Licht { $light })
practice-light-label-global-ambient = g_a (globales ambientes Licht)
practice-light-label-material-ambient = m_a (Material, ambient)
practice-light-label-material-diffuse = m_d (Material, diffus)
practice-light-label-material-specular = m_s (Material, spekular)
practice-light-label-shininess = s (Glanzexponent)
practice-light-equation = I = g_a + Σ l_a,i·m_a + Σ max(l̂_i·n̂, 0)·l_d,i·m_d + Σ [l̂_i·n̂ > 0]·max(ĥ_i·n̂, 0)^s·l_s,i·m_s, mit ĥ_i = normalize(l̂_i + v̂). Farben werden Kanal für Kanal multipliziert; [l̂_i·n̂ > 0] ist 1, wenn Licht i vor der Fläche liegt, sonst 0; I wird in jedem Kanal auf [0, 1] begrenzt.
# $tolerance: on 0–1; $tolerance255: on 0–255
practice-light-typing = Gib I als drei Zahlen auf der Skala 0–1 (mit 2 Nachkommastellen) oder auf der Skala 0–255 (ganze Zahlen) ein. Jeder Kanal wird mit ±{ $tolerance } (±{ $tolerance255 } auf 0–255) akzeptiert: für Rundung und von Hand gerundete Zwischenergebnisse.
practice-light-hint-1 = Geh Licht für Licht vor: erst l̂·n̂ (liegt das Licht vor der Fläche?), dann ĥ = normalize(l̂ + v̂) und ĥ·n̂, dann (ĥ·n̂)^s. Erst danach multiplizierst du die Farben, Kanal für Kanal.
# $length: |l̂₁ + v̂|
practice-light-hint-2 = Ein Licht hinter der Fläche (l̂·n̂ ≤ 0) trägt nur seinen ambienten Anteil l_a·m_a bei: max(l̂·n̂, 0) = 0 und das Gate [l̂·n̂ > 0] = 0. Jedes Licht trägt l_a·m_a bei, und g_a wird einmal addiert. Normalisiere l̂ + v̂: hier ist |l̂₁ + v̂| = { $length }.
# Light 1's numbers: $ln l̂₁·n̂, $h ĥ₁, $hn ĥ₁·n̂, $s the shininess, $power (ĥ₁·n̂)^s
practice-light-hint-3 = Für Licht 1: l̂₁·n̂ = { $ln }, ĥ₁ = { $h }, ĥ₁·n̂ = { $hn }, (ĥ₁·n̂)^{ $s } = { $power }. Addiere I_a, I_d und I_s je Kanal und begrenze dann jeden Kanal auf [0, 1].
# A light in front: $ambient, $diffuse, $specular what it adds, per channel
practice-light-solution-front = Licht { $light }: l̂{ $sub }·n̂ = { $ln } > 0, es beleuchtet also den Punkt. |l̂{ $sub } + v̂| = { $length }, ĥ{ $sub }·n̂ = { $hn }, (ĥ{ $sub }·n̂)^{ $s } = { $power }. Es trägt l_a,{ $light }·m_a = { $ambient }, { $ln }·l_d,{ $light }·m_d = { $diffuse } und { $power }·l_s,{ $light }·m_s = { $specular } bei.
practice-light-solution-behind = Licht { $light }: l̂{ $sub }·n̂ = { $ln } ≤ 0, das Licht liegt hinter der Fläche: max(l̂{ $sub }·n̂, 0) = 0 und das Gate [l̂{ $sub }·n̂ > 0] = 0, es trägt also keinen diffusen und keinen spekularen Anteil bei, egal wie groß ĥ{ $sub }·n̂ = { $hn } ist. Seinen ambienten Anteil l_a,{ $light }·m_a = { $ambient } trägt es trotzdem bei.
# $over: the channels above 1, e.g. R = 1.0425; $count: how many
practice-light-solution-clamp = Die Begrenzung: { $over } { $count ->
    [one] liegt
   *[other] liegen
} über 1 und { $count ->
    [one] wird
   *[other] werden
} zu 1; I = clamp(I_a + I_d + I_s, 0, 1) je Kanal.
practice-light-solution-no-clamp = Die Begrenzung: Jeder Kanal liegt schon in [0, 1], also ändert clamp(I_a + I_d + I_s, 0, 1) nichts.
practice-light-mistake-unnormalized-h = Das ist die Antwort mit vergessenem normalize: ĥ = l̂ + v̂ nicht normalisiert. Hier ist |l̂{ $sub } + v̂| = { $length }, nicht 1, also ist (l̂{ $sub } + v̂)·n̂ = { $unnormalized } nicht ĥ·n̂ = { $hn }. ĥ = normalize(l̂ + v̂) = (l̂ + v̂)/|l̂ + v̂|.
practice-light-mistake-no-gate = Das zählt das Glanzlicht von Licht { $light } mit, aber Licht { $light } liegt hinter der Fläche: l̂{ $sub }·n̂ = { $ln } < 0. Das Gate [l̂·n̂ > 0] streicht seinen spekularen Anteil, obwohl ĥ{ $sub }·n̂ = { $hn } > 0: Ein Licht hinter der Fläche erzeugt kein Glanzlicht.
practice-light-mistake-pow-before-clamp = Das potenziert ĥ{ $sub }·n̂ = { $hn } mit s = { $s } vor der Begrenzung (und ohne das Gate): ({ $hn })^{ $s } = { $power }. Der Faktor ist max(ĥ·n̂, 0)^s, zuerst begrenzt, also ergibt ein negatives ĥ·n̂ 0; und Licht { $light } liegt hinter der Fläche (l̂{ $sub }·n̂ = { $ln } < 0), also streicht das Gate [l̂·n̂ > 0] es ohnehin.
# $ambient: g_a, e.g. (0.1, 0.1, 0.2)
practice-light-mistake-no-global-ambient = Da fehlt das globale ambiente Licht g_a = { $ambient }: ein vergessener ambienter Anteil. I_a = g_a + Σ l_a·m_a, und g_a wird einmal addiert, unabhängig von den Lichtern.
practice-light-mistake-no-light-ambient = Da fehlen die ambienten Farben der Lichter: ein vergessener ambienter Anteil. I_a = g_a + Σ l_a·m_a: Jedes Licht trägt l_a·m_a bei, auch eines hinter der Fläche.
practice-light-mistake-no-diffuse-max = Das nimmt den diffusen Anteil ohne sein max(·, 0): l̂{ $sub }·n̂ = { $ln } ist negativ, und ein negativer diffuser Anteil verdunkelt den Punkt. Der diffuse Anteil ist max(l̂·n̂, 0)·l_d·m_d: Ein Licht hinter der Fläche trägt 0 bei, nie weniger.
practice-light-mistake-s-as-factor = Das verwendet s als Faktor statt als Exponent: Der spekulare Faktor ist (ĥ·n̂)^s, ĥ·n̂ s = { $s }-mal mit sich selbst multipliziert, nicht s·(ĥ·n̂).
# $channel: R, G or B; $sum: its sum before the clamp
practice-light-sums = { $channel } ergibt in der Summe { $sum }
# $over: practice-light-sums, joined by commas; $count: how many
practice-light-mistake-no-clamp = Das ist die Summe vor der abschließenden Begrenzung: { $over }. I wird je Kanal auf [0, 1] begrenzt (ein Pixel kann nicht heller als 1 sein), also ist { $count ->
    [one] dieser Kanal
   *[other] jeder dieser Kanäle
} 1.
# $rv: r̂₁·v̂; $hn: ĥ₁·n̂
practice-light-mistake-phong-r = Das verwendet den Reflexionsvektor r̂ = 2(n̂·l̂)n̂ − l̂ und (r̂·v̂)^s, das Phong-Modell (r̂₁·v̂ = { $rv }). Die Gleichung dieser Seite ist Blinn-Phong: der Halbvektor ĥ = normalize(l̂ + v̂) und (ĥ·n̂)^s (ĥ₁·n̂ = { $hn }).
# $one: I on 0–1; $full: I on 0–255
practice-light-shown = I = { $one } auf 0–1, { $full } auf 0–255.
practice-light-accepted = Jeder Kanal wird mit ±{ $tolerance } um I akzeptiert (±{ $tolerance255 } auf 0–255).
practice-light-damaged = Diese Antwort ließ sich nicht prüfen.
practice-light-three-channels = Gib I als drei Kanäle ein, R, G und B.
practice-light-too-many = Gib drei Kanäle ein, R, G und B, nicht { $count }.
practice-light-choose-scale = Wähle die Skala: 0–1 oder 0–255.
# $error: the first thing that could not be read
practice-light-fix-first = Korrigiere zuerst die Antwort: { $error }
practice-light-meant-255 = Das sind die richtigen Zahlen auf der Skala 0–255, gewählt ist aber die Skala 0–1, auf der kein Kanal über 1 liegt: Meintest du 0–255? Wähle diese Skala oder teile durch 255.
practice-light-meant-255-wrong = Das sind Zahlen auf der Skala 0–255, gewählt ist aber 0–1 (meintest du 0–255?), und selbst auf 0–255 sind sie nicht I.
practice-light-meant-1 = Das sind die richtigen Zahlen auf der Skala 0–1, gewählt ist aber die Skala 0–255: Meintest du 0–1? Wähle diese Skala oder multipliziere mit 255.
practice-light-not-i = Nicht I.
# Channels named together: $count 1 to 3; $first, $second, $third: R, G or B
practice-light-channels = { $count ->
    [1] { $first }
    [2] { $first } und { $second }
   *[other] { $first }, { $second } und { $third }
}
# $off: practice-light-channels that are off, $offCount how many; $right: those right, or none; $rightCount
practice-light-off = Nicht I: { $off } { $offCount ->
    [one] liegt
   *[other] liegen
} daneben{ $right ->
    [none] {""}
   *[other] , { $right } { $rightCount ->
        [one] stimmt
       *[other] stimmen
    }
}; jeder Kanal muss höchstens ±{ $tolerance } von I abweichen (±{ $tolerance255 } auf 0–255).
practice-light-above-1 = Ein Kanal über 1 kann nicht auf der Skala 0–1 liegen: I wird auf [0, 1] begrenzt. Oder meintest du 0–255?
practice-light-negative = Kein Kanal ist negativ: Jeder Anteil von I ist 0 oder mehr, und I wird auf [0, 1] begrenzt.
practice-light-above-255 = Kein Kanal liegt über 255: I wird auf [0, 1] begrenzt, also auf 0–255.
practice-light-check-each = Prüfe für jedes Licht l̂·n̂, ĥ = normalize(l̂ + v̂) und (ĥ·n̂)^s, und sieh dir die Tipps an.
