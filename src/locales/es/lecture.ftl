## Archivos de clase leídos de nuevo (src/lecture/format.js, pack.js, edit.js): qué falla en un documento.
## Los nombres de campo entre comillas ("format", "steps", title, controls.hidden) son los nombres JSON del
## archivo y se quedan como están en todos los idiomas.

# El título de una clase nueva, que se escribe en el documento
lecture-default-title = Mi clase
# El título de un documento de clase que no tiene ninguno
lecture-untitled = Una clase
# El título de un paso que no tiene ninguno, que se escribe en el documento
lecture-untitled-step = Paso sin título
# El título de un paso nuevo, antes de que la autora escriba uno
lecture-new-step = Un paso nuevo
# $size: un tamaño ya formateado, p. ej. 1,2
lecture-size-mb = { $size } MB
lecture-size-kb = { $size } kB

# Cómo llaman los mensajes a una clase cuando nada la nombra
lecture-name-default = la clase
lecture-name-kept = la clase guardada en este navegador
lecture-name-editing = la clase que se está editando
lecture-name-edit = clase
lecture-name-link = la clase del enlace
lecture-name-other-window = la clase de la otra ventana
# $name: el nombre del archivo, tal como lo dio quien lee
lecture-name-file = el archivo «{ $name }»
# $name: la dirección que dio ?lecture=
lecture-name-url = la clase «{ $name }»

# Cada mensaje sobre un documento: $name es uno de los mensajes lecture-name-…, $message lo que falla
lecture-read-about = { $name }: { $message }
# Un paso con errores: $number su número (1, 2, …), $title su título tal como está escrito, $message lo que falla
lecture-read-step = paso { $number } («{ $title }»): { $message }
lecture-read-step-untitled = paso { $number }: { $message }
# $size, $limit: tamaños como «10,0 MB»
lecture-read-too-big = ocupa { $size }, más que el límite de { $limit } para una clase; no se abrió
# $error: las palabras del propio navegador, en inglés
lecture-read-not-json = no es JSON ({ $error }); no se abrió. Una clase es el archivo .json que escribe «Guardar clase».
# $format: el nombre del formato, phong-lecture
lecture-read-not-lecture = no es una clase (un archivo de clase dice "format": "{ $format }"); no se abrió
# $version: lo que dice el archivo; $newest: el formato más reciente que lee esta página
lecture-read-bad-version = "version": { $version } no es una versión del formato de clase (de 1 a { $newest }); no se abrió
lecture-read-newer = se escribió con una versión más reciente de esta página (formato de clase { $version }; esta página lee los formatos de 1 a { $newest }); no se abrió. Ábrela en la página con la que se hizo, o actualiza esta.
# $field: el nombre de un campo del archivo
lecture-read-unknown-field = campo desconocido "{ $field }" ignorado
lecture-read-no-steps = no tiene lista "steps"; no se abrió
# $count: los pasos del archivo; $limit: el máximo que puede tener una clase
lecture-read-too-many-steps = tiene { $count } pasos, más que el límite de { $limit }; se abrieron los { $limit } primeros
lecture-read-no-step-opened = no tiene ningún paso que se pudiera abrir
# $field: el nombre del campo en el archivo; $kind: el tipo JSON encontrado (number, object, boolean)
lecture-read-not-text = { $field }: no es un texto ({ $kind }); ignorado
# $length: los caracteres del texto; $max: el máximo del campo
lecture-read-text-too-long = { $field }: { $length } caracteres, más que el límite de { $max }; se cortó ahí
lecture-read-rules-not-object = { $field }: no es un objeto con las listas "hidden" y "locked"; ignorado
lecture-read-rules-not-list = { $field }: no es una lista; ignorado
# $group: lo que dice el archivo; $groups: los nombres que puede usar un archivo
lecture-read-rules-unknown-group = { $field }: "{ $group }" no es uno de los controles de la página ({ $groups }); ignorado
# $key: el nombre de un campo dentro de $field
lecture-read-unknown-subfield = { $field }: campo desconocido "{ $key }" ignorado
lecture-read-step-not-object = no es un objeto; se omitió
lecture-read-scene-missing = scene: falta (la escena de un paso es el hash de un enlace, como "v=3&preset=lecture"); se omitió
# $reason: por qué la página no puede abrir el enlace de la escena
lecture-read-scene-bad = scene: { $reason }; se omitió
# $title: el título que se le dio en su lugar (lecture-untitled-step)
lecture-read-title-missing = title: falta; se llamó «{ $title }»
# $panel: lo que dice el archivo; $panels: los nombres que puede usar un archivo
lecture-read-bad-panel = panel: "{ $panel }" no es un panel ({ $panels }); ignorado
lecture-read-bad-values = values: solo se muestran rutas del estado de la escena (como "material.shininess"); se ignoraron las demás
# $activity: lo que dice el archivo; $activities: los nombres que puede usar un archivo
lecture-read-bad-activity = activity: "{ $activity }" no es una actividad ({ $activities }); ignorado
lecture-read-predict-unknown = activity: "predict" pregunta por un paso del recorrido integrado, tal como lo muestra su preset; ignorado

# $length: los caracteres del enlace; $max: el máximo que lleva un enlace
lecture-pack-too-long = tiene { $length } caracteres, más que los { $max } que lleva un enlace; no se abrió
lecture-pack-unreadable = no se pudo leer (¿se cortó o se modificó el enlace?); no se abrió. Pide el enlace de nuevo, o el archivo de la clase.

# Ediciones que el editor rechaza (src/lecture/edit.js). $max: caracteres
lecture-edit-too-big = este cambio haría la clase más larga que los { $max } caracteres que puede tener una clase; no se hizo
lecture-edit-not-made = el cambio no se hizo
lecture-edit-keeps-scene = el paso conserva su escena
# $number: el número de un paso, 1, 2, …
lecture-edit-no-step = no hay ningún paso { $number }
# $max: el máximo de pasos de una clase
lecture-edit-too-many = una clase tiene como máximo { $max } pasos; no se añadió ningún paso
# $field: lo que pidió el código
lecture-edit-no-field = un paso no tiene ningún campo "{ $field }" que el editor fije
lecture-edit-not-text = paso { $number }: { $field }: no es un texto; sin cambios
lecture-edit-bad-panel = paso { $number }: panel: "{ $panel }" no es un panel ({ $panels }); sin cambios
lecture-edit-title-not-text = title: no es un texto; sin cambios

## ?lecture= en la dirección (src/app/lectures.js). «URL: lecture:» nombra el parámetro de la dirección y
## se queda como está; $name es lecture-name-url.
lecture-url-no-draft = URL: lecture=draft: no se está editando ninguna clase en este navegador (un borrador vive en el navegador donde se creó); se mostró el recorrido integrado
lecture-url-empty = URL: lecture: { $name } está vacía (?lecture= espera la dirección del archivo .json de una clase junto a la página); se mostró el recorrido integrado
lecture-url-not-beside = URL: lecture: { $name } no es una dirección junto a la página: ?lecture= espera una dirección relativa como lectures/week3.json (o una clase empaquetada en el enlace); se mostró el recorrido integrado
lecture-url-from-file = URL: lecture: { $name } no se puede cargar desde una página abierta como archivo: ábrela con «Abrir clase»; se mostró el recorrido integrado
lecture-url-other-origin = URL: lecture: { $name } no está junto a la página; se mostró el recorrido integrado
# $error: las palabras del propio navegador, en inglés
lecture-url-fetch-failed = URL: lecture: { $name } no se pudo cargar ({ $error }); se mostró el recorrido integrado
lecture-url-not-found = URL: lecture: { $name } no se encontró (HTTP 404); se mostró el recorrido integrado
# $status: el estado HTTP del servidor, p. ej. 500
lecture-url-http-error = URL: lecture: { $name } no se pudo cargar (HTTP { $status }); se mostró el recorrido integrado
lecture-url-too-big = URL: lecture: { $name } ocupa { $size }, más que el límite de { $limit } para una clase; se mostró el recorrido integrado
# $message: lo que falla en el documento (lecture-read-about)
lecture-url-message = URL: lecture: { $message }
lecture-url-showed-tour = URL: lecture: se mostró el recorrido integrado

## «Tu clase»: el editor de clases en «Explorar» (src/ui/lecture-editor.js).

