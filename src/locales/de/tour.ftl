## Die geführte Tour: Titel, Notizen für die Referentenansicht und Abschnitt jedes Schritts, nach dem Preset
## des Schritts benannt; der Kasten der Tour und seine Knöpfe; wie ein Schritt verändert wurde.

tour-section-the-lighting-equation = Die Beleuchtungsgleichung
tour-section-many-lights = Mehrere Lichtquellen
tour-section-transforming-normals = Normalen transformieren
tour-section-where-the-lighting-happens = Wo die Beleuchtung berechnet wird
tour-section-shading = Schattierung

tour-lecture-title = Die drei Anteile: ambient, diffus, spekular
tour-lecture-notes = Bevor sich irgendetwas bewegt: Lass den Raum auf die drei Anteile auf der Kugel zeigen – die schwache Farbe auf der Seite, die vom Licht abgewandt ist, die breite Schattierung, die ihm zugewandt ist, und den kleinen weißen Fleck. Halte fest, dass I = I_a + I_d + I_s nur eine Summe ist, berechnet in jedem Punkt und für jedes Licht. Zieh den Schieberegler für den Glanzexponenten s von 64 Richtung 1 und wieder hoch: Nur das Glanzlicht ändert seine Form, die beiden anderen Anteile bleiben, wie sie sind.
tour-ambient-only-title = Nur der ambiente Anteil
tour-ambient-only-notes = Frag: Du betrittst einen Raum mit zugezogenen Vorhängen und ausgeschaltetem Licht – woran erkennst du, dass dieses Objekt rund ist? Hier an nichts: In I_a kommen weder n̂ noch l̂ vor, also bekommt jedes Pixel dasselbe g_a + Σ l_a·m_a, und die Kugel wirkt wie eine flache Scheibe. Zieh an den Schiebereglern für das globale ambiente Licht g_a, und die ganze Scheibe wird gleichmäßig heller. Der ambiente Anteil ist ein Sockel unter den anderen Anteilen; Form kann er nicht zeigen.
tour-diffuse-only-title = Nur der diffuse Anteil
tour-diffuse-only-notes = Frag, wo der hellste Punkt liegen wird und wo das Schwarz beginnt: am hellsten, wo n̂ genau auf das Licht zeigt, schwarz ab der Linie, an der l̂·n̂ 0 erreicht. Betone das max(l̂·n̂, 0) in der Bildunterschrift: Ohne es würde die abgewandte Seite Licht abziehen. Zieh an den Schiebereglern für die Position von Licht 1, und die dunkle Kante folgt dem Licht; lass die Kamera kreisen, indem du das Bild ziehst, und die Schattierung bleibt auf der Oberfläche, denn in I_d kommt kein Betrachter vor.
tour-specular-only-title = Nur der spekulare Anteil
tour-specular-only-notes = Frag: Wenn du den Kopf bewegst, bewegt sich dann ein Glanzlicht? Ja, denn ĥ ist der Halbvektor zwischen l̂ und der Richtung zum Auge, also hängt dieser Anteil anders als der diffuse vom Betrachter ab. Zieh das Bild, um die Kamera kreisen zu lassen: Der Fleck gleitet über die Kugel, während das Licht bleibt, wo es ist. Zeig auf den Faktor [l̂·n̂ > 0] in der Bildunterschrift: Eine Seite, die das Licht nicht erreicht, bekommt kein Glanzlicht.
tour-high-shininess-title = Der Glanzexponent s
tour-high-shininess-notes = Lass die Klasse den Punkt setzen, bevor du auflöst; das Bild ist ohne seinen spekularen Anteil gezeichnet, also müssen sie überlegen. Das Glanzlicht sitzt dort, wo n̂ mit ĥ übereinstimmt, auf halbem Weg zwischen den Richtungen zum Licht und zum Auge; die übliche falsche Antwort ist die Stelle, an der die Oberfläche dem Licht direkt zugewandt ist, der hellste diffuse Punkt. Zieh nach der Auflösung den Schieberegler für den Glanzexponenten s von 1024 auf etwa 8 herunter: Der Fleck wächst, aber seine Mitte bleibt, wo sie ist, denn s bestimmt nur, wie schnell (ĥ·n̂)^s abfällt.
tour-phong-specular-title = Phong gegen Blinn-Phong
tour-phong-specular-notes = Frag, welche Hälfte das kleinere Glanzlicht hat und warum, wo doch beide an derselben Stelle ihr Maximum haben. Phong nimmt den reflektierten Strahl, und der Winkel zwischen r̂ und v̂ ist etwa doppelt so groß wie der zwischen ĥ und n̂, also fällt Phong beim selben s schneller ab; Blinn braucht ungefähr den vierfachen Exponenten, um gleichzuziehen. Zieh am Schieberegler für den Glanzexponenten s, und beide Hälften schrumpfen gemeinsam. Erinnere daran, dass die Gleichung der Vorlesung die Blinn-Form ist, (ĥ·n̂)^s.
tour-two-lights-title = Die Summe über die Lichtquellen
tour-two-lights-notes = Frag, was dort passiert, wo beide Lichter den Torus erreichen: Ihre Beiträge addieren sich, warm plus kalt, also wird die Überlappung neutraler. Halte die Σ über i fest: Jedes Licht bringt sein eigenes l_d,i und l_s,i mit, daher zwei getrennte Glanzlichter. Schalte im Abschnitt der Lichtquellen eines der beiden Lichter aus, und die Schattierung des anderen Lichts ändert sich überhaupt nicht, denn die Anteile sind unabhängig.
tour-normals-are-directions-title = Normalen sind Richtungen
tour-normals-are-directions-notes = Frag: Eine Normale besteht aus drei Zahlen wie eine Position – warum transformiert man sie also nicht wie eine? Weil sie nur eine Richtung angibt: Sie hat keinen Ort, den eine Verschiebung bewegen könnte, und bei dieser Streckung kippt M sie (orange), während N = (M⁻¹)ᵀ sie senkrecht zur Oberfläche hält (cyan). Zieh Skalierung x und Skalierung y auf denselben Wert, und die orangen und cyanfarbenen Linien fallen zusammen: Die beiden unterscheiden sich nur, solange die Skalierung ungleichmäßig ist.
tour-translation-only-title = Eine Verschiebung lässt Normalen in Ruhe
tour-translation-only-notes = Frag, bevor du erklärst: Wenn sich die Kugel nur bewegt, ändern sich dann ihre Normalen? Die Tabelle der Vorlesung sagt Nein: Die Verschiebung steht in der vierten Spalte, die die linke obere 3×3-Matrix nie sieht, also beleuchtet sogar das naive M die Kugel richtig. Zieh an den Schiebereglern der Verschiebung T, und die Kugel bleibt richtig beleuchtet; drück dann „Normalenfehler zeigen“: überall Dunkelblau, 0°.
tour-rotation-only-title = Eine Drehung dreht sie mit der Oberfläche
tour-rotation-only-notes = Frag, was eine Drehung um θ rückgängig macht: eine Drehung um −θ, und die Vorlesung ergänzt, dass das auch ihre Transponierte ist, also (R⁻¹)ᵀ = R, und das naive M ist schon N. Das „Ja“ der Tabelle bei der Drehung heißt, dass sich Normalen durchaus drehen, aber genau so wie die Oberfläche. Zieh an den Schiebereglern der Drehung R: Die beleuchtete Seite bleibt dem Licht zugewandt, während sich der Torus dreht; „Normalenfehler zeigen“ bestätigt überall 0°.
tour-uniform-scale-title = Eine gleichmäßige Skalierung ändert nur ihre Länge
tour-uniform-scale-notes = Frag, ob das Verkleinern der Kugel auf 0,6 ändert, in welche Richtung irgendein Teil ihrer Oberfläche zeigt. Das tut es nicht: M·n ist kürzer, zeigt aber in dieselbe Richtung, und normalize() im Shader entfernt die Länge. Der Haken, den man aussprechen sollte: Ohne normalize() käme l̂·n̂ um den Faktor 0,6 zu klein heraus, und die Kugel sähe dunkler aus. Zieh Skalierung x, y und z gemeinsam, dann „Normalenfehler zeigen“ für 0°.
tour-non-uniform-scale-title = Eine ungleichmäßige Skalierung braucht N
tour-non-uniform-scale-notes = Frag, wie sich die Normalen auf der abgeflachten Ober- und Unterseite drehen müssen, wenn die Kugel in y gestaucht wird: stärker in Richtung y, also entgegengesetzt zur Bewegung der Punkte. Genau das macht S⁻¹ in N: Es skaliert jede Normale mit (1/1,5; 1/0,6; 1), bevor sie normiert wird. Die Drehung um 30° um z ist da, weil Skalierungen zusammen mit anderen Transformationen auftreten, wie die Vorlesung warnt. Zieh Skalierung y weiter herunter, und die Schattierung sieht immer noch wie ein glaubwürdig beleuchtetes Ellipsoid aus.
tour-tangent-argument-title = Warum N: Normalen bleiben senkrecht zu den Tangenten
tour-tangent-argument-notes = Frag, was eine Normale ausmacht: Sie steht senkrecht auf jeder Tangente, nᵀt = 0, und nach der Transformation muss sie senkrecht auf den transformierten Tangenten M·t bleiben. Geh den Pixel-Inspektor durch: (M·t)·(M·n) ist nicht 0, (M·t)·(N·n) dagegen bis auf Rundung 0, weil NᵀM = I. Klick auf andere Punkte oder nimm die Pfeiltasten, um zu zeigen, dass es überall gilt. Das ist ein zweiter Weg zum selben N wie die Herleitung der Vorlesung über R1·S·R2.
tour-naive-normals-title = Das naive M gegen N
tour-naive-normals-notes = Lass den Raum vor der Auflösung abstimmen, welche Hälfte falsch beleuchtet ist; bis dahin heißen die Hälften nur „die eine Hälfte“ und „die andere Hälfte“. Sag ihnen, sie sollen darauf achten, wo die Grenze zwischen Hell und Dunkel und das Glanzlicht liegen: Auf der falschen Hälfte werden sie entlang der Streckung mitgezogen, weil M die Normalen zur gestreckten Achse hin kippt. Zieh nach der Auflösung Skalierung x und Skalierung y zurück auf 1, und die Hälften stimmen überein: Der Fehler zeigt sich nur bei einer ungleichmäßigen Skalierung, deshalb übersieht man ihn leicht.
tour-normal-error-title = Wie falsch M ist, Pixel für Pixel
tour-normal-error-notes = Frag, wo auf der gestreckten Kugel M genau richtig sein sollte: wo die Normale entlang einer Achse der Skalierung liegt, hier mit der Kugel um 30° gedreht, denn dort ist M·n nur ein längeres oder kürzeres n. Mittig zwischen diesen Achsen gehen M·n und N·n am weitesten auseinander, etwa 46° bei (1,5; 0,6; 1), in den hellsten Farben. Zieh Skalierung y Richtung 1, und die hellen Streifen verblassen; stell dann das Bild-Menü wieder auf beleuchtet, um die Farben mit den Stellen zu verbinden, an denen die Schattierung falsch wird.
tour-rotate-scale-rotate-title = M = R1·S·R2, N = R1·S⁻¹·R2
tour-rotate-scale-rotate-notes = Halte die Aussage der Vorlesung fest, dass jede 3×3-Transformation aus zwei Drehungen und einer Skalierung besteht, M = R1·S·R2, und lies die drei Faktoren im Matrizen-Panel ab. Frag, warum in N nur die Skalierung invertiert wird: Für eine Drehung gilt (R⁻¹)ᵀ = R, also drehen die Drehungen Normalen genau so wie die Oberfläche. Wenn jemand bemerkt, dass auf der Folie M⁻¹ = R1⁻¹S⁻¹R2⁻¹ steht, gib ihm recht: Die Reihenfolge kehrt sich um, R2⁻¹S⁻¹R1⁻¹, die Transponierte kehrt sie wieder zurück, und N = R1·S⁻¹·R2 gilt weiterhin, wie das Panel anmerkt. Zieh an der Drehung R₂ vor der Skalierung, an Skalierung y oder an der Drehung R, und (M⁻¹)ᵀ im Panel stimmt weiter mit R1·S⁻¹·R2 überein.
tour-derivation-stages-title = Ein Faktor nach dem anderen: R2, dann S, dann R1
tour-derivation-stages-notes = Drück „Weiter“ Stufe für Stufe und frag vor jedem Druck, was der Würfel und seine cyanfarbenen Normalen tun werden. R2 dreht nur den Würfel und seine Normalen mit; S streckt die Flächen, während die Normalen durch S⁻¹ gehen und sich in die Gegenrichtung neigen, was sie senkrecht hält; R1 dreht das Ergebnis. Das Missverständnis, das du benennen solltest: Dass die Skalierung invertiert wird, heißt nicht, dass die Normalen sie ignorieren, denn gerade S⁻¹ hält sie auf den gestreckten Flächen senkrecht. „Zurück“ nimmt die Stufen zurück, und „Weiter“ nach der letzten Stufe geht zum nächsten Schritt.
tour-mirrored-title = Ein Spiegel: det M < 0
tour-mirrored-notes = Die Klasse sieht das F vor der Spiegelung und wählt, welches von drei Bildern das gespiegelte, mit N beleuchtete F ist. Die Falle ist das Bild, dessen dem Licht zugewandte Seite dunkel ist: N ohne das Vorzeichen von det M, Normalen, die nach innen zeigen; ein anderes nimmt Normalen, die gar nicht transformiert wurden. (M⁻¹)ᵀ selbst kommt mit dem Spiegel zurecht; was sich umkehrt, ist der Umlaufsinn der Dreiecke, sodass die Vorderseiten die im Uhrzeigersinn sind. Zieh nach der Auflösung Skalierung x von −1 über 0 auf 1: Das F wird zu einem schmalen Streifen und liest sich dann wieder vorwärts.
tour-flattened-title = Plattgedrückt: M hat keine Inverse
tour-flattened-notes = Frag: Was ist die Inverse einer Skalierung mit 0? 1/0 gibt es nicht, also lassen sich M⁻¹ und damit N = (M⁻¹)ᵀ, wie die Vorlesung es schreibt, hier nicht bilden. Die Scheibe hat trotzdem eine offensichtliche Normale, und die Seite bekommt sie aus der Kofaktor-Form, die überall, wo M invertierbar ist, det M·(M⁻¹)ᵀ entspricht (ein Faktor, den normalize() entfernt) und bei det M = 0 definiert bleibt. Das geht über die Folien hinaus, also bring es als Exkurs; zieh Skalierung z von 0 Richtung 1 und zurück, und die Beleuchtung bricht nie zusammen.
tour-eye-coordinates-title = Augkoordinaten
tour-eye-coordinates-notes = Frag, in welchem Koordinatensystem l̂·n̂ berechnet wird: in Augkoordinaten, also gehen Positionen durch MV, Normalen durch N und keins von beiden durch P, das die Vorlesung weglässt. Zieh an yaw° und pitch°: p_eye, n̂, l̂ und v̂ im Inspektor ändern ihre Zahlen, doch die beleuchtete Seite des Torus bleibt demselben Licht in der Welt zugewandt. Das Missverständnis, dem du zuvorkommen solltest: Neue Zahlen bedeuten neue Beleuchtung. Eine Drehung des Bezugssystems kann ein Skalarprodukt wie l̂·n̂ nicht ändern, also bewegt sich nur das Glanzlicht, mit v̂.
tour-object-space-normals-title = Normalen im Objektraum belassen
tour-object-space-normals-notes = Der Torus dreht sich von selbst; bitte den Raum, auf den hellen Fleck in jeder Hälfte zu achten. Links bleibt das Glanzlicht zum Licht oben links gerichtet, während die Oberfläche darunter durchgleitet; rechts behält jeder Punkt seine Helligkeit, wie aufgemalt, weil sich die Normalen nie drehen. Das ist der Fehler, N ganz zu vergessen, und in einem Standbild kann er unbemerkt bleiben. Drück „Pause“ oder K bei einem Bild, in dem die Hälften am stärksten voneinander abweichen.
tour-matrix-stack-title = Der Matrix-Stack
tour-matrix-stack-notes = Frag: Die Basis ist flach skaliert – warum ist der Arm dann nicht auch flach? Weil diese Skalierung zwischen push und pop steht und pop sie verwirft, bevor der Arm platziert wird, also erbt der Arm nur die Drehung der Basis und das Gelenk. Lies die Stack-Liste von oben nach unten: Jeder Zeichenaufruf bekommt sein eigenes MV, also muss N bei jedem Zeichenaufruf aus ms.current() hergeleitet werden, wie in render() aus der Vorlesung; die eigene Streckung des Arms ist ungleichmäßig, also braucht auch er N. Zieh an arm: base° und arm: joint°, und der Arm folgt, ohne dass die Skalierung der Basis auf ihn übergreift.
tour-per-vertex-title = Pro Vertex gegen pro Fragment
tour-per-vertex-notes = Die Klasse wählt unter drei Bildern die pro Vertex schattierte Kugel; die Falle ist das Bild ohne Glanzlicht, denn bei 24 Segmenten verschwindet das Glanzlicht nicht, sondern verteilt sich über die Dreiecke um die hellsten Vertices. Gleichung und N sind auf beiden Seiten dieselben; nur wo die Gleichung ausgewertet wird, unterscheidet sich. Zieh nach der Auflösung den Schieberegler für die Segmente hoch, und die Hälften nähern sich an, weil die Vertices die Gleichung feiner abtasten. Warne vor den Namen: Phong-Shading, die Option „pro Fragment“ im Shading-Menü, ist nicht das Phong-Beleuchtungsmodell.

