## El recorrido guiado: el título, las notas para la vista del presentador y la sección de cada paso,
## nombrados por el preset del paso; la caja del recorrido y sus botones; cómo se cambió un paso.

tour-section-the-lighting-equation = La ecuación de iluminación
tour-section-many-lights = Varias luces
tour-section-transforming-normals = Transformar las normales
tour-section-where-the-lighting-happens = Dónde se calcula la iluminación
tour-section-shading = Sombreado

tour-lecture-title = Los tres términos: ambiental, difuso, especular
tour-lecture-notes = Antes de mover nada, pide a la clase que señale los tres términos en la esfera: el color tenue del lado que no mira a la luz, el sombreado amplio del lado que sí la mira y la pequeña mancha blanca. Deja claro que I = I_a + I_d + I_s no es más que una suma, calculada en cada punto y para cada luz. Baja el control deslizante del exponente de brillo s de 64 hacia 1 y vuelve a subirlo: solo el brillo especular cambia de forma; los otros dos términos se quedan como están.
tour-ambient-only-title = Solo el término ambiental
tour-ambient-only-notes = Pregunta: entras en una habitación con las cortinas cerradas y la luz apagada; ¿qué te dice que este objeto es redondo? Aquí, nada: en I_a no aparecen ni n̂ ni l̂, así que cada píxel recibe el mismo g_a + Σ l_a·m_a y la esfera parece un disco plano. Mueve los controles deslizantes de la luz ambiental global g_a y todo el disco se aclara por igual. El término ambiental es un suelo bajo los demás términos; no puede mostrar la forma.
tour-diffuse-only-title = Solo el término difuso
tour-diffuse-only-notes = Pregunta dónde estará el punto más brillante y dónde empieza el negro: lo más brillante, donde n̂ apunta directamente a la luz; negro, a partir de la línea en la que l̂·n̂ llega a 0. Insiste en el max(l̂·n̂, 0) del pie de imagen: sin él, el lado que no mira a la luz restaría luz. Mueve los controles deslizantes de la posición de la luz 1 y el borde oscuro sigue a la luz; orbita la cámara arrastrando la imagen y el sombreado se queda en la superficie, porque en I_d no hay observador.
tour-specular-only-title = Solo el término especular
tour-specular-only-notes = Pregunta: si mueves la cabeza, ¿se mueve el brillo? Sí, porque ĥ es el vector medio entre l̂ y la dirección hacia el ojo, así que, a diferencia del difuso, este término depende del observador. Arrastra la imagen para orbitar la cámara: la mancha se desliza por la esfera mientras la luz se queda quieta. Señala el factor [l̂·n̂ > 0] del pie de imagen: un lado al que no llega la luz no tiene brillo.
tour-high-shininess-title = El exponente de brillo s
tour-high-shininess-notes = Deja que la clase sitúe el punto antes de revelarlo; la imagen se dibuja sin su término especular, así que tienen que razonar. El brillo está donde n̂ coincide con ĥ, a medio camino entre las direcciones hacia la luz y hacia el ojo; la respuesta equivocada habitual es el lugar donde la superficie mira de frente a la luz, el punto difuso más brillante. Después de revelarlo, baja el control deslizante del exponente de brillo s de 1024 hasta unos 8: la mancha crece, pero su centro no se mueve, porque s solo determina lo rápido que decae (ĥ·n̂)^s.
tour-phong-specular-title = Phong frente a Blinn-Phong
tour-phong-specular-notes = Pregunta qué mitad tiene el brillo más pequeño y por qué, si los dos alcanzan su máximo en el mismo sitio. Phong usa el rayo reflejado, y el ángulo entre r̂ y v̂ es más o menos el doble del ángulo entre ĥ y n̂, así que con la misma s Phong decae más rápido; Blinn necesita aproximadamente cuatro veces el exponente para igualarlo. Mueve el control deslizante del exponente de brillo s y las dos mitades se encogen a la vez. Recuerda que la ecuación de la clase es la forma de Blinn, (ĥ·n̂)^s.
tour-two-lights-title = La suma sobre las luces
tour-two-lights-notes = Pregunta qué pasa donde las dos luces llegan al toro: sus aportaciones se suman, cálida más fría, así que la zona común tiende a un tono neutro. Deja clara la Σ sobre i: cada luz aporta su propio l_d,i y l_s,i, y de ahí los dos brillos separados. Apaga una de las dos luces en la sección de las luces y el sombreado de la otra no cambia en absoluto, porque los términos son independientes.
tour-normals-are-directions-title = Las normales son direcciones
tour-normals-are-directions-notes = Pregunta: una normal son tres números, como una posición; ¿por qué no transformarla como tal? Porque solo indica una dirección: no tiene un lugar que una traslación pueda mover, y con este estiramiento M la inclina (naranja), mientras que N = (M⁻¹)ᵀ la mantiene perpendicular a la superficie (cian). Lleva Escala x y Escala y al mismo valor y las líneas naranjas y cian se juntan: solo difieren mientras la escala no es uniforme.
tour-translation-only-title = La traslación no toca las normales
tour-translation-only-notes = Pregunta antes de explicar: si la esfera solo se desplaza, ¿cambian sus normales? La tabla de la clase dice que no: la traslación está en la cuarta columna, que la submatriz 3×3 superior izquierda nunca ve, así que incluso la M ingenua la ilumina bien. Mueve los controles deslizantes de la traslación T y la esfera sigue bien iluminada; luego pulsa «Mostrar el error de la normal»: azul oscuro, 0°, en todas partes.
tour-rotation-only-title = La rotación las gira con la superficie
tour-rotation-only-notes = Pregunta qué deshace una rotación de θ: una rotación de −θ, y la clase añade que esa es también su traspuesta, así que (R⁻¹)ᵀ = R y la M ingenua ya es N. El «Sí» de la tabla para la rotación significa que las normales sí giran, pero exactamente igual que la superficie. Mueve los controles deslizantes de la rotación R: el lado iluminado sigue mirando a la luz mientras el toro gira; «Mostrar el error de la normal» confirma 0° en todas partes.
tour-uniform-scale-title = Una escala uniforme solo cambia su longitud
tour-uniform-scale-notes = Pregunta si encoger la esfera a 0,6 cambia hacia dónde mira alguna parte de su superficie. No lo cambia: M·n es más corto pero apunta en la misma dirección, y normalize() en el shader elimina la longitud. La trampa que conviene decir: sin normalize(), l̂·n̂ saldría 0,6 veces más pequeño y la esfera se vería más oscura. Mueve a la vez Escala x, y y z y luego «Mostrar el error de la normal» para ver 0°.
tour-non-uniform-scale-title = Una escala no uniforme necesita N
tour-non-uniform-scale-notes = Pregunta cómo deben girar las normales de la parte superior e inferior aplanadas cuando la esfera se aplasta en y: más hacia y, al revés de como se mueven los puntos. Eso es lo que hace S⁻¹ dentro de N: escala cada normal por (1/1,5; 1/0,6; 1) antes de normalizarla. El giro de 30° alrededor de z está ahí porque las escalas vienen combinadas con otras transformaciones, como advierte la clase. Baja más Escala y y el sombreado sigue pareciendo el de un elipsoide iluminado de forma creíble.
tour-tangent-argument-title = Por qué N: las normales siguen perpendiculares a las tangentes
tour-tangent-argument-notes = Pregunta qué define una normal: es perpendicular a toda tangente, nᵀt = 0, y después de la transformación tiene que seguir siendo perpendicular a las tangentes transformadas M·t. Recorre el inspector de píxeles: (M·t)·(M·n) no es 0, mientras que (M·t)·(N·n) es 0 salvo redondeo, porque NᵀM = I. Haz clic en otros puntos, o usa las flechas, para mostrar que se cumple en todas partes. Es un segundo camino hacia la misma N que la derivación de la clase con R1·S·R2.
tour-naive-normals-title = La M ingenua frente a N
tour-naive-normals-notes = Deja que la clase vote qué mitad está mal iluminada antes de revelarlo; hasta entonces las mitades solo se llaman «una mitad» y «la otra mitad». Diles que se fijen en dónde quedan el borde entre luz y sombra y el brillo: en la mitad equivocada se desplazan a lo largo del estiramiento, porque M inclina las normales hacia el eje estirado. Después de revelarlo, devuelve Escala x y Escala y a 1 y las mitades coinciden: el fallo solo aparece con una escala no uniforme, y por eso es fácil pasarlo por alto.
tour-normal-error-title = Cuánto se equivoca M, píxel a píxel
tour-normal-error-notes = Pregunta en qué lugar de la esfera estirada M debería acertar de lleno: donde la normal está a lo largo de un eje de la escala, aquí girado 30° con la esfera, porque ahí M·n es solo un n más largo o más corto. A medio camino entre esos ejes M·n y N·n se separan al máximo, unos 46° para (1,5; 0,6; 1), en los colores más brillantes. Lleva Escala y hacia 1 y las bandas brillantes se apagan; luego vuelve a poner el menú de la imagen en iluminada para relacionar los colores con los lugares donde el sombreado falla.
tour-rotate-scale-rotate-title = M = R1·S·R2, N = R1·S⁻¹·R2
tour-rotate-scale-rotate-notes = Deja clara la afirmación de la clase de que toda transformación 3×3 son dos rotaciones y una escala, M = R1·S·R2, y lee los tres factores en el panel de matrices. Pregunta por qué en N solo se invierte la escala: para una rotación (R⁻¹)ᵀ = R, así que las rotaciones giran las normales exactamente igual que la superficie. Si alguien nota que la diapositiva escribe M⁻¹ = R1⁻¹S⁻¹R2⁻¹, dale la razón: el orden se invierte, R2⁻¹S⁻¹R1⁻¹, la traspuesta lo vuelve a invertir y N = R1·S⁻¹·R2 sigue valiendo, como indica el panel. Mueve la rotación R₂ previa a la escala, Escala y o la rotación R, y la (M⁻¹)ᵀ del panel sigue coincidiendo con R1·S⁻¹·R2.
tour-derivation-stages-title = Un factor cada vez: R2, luego S, luego R1
tour-derivation-stages-notes = Pulsa «Siguiente» etapa a etapa y, antes de cada pulsación, pregunta qué harán el cubo y sus normales cian. R2 solo gira el cubo, y sus normales con él; S estira las caras mientras las normales pasan por S⁻¹ y se inclinan en sentido contrario, lo que las mantiene perpendiculares; R1 gira el resultado. La idea equivocada que hay que nombrar: invertir la escala no significa que las normales la ignoren, porque S⁻¹ es precisamente lo que las mantiene perpendiculares a las caras estiradas. «Anterior» deshace las etapas, y «Siguiente» tras la última etapa pasa al paso siguiente.
tour-mirrored-title = Un espejo: det M < 0
tour-mirrored-notes = La clase ve la F antes del espejo y elige cuál de tres imágenes es la F reflejada e iluminada con N. La trampa es la que tiene oscuro el lado que mira a la luz: N sin el signo de det M, con las normales apuntando hacia dentro; otra usa normales que nunca se transformaron. (M⁻¹)ᵀ ya resuelve el espejo por sí sola; lo que se invierte es el sentido de recorrido de los triángulos, así que las caras frontales pasan a ser las que van en sentido horario. Después de revelarlo, lleva Escala x de −1 a 1 pasando por 0: la F se aplana hasta ser una tira y luego vuelve a leerse al derecho.
tour-flattened-title = Aplanada: M no tiene inversa
tour-flattened-notes = Pregunta: ¿cuál es la inversa de una escala por 0? 1/0 no existe, así que aquí no se pueden formar M⁻¹ ni, con ella, N = (M⁻¹)ᵀ tal como la escribe la clase. Aun así, el disco tiene una normal evidente, y la página la obtiene de la forma de cofactores, que es igual a det M·(M⁻¹)ᵀ siempre que M es invertible (un factor que normalize() elimina) y sigue definida cuando det M = 0. Esto va más allá de las diapositivas, así que preséntalo como un inciso; sube Escala z de 0 hacia 1 y vuelve a bajarla, y la iluminación nunca se rompe.
tour-eye-coordinates-title = Coordenadas del ojo
tour-eye-coordinates-notes = Pregunta en qué sistema de coordenadas se calcula l̂·n̂: en coordenadas del ojo, así que las posiciones pasan por MV, las normales por N y ninguna de las dos por P, que la clase deja fuera. Mueve yaw° y pitch°: p_eye, n̂, l̂ y v̂ cambian sus números en el inspector, pero el lado iluminado del toro sigue mirando a la misma luz del mundo. La idea equivocada que hay que evitar es que números nuevos signifiquen una iluminación nueva; girar el sistema de referencia no puede cambiar un producto escalar como l̂·n̂, así que solo se mueve el brillo, con v̂.
tour-object-space-normals-title = Normales dejadas en el espacio del objeto
tour-object-space-normals-notes = El toro gira solo; pide a la clase que observe la zona brillante de cada mitad. A la izquierda, el brillo sigue orientado hacia la luz, arriba a la izquierda, mientras la superficie se desliza por debajo; a la derecha, cada punto conserva su tono, como si estuviera pintado, porque las normales nunca giran. Es el fallo de olvidarse de N por completo, y en una imagen fija puede pasar desapercibido. Pulsa «Pausa», o K, en un fotograma en el que las mitades difieran al máximo.
tour-matrix-stack-title = La pila de matrices
tour-matrix-stack-notes = Pregunta: la base está escalada hasta quedar plana; ¿por qué el brazo no queda plano también? Porque esa escala está entre push y pop, y pop la descarta antes de colocar el brazo, así que el brazo hereda solo el giro de la base y la articulación. Lee de arriba abajo la lista de la pila: cada dibujo recibe su propia MV, así que N tiene que derivarse de ms.current() en cada dibujo, como en el render() de la clase; el estiramiento propio del brazo no es uniforme, así que él también necesita N. Mueve arm: base° y arm: joint° y el brazo sigue el movimiento sin que la escala de la base se le contagie.
tour-per-vertex-title = Por vértice frente a por fragmento
tour-per-vertex-notes = La clase elige la esfera sombreada por vértice entre tres imágenes; la trampa es la que no tiene brillo, porque con 24 segmentos el brillo no desaparece, sino que se reparte por los triángulos que rodean los vértices más brillantes. La ecuación y N son las mismas en los dos lados; solo cambia dónde se evalúa la ecuación. Después de revelarlo, sube el control deslizante de los segmentos y las mitades se van pareciendo a medida que los vértices muestrean la ecuación con más detalle. Advierte sobre los nombres: el sombreado de Phong, la opción por fragmento del menú de sombreado, no es el modelo de iluminación de Phong.

# La línea bajo el primer paso: cómo usar la página con teclado y ratón
tour-hint = Recorre la clase con «Siguiente» (→ o Av Pág); mueve los controles deslizantes; haz clic en la imagen para inspeccionar un píxel; P inicia la presentación.
# Lo mismo en una pantalla táctil
tour-hint-touch = Recorre la clase con «Siguiente»; mueve los controles deslizantes; toca la imagen para inspeccionar un píxel, arrástrala para girar la vista y pellizca para hacer zoom; «Presentar» muestra la imagen en grande.

tour-step-counter = { $count ->
    [one] Paso { $at } de { $count }
   *[other] Paso { $at } de { $count }
}
tour-step-counter-changed = { $count ->
    [one] Paso { $at } de { $count } (modificado)
   *[other] Paso { $at } de { $count } (modificado)
}
tour-previous = ← Anterior
tour-next = Siguiente →
tour-reset = Restablecer este paso (R)
tour-present = Presentar (P)

tour-changed = Cambios: { $changes }.
tour-change-camera-moved = cámara movida
tour-change-camera-zoomed = cámara acercada o alejada
tour-change-value = { $control }: { $from } → { $to }
tour-change-light-value = luz { $light }, { $control }: { $from } → { $to }
tour-change-light-added = luz { $light } añadida
tour-change-light-removed = luz { $light } eliminada
tour-change-more = { $count ->
    [one] { $count } cambio más
   *[other] { $count } cambios más
}
tour-value-on = activado
tour-value-off = desactivado
tour-vector = ({ $x }; { $y }; { $z })

tour-step-announcement = Paso { $at } de { $count }: { $title }
