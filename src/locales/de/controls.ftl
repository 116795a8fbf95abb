## Das Bedienfeld: Abschnitte, Regler, Knöpfe und Anzeigen; die Legenden und Beschriftungen im Bild; die
## Meldungen zur OBJ-Datei und zum gespeicherten Bild; die Stufen von M = R1·S·R2; Abspielen, Präsentation, Druck.

## Abschnitte

controls-section-scene = Szene
controls-section-object = Objekt
controls-section-normals = Normalen und Achsen
controls-section-transform = Transformation (MV = V·T·Rx·Ry·Rz·S·R₂)
controls-section-camera = Kamera (V)
controls-section-material = Material
controls-section-ambient = Globales ambientes Licht
controls-section-lights = Lichtquellen

controls-skip-to = Direkt zu:
    .aria-label = Zu einem Abschnitt springen
controls-skip-material = Material
controls-skip-lights = Lichtquellen
controls-skip-transform = Transformation
controls-skip-camera = Kamera

## Beschriftungen der Regler und ihre Optionen (eine Anmerkung in Klammern am Ende fällt im
## zugänglichen Namen weg: darum in Klammern lassen)

controls-scene-kind = Szene
controls-scene-kind-single = ein Objekt
controls-scene-kind-arm = Sockel und Arm (push/pop)
controls-mesh-kind = Netz
controls-mesh-kind-sphere = Kugel
controls-mesh-kind-cube = Würfel
controls-mesh-kind-torus = Torus
controls-mesh-kind-letter-f = Buchstabe F (asymmetrisch)
controls-mesh-kind-teapot = Utah-Teekanne
controls-mesh-kind-file = geöffnete OBJ-Datei
controls-segments = Segmente
controls-shading = Schattierung
controls-shading-fragment = pro Fragment (Phong-Shading)
controls-shading-vertex = pro Vertex (Gouraud-Shading)
controls-term-ambient = ambient
controls-term-diffuse = diffus
controls-term-specular = spekular
controls-specular-model = spekular
controls-specular-model-blinn = Blinn: (ĥ·n̂)^s, Halbvektor
controls-specular-model-phong = Phong: (r̂·v̂)^s, Reflexion
controls-background = Hintergrund
controls-background-theme = wie das Farbschema der Seite
controls-background-light = hellgrau
controls-background-dark = dunkelgrau
controls-normal-matrix = Normalen transformiert mit
controls-normal-matrix-correct = N = (M⁻¹)ᵀ (richtig)
controls-normal-matrix-naive = M (naiv)
controls-normal-matrix-object = nichts (Objektraum)
controls-output = Bild
controls-output-shaded = beleuchtet
controls-output-normal-error = Normalenfehler (Grad)
controls-split = geteilte Ansicht
controls-split-none = aus: ein Bild
controls-split-normal-matrix = N | M (naiv)
controls-split-shading = pro Fragment | pro Vertex
controls-split-specular = Blinn | Phong
controls-split-output = beleuchtet | Normalenfehler
controls-split-object-space = N | Objektraum
controls-show-normals = Normalenvektoren:
controls-show-axes = Achsen:
controls-show-lights = Lichtquellen (zieh an einem Anfasser, um seine Lichtquelle zu verschieben):
controls-show-tangents = Tangentenargument am untersuchten Punkt (M·t, M·n, N·n, ⊥)
controls-translate = Verschiebung T
controls-rotate = Drehung R (Grad)
controls-scale = Skalierung S (durch 0 ins Negative: abgeflacht, gespiegelt)
controls-pre-rotate = Drehung R₂ vor der Skalierung (Grad)
controls-arm-base = Arm: Sockel°
controls-arm-elbow = Arm: Gelenk°
controls-camera-yaw = Gierwinkel°
controls-camera-pitch = Nickwinkel°
controls-camera-distance = Abstand
controls-material-ambient = ambient
controls-material-diffuse = diffus
controls-material-specular = spekular
controls-shininess = Glanzexponent
controls-global-ambient = globales ambientes Licht
controls-light-enabled = an
controls-light-type = Art
controls-light-type-directional = Richtungslicht
controls-light-type-point = Punktlicht
controls-light-position = Position (Welt; bei einem Richtungslicht die Richtung zum Licht hin)
controls-light-ambient = ambient
controls-light-diffuse = diffus
controls-light-specular = spekular

## Namen für Screenreader und Meldungen

controls-name-light = Licht { $n } { $name }
controls-name-component = { $name }, { $component }
controls-name-symbol = { $symbol } ({ $words })
controls-component-red = Rot
controls-component-green = Grün
controls-component-blue = Blau
controls-value-name = { $name }, Wert
controls-unit-degrees = { $value } Grad
controls-reset =
    .aria-label = { $name } zurücksetzen
    .title = Auf den Wert dieses Schritts zurücksetzen (oder doppelt auf die Beschriftung klicken)

## Farbe

controls-color = Farbe
controls-intensity = Intensität
controls-rgb = RGB
controls-color-name = { $name }, Farbe
controls-intensity-name = { $name }, Intensität

## Knöpfe

controls-reset-view = Ansicht zurücksetzen
controls-undo = ↶ Rückgängig
    .title = Rückgängig (Strg+Z)
controls-redo = ↷ Wiederholen
    .title = Wiederholen (Strg+Umschalt+Z oder Strg+Y)
controls-reset-all = Alles zurücksetzen
    .title = Alle Regler zurück auf die Voreinstellung dieses Schritts
controls-play = ▶ Abspielen
    .title = Lass das Objekt von selbst um seine y-Achse drehen, oder halte es an (K)