# Tras el título del panel: cuántos pasos tiene la clase
lecture-count = ({ $count ->
    [one] { $count } paso
   *[other] { $count } pasos
})
lecture-no-storage = este navegador no le da almacenamiento a la página
# $reason: por qué se negó el navegador, con sus propias palabras (a menudo en inglés)
lecture-storage-refused = clase: este navegador se negó a guardar el borrador ({ $reason }): guarda la clase en un archivo antes de salir de la página, o se perderá
lecture-playing-empty = La clase no tiene pasos: el recorrido muestra el recorrido integrado.
lecture-undone = Deshecho.
lecture-nothing-to-undo = No hay nada que deshacer.
lecture-redone = Rehecho.
lecture-nothing-to-redo = No hay nada que rehacer.
# $number: el número del paso nuevo, 1, 2, …
lecture-added = Escena añadida como paso { $number }.
# $from, $to: los números del paso antes y después, 1, 2, …
lecture-moved = Paso { $from } movido a { $to }.
# $title: el título del paso, tal como lo escribió la autora
lecture-deleted = Paso { $number } («{ $title }») eliminado: «Deshacer» lo recupera.
lecture-play-empty = La clase todavía no tiene pasos: primero añade como paso la escena de la página.
# $title: el título de la clase, tal como lo escribió la autora
lecture-playing = Reproduciendo «{ $title }» en el cuadro del recorrido: «Siguiente» y «Anterior» (o Av Pág y Re Pág) recorren los pasos.
lecture-builtin-again = El cuadro del recorrido vuelve a reproducir el recorrido integrado; tu clase se queda aquí.
# $file: el nombre del archivo guardado; ?lecture= es el parámetro de la dirección y se queda como está
lecture-saved = Guardada como { $file }: ponla junto a la página y ábrela con ?lecture={ $file }, o ábrela aquí con «Abrir clase…».
lecture-file-too-big = ocupa { $size }, más que el límite de { $limit } para una clase; no se leyó ni se abrió
# $error: las palabras del propio navegador, a menudo en inglés
lecture-file-unreadable = no se pudo leer ({ $error }); no se abrió
# $file: el nombre del archivo; $count: sus pasos; $replaced: yes si el editor tenía antes una clase
lecture-opened = { $replaced ->
    [yes] Se abrió { $file } ({ $count ->
        [one] { $count } paso
       *[other] { $count } pasos
    }); tu clase anterior está a un «Deshacer» de distancia (en «Tu clase»).
   *[no] Se abrió { $file } ({ $count ->
        [one] { $count } paso
       *[other] { $count } pasos
    }).
}
lecture-link-empty = La clase todavía no tiene pasos: no hay nada a lo que enlazar.
# $file: el nombre de archivo que le da «Guardar clase»
lecture-link-too-long = Esta clase es demasiado larga para un enlace. Guárdala («Guardar clase»), pon { $file } junto a la página y comparte la dirección de la página con ?lecture={ $file }.
# $length: los caracteres del enlace
lecture-link-copied = Enlace copiado: lleva la propia clase ({ $length } caracteres) y se abre en la escena de la página.

lecture-intro = Una clase propia: las escenas en tu orden, con tus palabras. Se guarda en este navegador mientras trabajas; guárdala en un archivo para llevarla a cualquier parte.
lecture-title = Título de la clase
lecture-add = Añadir esta escena como paso
lecture-from-tour = Empezar con el recorrido integrado
# $count: los pasos del recorrido integrado
lecture-copied-tour = Se copiaron los { $count } pasos del recorrido integrado: «Deshacer» recupera la clase anterior.
lecture-new = Nueva clase vacía
lecture-new-done = Una clase nueva y vacía: «Deshacer» recupera la anterior.
lecture-undo = ↶ Deshacer
    .title = Deshacer el último cambio de la clase (Ctrl+Z en este panel)
lecture-redo = ↷ Rehacer
    .title = Rehacer (Ctrl+Mayús+Z en este panel)
lecture-play = Reproducir esta clase
lecture-builtin = Volver al recorrido integrado
lecture-save = Guardar clase
lecture-open = Abrir clase…
lecture-file =
    .aria-label = Archivo de clase que abrir
lecture-link = Copiar enlace de la clase
lecture-steps =
    .aria-label = Los pasos de la clase (Alt+↑ y Alt+↓ mueven el paso enfocado)
lecture-empty = Todavía no hay pasos: elige una escena (con el menú de pasos o los controles deslizantes) y añádela, o empieza con el recorrido integrado.

# El grupo del paso seleccionado; $number: su número, 1, 2, …
lecture-step-words = Paso { $number }: sus textos
lecture-field-title = Título
lecture-field-caption = Pie de imagen
lecture-field-caption-hint = (lo que lee el público; vacío: el del preset)
lecture-field-notes = Notas para la presentación
lecture-field-notes-hint = (solo en la ventana de la vista del presentador)
lecture-field-section = Sección
lecture-field-panel = Panel que lleva la idea
lecture-panel-none = ninguno
# $title: lecture-untitled-step
lecture-title-needed = Un paso necesita un título: se llama «{ $title }» hasta que le pongas uno.
lecture-use-scene = Usar la escena de la página
lecture-used-scene = El paso { $number } muestra ahora la escena de la página.

# Los botones de los símbolos: el valor es cómo llama un lector de pantalla al símbolo (el título del
# botón), el aria-label lo que hace el botón.
lecture-symbols =
    .aria-label = Insertar un símbolo en el cursor
