## The page's messages: what a link, a script or a typed value asked that the page could not do as asked
## (the messages list under the picture), the fatal box, the notices, the OBJ file's errors.
## A $path is a field's place in the scene's JSON (state.material.shininess): it stays as written.

## Links (the address's hash and query). "URL:" starts every message about the address.
## A message's .problem is the problem alone, without what the page did instead: a lecture's step says it with
## "left out" after it (lecture-read-scene-bad).

# $message: one of the messages below, about the link's state
app-url-message = URL: { $message }
# $length and $max: numbers of characters; $preset: a preset's name
app-url-too-long = URL: the hash is { $length } characters long, over the limit of { $max }; ignored it and loaded the '{ $preset }' preset
    .problem = the hash is { $length } characters long, over the limit of { $max }
# $key: a parameter's name as the link has it
app-url-unknown-parameter = URL: unknown parameter '{ $key }' ignored
app-url-repeated = URL: { $key }: given more than once; used the first
# $step: what the link said; $count: the tour's number of steps
app-url-step-unknown = URL: step: "{ $step }" is not a step of the tour (1 to { $count }); loaded step 1
    .problem = step: "{ $step }" is not a step of the tour (1 to { $count })
# $version: the link's format; $current: the page's format
app-url-step-unknown-old = URL: step: "{ $step }" is not a step of the tour (1 to { $count }); loaded step 1 (a link without v={ $current } counts the steps as link format { $version } did)
    .problem = step: "{ $step }" is not a step of the tour (1 to { $count })
app-url-step-ignored = URL: step: ignored, since the link names a preset
# $preset: what the link said; $loaded: the preset shown; $presets: every preset's name, with commas
app-url-preset-unknown = URL: preset: unknown preset "{ $preset }"; loaded '{ $loaded }' (presets: { $presets })
    .problem = preset: unknown preset "{ $preset }"
# $escape: the end of the link as typed; $base: the preset (a tour step's name) shown instead
app-url-state-cut = URL: state: could not be read: the link was cut off inside it (it ends in "{ $escape }"); showed the '{ $base }' step without it. Copy the whole link again to get the changed scene.
    .problem = state: could not be read: the link was cut off inside it (it ends in "{ $escape }")
app-url-state-escape = URL: state: could not be read: "{ $escape }" is not a %-escape; showed the '{ $base }' step without it
    .problem = state: could not be read: "{ $escape }" is not a %-escape
app-url-state-json = URL: state: not valid JSON (was the link cut off?); showed the '{ $base }' step without it
    .problem = state: not valid JSON (was the link cut off?)
# $message: app-file-not-in-link
app-url-state-file = URL: state.mesh.kind: { $message }
# $base: the preset the link names; $kind: its mesh (sphere, cube, torus, teapot…), as the link writes it
app-file-not-in-link = an opened file is not in the link; the link shows this scene with the '{ $base }' step's mesh ({ $kind })
# $values: what the link gave, each in quotes, with commas
app-url-version-repeated = URL: v: given { $count } times ({ $values }); used the first
# $text: what the link said; $version: the page's link format
app-url-version-invalid = URL: v: "{ $text }" is not a link format version (a whole number from 1); read the link as format { $version }
# $version: the link's format; $current: the newest the page reads
app-url-version-newer = URL: v: this link was made with a newer version of the page (link format { $version }; this page reads up to { $current }): it shows the closest scene it can
# $message: what changed between two link formats; $version: the format that changed it
app-url-migrated = URL: { $message } (link format { $version })

## The scene's fields checked (a link's state, window.demo.set, the embed protocol). $got, $kept: a value as
## JSON writes it, or one of the app-value- messages.

