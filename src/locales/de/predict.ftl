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