lecture-symbol-n-hat = n gorro, la normal
    .aria-label = Insertar n gorro, la normal
lecture-symbol-l-hat = l gorro, hacia la luz
    .aria-label = Insertar l gorro, hacia la luz
lecture-symbol-h-hat = h gorro, el vector medio
    .aria-label = Insertar h gorro, el vector medio
lecture-symbol-v-hat = v gorro, hacia el ojo
    .aria-label = Insertar v gorro, hacia el ojo
lecture-symbol-dot = punto
    .aria-label = Insertar punto
lecture-symbol-inverse = inversa, superíndice menos uno
    .aria-label = Insertar inversa, superíndice menos uno
lecture-symbol-transpose = traspuesta, superíndice T
    .aria-label = Insertar traspuesta, superíndice T
lecture-symbol-sum = suma, sigma
    .aria-label = Insertar suma, sigma
lecture-symbol-degrees = grados
    .aria-label = Insertar grados
lecture-symbol-at-most = como máximo
    .aria-label = Insertar como máximo

# Un paso de la lista. $number: su número; $title: su título tal como está escrito; $selected: yes o no
lecture-item = { $selected ->
    [yes] Paso { $number }. { $title }, seleccionado
   *[no] Paso { $number }. { $title }
}
lecture-grip = Arrastra para mover
lecture-item-open = Abrir
    .title = Mostrar
    .aria-label = Mostrar el paso { $number }
lecture-item-up =
    .title = Subir
    .aria-label = Subir el paso { $number }
lecture-item-down =
    .title = Bajar
    .aria-label = Bajar el paso { $number }
lecture-item-duplicate = Duplicar
    .title = Duplicar
    .aria-label = Duplicar el paso { $number }
lecture-item-delete = Eliminar
    .title = Eliminar
    .aria-label = Eliminar el paso { $number }
# $number: el paso duplicado; $copy: el número de la copia
lecture-duplicated = Paso { $number } duplicado como paso { $copy }.

# Lo que ve el público: las reglas
lecture-rules = Lo que ve el público
lecture-rules-hint = Mientras esta parte está abierta, la página muestra estas reglas, para que veas lo que verá el público.
lecture-rules-for = Reglas para
lecture-rules-all = toda la clase
lecture-rules-step = solo el paso seleccionado
lecture-scope-all = Cada paso sin reglas propias.
lecture-scope-own = El paso { $number } tiene reglas propias.
lecture-scope-follows = El paso { $number } sigue las reglas de la clase; un cambio le da las suyas.
lecture-rules-follow = Este paso sigue las reglas de la clase
lecture-follows-rules = El paso { $number } sigue las reglas de la clase.
lecture-rule-shown = Visible
lecture-rule-hidden = Oculto
lecture-rule-locked = Bloqueado
# Los grupos que una regla oculta o bloquea: las secciones del panel de controles y los paneles de la página
lecture-group-scene = Escena
lecture-group-object = Objeto
lecture-group-normals = Normales y ejes
lecture-group-transform = Transformación (MV = V·T·Rx·Ry·Rz·S·R₂)
lecture-group-camera = Cámara (V)
lecture-group-material = Material
lecture-group-ambient = Luz ambiental global
lecture-group-lights = Luces
lecture-group-equation = El panel de la ecuación
lecture-group-matrices = Panel de matrices
lecture-group-stack = Panel de la pila de matrices
lecture-group-inspector = Inspector de píxeles
# La nota bajo el título de un grupo bloqueado (src/ui/control-rules.js)
lecture-locked-note = Bloqueado en este paso de la clase: visible, pero no se puede cambiar.

## La vista del presentador (src/ui/presenter.js): el reloj, las notas y el paso siguiente en la segunda ventana, y su botón.

# El título de la ventana del presentador; $title: el título propio de la página
lecture-presenter-window-title = Vista del presentador · { $title }
lecture-presenter-bar =
    .aria-label = Vista del presentador: reloj y pasos
# Antes de la hora
lecture-presenter-time = Hora
# Antes del tiempo desde que empezó la clase (m:ss)
lecture-presenter-elapsed = Transcurrido
    .aria-label = Tiempo desde que empezó la clase
lecture-presenter-restart = Reiniciar el reloj
lecture-presenter-previous = ← Anterior
lecture-presenter-next = Siguiente →
lecture-presenter-connected = La ventana del público sigue a esta.
lecture-presenter-alone = No hay ninguna ventana del público abierta: abre esta página en otra ventana para presentarla.
lecture-presenter-notes = Notas
lecture-presenter-no-notes = Este paso no tiene notas.
lecture-presenter-coming = Paso siguiente
lecture-presenter-last = Este es el último paso.
# N es la tecla que la abre
lecture-presenter-open = Presentador (N)
    .title = Vista del presentador: una segunda ventana para ti con este paso y el siguiente, tus notas y un reloj; esta ventana la sigue
