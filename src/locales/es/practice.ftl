## Practicar: la vista, sus formularios de respuesta, los números escritos, la puntuación y el enlace del ejercicio.

practice-heading = Practicar
practice-intro = Ejercicios sacados de la clase y corregidos por esta página. Cada uno tiene su propio enlace: cópialo para pasarle el mismo ejercicio a otra persona. Tu puntuación se queda en este navegador.
practice-kinds = Tipos de ejercicio
practice-hints-none = No hay más pistas
# $count: the hints not yet shown
practice-hint-button = { $count ->
    [one] Pista (queda { $count })
   *[other] Pista (quedan { $count })
}
practice-show = Mostrar la respuesta
practice-hints = Pistas
practice-solution = La respuesta, paso a paso
# $practises: the lecture's slides the exercise comes from
practice-practises = Practica: { $practises }.
# $seed: the number that draws the exercise (also in its link)
practice-seed = Ejercicio { $seed }.
practice-new = Nuevo ejercicio
practice-copy-link = Copiar enlace
practice-check-failed = La página no pudo corregir esta respuesta.
# $step: the tour step's title
practice-back = Volver al paso: { $step }
practice-again = Inténtalo de nuevo, pide una pista o muestra la respuesta.
practice-unread = No se pudo leer la respuesta.
practice-right = ✓ Correcto.
practice-wrong = ✗ No es correcto.

practice-check = Comprobar
# $name: the matrix's symbol (N, M⁻¹)
practice-cell-label = { $name } fila { $row }, columna { $column }
# $forms: practice-number-forms; $count: the matrix's entries
practice-cells-hint = Cada celda: { $forms }. Si pegas { $count } números en la primera celda, se rellena toda la cuadrícula.
practice-shortcuts = O responde con una fórmula
practice-shortcuts-lead = O responde con:
practice-scale-1 = de 0 a 1
practice-scale-255 = de 0 a 255
practice-rgb-red = I rojo
practice-rgb-green = I verde
practice-rgb-blue = I azul
practice-scale = en la escala
practice-channels-hint = Cada canal: { $forms }.
# $name: the picture's letter (A, B, C)
practice-picture = Imagen { $name }
practice-point-how = Haz clic en la imagen donde esperas el brillo especular, o enfócala y usa las flechas e Intro.
# $label: the form's label
practice-point-picture = { $label }: la imagen en la que hacer clic
# $x, $y: the point in pixels from the picture's top left; $size: the picture's width (and height)
practice-point-at = Tu punto: x { $x }, y { $y } (de { $size } × { $size } píxeles, desde la esquina superior izquierda). Intro o «Comprobar» para responder.
practice-point-mark = tu respuesta
# $name: the matrix's symbol
practice-matrix-label = { $name }, { $rows } por { $columns }

# $decimal: 0.25 written in the reader's locale
practice-number-forms = un decimal ({ $decimal }), una fracción (1/4) o una raíz (√2/2)
practice-parse-answer = la respuesta
# $what: which number (practice-cell, a colour channel, practice-parse-answer), capitalized; $forms: practice-number-forms
practice-parse-empty = { $what }: no has escrito nada; escribe { $forms }.
# $typed: what the student typed
practice-parse-not-a-number = { $what }: «{ $typed }» no es un número; escribe { $forms }.
practice-parse-zero = { $what }: «{ $typed }» divide entre cero.
practice-parse-too-large = { $what }: «{ $typed }» es demasiado grande para ser una respuesta aquí.
practice-cell = fila { $row }, columna { $column }
practice-cells-none = No has escrito nada: escribe los { $count } elementos, fila por fila.
# $size: the matrix's rows (and columns)
practice-cells-not-a-row = La fila { $row } no es una lista de { $size } elementos.
practice-cells-long-row = La fila { $row } tiene { $count } elementos; la matriz tiene { $size } columnas.
practice-cells-rows = Hay { $count } filas; la matriz tiene { $size }.
# $count: the things that could not be read, listed below the message
practice-unreadable = { $count ->
    [one] Hay una cosa que no se pudo leer (abajo): corrígela; la respuesta aún no se ha comprobado.
   *[other] Hay { $count } cosas que no se pudieron leer (abajo): corrígelas; la respuesta aún no se ha comprobado.
}

practice-score-none = Aún no has intentado ningún ejercicio en esta sesión.
# $right: exercises answered right; $tried: exercises tried; $firstTry: right on the first try
practice-score = En esta sesión has acertado { $right } de { $tried ->
    [one] { $tried } ejercicio
   *[other] { $tried } ejercicios
}, { $firstTry } al primer intento.