controls-pause = ❚❚ Pause
controls-leave-presentation = Beenden (Esc)
controls-add-light = Licht hinzufügen
controls-remove-light = Entfernen
    .aria-label = Licht { $n } entfernen
controls-light-summary = Licht { $n }

## Das Schrittmenü

controls-step = Schritt
controls-step-option = { $n }. { $title }
controls-step-changed = geändert (kopiere den Link, um die Szene zu behalten)
controls-copy-link = Link kopieren

## Die OBJ-Datei

controls-file-open = OBJ-Datei öffnen …
    .aria-label = OBJ-Datei, die geöffnet werden soll
controls-file-hint = oder zieh eine auf die Seite; sie steht nicht im Link
controls-file-not-in-link = eine geöffnete Datei steht nicht im Link; der Link zeigt die Szene mit dem Netz des Schritts
controls-file-opened = Datei: { $name } geöffnet: { $count ->
        [one] ein Dreieck
       *[other] { $triangles } Dreiecke
    }, { $normals ->
        [computed] Normalen berechnet (flächengewichtet)
       *[file] Normalen aus der Datei
    }; { $link }
controls-file-refused = Datei: { $name }: { $reason }; das bisherige Netz bleibt
controls-file-too-large = die Datei ist { $size } MB groß und damit über der Grenze von { $limit } MB

## Das gespeicherte Bild (ein PNG mit dem Link zur Szene)

controls-picture-no-link = Bild: Dieses PNG enthält keinen Link zu einer Szene (keinen Text „{ $keyword }“): Den haben nur Bilder, die mit dem Knopf „Bild speichern“ dieser Seite gespeichert wurden; die Szene bleibt unverändert
controls-picture-no-scene = Bild: Der Link im PNG enthält keine Szene (#…); die Szene bleibt unverändert
controls-picture-damaged = Bild: { $reason }; die Szene bleibt unverändert

## Die Legenden der Linien

controls-key-correct = N·n (richtig)
controls-key-naive = M·n (naiv)
controls-key-axes = die des Objekts kräftig, die der Welt blass, die des Auges unten links
controls-overlay-key =
    .aria-label = Legende der Linien im Bild
controls-axis-letters =
    .aria-label = die Buchstaben der Achsen
controls-overlay-normals-correct = N·n: Normalen mit N = (M⁻¹)ᵀ
controls-overlay-normals-naive = M·n: Normalen mit dem naiven M
controls-overlay-axes-object = die Achsen des Objekts
controls-overlay-axes-world = die Achsen der Welt (gestrichelt)
controls-overlay-axes-eye = Augachsen (unten links)
controls-overlay-light-name = Licht { $n }
controls-overlay-light = Licht { $n } ({ $type ->
        [point] ein Punktlicht
       *[directional] seine Richtung
    })
controls-overlay-tangents = (⊥: die eigene Senkrechte der Fläche)
controls-overlay-arrows = die Vektoren des Pixels
controls-split-labels =
    .aria-label = die geteilte Ansicht: die linke Hälfte, dann die rechte

## Die Kurve des spekularen Anteils im Pixel-Inspektor


## Der Ausdruck

controls-print-link = Diese Szene: { $link }

## Die Stufen der Herleitung, M = R1·S·R2

controls-stages =
    .aria-label = Stufen von M = R1·S·R2
controls-stage-previous = ← Vorige Stufe
controls-stage-next = Nächste Stufe →
controls-stage-object = Objekt
controls-stage-head = Stufe { $n } von { $count }: { $matrices }.
controls-stage-object-more = Das Objekt, wie es modelliert ist{ $camera ->
        [turned] {" "}(die Matrizen-Tabellen zeigen es mal der Drehung V der Kamera)
       *[still] {""}
    }: Seine Normalen stehen senkrecht auf seinen Flächen.
controls-stage-r2-more = R2 = { $rotation } dreht die Fläche und ihre Normalen gleich (eine Drehung ist ihr eigenes N): Sie bleiben senkrecht.
controls-stage-flat-more = S = { $scale } drückt die Fläche flach. S⁻¹ existiert nicht: Die Seite transformiert die Normalen stattdessen mit der Kofaktorform cof(S) = { $cofactor }, die der flachen Fläche trotzdem ihre eine Normale gibt.
controls-stage-scale-more = S = { $scale } { $mirrors ->
        [yes] spiegelt und skaliert
       *[no] skaliert
    } die Fläche; die Normalen gehen durch S⁻¹ = { $inverse } und bleiben so senkrecht zu ihr, während sich M·n mit der Streckung neigt.
controls-stage-r1-more = R1 = { $rotation }{ $camera ->
        [turned] {" "}(die Matrizen-Tabellen zeigen es mal der Drehung V der Kamera)
       *[still] {""}
    } dreht die gestreckte Fläche samt ihren Normalen: { $normals ->
        [cofactor] die Kofaktorform
       *[inverse] dasselbe N wie (M⁻¹)ᵀ
    }, zu sehen in den Matrizen-Tabellen.
controls-stage-panel-note = Stufe { $n } von { $count } der Herleitung: Die Tabellen zeigen bisher M = { $matrix }; die noch fehlenden Faktoren sind hier die Einheitsmatrix, nicht die Werte der Schieberegler.
controls-picture-reason = { $kind ->
    [signature] keine PNG-Datei (ihre ersten Bytes sind nicht die PNG-Signatur)
    [crc] die PNG-Datei ist beschädigt (die Prüfsumme des Blocks { $part } stimmt nicht)
    [text] der Text { $part } der PNG-Datei ist beschädigt
   *[short] die PNG-Datei ist unvollständig
}
