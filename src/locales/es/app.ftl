## Los mensajes de la página: lo que un enlace, un script o un valor escrito pidió y la página no pudo hacer
## tal cual (la lista de mensajes bajo la imagen), el recuadro de error, los avisos, los errores de un archivo OBJ.
## Un $path es el lugar de un campo en el JSON de la escena (state.material.shininess): se deja tal cual.

## Enlaces (el hash y la query de la dirección). «URL:» abre cada mensaje sobre la dirección.

app-url-message = URL: { $message }
app-url-too-long = URL: el hash tiene { $length } caracteres, más que el límite de { $max }; se ignoró y se cargó el preset «{ $preset }»
    .problem = el hash tiene { $length } caracteres, más que el límite de { $max }
app-url-unknown-parameter = URL: parámetro desconocido «{ $key }», ignorado
app-url-repeated = URL: { $key }: aparece más de una vez; se usó el primero
app-url-step-unknown = URL: step: «{ $step }» no es un paso del recorrido (del 1 al { $count }); se cargó el paso 1
    .problem = step: «{ $step }» no es un paso del recorrido (del 1 al { $count })
app-url-step-unknown-old = URL: step: «{ $step }» no es un paso del recorrido (del 1 al { $count }); se cargó el paso 1 (un enlace sin v={ $current } cuenta los pasos como el formato de enlace { $version })
    .problem = step: «{ $step }» no es un paso del recorrido (del 1 al { $count })
app-url-step-ignored = URL: step: ignorado, porque el enlace nombra un preset
app-url-preset-unknown = URL: preset: preset desconocido «{ $preset }»; se cargó «{ $loaded }» (presets: { $presets })
    .problem = preset: preset desconocido «{ $preset }»
app-url-state-cut = URL: state: no se pudo leer: el enlace se cortó en medio (termina en «{ $escape }»); se muestra el paso «{ $base }» sin él. Vuelve a copiar el enlace completo para obtener la escena modificada.
    .problem = state: no se pudo leer: el enlace se cortó en medio (termina en «{ $escape }»)
app-url-state-escape = URL: state: no se pudo leer: «{ $escape }» no es un escape % válido; se muestra el paso «{ $base }» sin él
    .problem = state: no se pudo leer: «{ $escape }» no es un escape % válido
app-url-state-json = URL: state: no es JSON válido (¿se cortó el enlace?); se muestra el paso «{ $base }» sin él
    .problem = state: no es JSON válido (¿se cortó el enlace?)
app-url-state-file = URL: state.mesh.kind: { $message }
app-file-not-in-link = un archivo abierto no va en el enlace; el enlace muestra esta escena con la malla del paso «{ $base }» ({ $kind })
app-url-version-repeated = URL: v: aparece { $count } veces ({ $values }); se usó el primero
app-url-version-invalid = URL: v: «{ $text }» no es una versión del formato de enlace (un número entero desde 1); el enlace se lee como formato { $version }
app-url-version-newer = URL: v: este enlace se hizo con una versión más nueva de la página (formato de enlace { $version }; esta página lee hasta el { $current }): muestra la escena más parecida que puede
app-url-migrated = URL: { $message } (formato de enlace { $version })

## Los campos de la escena comprobados. $got, $kept: un valor como lo escribe JSON, o un mensaje app-value-.

app-state-no-file = state.mesh.kind: no hay ningún archivo OBJ abierto (abre uno con el botón de archivo o arrástralo a la página); se mantiene { $kept }
app-state-more = { $count ->
    [one] … y { $shown } problema más
   *[other] … y { $shown } problemas más
}
app-state-expected-numbers = { $path }: se esperaban { $count } números, llegó { $got }; se mantiene { $kept }
app-state-expected-one-of = { $path }: se esperaba uno de { $values }, llegó { $got }; se mantiene { $kept }
app-state-expected-boolean = { $path }: se esperaba true o false, llegó { $got }; se mantiene { $kept }
app-state-expected-object = { $path }: se esperaba un objeto, llegó { $got }; se mantienen los valores actuales
app-state-unknown-field = { $path }: campo desconocido «{ $key }», ignorado
app-state-expected-list = { $path }: se esperaba una lista, llegó { $got }; se mantiene la lista actual
app-state-too-many = { $path }: como mucho { $max } entradas, llegaron { $count }; se usan las primeras { $max }
app-state-not-number = { $path }: se esperaba un número del { $min } al { $max }, llegó { $got }; se mantiene { $kept }
app-state-outside = { $path }: { $value } está fuera del intervalo de { $min } a { $max }; se limitó a { $set }
app-state-not-whole = { $path }: se esperaba un número entero, llegó { $value }; se redondeó a { $set }
app-control-not-number = { $name }: { $got } no es un número de { $min } a { $max }; se mantiene { $kept }
app-control-not-number-typed = { $name }: { $got } no es un número de { $min } a { $max }; se mantiene { $kept }. Escribe cifras, con coma para los decimales (1,5).
app-control-outside = { $name }: { $value } está fuera de { $min }…{ $max }; se fijó en { $set }
app-control-not-whole = { $name }: { $value } no es un número entero; se redondeó a { $set }
app-value-list = { $count ->
    [one] una lista de { $shown } elemento
   *[other] una lista de { $shown } elementos
}
app-value-object = un objeto
app-value-kind = { $kind ->
    [function] una función
    [symbol] un símbolo
    [bigint] un BigInt
    [string] una cadena
   *[other] un valor de tipo { $kind }
}

