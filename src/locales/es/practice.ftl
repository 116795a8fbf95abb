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
# $entries: practice-entry-off notes, joined by semicolons
practice-inverse-close = Casi, pero redondeado: { $entries }. Escribe las raíces como raíces (√2/2) o con 3 decimales (0,707).
practice-inverse-not = No es M⁻¹: { $entries }.
# $why: close (rounded), negated (−x for 1/x), entry-of-m (M's own entry) or none
practice-entry-off = en la { $cell } debería ir { $value } y has escrito { $typed }{ $why ->
    [close] {" "}(casi, pero no con 3 decimales)
    [negated] {" "}(la escala con el signo cambiado: x se deshace con 1/x)
    [entry-of-m] {" "}(el elemento de M)
   *[none] {""}
}

## Compute N: the normal matrix of M = R₁·S·R₂.

practice-normal-title = Calcula N
# The lecture's slides the exercise practises
practice-normal-practises = Presentación de la matriz normal N; Deducción de la matriz normal
practice-normal-accuracy = Los elementos se comprueban con unos 2 decimales: 0,33 para 1/3 se acepta.
# A rotation, R₁ or R₂: $angle e.g. 90°, $axis x, y or z
practice-normal-turn = la rotación de { $angle } alrededor de { $axis }
practice-normal-no-turn = la identidad (sin rotación)
# $det: det M; $half: 0.5 in the reader's locale
practice-normal-prompt = M es el bloque 3×3 superior izquierdo de una matriz modelo-vista, construida con una o dos rotaciones y una escala. det M = { $det } ≠ 0, así que M es invertible y su matriz normal N existe. Escribe N, nueve números (1/2, { $half } y −1 valen; se acepta cualquier múltiplo positivo de N), o elige la fórmula a la que es igual N.
practice-normal-hint-1 = N = (M⁻¹)ᵀ, la inversa traspuesta de M. Una rotación la atraviesa sin cambios; una escala sale invertida. Sirve cualquier múltiplo positivo de N: el shader normaliza la normal.
# $r1, $r2: practice-normal-turn or practice-normal-no-turn; $s: S, e.g. diag(2, 1, 1/2); $inverse: S⁻¹
practice-normal-hint-2 = M = R₁·S·R₂ con R₁ = { $r1 }, S = { $s } y R₂ = { $r2 }. Así que N = R₁·S⁻¹·R₂ con S⁻¹ = { $inverse }.
# $mirror: yes when a factor of S is negative; $length: each column's length
practice-normal-hint-2-uniform = Fíjate en que S es uniforme{ $mirror ->
    [yes] {" "}(salvo el signo del reflejo)
   *[no] {""}
}: cada columna de M mide { $length }.
# $multiple: N as a multiple of M, e.g. 1/4·M
practice-normal-hint-3-uniform = S es uniforme, así que M es { $length } veces una rotación{ $mirror ->
    [yes] {" "}(con un reflejo)
   *[no] {""}
} y N = (M⁻¹)ᵀ = { $multiple }: un múltiplo positivo de M, así que aquí N = M es correcto.
practice-normal-hint-3 = M tiene un único elemento distinto de cero en cada fila y en cada columna, y N también, en los mismos sitios: cada uno de N es el inverso del de M (donde M tiene 2, N tiene 1/2; donde M tiene −1/2, N tiene −2).
practice-normal-solution-factors = M = R₁·S·R₂: R₁ es { $r1 }, S = { $s }, R₂ es { $r2 }.
practice-normal-solution-order = M⁻¹ = (R₁·S·R₂)⁻¹ = R₂⁻¹·S⁻¹·R₁⁻¹ (el orden se invierte), y trasponer lo vuelve a invertir: (M⁻¹)ᵀ = (R₁⁻¹)ᵀ·(S⁻¹)ᵀ·(R₂⁻¹)ᵀ. La inversa de una rotación es su traspuesta, así que (R⁻¹)ᵀ = R; S es diagonal, así que (S⁻¹)ᵀ = S⁻¹, con cada elemento invertido:
practice-normal-solution-n = N = R₁·S⁻¹·R₂: las rotaciones se quedan, la escala se deshace.
practice-normal-solution-check = Es igual a (M⁻¹)ᵀ: aquí está M⁻¹, N con filas y columnas intercambiadas, y M·M⁻¹ = I.
practice-normal-solution-uniform = S es uniforme (|a| = |b| = |c| = { $length }), así que N = { $multiple }: cualquier múltiplo positivo de M, incluida la propia M, es una N correcta.
practice-normal-solution-mirror = det M = { $det } < 0: M refleja el espacio. N conserva el signo del reflejo (1/(−x) = −1/x); un múltiplo negativo de N, como la matriz de cofactores det M·N, volvería las normales hacia dentro.
# $shortcuts: the formulas to pick, e.g. N = M, N = M⁻¹
practice-normal-takes = Este ejercicio pide una matriz de 3×3: escribe los nueve elementos de N o elige una de { $shortcuts }.
# $choice: what the answer named
practice-normal-no-choice = No existe la opción «{ $choice }»: escribe los nueve elementos de N o elige una de { $shortcuts }.
practice-normal-shortcut-right = N = (M⁻¹)ᵀ, la inversa traspuesta de M, para toda M invertible.
practice-normal-shortcut-uniform = Aquí S es uniforme, así que M es un número por una rotación{ $mirror ->
    [yes] {" "}y un reflejo
   *[no] {""}
}, y N = (M⁻¹)ᵀ = { $multiple }. Sirve cualquier múltiplo positivo (el shader normaliza). En general, N = (M⁻¹)ᵀ.
practice-normal-shortcut-m = N = M solo cuando M escala todas las direcciones por igual. Esta M estira unos ejes más que otros, y sus normales deben encogerse donde la superficie se estira: N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂.
practice-normal-shortcut-inverse = M⁻¹ deshace M, pero N es su traspuesta: N = (M⁻¹)ᵀ. Con rotaciones en M, M⁻¹ gira en sentido contrario.
practice-normal-shortcut-transpose = Mᵀ es solo la traspuesta: deshace las rotaciones, pero no invierte la escala. N = (M⁻¹)ᵀ.
practice-normal-not-n = No es N.
practice-normal-zero = Son todo ceros: cada normal se convertiría en el vector nulo, que el shader no puede normalizar. N = (M⁻¹)ᵀ es invertible, como M.
# $uniform: yes when S is uniform and the answer is also a multiple of M
practice-normal-right = Eso es N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂{ $uniform ->
    [yes] {" "}(S es uniforme, así que también es un múltiplo de M)
   *[no] {""}
}.
# $multiple: the answer as a multiple of (M⁻¹)ᵀ, e.g. 2·(M⁻¹)ᵀ
practice-normal-right-multiple = Tu N es { $multiple }: el shader normaliza, así que sirve cualquier múltiplo positivo{ $uniform ->
    [yes] {" "}(S es uniforme, así que también es un múltiplo de M)
   *[no] {""}
}.
practice-normal-mistake-m = Esa es la propia M, R₁·S·R₂ sin invertir S: una superficie estirada necesita sus normales encogidas, así que N = R₁·S⁻¹·R₂ = (M⁻¹)ᵀ.
practice-normal-mistake-inverse = Esa es M⁻¹; N es su traspuesta, (M⁻¹)ᵀ. M⁻¹ gira las rotaciones en sentido contrario.
practice-normal-mistake-transpose = Esa es Mᵀ, solo la traspuesta: deshace las rotaciones (Rᵀ = R⁻¹), pero deja la escala sin invertir. N = (M⁻¹)ᵀ: hay que invertir además de trasponer.
practice-normal-mistake-order = Eso es R₂·S⁻¹·R₁: los factores en el orden equivocado. N = R₁·S⁻¹·R₂, en el mismo orden que M = R₁·S·R₂ (invertir invierte el orden y trasponer lo vuelve a invertir).
practice-normal-mistake-rotations = Eso es R₁ᵀ·S⁻¹·R₂ᵀ: también se invirtieron las rotaciones. En N se quedan como están, porque (R⁻¹)ᵀ = R; solo se invierte S.
# $multiple: e.g. −(M⁻¹)ᵀ; $mirror: yes when det M < 0
practice-normal-negative = Tu N es { $multiple }, un múltiplo negativo: todas las normales apuntan hacia dentro, así que las caras iluminadas se oscurecen. Solo sirven los múltiplos positivos{ $mirror ->
    [yes] {" "}(aquí det M < 0: la matriz de cofactores det M·(M⁻¹)ᵀ tiene exactamente este error de signo).
   *[no] .
}
# $multiple: the multiple of N the other entries fit, or none (N itself)
practice-normal-sign = Hay un signo mal: en la { $cell } debería ir { $value }{ $multiple ->
    [none] {""}
   *[other] {" "}(tus demás elementos son { $multiple })
} y has escrito { $typed }. El resto está bien.
# $against: the multiple of N most entries fit, or none (N itself); $entries: practice-entry-off notes
practice-normal-off = No es un múltiplo positivo de N = (M⁻¹)ᵀ{ $against ->
    [none] {""}
   *[other] {" "}(comparado con { $against }, el múltiplo al que se ajustan la mayoría de tus elementos)
}: { $entries }.
practice-normal-pattern = N tiene sus elementos distintos de cero en los mismos sitios que M.

