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
