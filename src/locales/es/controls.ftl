## El panel de controles: secciones, controles, botones y lecturas; las leyendas y etiquetas de la imagen;
## los mensajes del archivo OBJ y de la imagen guardada; las etapas de M = R1·S·R2; reproducir, presentar, imprimir.

## Secciones

controls-section-scene = Escena
controls-section-object = Objeto
controls-section-normals = Normales y ejes
controls-section-transform = Transformación (MV = V·T·Rx·Ry·Rz·S·R₂)
controls-section-camera = Cámara (V)
controls-section-material = Material
controls-section-ambient = Luz ambiental global
controls-section-lights = Luces

controls-skip-to = Ir a:
    .aria-label = Ir a una sección
controls-skip-material = material
controls-skip-lights = luces
controls-skip-transform = transformación
controls-skip-camera = cámara

## Etiquetas de los controles y sus opciones (una nota entre paréntesis al final no entra en el
## nombre accesible: déjala entre paréntesis)

controls-scene-kind = escena
controls-scene-kind-single = un objeto
controls-scene-kind-arm = base y brazo (push/pop)
controls-mesh-kind = malla
controls-mesh-kind-sphere = esfera
controls-mesh-kind-cube = cubo
controls-mesh-kind-torus = toro
controls-mesh-kind-letter-f = letra F (asimétrica)
controls-mesh-kind-teapot = tetera de Utah
controls-mesh-kind-file = archivo OBJ abierto
controls-segments = segmentos
controls-shading = sombreado
controls-shading-fragment = por fragmento (sombreado de Phong)
controls-shading-vertex = por vértice (sombreado de Gouraud)
controls-term-ambient = ambiental
controls-term-diffuse = difuso
controls-term-specular = especular
controls-specular-model = especular
controls-specular-model-blinn = Blinn: (ĥ·n̂)^s, vector medio
controls-specular-model-phong = Phong: (r̂·v̂)^s, reflexión
controls-background = fondo
controls-background-theme = el del tema de la página
controls-background-light = gris claro
controls-background-dark = gris oscuro
controls-normal-matrix = normales transformadas por
controls-normal-matrix-correct = N = (M⁻¹)ᵀ (correcta)
controls-normal-matrix-naive = M (ingenua)
controls-normal-matrix-object = nada (espacio del objeto)
controls-output = imagen
controls-output-shaded = iluminada
controls-output-normal-error = error de la normal (grados)
controls-split = vista dividida
controls-split-none = desactivada: una sola imagen
controls-split-normal-matrix = N | M (ingenua)
controls-split-shading = por fragmento | por vértice
controls-split-specular = Blinn | Phong
controls-split-output = iluminada | error de la normal
controls-split-object-space = N | espacio del objeto
controls-show-normals = vectores normales:
controls-show-axes = ejes:
controls-show-lights = luces (arrastra un asa para mover su luz):
controls-show-tangents = argumento de la tangente en el punto inspeccionado (M·t, M·n, N·n, ⊥)
controls-translate = traslación T
controls-rotate = rotación R (grados)
controls-scale = escala S (pasando por 0 a negativo: aplanada, reflejada)
controls-pre-rotate = rotación R₂ antes de la escala (grados)
controls-arm-base = brazo: base°
controls-arm-elbow = brazo: articulación°
controls-camera-yaw = guiñada°
controls-camera-pitch = cabeceo°
controls-camera-distance = distancia
controls-material-ambient = ambiental
controls-material-diffuse = difuso
controls-material-specular = especular
controls-shininess = exponente de brillo
controls-global-ambient = luz ambiental global
controls-light-enabled = encendida
controls-light-type = tipo
controls-light-type-directional = direccional
controls-light-type-point = puntual
controls-light-position = posición (mundo; para una luz direccional, la dirección hacia la luz)
controls-light-ambient = ambiental
controls-light-diffuse = difuso
controls-light-specular = especular

## Nombres para lectores de pantalla y mensajes

controls-name-light = luz { $n } { $name }
controls-name-component = { $name }, { $component }
controls-name-symbol = { $symbol } ({ $words })
controls-component-red = rojo
controls-component-green = verde
controls-component-blue = azul
controls-value-name = { $name }, valor
controls-unit-degrees = { $value } grados
controls-reset =
    .aria-label = restablecer { $name }
    .title = Restablecer el valor de este paso (o haz doble clic en la etiqueta)

## Color

controls-color = color
controls-intensity = intensidad
controls-rgb = RGB
controls-color-name = { $name }, color
controls-intensity-name = { $name }, intensidad

## Botones

controls-reset-view = Restablecer la vista
controls-undo = ↶ Deshacer
    .title = Deshacer (Ctrl+Z)
controls-redo = ↷ Rehacer
    .title = Rehacer (Ctrl+Mayús+Z o Ctrl+Y)
controls-reset-all = Restablecer todo
    .title = Todos los controles vuelven al preajuste de este paso
controls-play = ▶ Reproducir
    .title = Haz que el objeto gire solo alrededor de su eje y, o detenlo (K)
