## Los presets: el pie de imagen de cada escena con nombre (lo que muestra la imagen) y sus botones.

# La frase que cierra los pies de imagen de los pasos iluminados con la M ingenua, que para ellos es correcta
-preset-one-toggle = Su error de la normal es 0° (azul oscuro) en todas partes: muéstralo con el botón de abajo.

preset-lecture-caption = La ecuación de la clase sobre una esfera: término ambiental, difuso y un brillo de Blinn-Phong de una luz direccional.
preset-non-uniform-scale-caption = Escala (1,5; 0,6; 1) girada 30° alrededor de z: N = (M⁻¹)ᵀ mantiene las normales perpendiculares a la superficie estirada.
preset-high-shininess-caption = Exponente de brillo s = 1024: el brillo (ĥ·n̂)^s se reduce a un punto pequeño y brillante.
preset-ambient-only-caption = Solo I_a = g_a + Σ l_a·m_a: sin los términos difuso y especular, la esfera es un disco plano de un solo color.
preset-mirrored-caption = La escala x = −1 refleja la letra F: se lee al revés. det M < 0, y N conserva ese signo, así que la iluminación sigue siendo correcta (las caras que miran a la luz, arriba a la derecha, están iluminadas); el espejo invierte el sentido de recorrido de los triángulos, así que las caras frontales son las que van en sentido horario.
preset-flattened-caption = La escala z = 0 aplana la esfera en un disco: M no tiene inversa, pero N (la forma de cofactores) sigue dando al disco su única normal, iluminado aquí por una luz puntual situada encima.
preset-per-vertex-caption = La misma esfera de 24 segmentos sombreada por fragmento (izquierda) y por vértice, Gouraud (derecha): a la derecha la ecuación solo se evalúa en los vértices y los colores se interpolan, así que el brillo toma la forma de los triángulos.
preset-two-lights-caption = Dos luces puntuales sobre un toro, cálida desde la izquierda y fría desde la derecha: cada una suma su propio término difuso y especular.
preset-diffuse-only-caption = Solo I_d = Σ max(l̂·n̂, 0)·l_d·m_d: el término difuso solo, más brillante donde la superficie mira a la luz y negro donde se aparta de ella.
preset-specular-only-caption = Solo I_s = Σ [l̂·n̂ > 0]·max(ĥ·n̂, 0)^s·l_s·m_s: el brillo solo, donde el vector medio ĥ coincide con la normal.
preset-phong-specular-caption = El (ĥ·n̂)^s de Blinn (izquierda) junto al modelo de Phong (derecha), max(r̂·v̂, 0)^s, con r̂ el reflejo de l̂: con la misma s, el brillo de Phong es más pequeño.
preset-normals-are-directions-caption = Una normal es una dirección, no un punto: transformadas por M (naranja), las normales se inclinan con el estiramiento; transformadas por N = (M⁻¹)ᵀ (cian), siguen perpendiculares a la superficie.
preset-translation-only-caption = La traslación no afecta a las normales: aquí la transformación del modelo solo desplaza la esfera, así que incluso iluminada con la M ingenua (normales transformadas por M) está bien iluminada. { -preset-one-toggle }
preset-rotation-only-caption = La rotación gira las normales con la superficie: para una rotación R, (R⁻¹)ᵀ = R, así que el toro iluminado con la M ingenua está bien iluminado. { -preset-one-toggle }
preset-uniform-scale-caption = Una escala uniforme (0,6) solo cambia la longitud de M·n, que normalize() elimina: la esfera pequeña iluminada con la M ingenua está bien iluminada. { -preset-one-toggle }
preset-naive-normals-caption = La misma esfera estirada dos veces: a la izquierda sus normales se transforman por N = (M⁻¹)ᵀ; a la derecha, por la M ingenua, que las inclina hacia el estiramiento, así que el sombreado y el brillo caen en lugares equivocados.
preset-normal-error-caption = El ángulo entre M·n y la N·n correcta con la escala (1,5; 0,6; 1): ninguno donde la superficie mira a un eje de la escala, el mayor entre medias.
preset-object-space-normals-caption = Normales dejadas en el espacio del objeto (derecha) junto a N (izquierda): mientras el toro gira, N mantiene el brillo orientado hacia la luz, mientras que las normales sin transformar ignoran cualquier rotación, así que a la derecha cada punto conserva su tono y el sombreado gira con el toro como si estuviera pintado.
preset-rotate-scale-rotate-caption = M = R1·S·R2 en un cubo: girado 40° alrededor de z, escalado por (1; 0,45; 0,7) y girado de nuevo. El panel de matrices descompone M y muestra N = R1·S⁻¹·R2, las mismas rotaciones con la escala invertida.
preset-tangent-argument-caption = Por qué funciona N: una normal n es perpendicular a toda tangente t (nᵀt = 0). M lleva las tangentes a la superficie estirada (M·t); N·n sigue siendo perpendicular a ellas, ya que (N·n)ᵀ(M·t) = nᵀ·NᵀM·t = nᵀt = 0 cuando NᵀM = I, N = (M⁻¹)ᵀ. M·n se aparta de la perpendicular ⊥ propia de la superficie. Haz clic, o usa las flechas, para mover el punto; el inspector de píxeles muestra los números.
preset-derivation-stages-caption = M = R1·S·R2 factor a factor («Siguiente» añade uno), tal como lo muestra el panel de matrices: S estira el cubo, y S⁻¹ en N = R1·S⁻¹·R2 mantiene sus normales perpendiculares a las caras estiradas.
preset-eye-coordinates-caption = La iluminación se calcula en coordenadas del ojo: la cámara ha orbitado 50°, la luz se queda quieta en el mundo (los ejes discontinuos X, Y, Z son los del mundo; los continuos x, y, z, los del toro), y p_eye, n̂, l̂ y v̂ en el inspector de píxeles son vectores en el espacio del ojo (los ejes del ojo, abajo a la izquierda).
preset-matrix-stack-caption = Una base y un brazo colocados con push y pop: la escala de la base se queda dentro de su par push/pop, y el brazo hereda solo el giro y la articulación. La lista de la pila muestra cada operación con su MV.

# El botón bajo un pie de imagen que muestra la vista del error de la normal, y su texto una vez mostrada
preset-show-error = Mostrar el error de la normal
preset-show-lit = Mostrar la imagen iluminada
