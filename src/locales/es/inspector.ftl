## El inspector de píxeles (src/ui/inspector.js) y, en el modo presentación, la ecuación en el píxel
## inspeccionado (src/ui/pixel-equation.js). Los números llegan ya formateados; los símbolos matemáticos no cambian.

inspector-hint = Haz clic en un píxel de la imagen (o enfócala y usa las flechas) para ver la ecuación en ese punto.
inspector-equation-hint = Haz clic en un píxel de la imagen para ver la ecuación en ese punto, con sus números.
inspector-pixel = { $side ->
        [left] Píxel ({ $x }, { $y }), mitad izquierda ({ $half })
        [right] Píxel ({ $x }, { $y }), mitad derecha ({ $half })
       *[none] Píxel ({ $x }, { $y })
    }
inspector-pixel-object = { $pixel }, { $name }
inspector-background = { $pixel }: el fondo. La GPU escribió { $gpu }.
inspector-colour = { $pixel }: la GPU escribió { $gpu }; la referencia en float64 da { $reference } { $agreement }.
inspector-agreement = { $within ->
        [yes] (diferencia de 1 nivel como máximo)
       *[no] (diferencia de más de 1 nivel)
    }
inspector-error-angle = { $pixel }: el ángulo entre M·n y N·n es de { $angle }°.
inspector-normal-used = normal usada (sin normalizar)
inspector-normal-correct = N·n correcta
inspector-angle-between = ángulo entre ambas
inspector-total = I = clamp(los términos activos)
inspector-normals-by = { $matrix ->
        [naive] (normales con M)
        [object] (normales sin transformar)
       *[correct] (normales con N)
    }
inspector-light = luz
inspector-lights-vectors =
    .aria-label = vectores y factores de cada luz
inspector-lights-terms =
    .aria-label = términos de cada luz
inspector-diffuse = difuso
inspector-specular = especular
inspector-per-vertex = Sombreado por vértice: la GPU interpoló el color a partir de los vértices, { $reference } según la referencia; la ecuación en este mismo píxel da { $equation }.
inspector-arrows = Flechas en la imagen:
inspector-summary = { $pixel }: I = { $color }; ambiental { $ambient }{ $ambientOn ->
        [off] {" "}(apagado)
       *[on] {""}
    }, difuso { $diffuse }{ $diffuseOn ->
        [off] {" "}(apagado)
       *[on] {""}
    }, especular { $specular }{ $specularOn ->
        [off] {" "}(apagado)
       *[on] {""}
    }; { $dots }.
inspector-summary-dot = l̂·n̂ = { $dot }
inspector-summary-dot-light = luz { $light }: l̂·n̂ = { $dot }

inspector-tangent-caption = Por qué N: el argumento de las tangentes en este punto
inspector-tangent-n = n (espacio del objeto, unitaria)
inspector-tangent-t = t₁, t₂ (tangentes: nᵀt = 0)
inspector-tangent-mt = M·t₁, M·t₂ (las tangentes de la superficie)
inspector-tangent-mn = M·n (ingenua)
inspector-tangent-perpendicular = ⊥: (M·t₁)×(M·t₂) normalizado, del lado de N·n
inspector-tangent-parallel = ninguna: M·t₁ y M·t₂ son paralelas aquí
inspector-tangent-angle-surface = ángulo entre M·n y la superficie
inspector-tangent-angle-naive = ángulo entre M·n y ⊥
inspector-tangent-angle-correct = ángulo entre N·n y ⊥
inspector-angle-undefined = no definido aquí
inspector-tangent-proof = { $correct }, mientras que { $naive }: { $leans ->
        [yes] MᵀM no es un múltiplo de I cuando la escala no es uniforme, así que M·n se inclina hacia t₁.
       *[no] aquí M·n también es una normal, ya que MᵀM·n está en la dirección de n (una escala uniforme, o n a lo largo de un eje de la escala).
    }
inspector-kind-mirrored = det M = { $det } < 0: M refleja. (M·t₁)×(M·t₂) apunta entonces hacia dentro de la superficie, así que la N = sign(det M)·cof M de la página la vuelve hacia fuera; N sigue siendo un múltiplo positivo de (M⁻¹)ᵀ y el argumento se mantiene tal cual.
inspector-kind-singular = det M = { $det }: M aplana el objeto y M⁻¹ no existe. La forma de cofactores sigue dando una perpendicular: cof(M)ᵀ·M = det M·I, así que (cof M·n)ᵀ(M·t) = det M·nᵀt = 0 para todo t. N·n es la normal del lado plano (cero donde n está en la dirección aplanada).
inspector-kind-degenerate = M aplasta el objeto en una línea o un punto: no hay superficie ni plano tangente, y la página usa la identidad como N.
inspector-kind-orientation = det M = { $det } > 0: M conserva la orientación; la N de la página es (M⁻¹)ᵀ por un factor positivo k.
inspector-tangent-head = { $pixel }: M·n se desvía { $angle } de ⊥.

inspector-equation-behind = 0 (l̂·n̂ = { $dot } ≤ 0: la luz está detrás de la superficie)
inspector-equation-gpu = La GPU escribió { $gpu }; la referencia en float64 da { $reference }{ $shading ->
        [vertex] {" "}(por vértice: ambos interpolados a partir de los colores de los vértices).
       *[fragment] .
    }

inspector-plot-label = max({ $a }·{ $b }, 0)^s frente al ángulo entre { $a } y { $b }, con s = { $s }
inspector-plot-point = luz { $light }: { $a }·{ $b } = { $dot }, θ = { $angle }°
inspector-plot-axis = ángulo entre { $a } y { $b }; curva ({ $a }·{ $b })^s, s = { $s }
