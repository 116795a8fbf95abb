## Practice: the view, its answer forms, typed numbers, the score and the exercise's link.

practice-heading = Practice
practice-intro = Exercises drawn from the lecture and checked by this page. Each has a link of its own: copy it to hand the same exercise to someone else. Your score stays in this browser.
practice-kinds = Kinds of exercise
practice-hints-none = No more hints
# $count: the hints not yet shown
practice-hint-button = Hint ({ $count } left)
practice-show = Show the answer
practice-hints = Hints
practice-solution = The answer, step by step
# $practises: the lecture's slides the exercise comes from
practice-practises = Practises: { $practises }.
# $seed: the number that draws the exercise (also in its link)
practice-seed = Exercise { $seed }.
practice-new = New exercise
practice-copy-link = Copy link
practice-check-failed = The page could not check this answer.
# $step: the tour step's title
practice-back = Back to the step: { $step }
practice-again = Try again, ask for a hint, or show the answer.
practice-unread = Could not read the answer.
practice-right = ✓ Right.
practice-wrong = ✗ Not right.

practice-check = Check
# $name: the matrix's symbol (N, M⁻¹)
practice-cell-label = { $name } row { $row }, column { $column }
# $forms: practice-number-forms; $count: the matrix's entries
practice-cells-hint = Each cell: { $forms }. Pasting { $count } numbers into the first cell fills the grid.
practice-shortcuts = Or answer with a formula
practice-shortcuts-lead = Or answer with:
practice-scale-1 = 0 to 1
practice-scale-255 = 0 to 255
practice-rgb-red = I red
practice-rgb-green = I green
practice-rgb-blue = I blue
practice-scale = on a scale of
practice-channels-hint = Each channel: { $forms }.
# $name: the picture's letter (A, B, C)
practice-picture = Picture { $name }
practice-point-how = Click the picture where you expect the highlight, or focus it and use the arrow keys and Enter.
# $label: the form's label
practice-point-picture = { $label }: the picture to click
# $x, $y: the point in pixels from the picture's top left; $size: the picture's width (and height)
practice-point-at = Your point: x { $x }, y { $y } (of { $size } × { $size } pixels, from the top left). Enter or Check to answer.
practice-point-mark = your answer
# $name: the matrix's symbol
practice-matrix-label = { $name }, { $rows } by { $columns }

# $decimal: 0.25 written in the reader's locale
practice-number-forms = a decimal such as { $decimal }, a fraction such as 1/4, or a root such as √2/2
practice-parse-answer = the answer
# $what: which number (practice-cell, a colour channel, practice-parse-answer), capitalized; $forms: practice-number-forms
practice-parse-empty = { $what } is empty: type { $forms }.
# $typed: what the student typed
practice-parse-not-a-number = { $what }: "{ $typed }" is not a number; type { $forms }.
practice-parse-zero = { $what }: "{ $typed }" divides by zero.
practice-parse-too-large = { $what }: "{ $typed }" is too large to be an answer here.
practice-cell = row { $row }, column { $column }
practice-cells-none = No entries were typed: type the { $count } entries, row by row.
# $size: the matrix's rows (and columns)
practice-cells-not-a-row = Row { $row } is not a list of { $size } entries.
practice-cells-long-row = Row { $row } has { $count } entries; the matrix has { $size } columns.
practice-cells-rows = There are { $count } rows; the matrix has { $size }.
# $count: the things that could not be read, listed below the message
practice-unreadable = { $count ->
    [one] One thing could not be read (listed below): fix it; the answer was not checked yet.
   *[other] { $count } things could not be read (listed below): fix them; the answer was not checked yet.
}

practice-score-none = No exercise tried yet in this session.
# $right: exercises answered right; $tried: exercises tried; $firstTry: right on the first try
practice-score = This session: { $right } of { $tried ->
    [one] { $tried } exercise
   *[other] { $tried } exercises
} right, { $firstTry } on the first try.

# $key: a parameter the link has
practice-link-unreadable = practice link: a parameter could not be read; ignored it
practice-link-unknown = practice link: unknown parameter '{ $key }' ignored
practice-link-twice = practice link: '{ $key }' is given twice; used the first
# $kind: what the link asked; $opened: the kind opened instead; $kinds: every kind's id
practice-link-no-kind = practice link: no exercise kind "{ $kind }"; opened '{ $opened }' (kinds: { $kinds })
# $seed: what the link said; $max: the largest seed
practice-link-seed = practice link: seed "{ $seed }" is not a whole number from 1 to { $max }; drew a new exercise

## Shared by the kinds.

practice-damaged = This exercise could not be checked: its data are damaged. Draw a new one.
practice-damaged-error = The exercise's data are damaged.

## Inverses: invert a translation, a scale or a rotation.