lecture-presenter-no-channel = vista del presentador: este navegador no puede mantener dos ventanas sincronizadas (no tiene BroadcastChannel)
# $url: la dirección de la ventana del presentador
lecture-presenter-blocked = vista del presentador: el navegador bloqueó la ventana nueva; permite las ventanas emergentes para esta página, o abre { $url } en una ventana nueva

## El código QR del aula: qué dirección lleva (src/app/share-address.js). Las direcciones y los esquemas
## ($host: un host como localhost o 127.0.0.1, o un esquema como blob:) se quedan como están.

# Por qué los móviles no llegan a la página, como final de una frase (sin punto)
lecture-share-runs-file = esta página se ejecuta desde file: (un archivo de este ordenador)
lecture-share-runs-scheme = esta página se ejecuta desde { $host }
lecture-share-runs-own = esta página se ejecuta desde { $host }, la dirección propia de este ordenador
lecture-share-runs-nowhere = esta página se ejecuta desde { $host }, que ningún móvil puede abrir
lecture-share-runs-bare = esta página se ejecuta desde «{ $host }», un nombre sin punto que los móviles no pueden resolver
# Lo mismo, dicho de una dirección pública escrita (dentro de los paréntesis de lecture-share-unreachable)
lecture-share-is-file = es file: (un archivo de este ordenador)
lecture-share-is-scheme = es { $host }
lecture-share-is-own = es { $host }, la dirección propia de este ordenador
lecture-share-is-nowhere = es { $host }, que ningún móvil puede abrir
lecture-share-is-bare = es «{ $host }», un nombre sin punto que los móviles no pueden resolver
# $why: un mensaje lecture-share-runs-…, con su primera letra en mayúscula
lecture-share-no-code = { $why }; indica la dirección pública de la página publicada para obtener un código.
# $base: la dirección pública que lleva el código
lecture-share-public-note = { $why }: el código lleva la dirección pública, { $base }, con esta escena.
lecture-share-draft-note = La clase que estás editando solo vive en este navegador: el código abre solo esta escena, sin la clase.
# $shown: lo que se escribió (cortado a 80 caracteres)
lecture-share-not-address = dirección pública: «{ $shown }» no es una dirección web; indica la de la página publicada, empezando por https://
# $scheme: el esquema de la dirección escrita, como ftp:
lecture-share-not-web = dirección pública: «{ $shown }» es una dirección { $scheme }, no la de una página web; indica la de la página publicada, empezando por https://
# $why: un mensaje lecture-share-is-…
lecture-share-unreachable = dirección pública: los móviles no pueden abrir «{ $shown }» ({ $why }); indica la de la página publicada

## El diálogo del código QR del aula (src/ui/qr-code.js)

# Q es la tecla que lo abre
lecture-qr-open = Código QR (Q)
    .title = El enlace de este paso como un código QR grande, para los móviles del aula
# El mismo botón en la fila de botones del modo presentación: lo más corto posible
lecture-qr-open-short = QR (Q)
lecture-qr-title = Abrir esta escena en un móvil
lecture-qr-copy = Copiar la dirección
lecture-qr-copied = Dirección copiada.
lecture-qr-no-clipboard = Selecciona la dirección y cópiala (el portapapeles no está disponible aquí).
lecture-qr-public = Dirección pública de la página publicada
lecture-qr-save = Guardar
lecture-qr-public-hint = Se usa cuando esta página se ejecuta desde un archivo o desde la dirección propia de este ordenador, que los móviles no pueden abrir; se guarda en este navegador. Vacía, se olvida.
lecture-qr-saved = Guardada en este navegador.
lecture-qr-forgotten = Olvidada.
lecture-qr-not-kept = Este navegador se niega a guardarla: vale hasta que se cierre la página.
lecture-qr-close = Cerrar (Esc)
# $address: la dirección que lleva el código
lecture-qr-code =
    .aria-label = Código QR de la dirección { $address }
lecture-qr-scene-only = La clase hace el enlace demasiado largo para un código: el código abre solo esta escena, sin la clase.
# $length: los caracteres del enlace
lecture-qr-too-long = Este enlace es demasiado largo para un código QR ({ $length } caracteres): cópialo o comparte una escena más corta.
# $error: las palabras del propio navegador, a menudo en inglés
lecture-qr-no-encoder = No se pudo cargar el codificador del código QR ({ $error }).
