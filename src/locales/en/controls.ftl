## The control panel: its sections, controls, buttons and readouts; the keys and labels on the picture;
## the OBJ file and the saved picture's messages; the stages of M = R1·S·R2; Play, presentation and print.

## Sections of the panel

controls-section-scene = Scene
controls-section-object = Object
controls-section-normals = Normals and axes
controls-section-transform = Transform (MV = V·T·Rx·Ry·Rz·S·R₂)
controls-section-camera = Camera (V)
controls-section-material = Material
controls-section-ambient = Global ambient
controls-section-lights = Lights

# The links at the top of the panel that move the keyboard to a section
controls-skip-to = Skip to:
    .aria-label = Skip to a section
controls-skip-material = material
controls-skip-lights = lights
controls-skip-transform = transform
controls-skip-camera = camera

## The controls' labels and their options. A label's note in parentheses at its end is left out of the
## control's accessible name, so keep a note there in parentheses.

controls-scene-kind = scene
controls-scene-kind-single = one object
controls-scene-kind-arm = base and arm (push/pop)
controls-mesh-kind = mesh
controls-mesh-kind-sphere = sphere
controls-mesh-kind-cube = cube
controls-mesh-kind-torus = torus
controls-mesh-kind-letter-f = letter F (asymmetric)
controls-mesh-kind-teapot = Utah teapot
controls-mesh-kind-file = opened OBJ file
controls-segments = segments
controls-shading = shading
controls-shading-fragment = per-fragment (Phong shading)
controls-shading-vertex = per-vertex (Gouraud shading)
controls-term-ambient = ambient
controls-term-diffuse = diffuse
controls-term-specular = specular
controls-specular-model = specular
controls-specular-model-blinn = Blinn: (ĥ·n̂)^s, half-angle
controls-specular-model-phong = Phong: (r̂·v̂)^s, reflection
controls-background = background
controls-background-theme = the page theme's
controls-background-light = light grey
controls-background-dark = dark grey
controls-normal-matrix = normals transformed by
controls-normal-matrix-correct = N = (M⁻¹)ᵀ (correct)
controls-normal-matrix-naive = M (naive)
controls-normal-matrix-object = nothing (object space)
controls-output = picture
controls-output-shaded = lit
controls-output-normal-error = normal error (degrees)
controls-split = split view
controls-split-none = off: one picture
controls-split-normal-matrix = N | M (naive)
controls-split-shading = per fragment | per vertex
controls-split-specular = Blinn | Phong
controls-split-output = lit | normal error
controls-split-object-space = N | object space
controls-show-normals = normal vectors:
controls-show-axes = axes:
controls-show-lights = lights (drag a handle to move its light):
controls-show-tangents = tangent argument at the inspected point (M·t, M·n, N·n, ⊥)
controls-translate = translate T
controls-rotate = rotate R (degrees)
controls-scale = scale S (through 0 to negative: flattened, mirrored)
controls-pre-rotate = rotate R₂ before scaling (degrees)
controls-arm-base = arm: base°
controls-arm-elbow = arm: joint°
controls-camera-yaw = yaw°
controls-camera-pitch = pitch°
controls-camera-distance = distance
controls-material-ambient = ambient
controls-material-diffuse = diffuse
controls-material-specular = specular
controls-shininess = shininess
controls-global-ambient = global ambient
controls-light-enabled = on
controls-light-type = type
controls-light-type-directional = directional
controls-light-type-point = point
controls-light-position = position (world; for a directional light, the direction toward it)
controls-light-ambient = ambient
controls-light-diffuse = diffuse
controls-light-specular = specular

## How a control is named to a screen reader and in messages

# A light's control: $n is the light's number, $name the control's own name ("position", "l_d,2 diffuse")
controls-name-light = light { $n } { $name }
# A vector's or a colour's part: $name the control, $component x, y, z, a colour's channel or "intensity"
controls-name-component = { $name }, { $component }
# A control with a symbol, in messages: $symbol is the lecture's symbol (g_a), $words its label
controls-name-symbol = { $symbol } ({ $words })
controls-component-red = red
controls-component-green = green
controls-component-blue = blue
# The text field beside a slider; $name is the slider's name
controls-value-name = { $name }, value
# What a screen reader says for an angle slider; $value is the number as shown
controls-unit-degrees = { $value } degrees
controls-reset =
    .aria-label = reset { $name }
    .title = Reset to this step's value (or double-click the label)

## A colour control

controls-color = colour
controls-intensity = intensity
controls-rgb = RGB
# $name: the colour control's name (m_d diffuse)
controls-color-name = { $name }, colour
controls-intensity-name = { $name }, intensity

## Buttons

controls-reset-view = Reset view
controls-undo = ↶ Undo
    .title = Undo (Ctrl+Z)
controls-redo = ↷ Redo
    .title = Redo (Ctrl+Shift+Z or Ctrl+Y)
controls-reset-all = Reset all
    .title = Every control back to this step's preset
controls-play = ▶ Play
    .title = Turn the object about its y axis on its own, or stop it (K)
controls-pause = ❚❚ Pause
controls-leave-presentation = Leave (Esc)
controls-add-light = Add a light
# $n: the light's number
controls-remove-light = Remove
    .aria-label = Remove light { $n }
controls-light-summary = Light { $n }

## The step menu

controls-step = step
# $n: the step's number in the tour; $title: its title
controls-step-option = { $n }. { $title }
controls-step-changed = changed (copy the link to keep it)
controls-copy-link = Copy link