# $key: a parameter the link has
practice-link-unreadable = enlace de práctica: no se pudo leer un parámetro; se ha ignorado
practice-link-unknown = enlace de práctica: parámetro desconocido «{ $key }», ignorado
practice-link-twice = enlace de práctica: «{ $key }» aparece dos veces; se usa el primero
# $kind: what the link asked; $opened: the kind opened instead; $kinds: every kind's id
practice-link-no-kind = enlace de práctica: no hay ningún tipo de ejercicio «{ $kind }»; se ha abierto «{ $opened }» (tipos: { $kinds })
# $seed: what the link said; $max: the largest seed
practice-link-seed = enlace de práctica: la semilla «{ $seed }» no es un número entero de 1 a { $max }; se ha generado un ejercicio nuevo

## Shared by the kinds.

practice-damaged = No se pudo comprobar este ejercicio: sus datos están dañados. Genera uno nuevo.
practice-damaged-error = Los datos del ejercicio están dañados.

## Inverses: invert a translation, a scale or a rotation.

practice-inverse-title = Inversas
# The lecture's slides the exercise practises
practice-inverse-practises-translation = Matrices inversas (la inversa de una traslación)
practice-inverse-practises-scale = Ejemplo: inversa de una matriz de escala
practice-inverse-practises-rotation = Ejemplo: inversa de una matriz de rotación
# $offset: the translation, e.g. (2, −3, 1)
practice-inverse-prompt-translation = M es la traslación T{ $offset }. Escribe M⁻¹, la matriz que la deshace: M·M⁻¹ = I.
# $distance: how far M moves along x; $side: left or right
practice-inverse-hint-translation-1 = Si te mueves { $distance } hacia la { $side ->
    [left] izquierda
   *[right] derecha
} a lo largo de x, ¿cómo vuelves al punto de partida?
practice-inverse-hint-translation-2 = Una traslación por (−x, −y, −z) deshace una traslación por (x, y, z): solo cambia la última columna.
# $inverse: the inverse translation, e.g. (−2, 3, −1); $column: its numbers, e.g. −2, 3, −1
practice-inverse-hint-translation-3 = M⁻¹ = T{ $inverse }: la identidad con { $column } en la última columna.
practice-inverse-solution-translation = Una traslación por (−x, −y, −z) deshace una traslación por (x, y, z), así que M⁻¹ = T{ $inverse }: cambia el signo de la última columna y deja el resto.
practice-inverse-check = Comprobación: M·M⁻¹ = I, la identidad.
# $offset: the translation's numbers, e.g. 2, −3, 1
practice-inverse-solution-translation-transpose = ¿Trasponer? ¡Qué más da! Mᵀ no es la inversa de una traslación: lleva { $offset } a la última fila, donde la w de un punto los recogería.
# $factors: the scale, e.g. (2, 1/2, −1)
practice-inverse-prompt-scale = M es la escala S{ $factors }. Escribe M⁻¹, la matriz que la deshace: M·M⁻¹ = I.
practice-inverse-hint-scale-1 = ¿Qué número deshace multiplicar por { $factor }? Es lo mismo en cada eje de una escala.
practice-inverse-hint-scale-2 = Una escala de (1/x, 1/y, 1/z) deshace una escala de (x, y, z); el 1 de la esquina sigue siendo 1.
# $inverse: the inverse scale, e.g. (1/2, 2, −1); $diagonal: its diagonal, e.g. 1/2, 2, −1, 1
practice-inverse-hint-scale-3 = M⁻¹ = S{ $inverse }: la diagonal { $diagonal }.
practice-inverse-solution-scale = Una escala de (1/x, 1/y, 1/z) deshace una escala de (x, y, z): cada eje se escala por x, luego por 1/x, y x·(1/x) = 1. Así que M⁻¹ = S{ $inverse }.
practice-inverse-solution-scale-transpose = Fíjate en que Sᵀ = S: una matriz diagonal es su propia traspuesta, así que trasponer no es ningún atajo aquí. (La matriz normal usa este hecho más adelante).
# $axis: x, y or z
practice-inverse-prompt-rotation = M es una rotación alrededor del eje { $axis }. Escribe M⁻¹, la matriz que la deshace: M·M⁻¹ = I.
practice-inverse-hint-rotation-1 = M gira el espacio alrededor del eje { $axis } un ángulo θ (léelo en los cosenos y senos). ¿Qué deshace un giro?
practice-inverse-hint-rotation-2 = Una rotación de −θ deshace una rotación de θ alrededor del mismo eje: R(θ)⁻¹ = R(−θ). En una rotación, eso es también su traspuesta, Rᵀ.
# $angle: M's angle, e.g. 90°; $back: the angle negated; $self: yes at 180° (M is its own inverse)
practice-inverse-hint-rotation-3 = M = R({ $angle }) alrededor de { $axis }, así que M⁻¹ = R({ $back }) = Mᵀ: M con sus filas y columnas intercambiadas{ $self ->
    [yes] {" "}(aquí eso es la propia M).
   *[no] .
}
practice-inverse-solution-rotation = M es la rotación de θ = { $angle } alrededor del eje { $axis }. Una rotación de −θ alrededor del mismo eje la deshace: M⁻¹ = R({ $back }).
# $self: yes at 180°
practice-inverse-solution-rotation-transpose = Y R⁻¹ = R(−θ) = Rᵀ: cos(−θ) = cos θ y sin(−θ) = −sin θ, así que girar hacia atrás solo pasa los senos al otro lado de la diagonal{ $self ->
    [yes] ; a 180° los senos son 0 y R es su propia inversa
   *[no] {""}
}. Por eso (R⁻¹)ᵀ = R, algo que usa la matriz normal.
practice-inverse-accuracy = Se comprueba con exactitud: √3/2, 1/2 y −1 son exactos, y un decimal necesita 3 cifras decimales: 0,866 para √3/2 se acepta, 0,87 no.
# $size: 3 or 4; $count: the entries
practice-inverse-takes = Este ejercicio pide una matriz de { $size }×{ $size }: escribe sus { $count } elementos, fila por fila.
practice-inverse-rounding = (Y un decimal necesita 3 cifras decimales: 0,866 para √3/2).
practice-inverse-right-translation = M⁻¹ = T{ $inverse } devuelve lo que M desplazó, y M·M⁻¹ = I.
practice-inverse-right-scale = M⁻¹ = S{ $inverse } vuelve a escalar cada eje por el inverso del factor de M, y M·M⁻¹ = I.
practice-inverse-right-rotation = M⁻¹ = R({ $back }) = Mᵀ deshace el giro de M{ $self ->
    [yes] {" "}(a 180° eso es la propia M)
   *[no] {""}
}, y M·M⁻¹ = I.
practice-inverse-zero = Esa es la matriz nula: M·0 = 0, nunca I. La inversa deshace M.
practice-inverse-itself-translation = Esa es la propia M: desplazar otra vez por { $offset } duplica el desplazamiento. La inversa lo devuelve: T{ $inverse }.
practice-inverse-itself-scale = Esa es la propia M (y también Mᵀ: Sᵀ = S). Aplica la escala { $factors } por segunda vez; la inversa escala de vuelta por los inversos.
practice-inverse-itself-rotation = Esa es la propia M, la rotación del mismo ángulo { $angle }: gira más en lugar de volver. La inversa es la rotación de { $back }.
# $cell: practice-cell; $value: the right entry; $typed: what was typed; $reason: one of practice-inverse-reason-*
practice-inverse-sign = Un error de signo: en la { $cell } debería ir { $value } y has escrito { $typed }; { $reason }. El resto está bien.
practice-inverse-reason-offset = cada elemento de la última columna es el desplazamiento con el signo cambiado
practice-inverse-reason-identity = el resto de una traslación sigue siendo la identidad
practice-inverse-reason-corner = el 1 de la esquina sigue siendo 1
practice-inverse-reason-reciprocal = una escala por x se deshace con 1/x, con el mismo signo
practice-inverse-reason-cosine = los cosenos y el 1 del eje conservan su signo: cos(−θ) = cos θ
practice-inverse-reason-sine = sin(−θ) = −sin θ, así que cada seno cambia de signo una vez y los dos siguen siendo opuestos
practice-inverse-mistake-transpose = Esa es Mᵀ, la traspuesta: x, y, z acaban en la última fila. ¿Trasponer? ¡Qué más da! — pero no para la inversa de una traslación: cambia el signo de la última columna.
practice-inverse-mistake-bottom-row = Los números correctos en el sitio equivocado: la parte de traslación va en la última columna, no en la última fila (eso es (M⁻¹)ᵀ).
practice-inverse-mistake-reciprocal = Eso pone 1/x en la última columna: los inversos deshacen una escala. Una traslación por x se deshace con −x.
practice-inverse-mistake-negated-scale = Esa es la escala con el signo cambiado, −x en lugar de 1/x: escalar por −2 refleja y estira, no deshace una escala por 2. Una escala de (1/x, 1/y, 1/z) sí.
practice-inverse-mistake-negated-rotation = Esa es −M, con todos los elementos cambiados de signo: girar hacia atrás solo cambia el signo de los senos (R(−θ)), no el de los cosenos ni el del 1.
# $entries: practice-inverse-entry-off notes, joined by semicolons
practice-inverse-close = Casi, pero redondeado: { $entries }. Escribe las raíces como raíces (√2/2) o con 3 decimales (0,707).
practice-inverse-not = No es M⁻¹: { $entries }.
# $why: close (rounded), negated (−x for 1/x), entry-of-m (M's own entry) or none
practice-inverse-entry-off = en la { $cell } debería ir { $value } y has escrito { $typed }{ $why ->
    [close] {" "}(casi, pero no con 3 decimales)
    [negated] {" "}(la escala con el signo cambiado: x se deshace con 1/x)
    [entry-of-m] {" "}(el elemento de M)
   *[none] {""}
}