## Un archivo OBJ que alguien abrió: qué tiene de malo.

app-obj-empty = el archivo está vacío
app-obj-binary = el archivo es binario, no texto OBJ
app-obj-not-utf8 = el archivo es binario, no texto OBJ (no es UTF-8)
app-obj-not-obj-line = esto no es texto OBJ (la línea { $line } empieza por «{ $keyword }»)
app-obj-not-obj = esto no es texto OBJ (no hay líneas v ni f)
app-obj-three-numbers = línea { $line }: «{ $keyword }» necesita tres números
app-obj-not-number = línea { $line }: «{ $text }» no es un número
app-obj-too-far = línea { $line }: la coordenada { $text } está más allá de ±{ $max }
app-obj-not-index = línea { $line }: «{ $text }» no es un índice de { $what ->
    [vertex] vértice
   *[normal] normal
}
app-obj-index-range = línea { $line }: el índice de { $what ->
    [vertex] vértice
   *[normal] normal
} { $index } está fuera de rango (hay { $count } hasta ahora)
app-obj-face-corners = línea { $line }: una cara necesita al menos tres esquinas
app-obj-too-many = el archivo tiene más de { $max } triángulos, el límite
app-obj-no-faces = el archivo no tiene caras
app-obj-no-size = las caras no tienen tamaño (todos los vértices están en un punto)

## Los demás mensajes de la página.

app-url-size = URL: size: se esperaba un número entero de píxeles del { $min } al { $max }, llegó «{ $got }»; el lienzo sigue a la ventana
app-practice-not-loaded = Practicar: no se pudieron cargar los ejercicios ({ $error })
app-from = { $from ->
    [control] control
   *[other] { $from }
}: { $message }
app-highp = Esta GPU indica { $precision ->
    [0] ningún bit
   *[other] { $precision } bits
} de precisión highp de coma flotante en los fragment shaders (hacen falta 23): el brillo especular puede dibujarse mal.
app-context-lost = Se perdió el contexto WebGL; la imagen vuelve cuando el navegador lo restablezca.

## El recuadro de error, cuando la imagen no se puede dibujar en absoluto.

app-no-webgl2 = Esta página necesita WebGL2, y este navegador no lo ofrece.
app-no-webgl2-help = Usa una versión actual de Chrome, Edge, Firefox o Safari, y comprueba que la aceleración por hardware (o WebGL) no esté desactivada en su configuración.
app-fatal-shader-compile = El shader { $name } no se pudo compilar.
app-fatal-shader-link = El programa { $name } no se pudo enlazar.
app-fatal-drawing = Falló el dibujo: { $message }
app-worker-stopped = el worker de renderizado se detuvo ({ $error })
app-worker-error = un error
app-save-picture = Guardar imagen (PNG)
    .title = Un PNG de la imagen con el enlace de esta escena en sus metadatos: arrástralo a la página para volver a abrir la escena
app-save-picture-failed = imagen: no se pudo guardar la imagen ({ $error })
app-print-picture = La imagen: { $title }. { $caption }

## Las etiquetas de cada mitad en la vista dividida.

app-split-naive = M (ingenua)
app-split-fragment = por fragmento
app-split-vertex = por vértice (Gouraud)
app-split-lit = iluminada
app-split-normal-error = error de la normal θ
app-split-object-space = espacio del objeto (sin N)