controls-pause = ❚❚ Pausa
controls-leave-presentation = Salir (Esc)
controls-add-light = Añadir una luz
controls-remove-light = Quitar
    .aria-label = Quitar la luz { $n }
controls-light-summary = Luz { $n }

## El menú de pasos

controls-step = paso
controls-step-option = { $n }. { $title }
controls-step-changed = escena modificada (copia el enlace para conservarla)
controls-copy-link = Copiar enlace

## El archivo OBJ

controls-file-open = Abrir un archivo OBJ…
    .aria-label = Archivo OBJ que abrir
controls-file-hint = o suelta uno sobre la página; no se guarda en el enlace
controls-file-not-in-link = un archivo abierto no está en el enlace; el enlace muestra la escena con la malla propia del paso
controls-file-opened = archivo: se abrió { $name }: { $count ->
        [one] un triángulo
       *[other] { $triangles } triángulos
    }, { $normals ->
        [computed] normales calculadas (ponderadas por área)
       *[file] normales del archivo
    }; { $link }
controls-file-refused = archivo: { $name }: { $reason }; se mantiene la malla actual
controls-file-too-large = el archivo ocupa { $size } MB, por encima del límite de { $limit } MB

## La imagen guardada (un PNG con el enlace de la escena)

controls-picture-no-link = imagen: este PNG no contiene ningún enlace de escena (ningún texto «{ $keyword }»): solo lo tienen las imágenes guardadas con el botón «Guardar imagen» de esta página; la escena no cambia
controls-picture-no-scene = imagen: el enlace que contiene el PNG no lleva ninguna escena (#…); la escena no cambia
controls-picture-damaged = imagen: { $reason }; la escena no cambia

## Las leyendas de las líneas

controls-key-correct = N·n (correcta)
controls-key-naive = M·n (ingenua)
controls-key-axes = los del objeto, intensos; los del mundo, tenues; los del ojo, abajo a la izquierda
controls-overlay-key =
    .aria-label = Leyenda de las líneas de la imagen
controls-axis-letters =
    .aria-label = las letras de los ejes
controls-overlay-normals-correct = N·n: normales con N = (M⁻¹)ᵀ
controls-overlay-normals-naive = M·n: normales con la M ingenua
controls-overlay-axes-object = los ejes del objeto
controls-overlay-axes-world = los ejes del mundo (discontinuos)
controls-overlay-axes-eye = ejes del ojo (abajo a la izquierda)
controls-overlay-light-name = luz { $n }
controls-overlay-light = luz { $n } ({ $type ->
        [point] una luz puntual
       *[directional] su dirección
    })
controls-overlay-tangents = (⊥: la perpendicular propia de la superficie)
controls-overlay-arrows = los vectores del píxel
controls-split-labels =
    .aria-label = la vista dividida: la mitad izquierda y luego la derecha

## La curva del término especular en el inspector de píxeles


## La hoja impresa

controls-print-link = Esta escena: { $link }

## Las etapas de la derivación, M = R1·S·R2

controls-stages =
    .aria-label = Etapas de M = R1·S·R2
controls-stage-previous = ← Etapa anterior
controls-stage-next = Etapa siguiente →
controls-stage-object = Objeto
controls-stage-head = Etapa { $n } de { $count }: { $matrices }.
controls-stage-object-more = El objeto tal como se modeló{ $camera ->
        [turned] {" "}(las tablas de matrices lo muestran multiplicado por el giro V de la cámara)
       *[still] {""}
    }: sus normales son perpendiculares a sus caras.
controls-stage-r2-more = R2 = { $rotation } gira por igual la superficie y sus normales (una rotación es su propia N): siguen siendo perpendiculares.
controls-stage-flat-more = S = { $scale } aplana la superficie. S⁻¹ no existe: la página transforma las normales con la forma de cofactores cof(S) = { $cofactor }, que aun así da a la superficie plana su única normal.
controls-stage-scale-more = S = { $scale } { $mirrors ->
        [yes] refleja y escala
       *[no] escala
    } la superficie; las normales pasan por S⁻¹ = { $inverse }, que las mantiene perpendiculares a ella, mientras que M·n se inclina con el estiramiento.
controls-stage-r1-more = R1 = { $rotation }{ $camera ->
        [turned] {" "}(las tablas de matrices lo muestran multiplicado por el giro V de la cámara)
       *[still] {""}
    } gira la superficie estirada y, con ella, sus normales: { $normals ->
        [cofactor] la forma de cofactores
       *[inverse] la misma N que (M⁻¹)ᵀ
    }, en las tablas de matrices.
controls-stage-panel-note = Etapa { $n } de { $count } de la derivación: por ahora las tablas muestran M = { $matrix }; los factores que faltan son aquí la identidad, no los valores de los controles deslizantes.
controls-picture-reason = { $kind ->
    [signature] no es un archivo PNG (sus primeros bytes no son la firma PNG)
    [crc] el PNG está dañado (la suma de comprobación del bloque { $part } no coincide)
    [text] el texto { $part } del PNG está dañado
   *[short] el PNG está incompleto
}
