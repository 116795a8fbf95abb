## El marco de la página: los textos de index.html, los menús Idioma y Tema.

page-title = Iluminación de Phong y la matriz normal
page-views =
    .aria-label = Vistas de la página
page-explore = Explorar
page-practice = Practicar
page-subtitle = Iluminación de Blinn-Phong calculada en coordenadas del ojo, con las normales transformadas por N = (M⁻¹)ᵀ.
page-canvas =
    .aria-label = El objeto iluminado, dibujado con WebGL2. Haz clic en un píxel, o usa las flechas (con Mayús: de 10 en 10), para inspeccionarlo. Arrastra para orbitar, usa la rueda o pellizca para hacer zoom, doble clic para restablecer la vista; las teclas W, A, S, D orbitan, + y − hacen zoom, 0 o Inicio restablecen la vista.
page-inspector = Inspector de píxeles
page-notes =
    .aria-label = Lo que muestra la imagen
page-tour =
    .aria-label = Recorrido guiado
page-pixel-equation =
    .aria-label = La ecuación en el píxel inspeccionado, con sus números
page-legend =
    .aria-label = Leyenda de colores del error de las normales
page-equation = La ecuación de esta página
page-matrices = Matrices: MV, M, M⁻¹, N = (M⁻¹)ᵀ, M = R1·S·R2
page-stack = Pila de matrices: las operaciones que dibujaron esta imagen
page-lecture-editor = Tu clase
page-controls =
    .aria-label = Controles

language-label = Idioma
language-menu-title = El idioma de la página (se recuerda en este navegador); un enlace se abre en el idioma de cada lector
language-unknown = URL: lang: «{ $asked }» no es un idioma de esta página (en, de, es o las configuraciones de prueba long, double, rtl); se muestra { $shown }

theme-label = Tema
theme-menu-title = Los colores de la página: los del sistema, o siempre claro u oscuro (se recuerda en este navegador)
theme-system = Sistema
theme-light = Claro
theme-dark = Oscuro
theme-unknown = URL: theme: «{ $value }» no es light ni dark; se muestra el tema { $shown ->
    [light] claro
   *[dark] oscuro
}

page-link-copied = Enlace copiado.
page-link-copy-by-hand = Copia la dirección de la barra de direcciones (el portapapeles no está disponible aquí).
