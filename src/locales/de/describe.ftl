## Das Bild in Worten, für alle, die es nicht sehen (src/ui/describe-text.js): die Beschreibung der
## Zeichenfläche und was eine Änderung bewirkt hat, angesagt, sobald sie zur Ruhe kommt. Ein Ort ist
## eine von neun Stellen im 3×3-Raster des Bildes oder eine Seite des Objekts, von seiner Mitte aus gesehen.

describe-waiting = Hier steht die Beschreibung des Bildes, sobald es gezeichnet ist.
describe-object = Das Bild zeigt { $mesh ->
        [sphere] eine Kugel
        [cube] einen Würfel
        [torus] einen Torus, einen Ring
        [letter-f] den Buchstaben F
        [teapot] eine Teekanne
       *[other] das Modell aus deiner Datei
    }.
describe-arm = Das Bild zeigt einen flachen Sockel mit einem Arm an einem Gelenk, auf dem Sockel um { $base }° gedreht und im Gelenk um { $elbow }° abgewinkelt.
describe-object-place = Es liegt { $place ->
        [upper-left] oben links im Bild
        [top] oben im Bild
        [upper-right] oben rechts im Bild
        [left] links im Bild
        [right] rechts im Bild
        [lower-left] unten links im Bild
        [bottom] unten im Bild
        [lower-right] unten rechts im Bild
       *[center] in der Bildmitte
    }.
describe-turned = Es ist um { $degrees }° um seine { $axis }-Achse gedreht.
describe-pre-turned = Vor der Skalierung ist es um { $degrees }° um seine { $axis }-Achse gedreht.
describe-stretched = Entlang der { $axis }-Achse ist es auf das { $factor }-Fache seiner Länge gestreckt.
describe-squashed = Entlang der { $axis }-Achse ist es auf das { $factor }-Fache seiner Länge gestaucht.
describe-flattened = Entlang der { $axis }-Achse ist es plattgedrückt: Eine Skalierung von 0 macht es flach.
describe-uniform = Es ist in jeder Richtung auf das { $factor }-Fache seiner Größe skaliert.
describe-mirrored = Es ist gespiegelt: Eine ungerade Anzahl seiner Skalierungen ist negativ, deshalb erscheint es seitenverkehrt.
describe-camera-yaw = Die Kamera ist um { $degrees }° nach { $side ->
        [left] links
       *[right] rechts
    } um das Objekt gekreist.
describe-camera-pitch = Die Kamera blickt aus { $degrees }° von { $side ->
        [below] unten
       *[above] oben
    } auf das Objekt.
describe-nothing = Vom Objekt ist nichts zu sehen.
describe-failed = Das Bild konnte nicht beschrieben werden.
describe-half = { $side ->
        [left] Die linke Hälfte
       *[right] Die rechte Hälfte
    } zeigt { $label }.
describe-half-unnamed = { $side ->
        [left] Die linke Hälfte:
       *[right] Die rechte Hälfte:
    }
describe-flat = Kein Licht liefert einen diffusen Anteil, deshalb hat das Objekt überall dieselbe flache Farbe.
describe-lit = Am hellsten ist es { $place ->
        [upper-left] oben links
        [top] oben
        [upper-right] oben rechts
        [left] links
        [right] rechts
        [lower-left] unten links
        [bottom] unten
        [lower-right] unten rechts
       *[center] in der Mitte
    }.
describe-dark-side = { $place ->
        [upper-left] Die Seite oben links ist
        [top] Die Oberseite ist
        [upper-right] Die Seite oben rechts ist
        [left] Die linke Seite ist
        [right] Die rechte Seite ist
        [lower-left] Die Seite unten links ist
        [bottom] Die Unterseite ist
       *[lower-right] Die Seite unten rechts ist
    } vom Licht abgewandt und dunkel.
describe-dark-none = Kein Teil ist vom Licht abgewandt: Es ist überall beleuchtet.
describe-dark-all = Es ist von jedem Licht abgewandt: Nur der ambiente Anteil beleuchtet es.
describe-dark-scattered = Die vom Licht abgewandten Teile sind dunkel, und zwar an mehreren Stellen.
describe-highlight = Das Glanzlicht ist { $size ->
        [spot] ein kleiner heller Fleck
       *[sheen] ein breiter Schimmer
    } { $side ->
        [upper-left] oben links auf dem Objekt
        [top] oben auf dem Objekt
        [upper-right] oben rechts auf dem Objekt
        [left] links auf dem Objekt
        [right] rechts auf dem Objekt
        [lower-left] unten links auf dem Objekt
        [bottom] unten auf dem Objekt
        [lower-right] unten rechts auf dem Objekt
       *[center] mitten auf dem Objekt
    }, { $place ->
        [upper-left] oben links im Bild
        [top] oben im Bild
        [upper-right] oben rechts im Bild
        [left] links im Bild
        [right] rechts im Bild
        [lower-left] unten links im Bild
        [bottom] unten im Bild
        [lower-right] unten rechts im Bild
       *[center] in der Bildmitte
    }.