practice-inverse-title = Inverses
# The lecture's slides the exercise practises
practice-inverse-practises-translation = Matrix Inverses (a translation's inverse)
practice-inverse-practises-scale = Example: Scale Matrix Inverse
practice-inverse-practises-rotation = Example: Rotation Matrix Inverse
# $offset: the translation, e.g. (2, −3, 1)
practice-inverse-prompt-translation = M is the translation T{ $offset }. Type M⁻¹, the matrix that undoes it: M·M⁻¹ = I.
# $distance: how far M moves along x; $side: left or right
practice-inverse-hint-translation-1 = If you move { $distance } to the { $side ->
    [left] left
   *[right] right
} along x, how do you get back to where you started?
practice-inverse-hint-translation-2 = A translation by (−x, −y, −z) undoes a translation by (x, y, z): only the last column changes.
# $inverse: the inverse translation, e.g. (−2, 3, −1); $column: its numbers, e.g. −2, 3, −1
practice-inverse-hint-translation-3 = M⁻¹ = T{ $inverse }: the identity with { $column } in the last column.
practice-inverse-solution-translation = A translation by (−x, −y, −z) undoes a translation by (x, y, z), so M⁻¹ = T{ $inverse }: negate the last column, keep the rest.
practice-inverse-check = Check: M·M⁻¹ = I, the identity.
# $offset: the translation's numbers, e.g. 2, −3, 1
practice-inverse-solution-translation-transpose = Transpose? Who cares! Mᵀ is not the inverse of a translation: it moves { $offset } into the bottom row, where a point's w would pick them up.
# $factors: the scale, e.g. (2, 1/2, −1)
practice-inverse-prompt-scale = M is the scale S{ $factors }. Type M⁻¹, the matrix that undoes it: M·M⁻¹ = I.
practice-inverse-hint-scale-1 = Which number undoes multiplying by { $factor }? It is the same for each axis of a scale.
practice-inverse-hint-scale-2 = A scale of (1/x, 1/y, 1/z) undoes a scale of (x, y, z); the 1 in the corner stays 1.
# $inverse: the inverse scale, e.g. (1/2, 2, −1); $diagonal: its diagonal, e.g. 1/2, 2, −1, 1
practice-inverse-hint-scale-3 = M⁻¹ = S{ $inverse }: the diagonal { $diagonal }.
practice-inverse-solution-scale = A scale of (1/x, 1/y, 1/z) undoes a scale of (x, y, z): each axis is scaled by x, then by 1/x, and x·(1/x) = 1. So M⁻¹ = S{ $inverse }.
practice-inverse-solution-scale-transpose = Notice that Sᵀ = S: a diagonal matrix is its own transpose, so the transpose is no shortcut here. (The normal matrix uses this fact later.)
# $axis: x, y or z
practice-inverse-prompt-rotation = M is a rotation about the { $axis } axis. Type M⁻¹, the matrix that undoes it: M·M⁻¹ = I.
practice-inverse-hint-rotation-1 = M turns space about the { $axis } axis by some angle θ (read it from the cosines and sines). What undoes a turn?
practice-inverse-hint-rotation-2 = A rotation by −θ undoes a rotation by θ about the same axis: R(θ)⁻¹ = R(−θ). For a rotation that is also its transpose, Rᵀ.
# $angle: M's angle, e.g. 90°; $back: the angle negated; $self: yes at 180° (M is its own inverse)
practice-inverse-hint-rotation-3 = M = R({ $angle }) about { $axis }, so M⁻¹ = R({ $back }) = Mᵀ: M with its rows and columns exchanged{ $self ->
    [yes] {" "}(here that is M itself).
   *[no] .
}
practice-inverse-solution-rotation = M is the rotation by θ = { $angle } about the { $axis } axis. A rotation by −θ about the same axis undoes it: M⁻¹ = R({ $back }).
# $self: yes at 180°
practice-inverse-solution-rotation-transpose = And R⁻¹ = R(−θ) = Rᵀ: cos(−θ) = cos θ and sin(−θ) = −sin θ, so turning back only moves the sines across the diagonal{ $self ->
    [yes] ; at 180° the sines are 0 and R is its own inverse
   *[no] {""}
}. That is why (R⁻¹)ᵀ = R, which the normal matrix uses.
practice-inverse-accuracy = Checked exactly: √3/2, 1/2 and −1 are exact, and a decimal needs 3 places: 0.866 for √3/2 is accepted, 0.87 is not.
# $size: 3 or 4; $count: the entries
practice-inverse-takes = This exercise takes a { $size }×{ $size } matrix: type its { $count } entries, row by row.
practice-inverse-rounding = (And a decimal needs 3 places: 0.866 for √3/2.)
practice-inverse-right-translation = M⁻¹ = T{ $inverse } moves back what M moved, and M·M⁻¹ = I.
practice-inverse-right-scale = M⁻¹ = S{ $inverse } scales each axis back by the reciprocal of M's factor, and M·M⁻¹ = I.
practice-inverse-right-rotation = M⁻¹ = R({ $back }) = Mᵀ turns back what M turned{ $self ->
    [yes] {" "}(at 180° that is M itself)
   *[no] {""}
}, and M·M⁻¹ = I.
practice-inverse-zero = That is the zero matrix: M·0 = 0, never I. The inverse undoes M.
practice-inverse-itself-translation = That is M itself: moving by { $offset } again doubles the move. The inverse moves back: T{ $inverse }.
practice-inverse-itself-scale = That is M itself (and also Mᵀ: Sᵀ = S). It applies the scale { $factors } a second time; the inverse scales back by the reciprocals.
practice-inverse-itself-rotation = That is M itself, the rotation by the same angle { $angle }: it turns further instead of back. The inverse is the rotation by { $back }.
# $cell: practice-cell; $value: the right entry; $typed: what was typed; $reason: one of practice-inverse-reason-*
practice-inverse-sign = A sign error: { $cell } should be { $value }, you typed { $typed }; { $reason }. The rest is right.
practice-inverse-reason-offset = each entry of the last column is the offset negated
practice-inverse-reason-identity = the rest of a translation stays the identity
practice-inverse-reason-corner = the 1 in the corner stays 1
practice-inverse-reason-reciprocal = a scale by x is undone by 1/x, with the same sign
practice-inverse-reason-cosine = cosines and the axis' 1 keep their sign: cos(−θ) = cos θ
practice-inverse-reason-sine = sin(−θ) = −sin θ, so each sine changes sign once and the two stay opposite
practice-inverse-mistake-transpose = That is Mᵀ, the transpose: x, y, z land in the bottom row. Transpose? Who cares! — not for a translation's inverse: negate the last column instead.
practice-inverse-mistake-bottom-row = The right numbers in the wrong place: the translation part goes in the last column, not the bottom row (that is (M⁻¹)ᵀ).
practice-inverse-mistake-reciprocal = That puts 1/x in the last column: reciprocals undo a scale. A translation by x is undone by −x.
practice-inverse-mistake-negated-scale = That is the negated scale, −x instead of 1/x: scaling by −2 flips and stretches, it does not undo a scale by 2. A scale of (1/x, 1/y, 1/z) does.
practice-inverse-mistake-negated-rotation = That is −M, every entry negated: turning back negates only the sines (R(−θ)), not the cosines or the 1.
# $entries: practice-entry-off notes, joined by semicolons
practice-inverse-close = Close, but rounded: { $entries }. Type the roots as roots (√2/2) or to 3 decimals (0.707).
practice-inverse-not = Not M⁻¹: { $entries }.
# $why: close (rounded), negated (−x for 1/x), entry-of-m (M's own entry) or none
practice-entry-off = { $cell } should be { $value }, you typed { $typed }{ $why ->
    [close] {" "}(close, but not to 3 decimals)
    [negated] {" "}(the negated scale: undo x with 1/x)
    [entry-of-m] {" "}(M's entry)
   *[none] {""}
}

## Compute N: the normal matrix of M = R₁·S·R₂.

practice-normal-title = Compute N
# The lecture's slides the exercise practises
practice-normal-practises = Introducing the Normal Matrix, N; Deriving the Normal Matrix
practice-normal-accuracy = Entries are checked to about 2 decimals: 0.33 for 1/3 is accepted.
# A rotation, R₁ or R₂: $angle e.g. 90°, $axis x, y or z
practice-normal-turn = the rotation by { $angle } about { $axis }
practice-normal-no-turn = the identity (no rotation)
# $det: det M; $half: 0.5 in the reader's locale
practice-normal-prompt = M is the upper-left 3×3 of a model-view matrix, built from one or two rotations and a scale. det M = { $det } ≠ 0, so M is invertible and its normal matrix N exists. Type N, nine numbers (1/2, { $half } and −1 are all fine; any positive multiple of N is accepted), or pick the formula N equals.
practice-normal-hint-1 = N = (M⁻¹)ᵀ, the inverse-transpose of M. A rotation comes through it unchanged; a scale comes out inverted. Any positive multiple of N will do: the shader normalizes the normal.
# $r1, $r2: practice-normal-turn or practice-normal-no-turn; $s: S, e.g. diag(2, 1, 1/2); $inverse: S⁻¹
practice-normal-hint-2 = M = R₁·S·R₂ with R₁ = { $r1 }, S = { $s } and R₂ = { $r2 }. So N = R₁·S⁻¹·R₂ with S⁻¹ = { $inverse }.
# $mirror: yes when a factor of S is negative; $length: each column's length
practice-normal-hint-2-uniform = Notice that S is uniform{ $mirror ->
    [yes] {" "}(up to the mirror's sign)
   *[no] {""}
}: every column of M has length { $length }.
# $multiple: N as a multiple of M, e.g. 1/4·M
practice-normal-hint-3-uniform = S is uniform, so M is { $length } times a rotation{ $mirror ->
    [yes] {" "}(with a mirror)
   *[no] {""}
} and N = (M⁻¹)ᵀ = { $multiple }: a positive multiple of M, so N = M is right here.
practice-normal-hint-3 = M has one nonzero entry in each row and each column, and so does N, in the same places: each of N's is the reciprocal of M's (where M has 2, N has 1/2; where M has −1/2, N has −2).
practice-normal-solution-factors = M = R₁·S·R₂: R₁ is { $r1 }, S = { $s }, R₂ is { $r2 }.
practice-normal-solution-order = M⁻¹ = (R₁·S·R₂)⁻¹ = R₂⁻¹·S⁻¹·R₁⁻¹ (the order reverses), and transposing reverses it back: (M⁻¹)ᵀ = (R₁⁻¹)ᵀ·(S⁻¹)ᵀ·(R₂⁻¹)ᵀ. A rotation's inverse is its transpose, so (R⁻¹)ᵀ = R; S is diagonal, so (S⁻¹)ᵀ = S⁻¹, each entry inverted:
practice-normal-solution-n = N = R₁·S⁻¹·R₂: the rotations stay, the scale is undone.
practice-normal-solution-check = It equals (M⁻¹)ᵀ: here is M⁻¹, N with rows and columns exchanged, and M·M⁻¹ = I.
practice-normal-solution-uniform = S is uniform (|a| = |b| = |c| = { $length }), so N = { $multiple }: any positive multiple of M, M itself included, is a right N.
practice-normal-solution-mirror = det M = { $det } < 0: M mirrors space. N keeps the mirror's sign (1/(−x) = −1/x); a negative multiple of N, such as the cofactor matrix det M·N, would turn the normals inward.
# $shortcuts: the formulas to pick, e.g. N = M, N = M⁻¹
practice-normal-takes = This exercise takes a 3×3 matrix: type the nine entries of N, or pick one of { $shortcuts }.
# $choice: what the answer named
practice-normal-no-choice = There is no choice "{ $choice }": type the nine entries of N, or pick one of { $shortcuts }.
practice-normal-shortcut-right = N = (M⁻¹)ᵀ, the inverse-transpose of M, for every invertible M.
practice-normal-shortcut-uniform = Here S is uniform, so M is a number times a rotation{ $mirror ->
    [yes] {" "}and a mirror
   *[no] {""}
}, and N = (M⁻¹)ᵀ = { $multiple }. Any positive multiple works (the shader normalizes). In general N = (M⁻¹)ᵀ.
practice-normal-shortcut-m = N = M only when M scales every direction alike. This M stretches some axes more than others, and its normals must be squashed where the surface is stretched: N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂.
practice-normal-shortcut-inverse = M⁻¹ undoes M, but N is its transpose: N = (M⁻¹)ᵀ. With rotations in M, M⁻¹ turns the wrong way.
practice-normal-shortcut-transpose = Mᵀ is the transpose alone: it turns the rotations back but does not invert the scale. N = (M⁻¹)ᵀ.
practice-normal-not-n = Not N.
practice-normal-zero = That is all zeros: every normal would become the zero vector, which the shader cannot normalize. N = (M⁻¹)ᵀ is invertible, like M.
# $uniform: yes when S is uniform and the answer is also a multiple of M
practice-normal-right = That is N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂{ $uniform ->
    [yes] {" "}(S is uniform, so that is also a multiple of M)
   *[no] {""}
}.
# $multiple: the answer as a multiple of (M⁻¹)ᵀ, e.g. 2·(M⁻¹)ᵀ
practice-normal-right-multiple = Your N is { $multiple }: the shader normalizes, so any positive multiple works{ $uniform ->
    [yes] {" "}(S is uniform, so that is also a multiple of M)
   *[no] {""}
}.
practice-normal-mistake-m = That is M itself, R₁·S·R₂ with S not inverted: a stretched surface needs its normals squashed, so N = R₁·S⁻¹·R₂ = (M⁻¹)ᵀ.
practice-normal-mistake-inverse = That is M⁻¹ — N is its transpose, (M⁻¹)ᵀ. M⁻¹ turns the rotations the wrong way.
practice-normal-mistake-transpose = That is Mᵀ, the transpose alone: it turns the rotations back (Rᵀ = R⁻¹) but leaves the scale uninverted. N = (M⁻¹)ᵀ: invert as well as transpose.
practice-normal-mistake-order = That is R₂·S⁻¹·R₁: the factors in the wrong order. N = R₁·S⁻¹·R₂, in the same order as M = R₁·S·R₂ (inverting reverses the order, transposing reverses it back).
practice-normal-mistake-rotations = That is R₁ᵀ·S⁻¹·R₂ᵀ: the rotations were inverted too. In N they stay as they are, since (R⁻¹)ᵀ = R; only S is inverted.
# $multiple: e.g. −(M⁻¹)ᵀ; $mirror: yes when det M < 0
practice-normal-negative = Your N is { $multiple }, a negative multiple: every normal turned inward, so lit sides go dark. Only positive multiples work{ $mirror ->
    [yes] {" "}(det M < 0 here: the cofactor matrix det M·(M⁻¹)ᵀ has exactly this sign error).
   *[no] .
}
# $multiple: the multiple of N the other entries fit, or none (N itself)
practice-normal-sign = One sign is wrong: { $cell } should be { $value }{ $multiple ->
    [none] {""}
   *[other] {" "}(your other entries are { $multiple })
}, you typed { $typed }. The rest is right.
# $against: the multiple of N most entries fit, or none (N itself); $entries: practice-entry-off notes
practice-normal-off = Not a positive multiple of N = (M⁻¹)ᵀ{ $against ->
    [none] {""}
   *[other] {" "}(against { $against }, the multiple most of your entries fit)
}: { $entries }.
practice-normal-pattern = N has its nonzero entries in the same places as M.

## Predict the highlight: click where (ĥ·n̂)^s peaks on a sphere drawn without its specular term.

practice-highlight-title = Predict the highlight
# The lecture's slides the exercise practises
practice-highlight-practises = Specular Reflections: the shininess exponent and the half-angle vector ĥ
# Where the light is: $vertical above, below or none; $horizontal right, left or none
practice-highlight-where = { $vertical ->
    [above] { $horizontal ->
        [right] above and to the right of
        [left] above and to the left of
       *[none] above
    }
    [below] { $horizontal ->
        [right] below and to the right of
        [left] below and to the left of
       *[none] below
    }
   *[none] { $horizontal ->
        [right] to the right of
        [left] to the left of
       *[none] {""}
    }
} the sphere and in front of it, on the viewer's side
# Which way a point lies from another on the picture: $vertical up, down or none; $horizontal right, left or none
practice-highlight-way = { $vertical ->
    [up] { $horizontal ->
        [right] up and to the right
        [left] up and to the left
       *[none] up
    }
    [down] { $horizontal ->
        [right] down and to the right
        [left] down and to the left
       *[none] down
    }
   *[none] { $horizontal ->
       *[right] to the right
        [left] to the left
        [none] {""}
    }
}
# $where: practice-highlight-where; $light: l̂, e.g. (0.6, 0.48, 0.64); $distance: the camera's; $shininess: s
practice-highlight-prompt = A sphere of radius 1 is lit by one directional light, { $where }: l̂ = { $light } in eye coordinates, the direction toward the light. The viewer is at the camera: in eye coordinates the eye is at the origin looking down −z, and the sphere's centre is at (0, 0, −{ $distance }). The material's shininess is s = { $shininess }.
practice-highlight-prompt-click = The picture shows only I_a + I_d, the ambient and diffuse terms: the specular term is switched off. Click where the highlight I_s = max(ĥ·n̂, 0)^s·l_s·m_s will be brightest.
practice-highlight-form = Click the highlight's brightest point
practice-highlight-hint-1 = The highlight is brightest where ĥ·n̂ is largest, ĥ = normalize(l̂ + v̂): where n̂ points along ĥ. The shininess s only makes the highlight smaller or larger; it does not move it.
practice-highlight-hint-2 = ĥ lies halfway between l̂ (toward the light) and v̂ (toward the eye). The brightest point of this picture is where n̂ = l̂; the centre of the disc is where n̂ points at the eye. The highlight lies between the two — not on the brightest point.
# $half: ĥ without perspective; $way: practice-highlight-way; $share: how far out, e.g. 0.4
practice-highlight-hint-3 = Near the sphere v̂ ≈ (0, 0, 1), so ĥ ≈ normalize(l̂ + (0, 0, 1)) = { $half }: the highlight is where n̂ = ĥ, { $way } of the disc's centre, about { $share } of the way from the centre to the edge.
practice-highlight-solution-picture = The same sphere with the specular term on
practice-highlight-solution-mark = maximum of (ĥ·n̂)^s
# $p, $n, $v, $h: vectors at the maximum; $value: ĥ·n̂ there; $x, $y: its pixel
practice-highlight-solution-maximum = At the maximum, p_eye = { $p }, n̂ = { $n } and v̂ = normalize(−p_eye) = { $v }, so ĥ = normalize(l̂ + v̂) = { $h } and ĥ·n̂ = { $value }: n̂ = ĥ there: the point where the sphere mirrors the light into the eye, and everywhere else ĥ·n̂ < 1. (v̂ = normalize(−p_eye) changes across the sphere, and ĥ with it.) It is at ({ $x }, { $y }) in the picture, pixels from the top left.
# $x, $y: the diffuse maximum's pixel; $distance: from the highlight, in pixels; $centreX, $centreY: the disc's centre
practice-highlight-solution-diffuse = The diffuse term is largest where n̂ = l̂, at ({ $x }, { $y }): { $distance } px from the highlight. The highlight lies between it and the disc's centre ({ $centreX }, { $centreY }), where n̂ faces the eye, because ĥ lies halfway between l̂ and v̂.
practice-highlight-damaged = This click could not be checked.
practice-damaged-open-again = The exercise could not be read: open it again.
practice-highlight-click = Click a point in the picture.
# $coordinate: x or y; $given: what the answer had, or missing
practice-highlight-click-not-a-number = The click's { $coordinate } is not a number of pixels ({ $given ->
    [missing] missing
   *[other] { $given }
}): click a point in the picture.
# $radius: in pixels; $share: practice-highlight-share, or the tour's predict-highlight-share
practice-highlight-within = within { $radius } px, { $share }
practice-highlight-share = 8% of the picture
# $away: the click's distance from the maximum, in pixels
practice-highlight-off-sphere = That click is off the sphere: the highlight is on the sphere's surface, where ĥ·n̂ is largest. Your click is { $away } px from it; click on the sphere.
# $within: practice-highlight-within
practice-highlight-right = Your click is { $away } px from the maximum of (ĥ·n̂)^s at ({ $x }, { $y }) ({ $within }).
practice-highlight-far = Your click is { $away } px from the maximum of (ĥ·n̂)^s (it must be { $within }).
practice-highlight-diffuse = That is the diffuse maximum, where n̂ faces the light and l̂·n̂ is largest: the brightest point of the picture. The highlight is where n̂ faces ĥ = normalize(l̂ + v̂), halfway between the light and the eye: between the brightest point and the centre of the disc.
# $mirror: centre (through the disc's centre), left-right or up-down (swapped)
practice-highlight-mirror = That is the highlight's mirror image ({ $mirror ->
    [centre] mirrored through the disc's centre
    [left-right] left and right swapped
   *[up-down] up and down swapped
}): the highlight is on the side of the sphere toward the light, the same side as the brightest point of the picture.
# $way: practice-highlight-way, from the click to the maximum
practice-highlight-way-off = The maximum is { $way } of your click. ĥ = normalize(l̂ + v̂) lies halfway between the light and the eye, so the highlight is between the brightest point of the picture (n̂ = l̂) and the disc's centre (n̂ toward the eye).

