## Die Meldungen der Seite: was ein Link, ein Skript oder ein eingetippter Wert verlangte und die Seite so nicht
## tun konnte (die Meldungsliste unter dem Bild), der Fehlerkasten, die Hinweise, die Fehler einer OBJ-Datei.
## Ein $path ist die Stelle eines Felds im JSON der Szene (state.material.shininess): Er bleibt, wie er ist.

## Links (Hash und Query der Adresse). „URL:“ beginnt jede Meldung über die Adresse.

app-url-message = URL: { $message }
app-url-too-long = URL: Der Hash ist { $length } Zeichen lang und damit über der Grenze von { $max }; er wird ignoriert, geladen wurde das Preset „{ $preset }“
    .problem = Der Hash ist { $length } Zeichen lang und damit über der Grenze von { $max }
app-url-unknown-parameter = URL: Unbekannter Parameter „{ $key }“ ignoriert
app-url-repeated = URL: { $key }: mehrfach angegeben; der erste Wert gilt
app-url-step-unknown = URL: step: „{ $step }“ ist kein Schritt der Tour (1 bis { $count }); Schritt 1 wurde geladen
    .problem = step: „{ $step }“ ist kein Schritt der Tour (1 bis { $count })
app-url-step-unknown-old = URL: step: „{ $step }“ ist kein Schritt der Tour (1 bis { $count }); Schritt 1 wurde geladen (ein Link ohne v={ $current } zählt die Schritte wie Linkformat { $version })
    .problem = step: „{ $step }“ ist kein Schritt der Tour (1 bis { $count })
app-url-step-ignored = URL: step: ignoriert, weil der Link ein Preset nennt
app-url-preset-unknown = URL: preset: unbekanntes Preset „{ $preset }“; „{ $loaded }“ wurde geladen (Presets: { $presets })
    .problem = preset: unbekanntes Preset „{ $preset }“
app-url-state-cut = URL: state: nicht lesbar: Der Link wurde mitten darin abgeschnitten (er endet auf „{ $escape }“); der Schritt „{ $base }“ wird ohne ihn gezeigt. Kopiere den ganzen Link noch einmal, um die geänderte Szene zu bekommen.
    .problem = state: nicht lesbar: Der Link wurde mitten darin abgeschnitten (er endet auf „{ $escape }“)
app-url-state-escape = URL: state: nicht lesbar: „{ $escape }“ ist kein gültiges %-Escape; der Schritt „{ $base }“ wird ohne ihn gezeigt
    .problem = state: nicht lesbar: „{ $escape }“ ist kein gültiges %-Escape
app-url-state-json = URL: state: kein gültiges JSON (wurde der Link abgeschnitten?); der Schritt „{ $base }“ wird ohne ihn gezeigt
    .problem = state: kein gültiges JSON (wurde der Link abgeschnitten?)
app-url-state-file = URL: state.mesh.kind: { $message }
app-file-not-in-link = Eine geöffnete Datei steht nicht im Link; der Link zeigt diese Szene mit dem Mesh des Schritts „{ $base }“ ({ $kind })
app-url-version-repeated = URL: v: { $count }-mal angegeben ({ $values }); der erste Wert gilt
app-url-version-invalid = URL: v: „{ $text }“ ist keine Version des Linkformats (eine ganze Zahl ab 1); der Link wird als Format { $version } gelesen
app-url-version-newer = URL: v: Dieser Link stammt von einer neueren Version der Seite (Linkformat { $version }; diese Seite liest bis { $current }): Die Seite zeigt die Szene, so gut sie kann
app-url-migrated = URL: { $message } (Linkformat { $version })

## Die Felder der Szene geprüft. $got, $kept: ein Wert, wie JSON ihn schreibt, oder eine der app-value-Meldungen.

app-state-no-file = state.mesh.kind: Es ist keine OBJ-Datei geöffnet (öffne eine mit dem Datei-Button oder zieh sie auf die Seite); { $kept } beibehalten
app-state-more = { $count ->
    [one] … und { $shown } weiteres Problem
   *[other] … und { $shown } weitere Probleme
}
app-state-expected-numbers = { $path }: { $count } Zahlen erwartet, { $got } erhalten; { $kept } beibehalten
app-state-expected-one-of = { $path }: einer der Werte { $values } erwartet, { $got } erhalten; { $kept } beibehalten
app-state-expected-boolean = { $path }: true oder false erwartet, { $got } erhalten; { $kept } beibehalten
app-state-expected-object = { $path }: ein Objekt erwartet, { $got } erhalten; die bisherigen Werte bleiben
app-state-unknown-field = { $path }: Unbekanntes Feld „{ $key }“ ignoriert
app-state-expected-list = { $path }: eine Liste erwartet, { $got } erhalten; die bisherige Liste bleibt
app-state-too-many = { $path }: höchstens { $max } Einträge, { $count } erhalten; die ersten { $max } wurden übernommen
app-state-not-number = { $path }: eine Zahl von { $min } bis { $max } erwartet, { $got } erhalten; { $kept } beibehalten
app-state-outside = { $path }: { $value } liegt außerhalb von { $min } bis { $max }; auf { $set } begrenzt
app-state-not-whole = { $path }: eine ganze Zahl erwartet, { $value } erhalten; auf { $set } gerundet
app-control-not-number = { $name }: { $got } ist keine Zahl von { $min } bis { $max }; { $kept } beibehalten
app-control-not-number-typed = { $name }: { $got } ist keine Zahl von { $min } bis { $max }; { $kept } beibehalten. Tippe Ziffern, mit Komma für Dezimalstellen (1,5).
app-control-outside = { $name }: { $value } liegt außerhalb von { $min }…{ $max }; auf { $set } gesetzt
app-control-not-whole = { $name }: { $value } ist keine ganze Zahl; auf { $set } gerundet
app-value-list = { $count ->
    [one] eine Liste mit { $shown } Eintrag
   *[other] eine Liste mit { $shown } Einträgen
}
app-value-object = ein Objekt
app-value-kind = { $kind ->
    [function] eine Funktion
    [symbol] ein Symbol
    [bigint] ein BigInt
    [string] ein String
   *[other] ein Wert vom Typ { $kind }
}