# Die Zeile unter dem ersten Schritt: wie man die Seite mit Tastatur und Maus bedient
tour-hint = Geh mit „Weiter“ (→ oder Bild ab) durch die Vorlesung, zieh an den Schiebereglern, klick ins Bild, um ein Pixel zu untersuchen; P startet die Präsentation.
# Dasselbe auf einem Touchscreen
tour-hint-touch = Geh mit „Weiter“ durch die Vorlesung, zieh an den Schiebereglern, tipp ins Bild, um ein Pixel zu untersuchen, zieh darauf, um die Ansicht zu drehen, und zoom mit zwei Fingern; „Präsentieren“ zeigt das Bild groß.

tour-step-counter = { $count ->
    [one] Schritt { $at } von { $count }
   *[other] Schritt { $at } von { $count }
}
tour-step-counter-changed = { $count ->
    [one] Schritt { $at } von { $count } (geändert)
   *[other] Schritt { $at } von { $count } (geändert)
}
tour-previous = ← Zurück
tour-next = Weiter →
tour-reset = Schritt zurücksetzen (R)
tour-present = Präsentieren (P)

tour-changed = Geändert: { $changes }.
tour-change-camera-moved = Kamera bewegt
tour-change-camera-zoomed = Kamera gezoomt
tour-change-value = { $control }: { $from } → { $to }
tour-change-light-value = Licht { $light }, { $control }: { $from } → { $to }
tour-change-light-added = Licht { $light } hinzugefügt
tour-change-light-removed = Licht { $light } entfernt
tour-change-more = { $count ->
    [one] { $count } weitere Änderung
   *[other] { $count } weitere Änderungen
}
tour-value-on = an
tour-value-off = aus
tour-vector = ({ $x }; { $y }; { $z })

tour-step-announcement = Schritt { $at } von { $count }: { $title }
