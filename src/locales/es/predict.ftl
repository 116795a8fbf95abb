## Las predicciones del recorrido: «Predice y luego descubre».

predict-practise = Practicar esto
predict-ask = Predecir primero
predict-ask-hint = una pregunta antes de la respuesta
predict-reveal = Descubrir
predict-how-presenting = Predecid en voz alta: Siguiente (→) descubre la imagen.
predict-how = «Descubrir» muestra la imagen; Siguiente avanza sin ella.
predict-loading = Cargando la pregunta…
predict-title = Predice y luego descubre
predict-inspect = Inspeccionar ese punto
predict-answer = La respuesta.
predict-caption-why = El texto de arriba explica por qué.
predict-again = Inténtalo de nuevo o descubre la imagen.
predict-point-how = Haz clic en la imagen, o enfócala (Tab) y mueve el punto con las flechas; luego compruébalo.
predict-check-point = Comprobar este punto
predict-load-failed = No se pudo cargar la pregunta: «Descubrir» muestra la imagen.

predict-high-shininess-question = La imagen está dibujada sin su término especular. Con s = 1024, ¿dónde será más intenso el brillo especular (ĥ·n̂)^s? Pon el punto ahí en la imagen y luego compruébalo.
predict-naive-normals-question = La misma esfera estirada dos veces: una mitad transforma sus normales con N = (M⁻¹)ᵀ, la otra con la propia M. ¿Qué mitad está mal iluminada?
predict-mirrored-question = La imagen muestra la letra F antes del espejo. La escala x = −1 la refleja: det M = −1. ¿Qué imagen muestra la F reflejada iluminada con N = (M⁻¹)ᵀ?
predict-per-vertex-question = La imagen muestra la esfera de 24 segmentos sombreada por fragmento: la ecuación en cada píxel. Por vértice (Gouraud), la ecuación se evalúa solo en los vértices y los colores se interpolan entre ellos. ¿Qué imagen muestra la esfera sombreada por vértice?
predict-label-one-half = una mitad
predict-label-other-half = la otra mitad
