## Por qué la imagen está vacía o negra y qué cambiar (los mensajes bajo la caja del recorrido).
## $subject: «object» (un objeto) o «arm» (la base y el brazo de la escena de la pila de matrices).

explain-point = No hay nada que ver: una escala de 0 en todos los ejes reduce { $subject ->
    [arm] la base y el brazo
   *[object] el objeto
} a un punto (M = 0), que no cubre ningún píxel. Haz que al menos dos de los valores x, y, z de la escala S no sean cero.
explain-line = No hay nada que ver: una escala de 0 en dos ejes reduce { $subject ->
    [arm] la base y el brazo
   *[object] el objeto
} a una línea (M tiene rango 1), que no cubre ningún píxel. Haz que al menos dos de los valores x, y, z de la escala S no sean cero (un solo 0 está bien: un disco plano).
explain-behind = No hay nada que ver: { $subject ->
    [arm] la base y el brazo están
   *[object] el objeto está
} detrás de la cámara (o más cerca que su plano cercano, a { $near } delante del ojo). Vuelve a { $subject ->
    [arm] ponerlos
   *[object] ponerlo
} delante con la traslación T hacia 0: la cámara mira al origen desde una distancia de { $distance }.
explain-inside = No hay nada que ver: { $subject ->
    [arm] la base y el brazo rodean
   *[object] el objeto rodea
} la cámara. Solo se dibuja el exterior de una superficie (sus caras interiores miran en sentido contrario al ojo y se descartan). { $subject ->
    [arm] Apártalos con la traslación T o encógelos con la escala S.
   *[object] Apártalo con la traslación T o encógelo con la escala S.
}
explain-outside = No hay nada que ver: { $subject ->
    [arm] la base y el brazo están
   *[object] el objeto está
} fuera de la vista (la cámara ve { $angle }° alrededor del origen). { $subject ->
    [arm] Devuélvelos
   *[object] Devuélvelo
} hacia el centro con la traslación T o gira la cámara.
explain-edge-on = No hay nada que ver: una escala de 0 aplana { $subject ->
    [arm] la base y el brazo
   *[object] el objeto
} en un plano (M tiene rango 2), y el ojo está en ese plano, así que la forma plana se ve de canto, como una línea sin anchura. { $subject ->
    [arm] Gíralos
   *[object] Gíralo
} (rotación R, p. ej. y = 30°), orbita la cámara (yaw°, pitch°) o haz que el valor de la escala S que es 0 no lo sea.
explain-tiny = Casi no hay nada que ver: { $subject ->
    [arm] la base y el brazo son más pequeños
   *[object] el objeto es más pequeño
} que un píxel de la imagen (demasiado pequeño o demasiado lejos). Aumenta la escala S o acerca la cámara (distancia).

explain-terms-off = El objeto es negro: los tres términos de I = I_a + I_d + I_s están desactivados. Activa un término (las casillas I_a, I_d, I_s).
explain-black = El objeto es negro: ningún término de I = I_a + I_d + I_s aporta luz ({ $lights ->
    [none] no hay ninguna luz encendida
   *[zero] los colores de cada luz por los del material son 0 para los términos activados
}, y { $ambient ->
    [on] la luz ambiental global g_a es 0
   *[off] el término ambiental está desactivado
}). Enciende una luz (o sube sus colores y los del material), o sube g_a con el término ambiental activado.
explain-nearly-black = El objeto es casi negro: ningún píxel puede ser más brillante que { $total } de 1 (I = I_a + I_d + I_s en su máximo), ya que { $lights ->
    [none] no hay ninguna luz encendida
   *[some] las luces aportan como mucho { $added } (sus colores por los del material, para los términos activados)
}, y { $ambient ->
    [on] g_a·m_a es solo { $global } (g_a { $ga }, m_a { $ma })
   *[off] el término ambiental está desactivado
}. { $lights ->
    [none] Enciende una luz (su casilla «encendida» en la sección de las luces) o { $ambient ->
        [on] sube g_a (luz ambiental global) o m_a (ambiental)
       *[off] activa el término ambiental I_a
    }
   *[some] Sube el l_d,i (difuso) de una luz o el m_d (difuso) del material, o { $ambient ->
        [on] sube g_a (luz ambiental global) o m_a (ambiental)
       *[off] activa el término ambiental I_a
    }
}.
explain-color = ({ $r }; { $g }; { $b })
