## The pixel inspector (src/ui/inspector.js) and presentation mode's equation at the inspected pixel
## (src/ui/pixel-equation.js). Numbers arrive formatted; math symbols (n̂, l̂, M·n, N·n…) stay as they are.

inspector-hint = Click a pixel of the picture (or focus it and use the arrow keys) to see the equation there.
inspector-equation-hint = Click a pixel of the picture to see the equation there, with its numbers.
# The pixel, named at the start of a sentence. $x, $y: its column and row; $side: left, right (the split
# view's half it is in) or none; $half: that half's label, e.g. "N = (M⁻¹)ᵀ"
inspector-pixel = { $side ->
        [left] Pixel ({ $x }, { $y }), left half ({ $half })
        [right] Pixel ({ $x }, { $y }), right half ({ $half })
       *[none] Pixel ({ $x }, { $y })
    }
# $pixel: inspector-pixel; $name: the object's name, e.g. "sphere"
inspector-pixel-object = { $pixel }, { $name }
# $pixel: inspector-pixel; $gpu: the colour the GPU wrote, in 8 bits, e.g. (12, 14, 20)
inspector-background = { $pixel }: the background. The GPU wrote { $gpu }.
# $pixel: inspector-pixel-object; $gpu, $reference: 8-bit colours, e.g. (158, 122, 102); $agreement: inspector-agreement
inspector-colour = { $pixel }: the GPU wrote { $gpu }; the float64 reference gives { $reference } { $agreement }.
# $within: yes if the two colours differ by at most one level of 255 in each channel, else no
inspector-agreement = { $within ->
        [yes] (within 1 level)
       *[no] (off by more than 1 level)
    }
# The normal-error view. $pixel: inspector-pixel-object; $angle: degrees, e.g. 12.5
inspector-error-angle = { $pixel }: the angle between M·n and N·n is { $angle }°.
inspector-normal-used = normal used (not normalized)
inspector-normal-correct = correct N·n
inspector-angle-between = angle between them
inspector-total = I = clamp(the terms on)
# $matrix: correct (lit with N), naive (with M) or object (untransformed)
inspector-normals-by = { $matrix ->
        [naive] (normals by M)
        [object] (normals by nothing)
       *[correct] (normals by N)
    }
# The first column's head in the tables of each light
inspector-light = light
inspector-lights-vectors =
    .aria-label = each light's vectors and factors
inspector-lights-terms =
    .aria-label = each light's terms
inspector-diffuse = diffuse
inspector-specular = specular
# $reference: the reference's colour, interpolated from the vertices; $equation: the colour the equation gives at this pixel (8 bits)
inspector-per-vertex = Per-vertex shading: the GPU interpolated the colour from the vertices, { $reference } by the reference; the equation at this pixel itself gives { $equation }.
inspector-arrows = Arrows on the picture:
# The result in one sentence, for screen readers. $pixel: inspector-pixel-object; $color: I as three numbers
# "r · g · b"; $ambient, $diffuse, $specular: each term (one number, or three in brackets);
# $ambientOn, $diffuseOn, $specularOn: on or off (the term switched off); $dots: inspector-summary-dot, one per light
inspector-summary = { $pixel }: I = { $color }; ambient { $ambient }{ $ambientOn ->
        [off] {" "}(off)
       *[on] {""}
    }, diffuse { $diffuse }{ $diffuseOn ->
        [off] {" "}(off)
       *[on] {""}
    }, specular { $specular }{ $specularOn ->
        [off] {" "}(off)
       *[on] {""}
    }; { $dots }.
# $dot: l̂·n̂ at the pixel (negative: the light is behind the surface)
inspector-summary-dot = l̂·n̂ = { $dot }
# $light: the light's number (1, 2, …); $dot: its l̂·n̂ at the pixel
inspector-summary-dot-light = light { $light }: l̂·n̂ = { $dot }

# The tangent argument (why N = (M⁻¹)ᵀ): the table's row heads, then its notes
inspector-tangent-caption = Why N: the tangent argument at this point
inspector-tangent-n = n (object space, unit)
inspector-tangent-t = t₁, t₂ (tangents: nᵀt = 0)
inspector-tangent-mt = M·t₁, M·t₂ (the surface's tangents)
inspector-tangent-mn = M·n (naive)
inspector-tangent-perpendicular = ⊥: (M·t₁)×(M·t₂) normalized, on N·n's side
inspector-tangent-parallel = none: M·t₁ and M·t₂ are parallel here
inspector-tangent-angle-surface = angle between M·n and the surface
inspector-tangent-angle-naive = angle between M·n and ⊥
inspector-tangent-angle-correct = angle between N·n and ⊥
# An angle the argument cannot measure at this point
inspector-angle-undefined = undefined here
# $correct, $naive: the two products with their numbers, "(N·n)ᵀ(M·t₁) = … = 0" and "(M·n)ᵀ(M·t₁) = … = 0.31";
# $leans: yes if M·n leans off the perpendicular here, else no
inspector-tangent-proof = { $correct }, while { $naive }: { $leans ->
        [yes] MᵀM is not a multiple of I when the scale is not uniform, so M·n leans toward t₁.
       *[no] here M·n is a normal too, since MᵀM·n lies along n (a uniform scale, or n along an axis of the scale).
    }
# $det: det M
inspector-kind-mirrored = det M = { $det } < 0: M mirrors. (M·t₁)×(M·t₂) then points into the surface, so the page's N = sign(det M)·cof M turns it back out; N is still a positive multiple of (M⁻¹)ᵀ, and the argument holds as it is.
inspector-kind-singular = det M = { $det }: M flattens the object, and M⁻¹ does not exist. The cofactor form still gives a perpendicular: cof(M)ᵀ·M = det M·I, so (cof M·n)ᵀ(M·t) = det M·nᵀt = 0 for every t. N·n is the flat side's normal (zero where n lies in the flattened direction).
inspector-kind-degenerate = M squashes the object to a line or a point: there is no surface and no tangent plane, and the page uses the identity as N.
inspector-kind-orientation = det M = { $det } > 0: M keeps orientation; the page's N is (M⁻¹)ᵀ times a positive factor k.
# Presentation mode's head line. $pixel: inspector-pixel-object; $angle: e.g. 12.50° or inspector-angle-undefined
inspector-tangent-head = { $pixel }: M·n is { $angle } off ⊥.

# Presentation mode's equation at the pixel. $dot: l̂·n̂ there
inspector-equation-behind = 0 (l̂·n̂ = { $dot } ≤ 0: the light is behind the surface)
# $gpu, $reference: 8-bit colours; $shading: vertex (per-vertex shading) or fragment
inspector-equation-gpu = The GPU wrote { $gpu }; the float64 reference gives { $reference }{ $shading ->
        [vertex] {" "}(per vertex: both interpolated from the vertices' colours).
       *[fragment] .
    }

# The plot of the specular factor beside the tables (src/ui/specular-plot.js). $a, $b: the two unit
# vectors (ĥ and n̂, or r̂ and v̂); $s: the shininess exponent; $light: the light's number; $dot: $a·$b
inspector-plot-label = max({ $a }·{ $b }, 0)^s against the angle between { $a } and { $b }, for s = { $s }
inspector-plot-point = light { $light }: { $a }·{ $b } = { $dot }, θ = { $angle }°
inspector-plot-axis = angle between { $a } and { $b }; curve ({ $a }·{ $b })^s, s = { $s }
