## Los paneles junto a la imagen (src/ui/panels.js): las matrices, las operaciones de la pila de matrices y
## la leyenda de la vista de error de la normal; y las cabeceras ocultas de cada tabla de matriz (src/ui/dom.js).

panels-matrix-row = fila { $row }
panels-matrix-column = columna { $column }
panels-object = objeto
    .aria-label = objeto cuyas matrices se muestran
panels-not-finite = MV no es finita: no hay nada que descomponer.
panels-label-model-view = matriz modelo-vista
panels-label-inverse = inversa de M
panels-label-normal-matrix = matriz normal
panels-label-factors = R1 por la inversa de S por R2
panels-upper-left = { $M } = submatriz 3×3 superior izquierda
panels-det-condition = det M = { $det }, número de condición κ = σ_max/σ_min = { $condition }
panels-factors-sliders = M = R1 · S · R2 tal como la página la construyó con los controles deslizantes: R1 = V·R, el giro V de la cámara por los controles de rotación R = Rx·Ry·Rz; S = { $S }, los controles de escala (con los signos elegidos); R2 = R₂, los controles de preRotate (Rx·Ry·Rz). La traslación T no entra en M.
panels-factors-svd = M = R1 · S · R2 por la descomposición en valores singulares: aquí M es un producto más largo (las escalas y giros propios de la pila), no un único R·S·R₂ de los controles deslizantes.
panels-factors-svd-order = Sus factores están ordenados y con signo para seguir los ejes propios del objeto (R2 tan cerca de la identidad como la descomposición permite): S = { $S }.
panels-derivation-head = N a partir de los factores, con la inversa en el orden correcto:
panels-derivation-inverse = M⁻¹ = R2⁻¹ · S⁻¹ · R1⁻¹ = R2ᵀ · S⁻¹ · R1ᵀ (la inversa de un producto toma los factores en orden inverso; la inversa de una rotación es su traspuesta)
panels-derivation-transpose = N = (M⁻¹)ᵀ = (R1ᵀ)ᵀ · (S⁻¹)ᵀ · (R2ᵀ)ᵀ = R1 · S⁻¹ · R2 (la traspuesta vuelve a invertir el orden; S⁻¹ es diagonal, su propia traspuesta)
panels-derivation-slide = La diapositiva de la clase escribe M⁻¹ = R1⁻¹S⁻¹R2⁻¹: el orden es R2⁻¹S⁻¹R1⁻¹. Su N final = R1S⁻¹R2 es correcta.
panels-derivation-factors = N = R1 · S⁻¹ · R2 con S⁻¹ = { $inverse }: las mismas rotaciones, la escala invertida y la misma N que (M⁻¹)ᵀ de arriba:
panels-singular = M es singular (det M = 0): M⁻¹ y S⁻¹ no existen, así que N = (M⁻¹)ᵀ no se puede formar.
panels-singular-cofactor = La página usa N = sign(det M)·cof(M), la matriz de cofactores (columnas b×c, c×a, a×b de M = [a b c]): donde M es invertible es (M⁻¹)ᵀ·det M, un múltiplo que normalize() elimina. Aquí cof(M) = R1·cof(S)·R2 con cof(S) = diag(s_y·s_z, s_z·s_x, s_x·s_y) = { $cofactor }: envía cada normal de la superficie a { $column ->
        [1] un múltiplo de la primera columna de R1
        [2] un múltiplo de la segunda columna de R1
        [3] un múltiplo de la tercera columna de R1
       *[other] casi una sola dirección
    }, la única normal de la superficie aplanada, que la ilumina.
panels-singular-degenerate = M aplasta el objeto en una línea o un punto, que no cubre ningún píxel: cof(M) también es cero, así que la página sube la identidad como N.
panels-singular-uploaded = N = sign(det M)·cof(M), tal como se sube (entrada mayor 1)
panels-singular-identity = N, tal como se sube (la identidad)
panels-note-similarity = Una semejanza (rotación, traslación, escala uniforme): N es igual a M salvo un factor de escala, así que, tras normalizar, la M ingenua da las mismas normales. La página toma este atajo.
panels-note-mirrored = M refleja el espacio (det M < 0): la página conserva el signo de det M en N para que las normales apunten hacia fuera, e invierte el sentido de giro de las caras frontales.
panels-note-naive = La iluminación usa ahora M en lugar de N: incorrecta dondequiera que la escala no sea uniforme.
panels-note-object = La iluminación usa ahora las normales del espacio del objeto sin transformar: ignoran toda rotación y escala.

panels-stack-hint = Cada operación, sangrada según la profundidad de la pila, con la matriz que deja en la cima de la pila (la MV que usa un dibujo):
panels-stack-depth = profundidad { $depth }
panels-stack-matrix = matriz tras { $operation }

panels-legend = Cada píxel muestra el ángulo entre la normal que usó la iluminación y la correcta, N·n:
panels-legend-ramp = escala de colores de 0° a { $max }°
panels-degrees = { $degrees }°

# An object of the scene: $name is object, or base and arm in the arm scene
panels-object-name = { $name ->
    [base] base
    [arm] brazo
   *[object] objeto
}