## Predict the highlight: click where (ĥ·n̂)^s peaks on a sphere drawn without its specular term.

practice-highlight-title = Predice el brillo
# The lecture's slides the exercise practises
practice-highlight-practises = Reflexión especular: el exponente de brillo y el vector medio ĥ
# Where the light is: $vertical above, below or none; $horizontal right, left or none
practice-highlight-where = { $vertical ->
    [above] { $horizontal ->
        [right] arriba a la derecha de
        [left] arriba a la izquierda de
       *[none] encima de
    }
    [below] { $horizontal ->
        [right] abajo a la derecha de
        [left] abajo a la izquierda de
       *[none] debajo de
    }
   *[none] { $horizontal ->
        [right] a la derecha de
        [left] a la izquierda de
       *[none] {""}
    }
} la esfera y delante de ella, del lado del observador
# Which way a point lies from another on the picture: $vertical up, down or none; $horizontal right, left or none
practice-highlight-way = { $vertical ->
    [up] { $horizontal ->
        [right] arriba a la derecha
        [left] arriba a la izquierda
       *[none] arriba
    }
    [down] { $horizontal ->
        [right] abajo a la derecha
        [left] abajo a la izquierda
       *[none] abajo
    }
   *[none] { $horizontal ->
       *[right] a la derecha
        [left] a la izquierda
        [none] {""}
    }
}
# $where: practice-highlight-where; $light: l̂, e.g. (0.6, 0.48, 0.64); $distance: the camera's; $shininess: s
practice-highlight-prompt = Una esfera de radio 1 está iluminada por una luz direccional, { $where }: l̂ = { $light } en coordenadas del ojo, la dirección hacia la luz. El observador está en la cámara: en coordenadas del ojo, el ojo está en el origen mirando hacia −z, y el centro de la esfera está en (0, 0, −{ $distance }). El exponente de brillo del material es s = { $shininess }.
practice-highlight-prompt-click = La imagen muestra solo I_a + I_d, los términos ambiental y difuso: el término especular está apagado. Haz clic donde el brillo I_s = max(ĥ·n̂, 0)^s·l_s·m_s será más intenso.
practice-highlight-form = Haz clic en el punto más intenso del brillo
practice-highlight-hint-1 = El brillo es más intenso donde ĥ·n̂ es mayor, con ĥ = normalize(l̂ + v̂): donde n̂ apunta en la dirección de ĥ. El exponente de brillo s solo hace el brillo más pequeño o más grande; no lo mueve.
practice-highlight-hint-2 = ĥ está a medio camino entre l̂ (hacia la luz) y v̂ (hacia el ojo). El punto más claro de esta imagen está donde n̂ = l̂; el centro del disco, donde n̂ apunta al ojo. El brillo está entre los dos, no en el punto más claro.
# $half: ĥ without perspective; $way: practice-highlight-way; $share: how far out, e.g. 0.4
practice-highlight-hint-3 = Cerca de la esfera v̂ ≈ (0, 0, 1), así que ĥ ≈ normalize(l̂ + (0, 0, 1)) = { $half }: el brillo está donde n̂ = ĥ, { $way } respecto al centro del disco, a unos { $share } del camino del centro al borde.
practice-highlight-solution-picture = La misma esfera con el término especular encendido
practice-highlight-solution-mark = máximo de (ĥ·n̂)^s
# $p, $n, $v, $h: vectors at the maximum; $value: ĥ·n̂ there; $x, $y: its pixel
practice-highlight-solution-maximum = En el máximo, p_eye = { $p }, n̂ = { $n } y v̂ = normalize(−p_eye) = { $v }, así que ĥ = normalize(l̂ + v̂) = { $h } y ĥ·n̂ = { $value }: ahí n̂ = ĥ, el punto donde la esfera refleja la luz hacia el ojo, y en cualquier otro sitio ĥ·n̂ < 1. (v̂ = normalize(−p_eye) cambia a lo largo de la esfera, y ĥ con él). Está en ({ $x }, { $y }) en la imagen, en píxeles desde la esquina superior izquierda.
# $x, $y: the diffuse maximum's pixel; $distance: from the highlight, in pixels; $centreX, $centreY: the disc's centre
practice-highlight-solution-diffuse = El término difuso es máximo donde n̂ = l̂, en ({ $x }, { $y }): a { $distance } px del brillo. El brillo está entre ese punto y el centro del disco ({ $centreX }, { $centreY }), donde n̂ mira al ojo, porque ĥ está a medio camino entre l̂ y v̂.
practice-highlight-damaged = No se pudo comprobar este clic.
practice-damaged-open-again = No se pudo leer el ejercicio: vuelve a abrirlo.
practice-highlight-click = Haz clic en un punto de la imagen.
# $coordinate: x or y; $given: what the answer had, or missing
practice-highlight-click-not-a-number = La { $coordinate } del clic no es un número de píxeles ({ $given ->
    [missing] falta
   *[other] { $given }
}): haz clic en un punto de la imagen.
# $radius: in pixels; $share: practice-highlight-share, or the tour's predict-highlight-share
practice-highlight-within = a { $radius } px como mucho, { $share }
practice-highlight-share = el 8 % de la imagen
# $away: the click's distance from the maximum, in pixels
practice-highlight-off-sphere = Ese clic está fuera de la esfera: el brillo está en la superficie de la esfera, donde ĥ·n̂ es mayor. Tu clic está a { $away } px de él; haz clic sobre la esfera.
# $within: practice-highlight-within
practice-highlight-right = Tu clic está a { $away } px del máximo de (ĥ·n̂)^s en ({ $x }, { $y }) ({ $within }).
practice-highlight-far = Tu clic está a { $away } px del máximo de (ĥ·n̂)^s (debe estar { $within }).
practice-highlight-diffuse = Ese es el máximo difuso, donde n̂ mira a la luz y l̂·n̂ es mayor: el punto más claro de la imagen. El brillo está donde n̂ mira hacia ĥ = normalize(l̂ + v̂), a medio camino entre la luz y el ojo: entre el punto más claro y el centro del disco.
# $mirror: centre (through the disc's centre), left-right or up-down (swapped)
practice-highlight-mirror = Esa es la imagen reflejada del brillo ({ $mirror ->
    [centre] reflejada respecto al centro del disco
    [left-right] izquierda y derecha intercambiadas
   *[up-down] arriba y abajo intercambiados
}): el brillo está en el lado de la esfera que mira a la luz, el mismo lado que el punto más claro de la imagen.
# $way: practice-highlight-way, from the click to the maximum
practice-highlight-way-off = El máximo está { $way } de tu clic. ĥ = normalize(l̂ + v̂) está a medio camino entre la luz y el ojo, así que el brillo está entre el punto más claro de la imagen (n̂ = l̂) y el centro del disco (n̂ hacia el ojo).

## Which picture is right? The same object lit with N, and with the normals transformed wrongly.

practice-which-title = ¿Qué imagen es correcta?
# The lecture's slides the exercise practises
practice-which-practises = Transformar normales; Presentación de la matriz normal N; ¿Por qué, oh, por qué?
practice-which-form = ¿Qué imagen está bien iluminada?
# Where the light is on the picture: $vertical upper, lower or none; $side left or right
practice-which-light = { $vertical ->
    [upper] arriba a la { $side ->
        [left] izquierda
       *[right] derecha
    }
    [lower] abajo a la { $side ->
        [left] izquierda
       *[right] derecha
    }
   *[none] la { $side ->
        [left] izquierda
       *[right] derecha
    }
}
# One turn of the model transform: $angle e.g. 30°; $axis x, y or z
practice-which-turn = un giro de { $angle } alrededor del eje { $axis }
# The turns, in the order they act: $count 1 to 3; $first, $second, $third: practice-which-turn
practice-which-turns = { $count ->
    [1] { $first }
    [2] { $first } y luego { $second }
   *[other] { $first }, luego { $second } y luego { $third }
}
# The model transform: $scale the scale, e.g. (1.5, 0.6, 1), or none; $turns practice-which-turns, or none
practice-which-transform = { $scale ->
    [none] con { $turns }
   *[other] { $turns ->
        [none] con una escala de { $scale }
       *[other] con una escala de { $scale } y después { $turns }
    }
}
# $mesh: sphere, torus, teapot or letter-f; $transform: practice-which-transform; $count: 2 or 3 pictures;
# $light: practice-which-light; $direction: the direction toward the light, e.g. (−2, 1, 2)
practice-which-prompt = { $count ->
    [2] Dos veces
   *[other] Tres veces
} { $mesh ->
    [sphere] la misma esfera
    [torus] el mismo toro
    [teapot] la misma tetera
   *[letter-f] la misma letra F
}, { $transform }. Una luz direccional ilumina el objeto desde { $light } y desde delante (la dirección hacia ella es { $direction }); la cámara lo mira de frente.
practice-which-prompt-question = Cada imagen transforma las normales a coordenadas del ojo a su manera, y solo una lo hace con la matriz normal N = (M⁻¹)ᵀ. ¿Qué imagen está bien iluminada?
practice-which-hint-light = Busca primero la luz: ilumina desde { $light } y desde delante. En la imagen correcta, las partes de la superficie que miran hacia { $light } son las claras, y el brillo está en ese lado.
practice-which-hint-stretch = El objeto está estirado. Sus normales deben seguir perpendiculares a su superficie: donde la escala aplana la superficie, giran hacia el eje encogido, así que el brillo y el borde entre luz y sombra quedan donde una normal de la forma estirada mira a la luz, no arrastrados a lo largo del estiramiento.
practice-which-hint-turn = El objeto está muy girado. Sus normales deben girar con él: el lado de la superficie que ahora mira a la luz es el iluminado, sea cual sea el lado que era antes del giro. Una imagen cuya zona iluminada no tiene en cuenta dónde está la luz tiene normales que nunca se giraron.
practice-which-hint-mirror = El objeto está reflejado (una escala de −1): su superficie sigue iluminada por la misma luz, desde el mismo lado. Una imagen cuyo lado hacia la luz está oscuro y cuyo lado opuesto está iluminado tiene las normales apuntando hacia dentro.
# $giveaways: practice-which-giveaway-* clauses, one per wrong picture
practice-which-hint-rule-out = Descarta las incorrectas: { $giveaways } la que queda está iluminada con N.
practice-which-giveaway-naive = una imagen cuyo brillo y cuyo borde entre luz y sombra se arrastran a lo largo del eje estirado tiene las normales transformadas con M;
practice-which-giveaway-object = una imagen cuyo lado claro no mira a la luz tiene las normales sin salir del espacio del objeto;
practice-which-giveaway-unsigned = una imagen cuyo lado hacia la luz está oscuro, y cuyo lado opuesto está iluminado, tiene las normales vueltas hacia dentro;
# $label: the picture's letter
practice-which-right-is = { $label } es la correcta.
# $inward: yes when a picture has its normals turned inward
practice-which-error-views = Las vistas del error de la normal de abajo colorean cada píxel según el ángulo entre la normal que usó la imagen y la correcta, N·n: azul oscuro es 0° (la normal correcta), luego violeta (unos 22°), rosa (45°), naranja (unos 67°) y amarillo pálido a 90° o más.{ $inward ->
    [yes] {" "}Una normal vuelta hacia dentro está desviada 180°, así que también es amarillo pálido.
   *[no] {""}
}
practice-which-error-right = { $label }, el error de la normal: 0° en todas partes (la propia N)
# $normals: how the picture's normals were transformed: naive, object or unsigned
practice-which-error-wrong = { $label }, el error de la normal ({ $normals ->
    [naive] normales por M
    [object] normales en el espacio del objeto
   *[unsigned] N sin el signo de det M
})
practice-which-matrices = M es el bloque 3×3 superior izquierdo de la matriz modelo-vista (aquí la cámara no gira, así que es el de la transformación del modelo). N = (M⁻¹)ᵀ:
# $scale: the scale; $inverse: its reciprocals
practice-which-point-stretched = M escala por { $scale } y N por el inverso, { $inverse }, a lo largo de los mismos ejes girados (M = R₁·S·R₂, N = R₁·S⁻¹·R₂): N ≠ M, y M inclina las normales fuera de la superficie.
practice-which-point-rotation = Sin una escala no uniforme, M es una rotación (por un reflejo o una escala uniforme), y N = (M⁻¹)ᵀ = M: las normales giran exactamente como el objeto.
practice-which-point-object = Los giros están en M y en N: las normales que se quedan en el espacio del objeto se los pierden.
practice-which-point-mirror = det M = { $det } < 0: el reflejo. N = (M⁻¹)ᵀ conserva ese signo; calcular N como la matriz de cofactores de M sin el signo de det M vuelve todas las normales hacia dentro.
# $label: the picture's name, starting the sentence (A, or predict-half-left-start); $light: practice-which-light
practice-which-explain-correct = { $label } transforma las normales con N = (M⁻¹)ᵀ: siguen perpendiculares a la superficie transformada, así que el lado que mira a la luz ({ $light }) está iluminado y el brillo queda donde la superficie mira a medio camino entre la luz y el ojo.
practice-which-explain-naive = { $label } transforma las normales con la propia M: con la escala no uniforme { $scale }, M las inclina hacia el eje estirado, así que dejan de ser perpendiculares a la superficie, y el sombreado y el brillo se deslizan a lo largo del estiramiento. N = (M⁻¹)ᵀ las escala por el inverso, { $inverse }, que las inclina hacia el otro lado, de vuelta a la perpendicular.
practice-which-explain-object = { $label } usa las normales del objeto como si fueran del espacio del ojo: nunca se giran, así que la iluminación gira con el objeto; la zona iluminada se queda en la misma parte de la superficie gire como gire el objeto, como si la luz estuviera fijada al objeto, en lugar de mirar a la luz ({ $light }).
practice-which-explain-unsigned = { $label } usa N sin el signo de det M: el reflejo hace det M = { $det } < 0, y al quitar su signo las normales apuntan hacia dentro, así que el lado que mira a la luz ({ $light }) está oscuro y el lado opuesto, iluminado.
# The pictures' names for a message: $count of them; $list all but the last, joined by commas; $last the last
practice-which-labels = { $count ->
    [1] { $last }
   *[other] { $list } o { $last }
}
# $labels: practice-which-labels, or none
practice-which-pick = Elige una de las imágenes{ $labels ->
    [none] {""}
   *[other] : { $labels }
}.
practice-which-not-a-choice = La respuesta no es la elección de una imagen.
# $type: the answer's type (matrix, rgb, point…), or typed
practice-which-not-typed = Este ejercicio se responde eligiendo una imagen, no con { $type ->
    [typed] una respuesta escrita
   *[other] una respuesta de tipo «{ $type }»
}.
practice-which-none-chosen = No se ha elegido ninguna imagen.
# $id: what the answer named
practice-which-no-picture = No hay ninguna imagen «{ $id }».
# $why: the picture's explanation (practice-which-explain-*)
practice-which-not = No es { $label }: { $why }

## Light a pixel by hand: the lighting equation at one surface point, channel by channel.

practice-light-title = Ilumina un píxel a mano
# The lecture's slides the exercise practises
practice-light-practises = Ecuación de iluminación de Phong; reflexión ambiental, difusa y especular
# A colour channel, named in the parser's messages (capitalized there)
practice-light-channel-r = canal R (rojo)
practice-light-channel-g = canal G (verde)
practice-light-channel-b = canal B (azul)
# $count: the lights, 1 or 2
practice-light-prompt = El inspector de píxeles se ha detenido en un punto de la superficie. Todo está en coordenadas del ojo (el ojo en el origen, mirando hacia −z); { $count ->
    [one] una luz direccional ilumina el punto, y l̂₁ es el vector unitario hacia ella
   *[other] dos luces direccionales iluminan el punto, y l̂₁, l̂₂ son los vectores unitarios hacia ellas
}. Calcula el color I que escribe el shader, canal por canal.
# The given vectors' labels: _a, _d, _s, _eye are written as subscripts, ^s as an exponent
practice-light-label-point = p_eye (el punto de la superficie)
practice-light-label-normal = n̂ (la normal unitaria)
practice-light-label-view = v̂ = normalize(−p_eye) (hacia el ojo)
# $sub: the light's subscript (₁, ₂); $light: its number
practice-light-label-light = l̂{ $sub } (hacia la luz { $light })
practice-light-label-ambient = l_a,{ $light } (ambiental de la luz { $light })
practice-light-label-diffuse = l_d,{ $light } (difuso de la luz { $light })
practice-light-label-specular = l_s,{ $light } (especular de la luz { $light })
practice-light-label-global-ambient = g_a (luz ambiental global)
practice-light-label-material-ambient = m_a (material, ambiental)
practice-light-label-material-diffuse = m_d (material, difuso)
practice-light-label-material-specular = m_s (material, especular)
practice-light-label-shininess = s (exponente de brillo)
practice-light-equation = I = g_a + Σ l_a,i·m_a + Σ max(l̂_i·n̂, 0)·l_d,i·m_d + Σ [l̂_i·n̂ > 0]·max(ĥ_i·n̂, 0)^s·l_s,i·m_s, con ĥ_i = normalize(l̂_i + v̂). Los colores se multiplican canal por canal; [l̂_i·n̂ > 0] vale 1 cuando la luz i está delante de la superficie y 0 si no; I se limita a [0, 1] en cada canal.
# $tolerance: on 0–1; $tolerance255: on 0–255
practice-light-typing = Escribe I como tres números en la escala 0–1 (con 2 decimales) o en la escala 0–255 (números enteros). Cada canal se acepta con un margen de ±{ $tolerance } (±{ $tolerance255 } en 0–255): por el redondeo y los resultados intermedios redondeados a mano.
practice-light-hint-1 = Ve luz por luz: primero l̂·n̂ (¿está la luz delante de la superficie?), luego ĥ = normalize(l̂ + v̂) y ĥ·n̂, luego (ĥ·n̂)^s. Solo entonces multiplica los colores, canal por canal.
# $length: |l̂₁ + v̂|
practice-light-hint-2 = Una luz detrás de la superficie (l̂·n̂ ≤ 0) solo aporta su término ambiental l_a·m_a: max(l̂·n̂, 0) = 0 y la puerta [l̂·n̂ > 0] = 0. Cada luz aporta l_a·m_a, y g_a se suma una vez. Normaliza l̂ + v̂: aquí |l̂₁ + v̂| = { $length }.
# Light 1's numbers: $ln l̂₁·n̂, $h ĥ₁, $hn ĥ₁·n̂, $s the shininess, $power (ĥ₁·n̂)^s
practice-light-hint-3 = Para la luz 1: l̂₁·n̂ = { $ln }, ĥ₁ = { $h }, ĥ₁·n̂ = { $hn }, (ĥ₁·n̂)^{ $s } = { $power }. Suma I_a, I_d e I_s por canal y luego limita cada canal a [0, 1].
# A light in front: $ambient, $diffuse, $specular what it adds, per channel
practice-light-solution-front = Luz { $light }: l̂{ $sub }·n̂ = { $ln } > 0, así que ilumina el punto. |l̂{ $sub } + v̂| = { $length }, ĥ{ $sub }·n̂ = { $hn }, (ĥ{ $sub }·n̂)^{ $s } = { $power }. Aporta l_a,{ $light }·m_a = { $ambient }, { $ln }·l_d,{ $light }·m_d = { $diffuse } y { $power }·l_s,{ $light }·m_s = { $specular }.
practice-light-solution-behind = Luz { $light }: l̂{ $sub }·n̂ = { $ln } ≤ 0, la luz está detrás de la superficie: max(l̂{ $sub }·n̂, 0) = 0 y la puerta [l̂{ $sub }·n̂ > 0] = 0, así que no aporta término difuso ni especular, valga lo que valga ĥ{ $sub }·n̂ = { $hn }. Aun así aporta su término ambiental l_a,{ $light }·m_a = { $ambient }.
# $over: the channels above 1, e.g. R = 1.0425; $count: how many
practice-light-solution-clamp = El límite: { $over } { $count ->
    [one] supera 1, así que pasa
   *[other] superan 1, así que pasan
} a valer 1; I = clamp(I_a + I_d + I_s, 0, 1) por canal.
practice-light-solution-no-clamp = El límite: todos los canales ya están en [0, 1], así que clamp(I_a + I_d + I_s, 0, 1) no cambia nada.
practice-light-mistake-unnormalized-h = Esa es la respuesta con un normalize olvidado: ĥ = l̂ + v̂ sin normalizar. Aquí |l̂{ $sub } + v̂| = { $length }, no 1, así que (l̂{ $sub } + v̂)·n̂ = { $unnormalized } no es ĥ·n̂ = { $hn }. ĥ = normalize(l̂ + v̂) = (l̂ + v̂)/|l̂ + v̂|.
practice-light-mistake-no-gate = Eso cuenta el brillo de la luz { $light }, pero la luz { $light } está detrás de la superficie: l̂{ $sub }·n̂ = { $ln } < 0. La puerta [l̂·n̂ > 0] anula su término especular aunque ĥ{ $sub }·n̂ = { $hn } > 0: una luz detrás de la superficie no produce brillo.
practice-light-mistake-pow-before-clamp = Eso eleva ĥ{ $sub }·n̂ = { $hn } a la potencia s = { $s } antes de limitar (y sin la puerta): ({ $hn })^{ $s } = { $power }. El factor es max(ĥ·n̂, 0)^s, limitado primero, así que un ĥ·n̂ negativo da 0; y la luz { $light } está detrás de la superficie (l̂{ $sub }·n̂ = { $ln } < 0), así que la puerta [l̂·n̂ > 0] la anula de todos modos.
# $ambient: g_a, e.g. (0.1, 0.1, 0.2)
practice-light-mistake-no-global-ambient = Eso deja fuera la luz ambiental global g_a = { $ambient }: un término ambiental olvidado. I_a = g_a + Σ l_a·m_a, y g_a se suma una vez, haya las luces que haya.
practice-light-mistake-no-light-ambient = Eso deja fuera los colores ambientales de las luces: un término ambiental olvidado. I_a = g_a + Σ l_a·m_a: cada luz aporta l_a·m_a, incluso una detrás de la superficie.
practice-light-mistake-no-diffuse-max = Eso toma el término difuso sin su max(·, 0): l̂{ $sub }·n̂ = { $ln } es negativo, y un término difuso negativo oscurece el punto. El término difuso es max(l̂·n̂, 0)·l_d·m_d: una luz detrás de la superficie aporta 0, nunca menos.
practice-light-mistake-s-as-factor = Eso usa s como factor en lugar de como exponente: el factor especular es (ĥ·n̂)^s, ĥ·n̂ multiplicado por sí mismo s = { $s } veces, no s·(ĥ·n̂).
# $channel: R, G or B; $sum: its sum before the clamp
practice-light-sums = { $channel } suma { $sum }
# $over: practice-light-sums, joined by commas; $count: how many
practice-light-mistake-no-clamp = Esa es la suma antes del límite final: { $over }. I se limita a [0, 1] por canal (un píxel no puede ser más claro que 1), así que { $count ->
    [one] ese canal vale
   *[other] esos canales valen
} 1.
# $rv: r̂₁·v̂; $hn: ĥ₁·n̂
practice-light-mistake-phong-r = Eso usa el vector reflejado r̂ = 2(n̂·l̂)n̂ − l̂ y (r̂·v̂)^s, el modelo de Phong (r̂₁·v̂ = { $rv }). La ecuación de esta página es Blinn-Phong: el vector medio ĥ = normalize(l̂ + v̂) y (ĥ·n̂)^s (ĥ₁·n̂ = { $hn }).
# $one: I on 0–1; $full: I on 0–255
practice-light-shown = I = { $one } en 0–1, { $full } en 0–255.
practice-light-accepted = Cada canal se acepta con un margen de ±{ $tolerance } respecto a I (±{ $tolerance255 } en 0–255).
practice-light-damaged = No se pudo comprobar esta respuesta.
practice-light-three-channels = Escribe I como tres canales, R, G y B.
practice-light-too-many = Escribe tres canales, R, G y B, no { $count }.
practice-light-choose-scale = Elige la escala: 0–1 o 0–255.
# $error: the first thing that could not be read
practice-light-fix-first = Corrige primero la respuesta: { $error }
practice-light-meant-255 = Son los números correctos en la escala 0–255, pero está elegida la escala 0–1, donde ningún canal supera 1: ¿querías decir 0–255? Elige esa escala o divide entre 255.
practice-light-meant-255-wrong = Son números en la escala 0–255 con 0–1 elegida (¿querías decir 0–255?), y ni siquiera en 0–255 son I.
practice-light-meant-1 = Son los números correctos en la escala 0–1, pero está elegida la escala 0–255: ¿querías decir 0–1? Elige esa escala o multiplica por 255.
practice-light-not-i = No es I.
# Channels named together: $count 1 to 3; $first, $second, $third: R, G or B
practice-light-channels = { $count ->
    [1] { $first }
    [2] { $first } y { $second }
   *[other] { $first }, { $second } y { $third }
}
# $off: practice-light-channels that are off, $offCount how many; $right: those right, or none; $rightCount
practice-light-off = No es I: { $off } { $offCount ->
    [one] no está bien
   *[other] no están bien
}{ $right ->
    [none] {""}
   *[other] , { $right } sí
}; cada canal debe estar a ±{ $tolerance } de I como mucho (±{ $tolerance255 } en 0–255).
practice-light-above-1 = Un canal por encima de 1 no puede estar en la escala 0–1: I se limita a [0, 1]. ¿O querías decir 0–255?
practice-light-negative = Ningún canal es negativo: cada término de I es 0 o más, e I se limita a [0, 1].
practice-light-above-255 = Ningún canal supera 255: I se limita a [0, 1], que es 0–255.
practice-light-check-each = Revisa l̂·n̂, ĥ = normalize(l̂ + v̂) y (ĥ·n̂)^s de cada luz, y las pistas.
