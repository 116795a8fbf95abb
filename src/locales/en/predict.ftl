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
