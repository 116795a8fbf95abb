## Eingebetteter Modus (?embed): der Titel des iframes, sein Link zur vollen Seite, der Button „Einbetten“; die
## Antworten des Einbettungsprotokolls an die Host-Seite. Typen (phong:set…), Feldnamen (request, patch, name,
## step, id) und ein $path bleiben, wie sie sind: Das Skript der Host-Seite nennt sie so.

embed-url-panel = URL: embed: nichts oder einen der Werte { $panels } erwartet, „{ $got }“ erhalten; nur das Bild und seine Bildunterschrift werden gezeigt
embed-frame-title = Phong-Beleuchtung und die Normalenmatrix
embed-frame-title-step = Phong-Beleuchtung und die Normalenmatrix: { $step }
embed-full-page = Ganze Seite öffnen ↗
    .title = Diese Szene auf der ganzen Seite, mit ihren Bedienelementen, in einem neuen Tab
embed-button = Einbetten
    .title = Kopiert ein <iframe> für diese Szene (nur das Bild und seine Bildunterschrift), zum Einfügen in eine Seite oder eine Folie
embed-code = Einbettungscode
embed-copied = Einbettungscode kopiert.
embed-copy-by-hand = Kopiere den Einbettungscode aus dem Feld (die Zwischenablage ist hier nicht verfügbar).

embed-too-large = { $name }: größer als die Grenze von { $limit } (jeder Wert zählt 1, jeder String und Schlüssel zusätzlich seine Länge); nichts geändert
embed-not-plain-list = { $path }: { $kind } ist keine einfache Datenstruktur
embed-holes = { $path }: eine Liste mit Lücken (Eintrag { $entry } fehlt); sende jeden Eintrag (ein leeres Objekt lässt ein Licht, wie es ist)
embed-not-plain = { $path }: { $kind } ist keine einfache Datenstruktur (sende Objekte, Listen, Strings, Zahlen und Wahrheitswerte)
embed-bad-id = request: id muss ein String mit höchstens { $max } Zeichen oder eine endliche Zahl sein, { $got } erhalten; nichts geändert
embed-unknown-type = request: unbekannter Typ „{ $type }“ (Anfragen: { $types }); nichts geändert
embed-unknown-field = request: Unbekanntes Feld „{ $key }“ ignoriert
embed-bad-name = request: name: der Name eines Presets erwartet ({ $presets }), { $got } erhalten; nichts geändert
embed-bad-step = request: step: die Nummer eines Schritts erwartet (1, 2, …), { $got } erhalten; nichts geändert
embed-no-patch = request: phong:set braucht einen patch, z. B. {"{"}"material": {"{"}"shininess": 10{"}"}{"}"}; nichts geändert
embed-bad-patch = request: patch: ein Objekt erwartet, wie window.demo.set es nimmt, { $got } erhalten; nichts geändert
embed-failed = request: Die Seite konnte die Anfrage nicht ausführen ({ $error })
embed-step-range = request: step: { $step } ist kein Schritt der Vorlesung (1 bis { $count }); nichts geändert
embed-kind-string = ein String („{ $text }“)
embed-kind-list = eine Liste
embed-kind-object = ein Objekt
embed-kind-class = ein { $name }-Objekt

embed-file-warning = Der Browser blockiert ihr Skript. Öffne stattdessen { $link } (die einzelne Datei daneben), oder stelle diesen Ordner über http bereit, z. B. mit { $command }.
    .heading = Diese Seite kann nicht als Datei von der Festplatte laufen:
