## Der Pixel-Inspektor (src/ui/inspector.js) und im Präsentationsmodus die Gleichung am untersuchten Pixel
## (src/ui/pixel-equation.js). Zahlen kommen fertig formatiert; mathematische Symbole bleiben, wie sie sind.

inspector-hint = Klicke auf ein Pixel des Bildes (oder fokussiere das Bild und verwende die Pfeiltasten), um dort die Gleichung zu sehen.
inspector-equation-hint = Klicke auf ein Pixel des Bildes, um dort die Gleichung mit ihren Zahlen zu sehen.
inspector-pixel = { $side ->
        [left] Pixel ({ $x }, { $y }), linke Hälfte ({ $half })
        [right] Pixel ({ $x }, { $y }), rechte Hälfte ({ $half })
       *[none] Pixel ({ $x }, { $y })
    }
inspector-pixel-object = { $pixel }, { $name }
inspector-background = { $pixel }: der Hintergrund. Die GPU hat { $gpu } geschrieben.
inspector-colour = { $pixel }: Die GPU hat { $gpu } geschrieben; die float64-Referenz ergibt { $reference } { $agreement }.
inspector-agreement = { $within ->
        [yes] (höchstens 1 Stufe Abweichung)
       *[no] (mehr als 1 Stufe Abweichung)
    }
inspector-error-angle = { $pixel }: Der Winkel zwischen M·n und N·n beträgt { $angle }°.
inspector-normal-used = verwendete Normale (nicht normalisiert)
inspector-normal-correct = korrekte Normale N·n
inspector-angle-between = Winkel dazwischen
inspector-total = I = clamp(die eingeschalteten Anteile)
inspector-normals-by = { $matrix ->
        [naive] (Normalen mit M)
        [object] (Normalen untransformiert)
       *[correct] (Normalen mit N)
    }
inspector-light = Licht
inspector-lights-vectors =
    .aria-label = Vektoren und Faktoren jedes Lichts
inspector-lights-terms =
    .aria-label = Anteile jedes Lichts
inspector-diffuse = diffus
inspector-specular = spekular
inspector-per-vertex = Shading pro Vertex: Die GPU hat die Farbe aus den Vertices interpoliert, laut Referenz { $reference }; die Gleichung an diesem Pixel selbst ergibt { $equation }.
inspector-arrows = Pfeile im Bild:
inspector-summary = { $pixel }: I = { $color }; ambient { $ambient }{ $ambientOn ->
        [off] {" "}(aus)
       *[on] {""}
    }, diffus { $diffuse }{ $diffuseOn ->
        [off] {" "}(aus)
       *[on] {""}
    }, spekular { $specular }{ $specularOn ->
        [off] {" "}(aus)
       *[on] {""}
    }; { $dots }.
inspector-summary-dot = l̂·n̂ = { $dot }
inspector-summary-dot-light = Licht { $light }: l̂·n̂ = { $dot }

inspector-tangent-caption = Warum N: das Tangentenargument an diesem Punkt
inspector-tangent-n = n (Objektraum, Einheitsvektor)
inspector-tangent-t = t₁, t₂ (Tangenten: nᵀt = 0)
inspector-tangent-mt = M·t₁, M·t₂ (die Tangenten der Fläche)
inspector-tangent-mn = M·n (naiv)
inspector-tangent-perpendicular = ⊥: (M·t₁)×(M·t₂) normalisiert, auf der Seite von N·n
inspector-tangent-parallel = keine: M·t₁ und M·t₂ sind hier parallel
inspector-tangent-angle-surface = Winkel zwischen M·n und der Fläche
inspector-tangent-angle-naive = Winkel zwischen M·n und ⊥
inspector-tangent-angle-correct = Winkel zwischen N·n und ⊥
inspector-angle-undefined = hier nicht definiert
inspector-tangent-proof = { $correct }, während { $naive }: { $leans ->
        [yes] MᵀM ist bei ungleichmäßiger Skalierung kein Vielfaches von I, also kippt M·n in Richtung t₁.
       *[no] Hier ist auch M·n eine Normale, da MᵀM·n entlang n liegt (eine gleichmäßige Skalierung, oder n liegt auf einer Achse der Skalierung).
    }
inspector-kind-mirrored = det M = { $det } < 0: M spiegelt. (M·t₁)×(M·t₂) zeigt dann in die Fläche hinein, also dreht das N = sign(det M)·cof M der Seite es wieder nach außen; N ist weiterhin ein positives Vielfaches von (M⁻¹)ᵀ, und das Argument gilt unverändert.
inspector-kind-singular = det M = { $det }: M drückt das Objekt flach, und M⁻¹ existiert nicht. Die Kofaktorform liefert trotzdem eine Senkrechte: cof(M)ᵀ·M = det M·I, also (cof M·n)ᵀ(M·t) = det M·nᵀt = 0 für jedes t. N·n ist die Normale der flachen Seite (null, wo n in der plattgedrückten Richtung liegt).
inspector-kind-degenerate = M drückt das Objekt zu einer Linie oder einem Punkt zusammen: Es gibt keine Fläche und keine Tangentialebene, und die Seite nimmt die Einheitsmatrix als N.
inspector-kind-orientation = det M = { $det } > 0: M erhält die Orientierung; das N der Seite ist (M⁻¹)ᵀ mal einen positiven Faktor k.
inspector-tangent-head = { $pixel }: M·n weicht um { $angle } von ⊥ ab.

inspector-equation-behind = 0 (l̂·n̂ = { $dot } ≤ 0: Das Licht liegt hinter der Fläche)
inspector-equation-gpu = Die GPU hat { $gpu } geschrieben; die float64-Referenz ergibt { $reference }{ $shading ->
        [vertex] {" "}(pro Vertex: beide aus den Farben der Vertices interpoliert).
       *[fragment] .
    }

inspector-plot-label = max({ $a }·{ $b }, 0)^s über dem Winkel zwischen { $a } und { $b }, für s = { $s }
inspector-plot-point = Licht { $light }: { $a }·{ $b } = { $dot }, θ = { $angle }°
inspector-plot-axis = Winkel zwischen { $a } und { $b }; Kurve ({ $a }·{ $b })^s, s = { $s }
