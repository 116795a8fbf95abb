## Der Rahmen der Seite: die Texte aus index.html, die Menüs Sprache und Farbschema.

page-title = Phong-Beleuchtung und die Normalenmatrix
page-views =
    .aria-label = Ansichten der Seite
page-explore = Erkunden
page-practice = Üben
page-subtitle = Blinn-Phong-Beleuchtung, berechnet in Augkoordinaten, mit Normalen, die mit N = (M⁻¹)ᵀ transformiert werden.
page-canvas =
    .aria-label = Das beleuchtete Objekt, mit WebGL2 gezeichnet. Klicke auf ein Pixel oder nutze die Pfeiltasten (mit Umschalt: 10 auf einmal), um es zu untersuchen. Ziehen dreht die Kamera um das Objekt, Mausrad oder zwei Finger zoomen, Doppelklick setzt die Ansicht zurück; die Tasten W, A, S, D drehen, + und − zoomen, 0 oder Pos1 setzen die Ansicht zurück.
page-inspector = Pixel-Inspektor
page-notes =
    .aria-label = Was das Bild zeigt
page-tour =
    .aria-label = Geführte Tour
page-pixel-equation =
    .aria-label = Die Gleichung am untersuchten Pixel, mit ihren Zahlen
page-legend =
    .aria-label = Farblegende des Normalenfehlers
page-equation = Die Gleichung dieser Seite
page-matrices = Matrizen: MV, M, M⁻¹, N = (M⁻¹)ᵀ, M = R1·S·R2
page-stack = Matrix-Stack: die Operationen, die dieses Bild gezeichnet haben
page-lecture-editor = Deine Vorlesung
page-controls =
    .aria-label = Regler

language-label = Sprache
language-menu-title = Die Sprache der Seite (in diesem Browser gespeichert); ein Link öffnet sich für alle in ihrer eigenen Sprache
language-unknown = URL: lang: „{ $asked }“ ist keine Sprache dieser Seite (en, de, es oder die Testlokalen long, double, rtl); angezeigt wird { $shown }

theme-label = Farbschema
theme-menu-title = Die Farben der Seite: wie im System eingestellt, oder immer hell oder dunkel (in diesem Browser gespeichert)
theme-system = System
theme-light = Hell
theme-dark = Dunkel
theme-unknown = URL: theme: „{ $value }“ ist weder light noch dark; angezeigt wird das { $shown ->
    [light] helle
   *[dark] dunkle
} Farbschema

page-link-copied = Link kopiert.
page-link-copy-by-hand = Kopiere die Adresse aus der Adressleiste (die Zwischenablage ist hier nicht verfügbar).