describe-highlight-two = Es gibt zwei etwa gleich helle Glanzlichter, eines { $place ->
        [upper-left] oben links
        [top] oben
        [upper-right] oben rechts
        [left] links
        [right] rechts
        [lower-left] unten links
        [bottom] unten
        [lower-right] unten rechts
       *[center] in der Mitte
    } und eines { $other ->
        [upper-left] oben links
        [top] oben
        [upper-right] oben rechts
        [left] links
        [right] rechts
        [lower-left] unten links
        [bottom] unten
        [lower-right] unten rechts
       *[center] in der Mitte
    } im Bild.
describe-highlight-many = Glanzlichter gibt es an { $count } Stellen; das hellste liegt { $place ->
        [upper-left] oben links im Bild
        [top] oben im Bild
        [upper-right] oben rechts im Bild
        [left] links im Bild
        [right] rechts im Bild
        [lower-left] unten links im Bild
        [bottom] unten im Bild
        [lower-right] unten rechts im Bild
       *[center] in der Bildmitte
    }.
describe-highlight-none = Es gibt kein Glanzlicht.
describe-error-view = Das Bild zeigt den Normalenfehler: den Winkel zwischen der verwendeten und der richtigen Normale, als Farbe.
describe-error-none = Der Fehler ist überall 0°: Jede Normale stimmt.
describe-error = Am größten ist der Fehler { $place ->
        [upper-left] oben links im Bild
        [top] oben im Bild
        [upper-right] oben rechts im Bild
        [left] links im Bild
        [right] rechts im Bild
        [lower-left] unten links im Bild
        [bottom] unten im Bild
        [lower-right] unten rechts im Bild
       *[center] in der Bildmitte
    }: { $degrees }°.

## Was eine Änderung bewirkt hat, angesagt, sobald sie zur Ruhe kommt.

change-in-half = { $side ->
        [left] In der linken Hälfte:
       *[right] In der rechten Hälfte:
    }
change-highlight-moved = { $place ->
        [upper-left] Das Glanzlicht ist nach oben links gewandert.
        [top] Das Glanzlicht ist nach oben gewandert.
        [upper-right] Das Glanzlicht ist nach oben rechts gewandert.
        [left] Das Glanzlicht ist nach links gewandert.
        [right] Das Glanzlicht ist nach rechts gewandert.
        [lower-left] Das Glanzlicht ist nach unten links gewandert.
        [bottom] Das Glanzlicht ist nach unten gewandert.
        [lower-right] Das Glanzlicht ist nach unten rechts gewandert.
       *[center] Das Glanzlicht ist in die Bildmitte gewandert.
    }
change-highlight-side = Das Glanzlicht ist auf dem Objekt gewandert: Jetzt liegt es { $side ->
        [upper-left] oben links
        [top] oben
        [upper-right] oben rechts
        [left] links
        [right] rechts
        [lower-left] unten links
        [bottom] unten
        [lower-right] unten rechts
       *[center] in der Mitte
    } auf dem Objekt.
change-highlight-size = Das Glanzlicht ist jetzt { $size ->
        [spot] ein kleiner heller Fleck
       *[sheen] ein breiter Schimmer
    }.
change-highlight-gone = Das Glanzlicht ist verschwunden.
change-highlight-back = Ein Glanzlicht ist { $place ->
        [upper-left] oben links im Bild
        [top] oben im Bild
        [upper-right] oben rechts im Bild
        [left] links im Bild
        [right] rechts im Bild
        [lower-left] unten links im Bild
        [bottom] unten im Bild
        [lower-right] unten rechts im Bild
       *[center] in der Bildmitte
    } erschienen.
change-dark-moved = Jetzt ist { $place ->
        [upper-left] die Seite oben links
        [top] die Oberseite
        [upper-right] die Seite oben rechts
        [left] die linke Seite
        [right] die rechte Seite
        [lower-left] die Seite unten links
        [bottom] die Unterseite
       *[lower-right] die Seite unten rechts
    } dunkel.
change-dark-none = Jetzt ist kein Teil mehr vom Licht abgewandt.
change-dark-all = Jetzt ist jeder Teil vom Licht abgewandt.
change-dark-scattered = Jetzt liegen die dunklen Teile an mehreren Stellen.
change-error-moved = Am größten ist der Fehler jetzt { $place ->
        [upper-left] oben links im Bild
        [top] oben im Bild
        [upper-right] oben rechts im Bild
        [left] links im Bild
        [right] rechts im Bild
        [lower-left] unten links im Bild
        [bottom] unten im Bild
        [lower-right] unten rechts im Bild
       *[center] in der Bildmitte
    }: { $degrees }°.
change-camera = Die Kamera hat sich bewegt: Sie blickt aus { $yaw }° von { $yawSide ->
        [left] links
       *[right] rechts
    } und { $pitch }° von { $pitchSide ->
        [below] unten
       *[above] oben
    }.
change-camera-front = Die Kamera steht wieder vorn: Sie blickt gerade auf das Objekt.
change-camera-closer = Die Kamera ist näher herangefahren: Das Objekt erscheint größer.
change-camera-farther = Die Kamera hat sich entfernt: Das Objekt erscheint kleiner.