## Eine OBJ-Datei, die jemand geöffnet hat: was an ihr falsch ist.

app-obj-empty = Die Datei ist leer
app-obj-binary = Die Datei ist binär, kein OBJ-Text
app-obj-not-utf8 = Die Datei ist binär, kein OBJ-Text (sie ist nicht UTF-8)
app-obj-not-obj-line = Das ist kein OBJ-Text (Zeile { $line } beginnt mit „{ $keyword }“)
app-obj-not-obj = Das ist kein OBJ-Text (keine v- oder f-Zeilen)
app-obj-three-numbers = Zeile { $line }: „{ $keyword }“ braucht drei Zahlen
app-obj-not-number = Zeile { $line }: „{ $text }“ ist keine Zahl
app-obj-too-far = Zeile { $line }: Die Koordinate { $text } liegt jenseits von ±{ $max }
app-obj-not-index = Zeile { $line }: „{ $text }“ ist kein { $what ->
    [vertex] Vertex-Index
   *[normal] Normalen-Index
}
app-obj-index-range = Zeile { $line }: { $what ->
    [vertex] Vertex-Index
   *[normal] Normalen-Index
} { $index } liegt außerhalb des Bereichs (bisher { $count })
app-obj-face-corners = Zeile { $line }: Eine Fläche braucht mindestens drei Ecken
app-obj-too-many = Die Datei hat mehr als { $max } Dreiecke, die Grenze
app-obj-no-faces = Die Datei hat keine Flächen
app-obj-no-size = Die Flächen haben keine Ausdehnung (alle Vertices liegen in einem Punkt)

## Die übrigen Meldungen der Seite.

app-url-size = URL: size: eine ganze Zahl von Pixeln von { $min } bis { $max } erwartet, „{ $got }“ erhalten; die Zeichenfläche folgt dem Fenster
app-practice-not-loaded = Üben: Die Aufgaben konnten nicht geladen werden ({ $error })
app-from = { $from ->
    [control] Bedienelement
   *[other] { $from }
}: { $message }
app-highp = Diese GPU meldet { $precision ->
    [0] keine
   *[other] { $precision }
} Bit highp-Gleitkommagenauigkeit in Fragment-Shadern (23 sind nötig): Glanzlichter werden vielleicht falsch gezeichnet.
app-context-lost = Der WebGL-Kontext ist verloren gegangen; das Bild kommt zurück, sobald der Browser ihn wiederherstellt.

## Der Fehlerkasten, wenn das Bild gar nicht gezeichnet werden kann.

app-no-webgl2 = Diese Seite braucht WebGL2, und dieser Browser stellt es nicht bereit.
app-no-webgl2-help = Nimm einen aktuellen Chrome, Edge, Firefox oder Safari und prüfe, dass die Hardwarebeschleunigung (oder WebGL) in den Einstellungen nicht abgeschaltet ist.
app-fatal-shader-compile = Der Shader { $name } ließ sich nicht kompilieren.
app-fatal-shader-link = Das Programm { $name } ließ sich nicht linken.
app-fatal-drawing = Zeichnen fehlgeschlagen: { $message }
app-worker-stopped = Der Render-Worker wurde beendet ({ $error })
app-worker-error = ein Fehler
app-save-picture = Bild speichern (PNG)
    .title = Ein PNG des Bilds, in dessen Metadaten der Link dieser Szene steht: Zieh es auf die Seite, um die Szene wieder zu öffnen
app-save-picture-failed = Bild: Das Bild konnte nicht gespeichert werden ({ $error })
app-print-picture = Das Bild: { $title }. { $caption }

## Die Beschriftungen der beiden Hälften in der geteilten Ansicht.

app-split-naive = M (naiv)
app-split-fragment = pro Fragment
app-split-vertex = pro Vertex (Gouraud)
app-split-lit = beleuchtet
app-split-normal-error = Normalenfehler θ
app-split-object-space = Objektraum (ohne N)
