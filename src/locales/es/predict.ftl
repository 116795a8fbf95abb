## Las predicciones del recorrido: «Predice y luego descubre».

predict-practise = Practicar esto
predict-ask = Predecir primero
predict-ask-hint = una pregunta antes de la respuesta
predict-reveal = Descubrir
predict-how-presenting = Predecid en voz alta: Siguiente (→) descubre la imagen.
predict-how = «Descubrir» muestra la imagen; Siguiente avanza sin ella.
predict-loading = Cargando la pregunta…
predict-title = Predice y luego descubre
predict-inspect = Inspeccionar ese punto
predict-answer = La respuesta.
predict-caption-why = El texto de arriba explica por qué.
predict-again = Inténtalo de nuevo o descubre la imagen.
predict-point-how = Haz clic en la imagen, o enfócala (Tab) y mueve el punto con las flechas; luego compruébalo.
predict-check-point = Comprobar este punto
predict-load-failed = No se pudo cargar la pregunta: «Descubrir» muestra la imagen.

predict-high-shininess-question = La imagen está dibujada sin su término especular. Con s = 1024, ¿dónde será más intenso el brillo especular (ĥ·n̂)^s? Pon el punto ahí en la imagen y luego compruébalo.
predict-naive-normals-question = La misma esfera estirada dos veces: una mitad transforma sus normales con N = (M⁻¹)ᵀ, la otra con la propia M. ¿Qué mitad está mal iluminada?
predict-mirrored-question = La imagen muestra la letra F antes del espejo. La escala x = −1 la refleja: det M = −1. ¿Qué imagen muestra la F reflejada iluminada con N = (M⁻¹)ᵀ?
predict-per-vertex-question = La imagen muestra la esfera de 24 segmentos sombreada por fragmento: la ecuación en cada píxel. Por vértice (Gouraud), la ecuación se evalúa solo en los vértices y los colores se interpolan entre ellos. ¿Qué imagen muestra la esfera sombreada por vértice?
predict-label-one-half = una mitad
predict-label-other-half = la otra mitad

# $preset: the step's id (as in its link)
predict-practises = el paso { $preset } del recorrido
predict-half-left = la mitad izquierda
predict-half-right = la mitad derecha
# The start of a sentence about the half (practice-which-explain-*)
predict-half-left-start = La mitad izquierda
predict-half-right-start = La mitad derecha
predict-half-form = ¿Qué mitad está mal iluminada?
predict-mirrored-form = ¿Qué imagen es la F reflejada, iluminada con N?
predict-per-vertex-form = ¿Qué imagen muestra la esfera sombreada por vértice?
predict-per-vertex-a = A está sombreada por fragmento, la imagen del lienzo: la ecuación se evalúa en cada píxel con la normal interpolada, así que el brillo es la mancha redonda donde (ĥ·n̂)^s es máximo. Por vértice solo se evalúa en los vértices.
# $segments: the sphere's segments
predict-per-vertex-b = B no tiene ningún brillo. Por vértice, el brillo no desaparece en esta esfera de { $segments } segmentos: los vértices cercanos al máximo de (ĥ·n̂)^s quedan muy iluminados, y su color se interpola por los triángulos que los rodean.
predict-per-vertex-c = C está sombreada por vértice (Gouraud): la ecuación se evalúa solo en los vértices de la esfera y los colores se interpolan en cada triángulo, así que el brillo se reparte por los triángulos que rodean los vértices más claros y toma su forma.
predict-not-the-sphere = Aquí el brillo se puede predecir sobre la esfera propia del paso: restablece este paso (R) y vuelve a hacer clic.
predict-no-light = No hay ninguna luz encendida, así que no hay brillo que predecir: restablece este paso (R).
# $max, $diffuse, $centre: points on the picture, e.g. (412, 230)
predict-highlight-answer = El brillo es más intenso en { $max }, donde n̂ = ĥ = normalize(l̂ + v̂) y ĥ·n̂ = { $value }: entre el punto que mira a la luz (n̂ = l̂) en { $diffuse }, el punto más claro de la imagen sin su término especular, y el centro del disco { $centre }, donde n̂ mira al ojo. Un s mayor hace la mancha más pequeña; no la mueve.
predict-highlight-share = un cuarto del radio de la esfera en la imagen
