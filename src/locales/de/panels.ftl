## Die Felder neben dem Bild (src/ui/panels.js): die Matrizen, die Operationen des Matrix-Stacks und die
## Legende der Normalenfehler-Ansicht; dazu die verborgenen Kopfzellen jeder Matrixtabelle (src/ui/dom.js).

panels-matrix-row = Zeile { $row }
panels-matrix-column = Spalte { $column }
panels-object = Objekt
    .aria-label = Objekt, dessen Matrizen gezeigt werden
panels-not-finite = MV ist nicht endlich: Es gibt nichts zu zerlegen.
panels-label-model-view = Modelview-Matrix
panels-label-inverse = Inverse von M
panels-label-normal-matrix = Normalenmatrix
panels-label-factors = R1 mal Inverse von S mal R2
panels-upper-left = { $M } = obere linke 3×3-Teilmatrix
panels-det-condition = det M = { $det }, Konditionszahl κ = σ_max/σ_min = { $condition }
panels-factors-sliders = M = R1 · S · R2, wie die Seite sie aus den Schiebereglern gebaut hat: R1 = V·R, die Drehung V der Kamera mal die Drehregler R = Rx·Ry·Rz; S = { $S }, die Skalierungsregler (Vorzeichen wie eingestellt); R2 = R₂, die preRotate-Regler (Rx·Ry·Rz). Die Verschiebung T geht nicht in M ein.
panels-factors-svd = M = R1 · S · R2 aus der Singulärwertzerlegung: Hier ist M ein längeres Produkt (die eigenen Skalierungen und Drehungen des Stacks), nicht ein einzelnes R·S·R₂ der Schieberegler.
panels-factors-svd-order = Die Faktoren sind so geordnet und mit Vorzeichen versehen, dass sie den eigenen Achsen des Objekts folgen (R2 so nah an der Einheitsmatrix, wie die Zerlegung es zulässt): S = { $S }.
panels-derivation-head = N aus den Faktoren, mit der Inversen in der richtigen Reihenfolge:
panels-derivation-inverse = M⁻¹ = R2⁻¹ · S⁻¹ · R1⁻¹ = R2ᵀ · S⁻¹ · R1ᵀ (die Inverse eines Produkts nimmt die Faktoren in umgekehrter Reihenfolge; die Inverse einer Drehung ist ihre Transponierte)
panels-derivation-transpose = N = (M⁻¹)ᵀ = (R1ᵀ)ᵀ · (S⁻¹)ᵀ · (R2ᵀ)ᵀ = R1 · S⁻¹ · R2 (die Transponierte kehrt die Reihenfolge wieder um; S⁻¹ ist diagonal und damit ihre eigene Transponierte)
panels-derivation-slide = Die Folie der Vorlesung schreibt M⁻¹ = R1⁻¹S⁻¹R2⁻¹: Die Reihenfolge ist R2⁻¹S⁻¹R1⁻¹. Ihr Endergebnis N = R1S⁻¹R2 stimmt.
panels-derivation-factors = N = R1 · S⁻¹ · R2 mit S⁻¹ = { $inverse }: dieselben Drehungen, die Skalierung invertiert, und dasselbe N wie (M⁻¹)ᵀ oben:
panels-singular = M ist singulär (det M = 0): M⁻¹ und S⁻¹ existieren nicht, also lässt sich N = (M⁻¹)ᵀ nicht bilden.
panels-singular-cofactor = Die Seite verwendet N = sign(det M)·cof(M), die Kofaktormatrix (Spalten b×c, c×a, a×b von M = [a b c]): Wo M invertierbar ist, ist sie (M⁻¹)ᵀ·det M, ein Vielfaches, das normalize() entfernt. Hier ist cof(M) = R1·cof(S)·R2 mit cof(S) = diag(s_y·s_z, s_z·s_x, s_x·s_y) = { $cofactor }: Sie schickt jede Normale der Fläche auf { $column ->
        [1] ein Vielfaches der ersten Spalte von R1
        [2] ein Vielfaches der zweiten Spalte von R1
        [3] ein Vielfaches der dritten Spalte von R1
       *[other] beinahe eine einzige Richtung
    }, die eine Normale der plattgedrückten Fläche, die sie beleuchtet.
panels-singular-degenerate = M drückt das Objekt zu einer Linie oder einem Punkt zusammen, der keine Pixel bedeckt: Auch cof(M) ist null, also lädt die Seite die Einheitsmatrix als N hoch.
panels-singular-uploaded = N = sign(det M)·cof(M), wie hochgeladen (größter Eintrag 1)
panels-singular-identity = N, wie hochgeladen (die Einheitsmatrix)
panels-note-similarity = Eine Ähnlichkeitsabbildung (Drehung, Verschiebung, gleichmäßige Skalierung): N ist bis auf einen Faktor gleich M, also liefert nach dem Normalisieren auch das naive M dieselben Normalen. Die Seite nimmt diesen schnellen Weg.
panels-note-mirrored = M spiegelt den Raum (det M < 0): Die Seite behält das Vorzeichen von det M in N, damit die Normalen nach außen zeigen, und vertauscht den Umlaufsinn der Vorderseiten.
panels-note-naive = Die Beleuchtung verwendet jetzt M statt N: falsch überall, wo die Skalierung nicht gleichmäßig ist.
panels-note-object = Die Beleuchtung verwendet jetzt die Normalen im Objektraum, untransformiert: Sie ignorieren jede Drehung und Skalierung.

panels-stack-hint = Jede Operation, eingerückt nach der Tiefe im Stack, mit der Matrix, die sie oben auf dem Stack hinterlässt (das MV, das ein Zeichenaufruf verwendet):
panels-stack-depth = Tiefe { $depth }
panels-stack-matrix = Matrix nach { $operation }

panels-legend = Jedes Pixel zeigt den Winkel zwischen der Normale, die die Beleuchtung verwendet hat, und der korrekten, N·n:
panels-legend-ramp = Farbskala von 0° bis { $max }°
panels-degrees = { $degrees }°

# An object of the scene: $name is object, or base and arm in the arm scene
panels-object-name = { $name ->
    [base] Sockel
    [arm] Arm
   *[object] Objekt
}
