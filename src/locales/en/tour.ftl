## The guided tour: each step's title, presenter notes (in the presenter view) and section, by the step's
## preset; the tour's box and its buttons; how a step was changed. The English titles, notes and sections
## are src/scene/tour.json's, word for word (tests/unit/tour-messages.test.js).

tour-section-the-lighting-equation = The lighting equation
tour-section-many-lights = Many lights
tour-section-transforming-normals = Transforming normals
tour-section-where-the-lighting-happens = Where the lighting happens
tour-section-shading = Shading

tour-lecture-title = The three terms: ambient, diffuse, specular
tour-lecture-notes = Before anything moves, ask the room to point at the three terms on the sphere: the dim colour on the side away from the light, the broad shading that faces it, and the small white spot. Land that I = I_a + I_d + I_s is only a sum, worked out at every point and for every light. Drag the shininess slider s down from 64 toward 1 and back up: only the highlight changes shape, the other two terms stay as they are.
tour-ambient-only-title = Ambient alone
tour-ambient-only-notes = Ask: you walk into a room with the curtains closed and the lights off, so what tells you this object is round? Nothing here does: I_a has no n̂ and no l̂ in it, so every pixel gets the same g_a + Σ l_a·m_a and the sphere reads as a flat disc. Drag the g_a global ambient sliders and the whole disc brightens evenly. Ambient is a floor under the other terms; it cannot show shape.
tour-diffuse-only-title = Diffuse alone
tour-diffuse-only-notes = Ask where the brightest point will be and where black begins: brightest where n̂ points straight at the light, black from the line where l̂·n̂ reaches 0. Stress the max(l̂·n̂, 0) in the caption: without it the side turned away would subtract light. Drag the light 1 position sliders and the dark edge follows the light; orbit the camera by dragging the picture and the shading stays on the surface, because there is no viewer in I_d.
tour-specular-only-title = Specular alone
tour-specular-only-notes = Ask: if you move your head, does a highlight move? Yes, because ĥ is the half-angle vector between l̂ and the direction to the eye, so unlike diffuse this term depends on the viewer. Drag the picture to orbit the camera and the spot slides over the sphere while the light stays put. Point to the [l̂·n̂ > 0] factor in the caption: a side the light cannot reach gets no highlight.
tour-high-shininess-title = The shininess exponent s
tour-high-shininess-notes = Let the class place the point before revealing; the picture is drawn without its specular term, so they have to reason. The highlight sits where n̂ lines up with ĥ, halfway between the directions to the light and to the eye; the usual wrong answer is where the surface faces the light head on, the brightest diffuse point. After the reveal, drag the shininess slider s from 1024 down to about 8: the spot grows but its centre stays put, because s only shapes how fast (ĥ·n̂)^s falls off.
tour-phong-specular-title = Phong against Blinn-Phong
tour-phong-specular-notes = Ask which half has the smaller highlight and why, when both peak at the same spot. Phong uses the reflected ray, and the angle between r̂ and v̂ is about twice the angle between ĥ and n̂, so at the same s Phong falls off faster; Blinn needs roughly four times the exponent to match. Drag the shininess slider s and both halves shrink together. Remind them that the lecture's equation is the Blinn form, (ĥ·n̂)^s.
tour-two-lights-title = The sum over lights
tour-two-lights-notes = Ask what happens where both lights reach the torus: their contributions add, warm plus cool, so the overlap goes toward neutral. Land the Σ over i: each light brings its own l_d,i and l_s,i, hence two separate highlights. Untick one light's on checkbox in the Lights section and the other light's shading does not change at all, because the terms are independent.
tour-normals-are-directions-title = Normals are directions
tour-normals-are-directions-notes = Ask: a normal is three numbers like a position, so why not transform it like one? Because it only gives a direction: it has no place for a translation to move, and under this stretch M tilts it (orange) while N = (M⁻¹)ᵀ keeps it perpendicular to the surface (cyan). Drag Scale x and Scale y toward the same value and the orange and cyan lines come together: the two differ only while the scale is non-uniform.
tour-translation-only-title = Translation leaves normals alone
tour-translation-only-notes = Ask before explaining: if the sphere only moves, do its normals change? The lecture's table says no: the translation sits in the fourth column, which the upper-left 3×3 never sees, so even the naive M lights it correctly. Drag the translate T sliders and the sphere stays correctly lit, then press Show the normal error for dark blue, 0°, everywhere.
tour-rotation-only-title = Rotation turns them with the surface
tour-rotation-only-notes = Ask what undoes a rotation by θ: a rotation by −θ, and the lecture adds that this is also its transpose, so (R⁻¹)ᵀ = R and the naive M already is N. The table's "Yes" for rotation means normals do turn, but they turn exactly as the surface does. Drag the rotate R sliders and the lit side keeps facing the light while the torus turns; Show the normal error confirms 0° everywhere.
tour-uniform-scale-title = A uniform scale only changes their length
tour-uniform-scale-notes = Ask whether shrinking the sphere to 0.6 changes which way any part of its surface faces. It does not: M·n is shorter but points the same way, and normalize() in the shader removes the length. The catch worth saying: without normalize(), l̂·n̂ would come out 0.6 times too small and the sphere would look dimmer. Drag Scale x, y and z together, then Show the normal error for 0°.
tour-non-uniform-scale-title = A non-uniform scale needs N
tour-non-uniform-scale-notes = Ask how the normals on the flattened top and bottom must turn when the sphere is squashed in y: more toward y, the opposite of the way the points move. That is what S⁻¹ inside N does, scaling each normal by (1/1.5, 1/0.6, 1) before it is normalized. The 30° turn about z is there because scales come combined with other transforms, as the lecture warns. Drag Scale y lower and the shading still looks like a believable lit ellipsoid.
tour-tangent-argument-title = Why N: normals stay perpendicular to tangents
tour-tangent-argument-notes = Ask what defines a normal: it is perpendicular to every tangent, nᵀt = 0, and after the transform it has to stay perpendicular to the transformed tangents M·t. Walk through the pixel inspector: (M·t)·(M·n) is not 0, while (M·t)·(N·n) is 0 to rounding, because NᵀM = I. Click other points, or use the arrow keys, to show it holds everywhere. This is a second route to the same N as the lecture's R1·S·R2 derivation.
tour-naive-normals-title = The naive M against N
tour-naive-normals-notes = Let the room vote on which half is lit wrongly before the reveal; the halves are labelled only "one half" and "the other half" until then. Tell them to look at where the edge between light and dark and the highlight sit: on the wrong half they are dragged along the stretch, because M tilts the normals toward the stretched axis. After the reveal, drag Scale x and Scale y back to 1 and the halves match: the bug only shows under a non-uniform scale, which is why it is easy to miss.
tour-normal-error-title = How wrong M is, pixel by pixel
tour-normal-error-notes = Ask where on the stretched sphere M should be exactly right: where the normal lies along an axis of the scale, here turned 30° with the sphere, since there M·n is just a longer or shorter n. Midway between those axes M·n and N·n part the most, about 46° for (1.5, 0.6, 1), in the brightest colours. Drag Scale y toward 1 and the bright bands fade, then set the picture menu back to lit to tie the colours to where the shading goes wrong.
tour-rotate-scale-rotate-title = M = R1·S·R2, N = R1·S⁻¹·R2
tour-rotate-scale-rotate-notes = Land the lecture's claim that any 3×3 transform is two rotations and a scale, M = R1·S·R2, and read the three factors off the matrices panel. Ask why only the scale ends up inverted in N: for a rotation (R⁻¹)ᵀ = R, so the rotations turn normals exactly as they turn the surface. If someone spots that the slide writes M⁻¹ = R1⁻¹S⁻¹R2⁻¹, agree: the order reverses, R2⁻¹S⁻¹R1⁻¹, the transpose reverses it back, and N = R1·S⁻¹·R2 still holds, as the panel notes. Drag rotate R₂ before scaling, Scale y or rotate R and the panel's (M⁻¹)ᵀ keeps matching R1·S⁻¹·R2.
tour-derivation-stages-title = One factor at a time: R2, then S, then R1
tour-derivation-stages-notes = Press Next one stage at a time and before each press ask what the cube and its cyan normals will do. R2 only turns the cube and its normals with it; S stretches the faces while the normals go through S⁻¹ and tilt the opposite way, which keeps them perpendicular; R1 turns the result. The misconception to name: undoing the scale does not mean the normals ignore it, since S⁻¹ is exactly what keeps them on the stretched faces. Previous takes the stages back, and Next after the last stage moves on.
tour-mirrored-title = A mirror: det M < 0
tour-mirrored-notes = The class sees the F before the mirror and picks which of three pictures is the mirrored F lit with N. The trap is the one whose side toward the light is dark: N without the sign of det M, normals pointing inward; another uses normals never transformed at all. (M⁻¹)ᵀ itself handles the mirror; what flips is the triangles' winding, so the front faces become the clockwise ones. After the reveal, drag Scale x from −1 through 0 to 1: the F flattens to a sliver, then reads forwards again.
tour-flattened-title = Flattened: M has no inverse
tour-flattened-notes = Ask: what is the inverse of a scale by 0? 1/0 does not exist, so M⁻¹, and with it N = (M⁻¹)ᵀ as the lecture writes it, cannot be formed here. The disc still has an obvious normal, and the page gets it from the cofactor form, which equals det M·(M⁻¹)ᵀ wherever M is invertible (a factor normalize() removes) and stays defined at det M = 0. This goes beyond the slides, so present it as an aside; drag Scale z up from 0 toward 1 and back, and the lighting never breaks.
tour-eye-coordinates-title = Eye coordinates
tour-eye-coordinates-notes = Ask which coordinate system l̂·n̂ is computed in: eye coordinates, so positions go through MV, normals through N, and neither through P, which the lecture leaves out. Drag yaw° and pitch°: the inspector's p_eye, n̂, l̂ and v̂ change their numbers, yet the lit side of the torus keeps facing the same light in the world. The misconception to head off is that new numbers mean new lighting; turning the frame cannot change a dot product like l̂·n̂, so only the highlight moves, with v̂.
tour-object-space-normals-title = Normals left in object space
tour-object-space-normals-notes = The torus turns by itself; ask the room to watch the bright patch on each half. On the left the highlight stays toward the light at the upper left while the surface slides under it; on the right each point keeps its shade, as if painted on, because the normals never turn. This is the bug of forgetting N altogether, and it can pass unnoticed in a still picture. Press Pause, or K, on a frame where the halves disagree most.
tour-matrix-stack-title = The matrix stack
tour-matrix-stack-notes = Ask: the base is scaled flat, so why isn't the arm flat too? Because that scale sits between push and pop, and pop throws it away before the arm is placed, so the arm inherits only the base's turn and the joint. Read down the stack listing: each draw gets its own MV, so N has to be derived from ms.current() at each draw, as in the lecture's render(); the arm's own stretch is non-uniform, so it needs N too. Drag arm: base° and arm: joint° and the arm follows without the base's scale leaking into it.
tour-per-vertex-title = Per vertex against per fragment
tour-per-vertex-notes = The class picks the per-vertex sphere among three pictures; the trap is the one with no highlight, since on 24 segments the highlight does not vanish but spreads over the triangles around the brightest vertices. The equation and N are the same on both sides; only where the equation runs differs. After the reveal, drag the segments slider up and the halves converge as the vertices sample the equation more finely. Warn about the names: Phong shading, the per-fragment option in the shading menu, is not the Phong lighting model.