app-state-no-file = state.mesh.kind: no OBJ file is open (open one with the file button or drop it on the page); kept { $kept }
# $count: a number to choose the words by; $shown: the same number, as shown
app-state-more = { $count ->
   *[other] … and { $shown } more problems
}
app-state-expected-numbers = { $path }: expected { $count } numbers, got { $got }; kept { $kept }
# $values: the allowed values, with commas
app-state-expected-one-of = { $path }: expected one of { $values }, got { $got }; kept { $kept }
app-state-expected-boolean = { $path }: expected true or false, got { $got }; kept { $kept }
app-state-expected-object = { $path }: expected an object, got { $got }; kept the current values
app-state-unknown-field = { $path }: unknown field '{ $key }' ignored
app-state-expected-list = { $path }: expected a list, got { $got }; kept the current list
app-state-too-many = { $path }: at most { $max } entries, got { $count }; kept the first { $max }
app-state-not-number = { $path }: expected a number from { $min } to { $max }, got { $got }; kept { $kept }
app-state-outside = { $path }: { $value } is outside { $min } to { $max }; clamped to { $set }
app-state-not-whole = { $path }: expected a whole number, got { $value }; rounded to { $set }
# A typed value, named in a control's words ($name: "shininess", "light 1, red"); the numbers in the locale
app-control-not-number = { $name }: { $got } is not a number from { $min } to { $max }; kept { $kept }
app-control-not-number-typed = { $name }: { $got } is not a number from { $min } to { $max }; kept { $kept }. Type digits, with a dot for decimals (1.5).
app-control-outside = { $name }: { $value } is outside { $min }…{ $max }; set to { $set }
app-control-not-whole = { $name }: { $value } is not a whole number; rounded to { $set }
# What a value was, where it cannot be shown: $count (to choose the words by) and $shown entries
app-value-list = { $count ->
   *[other] a list of { $shown }
}
app-value-object = an object
# $kind: JavaScript's name of the value's type
app-value-kind = { $kind ->
    [function] a function
    [symbol] a symbol
    [bigint] a bigint
    [string] a string
   *[other] a { $kind }
}

## An OBJ file a reader opened: what is wrong with it. $line: a line's number in the file;
## $keyword, $text: what the file has there, as written.

app-obj-empty = the file is empty
app-obj-binary = the file is binary, not OBJ text
app-obj-not-utf8 = the file is binary, not OBJ text (it is not UTF-8)
app-obj-not-obj-line = this is not OBJ text (line { $line } starts with "{ $keyword }")
app-obj-not-obj = this is not OBJ text (no v or f lines)
# $keyword: v or vn
app-obj-three-numbers = line { $line }: "{ $keyword }" needs three numbers
app-obj-not-number = line { $line }: "{ $text }" is not a number
# $max: the largest coordinate allowed
app-obj-too-far = line { $line }: the coordinate { $text } is beyond ±{ $max }
# $what: vertex or normal
app-obj-not-index = line { $line }: "{ $text }" is not a { $what ->
    [vertex] vertex
   *[normal] normal
} index
# $index: the index as written; $count: how many vertices or normals the file has so far
app-obj-index-range = line { $line }: { $what ->
    [vertex] vertex
   *[normal] normal
} index { $index } is out of range ({ $count } so far)
app-obj-face-corners = line { $line }: a face needs at least three corners
app-obj-too-many = the file has more than { $max } triangles, the limit
app-obj-no-faces = the file has no faces
app-obj-no-size = the faces have no size (every vertex is at one point)

## The page's other messages.

# $min, $max: pixels; $got: what ?size= said
app-url-size = URL: size: expected a whole number of pixels from { $min } to { $max }, got "{ $got }"; the canvas follows the window
# $error: why, as the browser said it (often in English)
app-practice-not-loaded = practice: the exercises could not be loaded ({ $error })
# $from: the door a change came through (control: a control of the page); $message: what it did not take as given
app-from = { $from ->
    [control] control
   *[other] { $from }
}: { $message }
# $precision: the bits the GPU reports
app-highp = This GPU reports { $precision ->
    [0] no
   *[other] { $precision }
} bits of highp float precision in fragment shaders (23 are needed): highlights may be drawn wrong.
app-context-lost = The WebGL context was lost; the picture comes back when the browser restores it.

## The fatal box, where the picture cannot be drawn at all.

app-no-webgl2 = This page needs WebGL2, and this browser did not provide it.
app-no-webgl2-help = Use a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration (or WebGL) is not turned off in its settings.
# $name: the shader's file (shaders/phong.frag)
app-fatal-shader-compile = The shader { $name } failed to compile.
# $name: the program's name (phong, lines)
app-fatal-shader-link = The program { $name } failed to link.
# $message: what went wrong (app-worker-stopped, or the browser's words)
app-fatal-drawing = Drawing failed: { $message }
# $error: the browser's words, or app-worker-error
app-worker-stopped = the render worker stopped ({ $error })
app-worker-error = an error
app-save-picture = Save picture (PNG)
    .title = A PNG of the picture whose metadata holds this scene's link: drop it on the page to open the scene again
# $error: why, as the browser said it
app-save-picture-failed = picture: could not save the picture ({ $error })
# The printed handout's description of the picture. $title: the step's title; $caption: its caption
app-print-picture = The picture: { $title }. { $caption }

## The split view's labels on each half (a formula's label, N = (M⁻¹)ᵀ, is the same in every language).

app-split-naive = M (naive)
app-split-fragment = per fragment
app-split-vertex = per vertex (Gouraud)
app-split-lit = lit
app-split-normal-error = normal error θ
app-split-object-space = object space (no N)
