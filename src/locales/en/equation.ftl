## The lighting equation's prose (src/ui/equation-source.js, equation.js) and its "show" menu
## (src/ui/term-view.js). A `{ $name }` in the equation's messages is a typeset formula: put it where the
## sentence needs it. `*x*` is a symbol, set in italics: keep the stars around it.

# A lighting term's line is switched off (a small badge on the line)
equation-badge-off = off
# A lighting term in the top line I = I_a + I_d + I_s is switched off (read by screen readers only)
equation-term-off = (off)
equation-badge-error-view = error view
equation-badge-wrong = wrong
equation-badge-untransformed = untransformed
equation-idle-note = Not evaluated in the normal-error view: the picture shows the angle θ above, not the lighting.
# $theta: the formula θ = arccos(n̂_used · n̂_correct)
equation-error-angle = { $theta } at every pixel, between the normal the page would light with (*n̂* below) and the correct *N* n, both interpolated across the triangle (computed as atan2(|a×b|, a·b), exact near 0°), mapped to the colour ramp from 0° to 90°: the picture is an angle, not lighting.
# $light: the formula l̂_i = normalize(p_light,i − p_eye)
equation-light-direction = { $light } for a point light, or the unit direction toward light *i* for a directional one
# $M: the formula "M ="; $size: "3×3"; $MV: the model-view matrix "MV"
equation-upper-left = { $M } upper-left { $size } of { $MV }
equation-naive-note = the naive choice: wrong for a non-uniform scale, which tilts *M* n away from the surface's normal; the right matrix is *N* = (*M*⁻¹)ᵀ
equation-object-note = the object-space normal as it is, whatever *MV* turns or scales: the lighting does not follow the object
equation-per-fragment = Evaluated per fragment (Phong shading): the eye-space position and the normal are interpolated across each triangle, *n̂* is normalized again, and *I* is computed at every pixel.
equation-per-vertex = Evaluated per vertex (Gouraud shading): *I* is computed at each vertex and the colours are interpolated across each triangle, so a highlight between vertices is smeared or lost.

# The menu that shows one term of the equation alone, or all three
equation-show = show
equation-show-all = all terms
equation-show-ambient = ambient alone
equation-show-diffuse = diffuse alone
equation-show-specular = specular alone
# Shown (disabled) when the term switches make a mix the menu has no entry for
equation-show-mix = other mix
