## The presets: each named scene's caption (what the picture shows), and its caption's buttons.
## The built-in tour shows each step's preset caption. Keep the Unicode math (n̂, ĥ, M⁻¹, (M⁻¹)ᵀ) as it is.

# The sentence that ends the captions of the steps lit with the naive M, which is right for them
-preset-one-toggle = Its normal error is 0° (dark blue) everywhere: show it with the button below.

preset-lecture-caption = The lecture's equation on a sphere: ambient, diffuse and a Blinn-Phong highlight from one directional light.
preset-non-uniform-scale-caption = Scale (1.5, 0.6, 1) turned 30° about z: N = (M⁻¹)ᵀ keeps the normals perpendicular to the stretched surface.
preset-high-shininess-caption = Shininess s = 1024: the highlight (ĥ·n̂)^s shrinks to a small bright point.
preset-ambient-only-caption = Only I_a = g_a + Σ l_a·m_a: without diffuse and specular terms the sphere is a flat disc of one colour.
preset-mirrored-caption = Scale x = −1 mirrors the letter F: it reads backwards. det M < 0, and N keeps that sign, so the lighting is still right (the faces toward the light, upper right, are lit); the mirror turns the triangles' winding round, so the front faces are the clockwise ones.
preset-flattened-caption = Scale z = 0 flattens the sphere to a disc: M has no inverse, yet N (the cofactor form) still gives the disc its one normal, lit here by a point light above it.
preset-per-vertex-caption = The same 24-segment sphere shaded per fragment (left) and per vertex, Gouraud (right): on the right the equation runs only at the vertices and the colours are interpolated, so the highlight takes the shape of the triangles.
preset-two-lights-caption = Two point lights on a torus, warm from the left and cool from the right: each adds its own diffuse and specular term.
preset-diffuse-only-caption = Only I_d = Σ max(l̂·n̂, 0)·l_d·m_d: the diffuse term alone, brightest where the surface faces the light and black where it turns away.
preset-specular-only-caption = Only I_s = Σ [l̂·n̂ > 0]·max(ĥ·n̂, 0)^s·l_s·m_s: the highlight alone, where the half-angle vector ĥ lines up with the normal.
preset-phong-specular-caption = Blinn's (ĥ·n̂)^s (left) beside the Phong model (right), max(r̂·v̂, 0)^s with r̂ the reflection of l̂: for the same s, Phong's highlight is smaller.
preset-normals-are-directions-caption = A normal is a direction, not a point: transformed by M (orange) the normals lean with the stretch; transformed by N = (M⁻¹)ᵀ (cyan) they stay perpendicular to the surface.
preset-translation-only-caption = Translation does not affect normals: the model transform here only moves the sphere, so even lit with the naive M (normals transformed by M) it is lit correctly. { -preset-one-toggle }
preset-rotation-only-caption = Rotation turns normals with the surface: for a rotation R, (R⁻¹)ᵀ = R, so the torus lit with the naive M is lit correctly. { -preset-one-toggle }
preset-uniform-scale-caption = A uniform scale (0.6) only changes the length of M·n, which normalize() removes: the small sphere lit with the naive M is lit correctly. { -preset-one-toggle }
preset-naive-normals-caption = The same stretched sphere twice: on the left its normals are transformed by N = (M⁻¹)ᵀ, on the right by the naive M, where they tilt toward the stretch, so the shading and the highlight land in the wrong places.
preset-normal-error-caption = The angle between M·n and the correct N·n under the scale (1.5, 0.6, 1): none where the surface faces an axis of the scale, the most in between.
preset-object-space-normals-caption = Normals left in object space (right) beside N (left): as the torus turns, N keeps the highlight toward the light, while untransformed normals ignore every rotation, so on the right each point keeps its shade and the shading turns with the torus as if painted on.
preset-rotate-scale-rotate-caption = M = R1·S·R2 on a cube: turned 40° about z, scaled (1, 0.45, 0.7), then turned again. The matrices panel decomposes M and shows N = R1·S⁻¹·R2, the same rotations with the scale inverted.
preset-tangent-argument-caption = Why N works: a normal n is perpendicular to every tangent t (nᵀt = 0). M carries the tangents onto the stretched surface (M·t); N·n stays perpendicular to them, since (N·n)ᵀ(M·t) = nᵀ·NᵀM·t = nᵀt = 0 when NᵀM = I, N = (M⁻¹)ᵀ. M·n leans off the surface's own perpendicular ⊥. Click, or use the arrow keys, to move the point; the pixel inspector shows the numbers.
preset-derivation-stages-caption = M = R1·S·R2 one factor at a time (Next adds one), as the matrices panel shows it: S stretches the cube, and S⁻¹ in N = R1·S⁻¹·R2 keeps its normals perpendicular to the stretched faces.
preset-eye-coordinates-caption = Lighting happens in eye coordinates: the camera has orbited 50°, the light stays put in the world (the dashed X, Y, Z axes are the world's, the solid x, y, z the torus's), and p_eye, n̂, l̂ and v̂ in the pixel inspector are eye-space vectors (the eye axes, lower left).
preset-matrix-stack-caption = A base and an arm placed with push and pop: the base's scale stays inside its push/pop pair, and the arm inherits only the turn and the joint. The stack listing shows each operation with its MV.

# The button under a caption that shows the normal-error view, and its label once shown
preset-show-error = Show the normal error
preset-show-lit = Show the lit picture