# The line under the first step: how to use the page with a keyboard and a mouse
tour-hint = Step through the lecture with Next (→ or Page Down); drag the sliders; click the picture to inspect a pixel; P presents.
# The same on a touch screen
tour-hint-touch = Step through the lecture with Next; drag the sliders; tap the picture to inspect a pixel, drag on it to turn the view, pinch to zoom; Present shows the picture large.

# The tour's box. $at: the step's number (from 1); $count: the lecture's steps (a number: a language
# whose words change with it selects on $count, as German and Spanish do)
tour-step-counter = Step { $at } of { $count }
tour-step-counter-changed = Step { $at } of { $count } (changed)
# Said to a screen reader when the step changes: $title is the step's title
tour-step-announcement = Step { $at } of { $count }: { $title }
tour-previous = ← Previous
tour-next = Next →
tour-reset = Reset this step (R)
tour-present = Present (P)

## How the scene differs from its step, listed after "Changed:". $control: a control's words (e.g.
## "shininess"); $from and $to: its values as the controls show them; $light: a light's number (from 1)

# $changes: the changes, joined by "; "
tour-changed = Changed: { $changes }.
tour-change-camera-moved = camera moved
tour-change-camera-zoomed = camera zoomed
tour-change-value = { $control } { $from } → { $to }
tour-change-light-value = light { $light } { $control } { $from } → { $to }
tour-change-light-added = light { $light } added
tour-change-light-removed = light { $light } removed
# $count: the changes not listed (2 or more)
tour-change-more = { $count } more
# A switch's value in a change: "axes off → on"
tour-value-on = on
tour-value-off = off
# A vector's value: $x, $y, $z are numbers as the sliders show them
tour-vector = ({ $x }, { $y }, { $z })
