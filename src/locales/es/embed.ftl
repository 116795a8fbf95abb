## Modo incrustado (?embed): el título del iframe, su enlace a la página completa, el botón «Incrustar»; las
## respuestas del protocolo de incrustación a la página anfitriona. Los tipos (phong:set…), los nombres de campo
## (request, patch, name, step, id) y un $path se dejan tal cual: el script de la página anfitriona los nombra así.

embed-url-panel = URL: embed: se esperaba nada o uno de { $panels }, llegó «{ $got }»; solo se muestran la imagen y su pie
embed-frame-title = La iluminación de Phong y la matriz normal
embed-frame-title-step = La iluminación de Phong y la matriz normal: { $step }
embed-full-page = Abrir la página completa ↗
    .title = Esta escena en la página completa, con sus controles, en una pestaña nueva
embed-button = Incrustar
    .title = Copia un <iframe> de esta escena (solo la imagen y su pie) para pegarlo en una página o una diapositiva
embed-code = Código para incrustar
embed-copied = Código para incrustar copiado.
embed-copy-by-hand = Copia el código para incrustar desde el campo (aquí no hay portapapeles disponible).

embed-too-large = { $name }: supera el límite de { $limit } (cada valor cuenta 1, y cada cadena y clave, además, su longitud); no se cambió nada
embed-not-plain-list = { $path }: { $kind } no es un dato simple
embed-holes = { $path }: una lista con huecos (falta la entrada { $entry }); envía todas las entradas (un objeto vacío deja una luz como está)
embed-not-plain = { $path }: { $kind } no es un dato simple (envía objetos, listas, cadenas, números y booleanos)
embed-bad-id = request: id debe ser una cadena de { $max } caracteres como mucho o un número finito, llegó { $got }; no se cambió nada
embed-unknown-type = request: tipo desconocido «{ $type }» (solicitudes: { $types }); no se cambió nada
embed-unknown-field = request: campo desconocido «{ $key }», ignorado
embed-bad-name = request: name: se esperaba el nombre de un preset ({ $presets }), llegó { $got }; no se cambió nada
embed-bad-step = request: step: se esperaba el número de un paso (1, 2, …), llegó { $got }; no se cambió nada
embed-no-patch = request: phong:set necesita un patch, p. ej. {"{"}"material": {"{"}"shininess": 10{"}"}{"}"}; no se cambió nada
embed-bad-patch = request: patch: se esperaba un objeto, como el que acepta window.demo.set, llegó { $got }; no se cambió nada
embed-failed = request: la página no pudo llevarla a cabo ({ $error })
embed-step-range = request: step: { $step } no es un paso de la clase (del 1 al { $count }); no se cambió nada
embed-kind-string = una cadena («{ $text }»)
embed-kind-list = una lista
embed-kind-object = un objeto
embed-kind-class = un objeto { $name }

embed-file-warning = el navegador bloquea su script. Abre en su lugar { $link } (el archivo único que está al lado), o sirve esta carpeta por http, p. ej. con { $command }.
    .heading = Esta página no puede funcionar desde un archivo del disco:
