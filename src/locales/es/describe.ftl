## La imagen descrita, para quien no puede verla (src/ui/describe-text.js): la descripción del lienzo y
## lo que ha cambiado, anunciado cuando el cambio se asienta. Un lugar es una de nueve zonas de la
## cuadrícula 3×3 de la imagen, o un lado del objeto visto desde su centro.

describe-waiting = Aquí aparecerá la descripción de la imagen en cuanto esté dibujada.
describe-object = La imagen muestra { $mesh ->
        [sphere] una esfera
        [cube] un cubo
        [torus] un toro, un anillo
        [letter-f] la letra F
        [teapot] una tetera
       *[other] el modelo de tu archivo
    }.
describe-arm = La imagen muestra una base plana con un brazo articulado, girado { $base }° sobre la base y doblado { $elbow }° en la articulación.
describe-object-place = El objeto está { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen.
describe-turned = El objeto está girado { $degrees }° alrededor de su eje { $axis }.
describe-pre-turned = Antes de escalarlo, el objeto se gira { $degrees }° alrededor de su eje { $axis }.
describe-stretched = El objeto está estirado a { $factor } veces su longitud a lo largo del eje { $axis }.
describe-squashed = El objeto está comprimido a { $factor } veces su longitud a lo largo del eje { $axis }.
describe-flattened = El objeto está aplanado a lo largo del eje { $axis }: una escala de 0 lo deja plano.
describe-uniform = El objeto está escalado a { $factor } veces su tamaño en todas las direcciones.
describe-mirrored = El objeto está reflejado: un número impar de sus escalas es negativo, así que se ve al revés.
describe-camera-yaw = La cámara ha orbitado { $degrees }° hacia la { $side ->
        [left] izquierda
       *[right] derecha
    }.
describe-camera-pitch = La cámara mira desde { $degrees }° por { $side ->
        [below] debajo
       *[above] encima
    }.
describe-nothing = No se ve nada del objeto.
describe-failed = No se ha podido describir la imagen.
describe-half = { $side ->
        [left] La mitad izquierda
       *[right] La mitad derecha
    } muestra { $label }.
describe-half-unnamed = { $side ->
        [left] La mitad izquierda:
       *[right] La mitad derecha:
    }
describe-flat = Ninguna luz aporta término difuso, así que el objeto tiene un único color plano.
describe-lit = La zona más iluminada está { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    }.
describe-dark-side = { $place ->
        [upper-left] Su lado superior izquierdo está de espaldas a la luz y queda oscuro.
        [top] Su parte superior está de espaldas a la luz y queda oscura.
        [upper-right] Su lado superior derecho está de espaldas a la luz y queda oscuro.
        [left] Su lado izquierdo está de espaldas a la luz y queda oscuro.
        [right] Su lado derecho está de espaldas a la luz y queda oscuro.
        [lower-left] Su lado inferior izquierdo está de espaldas a la luz y queda oscuro.
        [bottom] Su parte inferior está de espaldas a la luz y queda oscura.
       *[lower-right] Su lado inferior derecho está de espaldas a la luz y queda oscuro.
    }
describe-dark-none = Ninguna parte está de espaldas a la luz: el objeto está iluminado por completo.
describe-dark-all = El objeto está de espaldas a todas las luces: solo lo ilumina el término ambiental.
describe-dark-scattered = Las partes que están de espaldas a la luz quedan oscuras, en varios lugares.
describe-highlight = El brillo especular es { $size ->
        [spot] un pequeño punto brillante
       *[sheen] un reflejo amplio y suave
    } { $side ->
        [upper-left] en su parte superior izquierda
        [top] en su parte superior
        [upper-right] en su parte superior derecha
        [left] en su lado izquierdo
        [right] en su lado derecho
        [lower-left] en su parte inferior izquierda
        [bottom] en su parte inferior
        [lower-right] en su parte inferior derecha
       *[center] en su centro
    }, { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen.
describe-highlight-two = Hay dos brillos especulares de intensidad parecida, uno { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } y otro { $other ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen.
describe-highlight-many = Hay brillos especulares en { $count } lugares; el más intenso está { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen.
describe-highlight-none = No hay brillo especular.
describe-error-view = La imagen muestra el error de la normal: el ángulo entre la normal usada y la correcta, como un color.
describe-error-none = El error es de 0° en todas partes: todas las normales son correctas.
describe-error = El error es máximo { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen: { $degrees }°.

## Lo que ha cambiado, anunciado cuando el cambio se asienta.

change-in-half = { $side ->
        [left] En la mitad izquierda:
       *[right] En la mitad derecha:
    }
change-highlight-moved = El brillo especular se ha movido { $place ->
        [upper-left] hacia arriba a la izquierda
        [top] hacia arriba
        [upper-right] hacia arriba a la derecha
        [left] hacia la izquierda
        [right] hacia la derecha
        [lower-left] hacia abajo a la izquierda
        [bottom] hacia abajo
        [lower-right] hacia abajo a la derecha
       *[center] al centro
    }.
change-highlight-side = El brillo especular se ha desplazado sobre el objeto: ahora está { $side ->
        [upper-left] en su parte superior izquierda
        [top] en su parte superior
        [upper-right] en su parte superior derecha
        [left] en su lado izquierdo
        [right] en su lado derecho
        [lower-left] en su parte inferior izquierda
        [bottom] en su parte inferior
        [lower-right] en su parte inferior derecha
       *[center] en su centro
    }.
change-highlight-size = Ahora el brillo especular es { $size ->
        [spot] un pequeño punto brillante
       *[sheen] un reflejo amplio y suave
    }.
change-highlight-gone = El brillo especular ha desaparecido.
change-highlight-back = Ha aparecido un brillo especular { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen.
change-dark-moved = { $place ->
        [upper-left] Ahora queda oscuro su lado superior izquierdo.
        [top] Ahora queda oscura su parte superior.
        [upper-right] Ahora queda oscuro su lado superior derecho.
        [left] Ahora queda oscuro su lado izquierdo.
        [right] Ahora queda oscuro su lado derecho.
        [lower-left] Ahora queda oscuro su lado inferior izquierdo.
        [bottom] Ahora queda oscura su parte inferior.
       *[lower-right] Ahora queda oscuro su lado inferior derecho.
    }
change-dark-none = Ahora ninguna parte está de espaldas a la luz.
change-dark-all = Ahora todas las partes están de espaldas a la luz.
change-dark-scattered = Ahora las partes oscuras están en varios lugares.
change-error-moved = Ahora el error es máximo { $place ->
        [upper-left] arriba a la izquierda
        [top] arriba
        [upper-right] arriba a la derecha
        [left] a la izquierda
        [right] a la derecha
        [lower-left] abajo a la izquierda
        [bottom] abajo
        [lower-right] abajo a la derecha
       *[center] en el centro
    } de la imagen: { $degrees }°.
change-camera = La cámara se ha movido: mira desde { $yaw }° a la { $yawSide ->
        [left] izquierda
       *[right] derecha
    } y { $pitch }° por { $pitchSide ->
        [below] debajo
       *[above] encima
    }.
change-camera-front = La cámara ha vuelto al frente: mira el objeto de cara.
change-camera-closer = La cámara se ha acercado: el objeto se ve más grande.
change-camera-farther = La cámara se ha alejado: el objeto se ve más pequeño.
