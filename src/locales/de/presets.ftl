## Die Presets: die Bildunterschrift jeder benannten Szene (was das Bild zeigt) und die Knöpfe darunter.

# Der Satz am Ende der Bildunterschriften der Schritte, die mit dem naiven M beleuchtet sind, das für sie stimmt
-preset-one-toggle = Der Normalenfehler ist überall 0° (Dunkelblau): Zeig ihn mit dem Knopf unten an.

preset-lecture-caption = Die Gleichung der Vorlesung auf einer Kugel: ambienter und diffuser Anteil und ein Blinn-Phong-Glanzlicht von einem Richtungslicht.
preset-non-uniform-scale-caption = Skalierung (1,5; 0,6; 1), um 30° um z gedreht: N = (M⁻¹)ᵀ hält die Normalen senkrecht zur gestreckten Oberfläche.
preset-high-shininess-caption = Glanzexponent s = 1024: Das Glanzlicht (ĥ·n̂)^s schrumpft zu einem kleinen hellen Punkt.
preset-ambient-only-caption = Nur I_a = g_a + Σ l_a·m_a: Ohne diffusen und spekularen Anteil ist die Kugel eine flache Scheibe in einer einzigen Farbe.
preset-mirrored-caption = Skalierung x = −1 spiegelt den Buchstaben F: Er liest sich rückwärts. det M < 0, und N behält dieses Vorzeichen, also stimmt die Beleuchtung weiterhin (die dem Licht zugewandten Flächen oben rechts sind beleuchtet); der Spiegel kehrt den Umlaufsinn der Dreiecke um, sodass die Vorderseiten die im Uhrzeigersinn sind.
preset-flattened-caption = Skalierung z = 0 drückt die Kugel zu einer Scheibe platt: M hat keine Inverse, doch N (die Kofaktor-Form) gibt der Scheibe trotzdem ihre eine Normale, hier beleuchtet von einem Punktlicht darüber.
preset-per-vertex-caption = Dieselbe Kugel mit 24 Segmenten, pro Fragment (links) und pro Vertex nach Gouraud (rechts) schattiert: Rechts wird die Gleichung nur an den Vertices ausgewertet und die Farben werden interpoliert, also nimmt das Glanzlicht die Form der Dreiecke an.
preset-two-lights-caption = Zwei Punktlichter auf einem Torus, warm von links und kalt von rechts: Jedes steuert seinen eigenen diffusen und spekularen Anteil bei.
preset-diffuse-only-caption = Nur I_d = Σ max(l̂·n̂, 0)·l_d·m_d: der diffuse Anteil allein, am hellsten, wo die Oberfläche dem Licht zugewandt ist, und schwarz, wo sie sich abwendet.
preset-specular-only-caption = Nur I_s = Σ [l̂·n̂ > 0]·max(ĥ·n̂, 0)^s·l_s·m_s: das Glanzlicht allein, dort, wo der Halbvektor ĥ mit der Normale übereinstimmt.
preset-phong-specular-caption = Blinns (ĥ·n̂)^s (links) neben dem Phong-Modell (rechts), max(r̂·v̂, 0)^s mit r̂ als Spiegelung von l̂: Beim selben s ist Phongs Glanzlicht kleiner.
preset-normals-are-directions-caption = Eine Normale ist eine Richtung, kein Punkt: Mit M transformiert (orange) neigen sich die Normalen mit der Streckung; mit N = (M⁻¹)ᵀ transformiert (cyan) bleiben sie senkrecht zur Oberfläche.
preset-translation-only-caption = Eine Verschiebung wirkt nicht auf Normalen: Die Modelltransformation bewegt die Kugel hier nur, also ist sie selbst mit dem naiven M beleuchtet (die Normalen mit M transformiert) richtig beleuchtet. { -preset-one-toggle }
preset-rotation-only-caption = Eine Drehung dreht die Normalen mit der Oberfläche: Für eine Drehung R gilt (R⁻¹)ᵀ = R, also ist der mit dem naiven M beleuchtete Torus richtig beleuchtet. { -preset-one-toggle }
preset-uniform-scale-caption = Eine gleichmäßige Skalierung (0,6) ändert nur die Länge von M·n, die normalize() entfernt: Die kleine, mit dem naiven M beleuchtete Kugel ist richtig beleuchtet. { -preset-one-toggle }
preset-naive-normals-caption = Zweimal dieselbe gestreckte Kugel: Links werden ihre Normalen mit N = (M⁻¹)ᵀ transformiert, rechts mit dem naiven M, das sie zur Streckung hin kippt, also landen Schattierung und Glanzlicht an den falschen Stellen.
preset-normal-error-caption = Der Winkel zwischen M·n und dem richtigen N·n bei der Skalierung (1,5; 0,6; 1): keiner, wo die Oberfläche einer Achse der Skalierung zugewandt ist, der größte dazwischen.
preset-object-space-normals-caption = Im Objektraum belassene Normalen (rechts) neben N (links): Während sich der Torus dreht, hält N das Glanzlicht zum Licht hin, untransformierte Normalen dagegen ignorieren jede Drehung, also behält rechts jeder Punkt seine Helligkeit, und die Schattierung dreht sich mit dem Torus, als wäre sie aufgemalt.
preset-rotate-scale-rotate-caption = M = R1·S·R2 an einem Würfel: um 40° um z gedreht, mit (1; 0,45; 0,7) skaliert, dann erneut gedreht. Das Matrizen-Panel zerlegt M und zeigt N = R1·S⁻¹·R2, dieselben Drehungen mit invertierter Skalierung.
preset-tangent-argument-caption = Warum N funktioniert: Eine Normale n steht senkrecht auf jeder Tangente t (nᵀt = 0). M bringt die Tangenten auf die gestreckte Oberfläche (M·t); N·n bleibt senkrecht zu ihnen, denn (N·n)ᵀ(M·t) = nᵀ·NᵀM·t = nᵀt = 0, wenn NᵀM = I, N = (M⁻¹)ᵀ. M·n kippt von der eigentlichen Senkrechten ⊥ der Oberfläche weg. Klick oder nimm die Pfeiltasten, um den Punkt zu verschieben; der Pixel-Inspektor zeigt die Zahlen.
preset-derivation-stages-caption = M = R1·S·R2 Faktor für Faktor („Weiter“ fügt einen hinzu), wie das Matrizen-Panel es zeigt: S streckt den Würfel, und S⁻¹ in N = R1·S⁻¹·R2 hält seine Normalen senkrecht zu den gestreckten Flächen.
preset-eye-coordinates-caption = Die Beleuchtung wird in Augkoordinaten berechnet: Die Kamera ist um 50° gekreist, das Licht bleibt in der Welt, wo es ist (die gestrichelten Achsen X, Y, Z gehören zur Welt, die durchgezogenen x, y, z zum Torus), und p_eye, n̂, l̂ und v̂ im Pixel-Inspektor sind Vektoren im Augraum (die Augachsen unten links).
preset-matrix-stack-caption = Eine Basis und ein Arm, mit push und pop platziert: Die Skalierung der Basis bleibt innerhalb ihres push/pop-Paars, und der Arm erbt nur die Drehung und das Gelenk. Die Stack-Liste zeigt jede Operation mit ihrem MV.

# Der Knopf unter einer Bildunterschrift, der die Ansicht des Normalenfehlers zeigt, und seine Beschriftung danach
preset-show-error = Normalenfehler zeigen
preset-show-lit = Beleuchtetes Bild zeigen
