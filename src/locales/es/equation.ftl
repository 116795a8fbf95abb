## El texto de la ecuación de iluminación (src/ui/equation-source.js, equation.js) y su menú «mostrar»
## (src/ui/term-view.js). Un `{ $name }` es una fórmula compuesta; `*x*` es un símbolo en cursiva.

equation-badge-off = apagado
equation-term-off = (apagado)
equation-badge-error-view = vista de error
equation-badge-wrong = incorrecto
equation-badge-untransformed = sin transformar
equation-idle-note = No se evalúa en la vista de error de la normal: la imagen muestra el ángulo θ de arriba, no la iluminación.
equation-error-angle = { $theta } en cada píxel, entre la normal con la que la página iluminaría (*n̂*, abajo) y la correcta *N* n, ambas interpoladas sobre el triángulo (calculado como atan2(|a×b|, a·b), exacto cerca de 0°), llevado a la escala de colores de 0° a 90°: la imagen es un ángulo, no iluminación.
equation-light-direction = { $light } para una luz puntual; para una luz direccional, la dirección unitaria hacia la luz *i*
equation-upper-left = { $M } submatriz { $size } superior izquierda de { $MV }
equation-naive-note = la elección ingenua: incorrecta con una escala no uniforme, que inclina *M* n lejos de la normal de la superficie; la matriz correcta es *N* = (*M*⁻¹)ᵀ
equation-object-note = la normal del espacio del objeto tal cual, gire o escale lo que gire o escale *MV*: la iluminación no sigue al objeto
equation-per-fragment = Evaluada por fragmento (sombreado de Phong): la posición en coordenadas del ojo y la normal se interpolan sobre cada triángulo, *n̂* se vuelve a normalizar e *I* se calcula en cada píxel.
equation-per-vertex = Evaluada por vértice (sombreado de Gouraud): *I* se calcula en cada vértice y los colores se interpolan sobre cada triángulo, así que un brillo especular entre vértices se difumina o se pierde.

equation-show = mostrar
equation-show-all = todos los términos
equation-show-ambient = solo el término ambiental
equation-show-diffuse = solo el término difuso
equation-show-specular = solo el término especular
equation-show-mix = otra combinación