## The OBJ file

controls-file-open = Open an OBJ file…
    .aria-label = OBJ file to open
controls-file-hint = or drop one on the page; not kept in the link
controls-file-not-in-link = an opened file is not in the link; the link shows the scene with the step's own mesh
# $name: the file's name; $count: how many triangles (a number, for the plural), $triangles: the same as
# written (no digit grouping); $normals: computed or file; $link: controls-file-not-in-link
controls-file-opened = file: opened { $name }: { $count ->
        [one] one triangle
       *[other] { $triangles } triangles
    }, { $normals ->
        [computed] normals computed (area-weighted)
       *[file] normals from the file
    }; { $link }
# $reason: what is wrong with the file (from the OBJ reader)
controls-file-refused = file: { $name }: { $reason }; kept the current mesh
# $size and $limit in MB
controls-file-too-large = the file is { $size } MB, over the limit of { $limit } MB

## The saved picture (a PNG with the scene's link in it)

# $keyword: the PNG text chunk's keyword, as the file has it
controls-picture-no-link = picture: this PNG holds no scene link (no "{ $keyword }" text): only pictures saved by this page's "Save picture" button do; the scene is unchanged
controls-picture-no-scene = picture: the PNG's scene link is not a link with a scene (#…) in it; the scene is unchanged
# $reason: what is wrong with the PNG
controls-picture-damaged = picture: { $reason }; the scene is unchanged

## The keys to the lines

controls-key-correct = N·n (correct)
controls-key-naive = M·n (naive)
controls-key-axes = the object's bright, the world's dim, the eye's lower left
controls-overlay-key =
    .aria-label = Key to the lines on the picture
controls-axis-letters =
    .aria-label = the axes' letters
controls-overlay-normals-correct = N·n: normals by N = (M⁻¹)ᵀ
controls-overlay-normals-naive = M·n: normals by the naive M
controls-overlay-axes-object = the object's axes
controls-overlay-axes-world = the world's axes (dashed)
controls-overlay-axes-eye = eye axes (lower left)
# $n: the light's number
controls-overlay-light-name = light { $n }
# $n: the light's number; $type: point or directional
controls-overlay-light = light { $n } ({ $type ->
        [point] a point light
       *[directional] its direction
    })
controls-overlay-tangents = (⊥: the surface's own perpendicular)
controls-overlay-arrows = the pixel's vectors
controls-split-labels =
    .aria-label = the split view: the left half, then the right half

## The specular plot in the pixel inspector. $a and $b are the two unit vectors (ĥ and n̂, or r̂ and v̂),
## $s the shininess.


## The printed handout

# $link: the scene's link
controls-print-link = This scene: { $link }

## The derivation's stages, M = R1·S·R2. The matrices and diag(…) are the lecture's notation.

controls-stages =
    .aria-label = Stages of M = R1·S·R2
controls-stage-previous = ← Previous stage
controls-stage-next = Next stage →
controls-stage-object = Object
# $n: the stage's number; $count: how many; $matrices: the stage's M and N (M = S·R2, N = S⁻¹·R2)
controls-stage-head = Stage { $n } of { $count }: { $matrices }.
# $camera: turned when the camera has turned (the matrices panel then shows R1 times V), else still
controls-stage-object-more = The object as modelled{ $camera ->
        [turned] {" "}(the matrices panel shows it times the camera's turn V)
       *[still] {""}
    }: its normals are perpendicular to its faces.
# $rotation: R2 as turns, Rx(30°)·Ry(10°), or I
controls-stage-r2-more = R2 = { $rotation } turns the surface and its normals alike (a rotation is its own N): still perpendicular.
# $scale: S as diag(…); $cofactor: cof(S) as diag(…)
controls-stage-flat-more = S = { $scale } flattens the surface. S⁻¹ does not exist: the page turns the normals by the cofactor form cof(S) = { $cofactor } instead, which still gives the flat surface its one normal.
# $scale: S, $inverse: S⁻¹, each as diag(…); $mirrors: yes when S mirrors (an odd number of negative factors)
controls-stage-scale-more = S = { $scale } { $mirrors ->
        [yes] mirrors and scales
       *[no] scales
    } the surface; the normals go through S⁻¹ = { $inverse }, which keeps them perpendicular to it, where M·n leans with the stretch.
# $rotation: R1 as turns; $camera: turned or still (as above); $normals: cofactor when S has a 0, else inverse
controls-stage-r1-more = R1 = { $rotation }{ $camera ->
        [turned] {" "}(the matrices panel shows it times the camera's turn V)
       *[still] {""}
    } turns the stretched surface and its normals with it: { $normals ->
        [cofactor] the cofactor form
       *[inverse] the same N as (M⁻¹)ᵀ
    }, in the matrices panel.
# The matrices panel's note during a stage: $n the stage, $count how many, $matrix M so far (I, R2, S·R2)
controls-stage-panel-note = Stage { $n } of { $count } of the derivation: the tables show M = { $matrix } so far; the factors still to come are the identity here, not the sliders' values.
# Why a dropped PNG could not be read: $kind is signature, short, crc or text; $part names the chunk or text
controls-picture-reason = { $kind ->
    [signature] not a PNG file (its first bytes are not the PNG signature)
    [crc] the PNG is damaged (the { $part } chunk's CRC does not match)
    [text] the PNG's { $part } text is damaged
   *[short] the PNG is cut short
}
