## Die Vorhersagen der Tour: „Erst vorhersagen, dann aufdecken“.

predict-practise = Das üben
predict-ask = Erst vorhersagen
predict-ask-hint = eine Frage vor der Antwort
predict-reveal = Aufdecken
predict-how-presenting = Sagt es laut voraus: Weiter (→) deckt das Bild auf.
predict-how = „Aufdecken“ zeigt das Bild; Weiter geht ohne es zum nächsten Schritt.
predict-loading = Die Frage wird geladen …
predict-title = Erst vorhersagen, dann aufdecken
predict-inspect = Diesen Punkt untersuchen
predict-answer = Die Antwort.
predict-caption-why = Die Bildunterschrift oben erklärt, warum.
predict-again = Versuch es noch einmal oder deck das Bild auf.
predict-point-how = Klicke ins Bild oder fokussiere es (Tab) und verschiebe den Punkt mit den Pfeiltasten; dann prüfe ihn.
predict-check-point = Diesen Punkt prüfen
predict-load-failed = Die Frage ließ sich nicht laden: „Aufdecken“ zeigt das Bild.

predict-high-shininess-question = Das Bild ist ohne seinen spekularen Anteil gezeichnet. Wo wird das Glanzlicht (ĥ·n̂)^s mit s = 1024 am hellsten sein? Setze den Punkt dort ins Bild und prüfe ihn.
predict-naive-normals-question = Zweimal dieselbe gestreckte Kugel: Die eine Hälfte transformiert ihre Normalen mit N = (M⁻¹)ᵀ, die andere mit M selbst. Welche Hälfte ist falsch beleuchtet?
predict-mirrored-question = Das Bild zeigt den Buchstaben F vor der Spiegelung. Die Skalierung x = −1 spiegelt ihn: det M = −1. Welches Bild zeigt das gespiegelte F, beleuchtet mit N = (M⁻¹)ᵀ?
predict-per-vertex-question = Das Bild zeigt die Kugel aus 24 Segmenten, pro Fragment schattiert: die Gleichung an jedem Pixel. Pro Vertex (Gouraud) läuft die Gleichung nur an den Vertices, und die Farben werden dazwischen interpoliert. Welches Bild zeigt die Kugel pro Vertex schattiert?
predict-label-one-half = die eine Hälfte
predict-label-other-half = die andere Hälfte

# $preset: the step's id (as in its link)
predict-practises = der Schritt { $preset } der Tour
predict-half-left = die linke Hälfte
predict-half-right = die rechte Hälfte
# The start of a sentence about the half (practice-which-explain-*)
predict-half-left-start = Die linke Hälfte
predict-half-right-start = Die rechte Hälfte
predict-half-form = Welche Hälfte ist falsch beleuchtet?
predict-mirrored-form = Welches Bild ist das gespiegelte F, beleuchtet mit N?
predict-per-vertex-form = Welches Bild zeigt die Kugel pro Vertex schattiert?
predict-per-vertex-a = A ist pro Fragment schattiert, das Bild auf der Zeichenfläche: Die Gleichung läuft an jedem Pixel mit der interpolierten Normale, also ist das Glanzlicht der runde Fleck, wo (ĥ·n̂)^s am größten ist. Pro Vertex läuft sie nur an den Vertices.
# $segments: the sphere's segments
predict-per-vertex-b = B hat gar kein Glanzlicht. Pro Vertex verschwindet das Glanzlicht auf dieser Kugel aus { $segments } Segmenten nicht: Die Vertices nahe dem Maximum von (ĥ·n̂)^s werden hell beleuchtet, und ihre Farbe wird über die Dreiecke um sie herum interpoliert.
predict-per-vertex-c = C ist pro Vertex schattiert (Gouraud): Die Gleichung läuft nur an den Vertices der Kugel, und die Farben werden über jedes Dreieck interpoliert, also verteilt sich das Glanzlicht über die Dreiecke um die hellsten Vertices und nimmt ihre Form an.
predict-not-the-sphere = Das Glanzlicht lässt sich hier auf der eigenen Kugel des Schritts vorhersagen: Setze diesen Schritt zurück (R) und klicke noch einmal.
predict-no-light = Kein Licht ist an, also gibt es kein Glanzlicht vorherzusagen: Setze diesen Schritt zurück (R).
# $max, $diffuse, $centre: points on the picture, e.g. (412, 230)
predict-highlight-answer = Das Glanzlicht ist bei { $max } am hellsten, wo n̂ = ĥ = normalize(l̂ + v̂) und ĥ·n̂ = { $value }: zwischen dem Punkt, der zum Licht zeigt (n̂ = l̂), bei { $diffuse }, dem hellsten Punkt des Bildes ohne seinen spekularen Anteil, und der Mitte der Scheibe { $centre }, wo n̂ zum Auge zeigt. Ein größeres s macht den Fleck kleiner; es verschiebt ihn nicht.
predict-highlight-share = ein Viertel des Kugelradius im Bild