## Which picture is right? The same object lit with N, and with the normals transformed wrongly.

practice-which-title = Which picture is right?
# The lecture's slides the exercise practises
practice-which-practises = Transforming Normals; Introducing the Normal Matrix, N; Why, oh why?
practice-which-form = Which picture is lit correctly?
# Where the light is on the picture: $vertical upper, lower or none; $side left or right
practice-which-light = { $vertical ->
    [upper] upper { $side ->
        [left] left
       *[right] right
    }
    [lower] lower { $side ->
        [left] left
       *[right] right
    }
   *[none] { $side ->
        [left] left
       *[right] right
    }
}
# One turn of the model transform: $angle e.g. 30°; $axis x, y or z
practice-which-turn = { $angle } about { $axis }
# The turns, in the order they act: $count 1 to 3; $first, $second, $third: practice-which-turn
practice-which-turns = { $count ->
    [1] { $first }
    [2] { $first }, then { $second }
   *[other] { $first }, then { $second }, then { $third }
}
# The model transform: $scale the scale, e.g. (1.5, 0.6, 1), or none; $turns practice-which-turns, or none
practice-which-transform = { $scale ->
    [none] turned { $turns }
   *[other] { $turns ->
        [none] scaled by { $scale }
       *[other] scaled by { $scale }, then turned { $turns }
    }
}
# $mesh: sphere, torus, teapot or letter-f; $transform: practice-which-transform; $count: 2 or 3 pictures;
# $light: practice-which-light; $direction: the direction toward the light, e.g. (−2, 1, 2)
practice-which-prompt = The same { $mesh ->
    [sphere] sphere
    [torus] torus
    [teapot] teapot
   *[letter-f] letter F
}, { $transform }, drawn { $count ->
    [2] twice
   *[other] three times
}. One directional light shines on it from the { $light } and in front (the direction toward it is { $direction }); the camera looks at it from the front.
practice-which-prompt-question = Each picture transforms the normals to eye space in its own way, and only one of them with the normal matrix N = (M⁻¹)ᵀ. Which picture is lit correctly?
practice-which-hint-light = Find the light first: it shines from the { $light }, and from in front. On the correct picture the parts of the surface that face the { $light } are the bright ones, and the highlight is on that side.
practice-which-hint-stretch = The object is stretched. Its normals must stay perpendicular to its surface: where the surface is flattened by the scale they turn toward the squashed axis, so the highlight and the edge between light and dark lie where a normal of the stretched shape faces the light — not dragged along the stretch.
practice-which-hint-turn = The object is turned a long way. Its normals must turn with it: the side of the surface that now faces the light is the lit one, whatever side it was before the turn. A picture whose lit patch ignores where the light is has normals that were never turned.
practice-which-hint-mirror = The object is mirrored (a scale of −1): its surface is still lit by the same light, from the same side. A picture whose side toward the light is dark and whose far side is lit has its normals pointing inward.
# $giveaways: practice-which-giveaway-* clauses, one per wrong picture
practice-which-hint-rule-out = Rule the wrong ones out: { $giveaways } the one left is lit with N.
practice-which-giveaway-naive = a picture whose highlight and edge between light and dark are dragged along the stretched axis has its normals transformed by M;
practice-which-giveaway-object = a picture whose bright side does not face the light has its normals left in object space;
practice-which-giveaway-unsigned = a picture whose side toward the light is dark, and whose far side is lit, has its normals turned inward;
# $label: the picture's letter
practice-which-right-is = { $label } is right.
# $inward: yes when a picture has its normals turned inward
practice-which-error-views = The normal-error views below colour each pixel by the angle between the normal the picture used and the correct one, N·n: dark blue is 0° (the correct normal), then purple (about 22°), pink (45°), orange (about 67°) and pale yellow at 90° or more.{ $inward ->
    [yes] {" "}A normal turned inward is 180° off, so it is pale yellow too.
   *[no] {""}
}
practice-which-error-right = { $label }, the normal error: 0° everywhere (N itself)
# $normals: how the picture's normals were transformed: naive, object or unsigned
practice-which-error-wrong = { $label }, the normal error ({ $normals ->
    [naive] normals by M
    [object] normals left in object space
   *[unsigned] N without the sign of det M
})
practice-which-matrices = M is the upper-left 3×3 of the model-view matrix (the camera does not turn here, so it is the model transform's). N = (M⁻¹)ᵀ:
# $scale: the scale; $inverse: its reciprocals
practice-which-point-stretched = M scales by { $scale } and N by the inverse, { $inverse }, along the same turned axes (M = R₁·S·R₂, N = R₁·S⁻¹·R₂): N ≠ M, and M tilts the normals off the surface.
practice-which-point-rotation = Without a non-uniform scale M is a rotation (times a mirror or a uniform scale), and N = (M⁻¹)ᵀ = M: the normals turn exactly as the object does.
practice-which-point-object = The turns are in both M and N: normals left in object space miss them.
practice-which-point-mirror = det M = { $det } < 0: the mirror. N = (M⁻¹)ᵀ keeps that sign; computing N as the cofactor matrix of M without the sign of det M turns every normal inward.
# $label: the picture's name, starting the sentence (A, or predict-half-left-start); $light: practice-which-light
practice-which-explain-correct = { $label } transforms the normals with N = (M⁻¹)ᵀ: they stay perpendicular to the transformed surface, so the side that faces the light (the { $light }) is lit and the highlight sits where the surface faces halfway between the light and the eye.
practice-which-explain-naive = { $label } transforms the normals with M itself: under the non-uniform scale { $scale } M tilts them toward the stretched axis, so they are no longer perpendicular to the surface, and the shading and the highlight slide along the stretch. N = (M⁻¹)ᵀ scales them by the inverse, { $inverse }, which tilts them the other way, back to perpendicular.
practice-which-explain-object = { $label } uses the object's normals as if they were eye-space ones: they are never turned, so the lighting turns with the object — the lit patch stays on the same part of the surface wherever the object is turned, as if the light were fixed to the object, instead of facing the light (the { $light }).
practice-which-explain-unsigned = { $label } uses N without the sign of det M: the mirror makes det M = { $det } < 0, and dropping its sign points the normals inward, so the side that faces the light (the { $light }) is dark and the side away from it is lit.
# The pictures' names for a message: $count of them; $list all but the last, joined by commas; $last the last
practice-which-labels = { $count ->
    [1] { $last }
   *[other] { $list } or { $last }
}
# $labels: practice-which-labels, or none
practice-which-pick = Pick one of the pictures{ $labels ->
    [none] {""}
   *[other] : { $labels }
}.
practice-which-not-a-choice = The answer is not a choice of picture.
# $type: the answer's type (matrix, rgb, point…), or typed
practice-which-not-typed = This exercise is answered by choosing a picture, not by a { $type } answer.
practice-which-none-chosen = No picture was chosen.
# $id: what the answer named
practice-which-no-picture = There is no picture '{ $id }'.
# $why: the picture's explanation (practice-which-explain-*)
practice-which-not = Not { $label }: { $why }

## Light a pixel by hand: the lighting equation at one surface point, channel by channel.

practice-light-title = Light a pixel by hand
# The lecture's slides the exercise practises
practice-light-practises = Phong Lighting Equation; Ambient Reflections, Diffuse Reflections and Specular Reflections
# A colour channel, named in the parser's messages (capitalized there)
practice-light-channel-r = channel R (red)
practice-light-channel-g = channel G (green)
practice-light-channel-b = channel B (blue)
# $count: the lights, 1 or 2
practice-light-prompt = The pixel inspector stopped at one surface point. Everything is in eye coordinates (the eye at the origin, looking down −z); { $count ->
    [one] one directional light shines on the point, and l̂₁ is the unit vector toward it
   *[other] two directional lights shine on the point, and l̂₁, l̂₂ are the unit vectors toward them
}. Compute the colour I the shader writes, channel by channel.
# The given vectors' labels: _a, _d, _s, _eye are written as subscripts, ^s as an exponent
practice-light-label-point = p_eye (the surface point)
practice-light-label-normal = n̂ (the unit normal)
practice-light-label-view = v̂ = normalize(−p_eye) (toward the eye)
# $sub: the light's subscript (₁, ₂); $light: its number
practice-light-label-light = l̂{ $sub } (toward light { $light })
practice-light-label-ambient = l_a,{ $light } (light { $light }'s ambient)
practice-light-label-diffuse = l_d,{ $light } (light { $light }'s diffuse)
practice-light-label-specular = l_s,{ $light } (light { $light }'s specular)
practice-light-label-global-ambient = g_a (global ambient)
practice-light-label-material-ambient = m_a (material ambient)
practice-light-label-material-diffuse = m_d (material diffuse)
practice-light-label-material-specular = m_s (material specular)
practice-light-label-shininess = s (shininess)
practice-light-equation = I = g_a + Σ l_a,i·m_a + Σ max(l̂_i·n̂, 0)·l_d,i·m_d + Σ [l̂_i·n̂ > 0]·max(ĥ_i·n̂, 0)^s·l_s,i·m_s, with ĥ_i = normalize(l̂_i + v̂). Colours multiply channel by channel; [l̂_i·n̂ > 0] is 1 when light i is in front of the surface and 0 when not; I is clamped to [0, 1] in each channel.
# $tolerance: on 0–1; $tolerance255: on 0–255
practice-light-typing = Type I as three numbers on the 0–1 scale (to 2 decimals) or on the 0–255 scale (whole numbers). Each channel is accepted within ±{ $tolerance } (±{ $tolerance255 } on 0–255): rounding, and intermediates rounded by hand.
practice-light-hint-1 = Work light by light: first l̂·n̂ (is the light in front of the surface?), then ĥ = normalize(l̂ + v̂) and ĥ·n̂, then (ĥ·n̂)^s. Only then multiply the colours, channel by channel.
# $length: |l̂₁ + v̂|
practice-light-hint-2 = A light behind the surface (l̂·n̂ ≤ 0) adds its ambient l_a·m_a and nothing else: max(l̂·n̂, 0) = 0 and the gate [l̂·n̂ > 0] = 0. Every light adds l_a·m_a, and g_a is added once. Normalize l̂ + v̂: here |l̂₁ + v̂| = { $length }.
# Light 1's numbers: $ln l̂₁·n̂, $h ĥ₁, $hn ĥ₁·n̂, $s the shininess, $power (ĥ₁·n̂)^s
practice-light-hint-3 = For light 1: l̂₁·n̂ = { $ln }, ĥ₁ = { $h }, ĥ₁·n̂ = { $hn }, (ĥ₁·n̂)^{ $s } = { $power }. Add I_a, I_d and I_s per channel, then clamp each channel to [0, 1].
# A light in front: $ambient, $diffuse, $specular what it adds, per channel
practice-light-solution-front = Light { $light }: l̂{ $sub }·n̂ = { $ln } > 0, so it lights the point. |l̂{ $sub } + v̂| = { $length }, ĥ{ $sub }·n̂ = { $hn }, (ĥ{ $sub }·n̂)^{ $s } = { $power }. It adds l_a,{ $light }·m_a = { $ambient }, { $ln }·l_d,{ $light }·m_d = { $diffuse } and { $power }·l_s,{ $light }·m_s = { $specular }.
practice-light-solution-behind = Light { $light }: l̂{ $sub }·n̂ = { $ln } ≤ 0, the light is behind the surface: max(l̂{ $sub }·n̂, 0) = 0 and the gate [l̂{ $sub }·n̂ > 0] = 0, so it adds no diffuse and no specular term, whatever ĥ{ $sub }·n̂ = { $hn } is. It still adds its ambient l_a,{ $light }·m_a = { $ambient }.
# $over: the channels above 1, e.g. R = 1.0425; $count: how many
practice-light-solution-clamp = The clamp: { $over } { $count ->
    [one] is above 1, so it becomes 1
   *[other] are above 1, so they become 1
}; I = clamp(I_a + I_d + I_s, 0, 1) per channel.
practice-light-solution-no-clamp = The clamp: every channel is already in [0, 1], so clamp(I_a + I_d + I_s, 0, 1) changes nothing.
practice-light-mistake-unnormalized-h = That is the answer with a forgotten normalize: ĥ = l̂ + v̂ left unnormalized. |l̂{ $sub } + v̂| = { $length } here, not 1, so (l̂{ $sub } + v̂)·n̂ = { $unnormalized } is not ĥ·n̂ = { $hn }. ĥ = normalize(l̂ + v̂) = (l̂ + v̂)/|l̂ + v̂|.
practice-light-mistake-no-gate = That counts light { $light }'s highlight, but light { $light } is behind the surface: l̂{ $sub }·n̂ = { $ln } < 0. The gate [l̂·n̂ > 0] drops its specular term even though ĥ{ $sub }·n̂ = { $hn } > 0: a light behind the surface casts no highlight.
practice-light-mistake-pow-before-clamp = That raises ĥ{ $sub }·n̂ = { $hn } to the power s = { $s } before the clamp (and without the gate): ({ $hn })^{ $s } = { $power }. The factor is max(ĥ·n̂, 0)^s, clamped first, so a negative ĥ·n̂ gives 0; and light { $light } is behind the surface (l̂{ $sub }·n̂ = { $ln } < 0), so the gate [l̂·n̂ > 0] drops it anyway.
# $ambient: g_a, e.g. (0.1, 0.1, 0.2)
practice-light-mistake-no-global-ambient = That leaves out the global ambient g_a = { $ambient }: a forgotten ambient term. I_a = g_a + Σ l_a·m_a, and g_a is added once, whatever the lights.
practice-light-mistake-no-light-ambient = That leaves out the lights' ambient colours: a forgotten ambient term. I_a = g_a + Σ l_a·m_a: every light adds l_a·m_a, even one behind the surface.
practice-light-mistake-no-diffuse-max = That takes the diffuse term without its max(·, 0): l̂{ $sub }·n̂ = { $ln } is negative, and a negative diffuse term darkens the point. The diffuse term is max(l̂·n̂, 0)·l_d·m_d: a light behind the surface adds 0, never less.
practice-light-mistake-s-as-factor = That uses s as a factor instead of an exponent: the specular factor is (ĥ·n̂)^s, ĥ·n̂ multiplied by itself s = { $s } times, not s·(ĥ·n̂).
# $channel: R, G or B; $sum: its sum before the clamp
practice-light-sums = { $channel } sums to { $sum }
# $over: practice-light-sums, joined by commas; $count: how many
practice-light-mistake-no-clamp = That is the sum before the final clamp: { $over }. I is clamped to [0, 1] per channel (a pixel cannot be brighter than 1), so { $count ->
    [one] that channel is
   *[other] those channels are
} 1.
# $rv: r̂₁·v̂; $hn: ĥ₁·n̂
practice-light-mistake-phong-r = That uses the reflection vector r̂ = 2(n̂·l̂)n̂ − l̂ and (r̂·v̂)^s, the Phong model (r̂₁·v̂ = { $rv }). This page's equation is Blinn-Phong: the half-angle vector ĥ = normalize(l̂ + v̂) and (ĥ·n̂)^s (ĥ₁·n̂ = { $hn }).
# $one: I on 0–1; $full: I on 0–255
practice-light-shown = I = { $one } on 0–1, { $full } on 0–255.
practice-light-accepted = Each channel is accepted within ±{ $tolerance } of I (±{ $tolerance255 } on 0–255).
practice-light-damaged = This answer could not be checked.
practice-light-three-channels = Type I as three channels, R, G and B.
practice-light-too-many = Type three channels, R, G and B, not { $count }.
practice-light-choose-scale = Choose the scale: 0–1 or 0–255.
# $error: the first thing that could not be read
practice-light-fix-first = Fix the answer first: { $error }
practice-light-meant-255 = Those are the right numbers on the 0–255 scale, but the 0–1 scale is chosen, where no channel is above 1: did you mean 0–255? Choose that scale, or divide by 255.
practice-light-meant-255-wrong = Those are numbers on the 0–255 scale with 0–1 chosen (did you mean 0–255?), and even on 0–255 they are not I.
practice-light-meant-1 = Those are the right numbers on the 0–1 scale, but the 0–255 scale is chosen: did you mean 0–1? Choose that scale, or multiply by 255.
practice-light-not-i = Not I.
# Channels named together: $count 1 to 3; $first, $second, $third: R, G or B
practice-light-channels = { $count ->
    [1] { $first }
    [2] { $first } and { $second }
   *[other] { $first } and { $second } and { $third }
}
# $off: practice-light-channels that are off, $offCount how many; $right: those right, or none; $rightCount
practice-light-off = Not I: { $off } { $offCount ->
    [one] is
   *[other] are
} off{ $right ->
    [none] {""}
   *[other] , { $right } { $rightCount ->
        [one] is
       *[other] are
    } right
}; each channel must be within ±{ $tolerance } of I (±{ $tolerance255 } on 0–255).
practice-light-above-1 = A channel above 1 cannot be on the 0–1 scale: I is clamped to [0, 1]. Or did you mean 0–255?
practice-light-negative = No channel is negative: every term of I is 0 or more, and I is clamped to [0, 1].
practice-light-above-255 = No channel is above 255: I is clamped to [0, 1], which is 0–255.
practice-light-check-each = Check each light's l̂·n̂, ĥ = normalize(l̂ + v̂) and (ĥ·n̂)^s, and the hints.
