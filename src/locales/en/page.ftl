## The page's frame: index.html's own words, the Language and Theme menus.

page-title = Phong lighting and the normal matrix
page-views =
    .aria-label = Views of the page
page-explore = Explore
page-practice = Practice
page-subtitle = Blinn-Phong lighting computed in eye coordinates, with normals transformed by N = (M⁻¹)ᵀ.
page-canvas =
    .aria-label = The lit object, drawn with WebGL2. Click a pixel, or use the arrow keys (Shift: by 10), to inspect it. Drag to orbit, wheel or pinch to zoom, double-click to reset the view; keys W, A, S, D orbit, + and − zoom, 0 or Home reset the view.
page-inspector = Pixel inspector
page-notes =
    .aria-label = What the picture shows
page-tour =
    .aria-label = Guided tour
page-pixel-equation =
    .aria-label = The equation at the inspected pixel, with its numbers
page-legend =
    .aria-label = Normal-error colour legend
page-equation = The equation on this page
page-matrices = Matrices: MV, M, M⁻¹, N = (M⁻¹)ᵀ, M = R1·S·R2
page-stack = Matrix stack: the operations that drew this frame
page-lecture-editor = Your lecture
page-controls =
    .aria-label = Controls

language-label = Language
language-menu-title = The page's language (remembered in this browser); a link opens in each reader's own language
# $asked: what ?lang= said; $shown: the language shown instead, in its own name
language-unknown = URL: lang: "{ $asked }" is not a language of this page (en, de, es, or the test locales long, double, rtl); showing { $shown }

theme-label = Theme
theme-menu-title = The page's colours: the system's setting, or always light or dark (remembered in this browser)
theme-system = System
theme-light = Light
theme-dark = Dark
# $value: what ?theme= said; $shown: the theme shown instead
theme-unknown = URL: theme: "{ $value }" is not light or dark; showing the { $shown ->
    [light] light
   *[dark] dark
} theme

page-link-copied = Link copied.
page-link-copy-by-hand = Copy the address from the address bar (the clipboard is not available here).
