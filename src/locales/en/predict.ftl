## The tour's predictions: "Predict, then reveal".

predict-practise = Practise this
predict-ask = Predict first
predict-ask-hint = a question before the answer
predict-reveal = Reveal
predict-how-presenting = Predict aloud: Next (→) reveals the picture.
predict-how = Reveal shows the picture; Next moves on without it.
predict-loading = Loading the question…
predict-title = Predict, then reveal
predict-inspect = Inspect that point
predict-answer = The answer.
predict-caption-why = The caption above says why.
predict-again = Try again, or reveal the picture.
predict-point-how = Click the picture, or focus it (Tab) and move the point with the arrow keys; then check it.
predict-check-point = Check this point
predict-load-failed = The question could not be loaded: Reveal shows the picture.

predict-high-shininess-question = The picture is drawn without its specular term. With s = 1024, where will the highlight (ĥ·n̂)^s be brightest? Put the point there on the picture, then check it.
predict-naive-normals-question = The same stretched sphere twice: one half transforms its normals with N = (M⁻¹)ᵀ, the other with M itself. Which half is lit wrongly?
predict-mirrored-question = The picture shows the letter F before the mirror. Scale x = −1 mirrors it: det M = −1. Which picture shows the mirrored F lit with N = (M⁻¹)ᵀ?
predict-per-vertex-question = The picture shows the 24-segment sphere shaded per fragment: the equation at every pixel. Per vertex (Gouraud) the equation runs only at the vertices and the colours are interpolated between them. Which picture is the sphere shaded per vertex?
predict-label-one-half = one half
predict-label-other-half = the other half

# $preset: the step's id (as in its link)
predict-practises = the tour's step { $preset }
predict-half-left = the left half
predict-half-right = the right half
# The start of a sentence about the half (practice-which-explain-*)
predict-half-left-start = The left half
predict-half-right-start = The right half
predict-half-form = Which half is lit wrongly?
predict-mirrored-form = Which picture is the mirrored F, lit with N?
predict-per-vertex-form = Which picture is the sphere shaded per vertex?
predict-per-vertex-a = A is shaded per fragment, the picture on the canvas: the equation runs at every pixel with the interpolated normal, so the highlight is the round spot where (ĥ·n̂)^s peaks. Per vertex it runs only at the vertices.
# $segments: the sphere's segments
predict-per-vertex-b = B has no highlight at all. Per vertex the highlight does not vanish on this { $segments }-segment sphere: the vertices near the peak of (ĥ·n̂)^s are lit brightly, and their colour is interpolated across the triangles around them.
predict-per-vertex-c = C is shaded per vertex (Gouraud): the equation runs only at the sphere's vertices and the colours are interpolated across each triangle, so the highlight spreads over the triangles around the brightest vertices and takes their shape.
predict-not-the-sphere = The highlight can be predicted here on the step's own sphere: Reset this step (R) and click again.
predict-no-light = No light is on, so there is no highlight to predict: Reset this step (R).
# $max, $diffuse, $centre: points on the picture, e.g. (412, 230)
predict-highlight-answer = The highlight is brightest at { $max }, where n̂ = ĥ = normalize(l̂ + v̂) and ĥ·n̂ = { $value }: between the point facing the light (n̂ = l̂) at { $diffuse }, the brightest point of the picture without its specular term, and the disc's centre { $centre }, where n̂ faces the eye. A larger s makes the spot smaller; it does not move it.
predict-highlight-share = a quarter of the sphere's radius on the picture
