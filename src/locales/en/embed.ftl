## Embed mode (?embed): the iframe's title, its link to the full page, the Embed button; the replies of the
## embed protocol to the host page (docs/links.md). The protocol's types (phong:set, phong:error…), field
## names (request, patch, name, step, id) and a $path stay as written: the host page's script names them.

# ?embed= named no panel. $panels: the panels, with commas; $got: what the link said
embed-url-panel = URL: embed: expected nothing or one of { $panels }, got "{ $got }"; showing the picture and its caption only
# The iframe's accessible name, what a screen reader announces for the frame
embed-frame-title = Phong lighting and the normal matrix
# $step: the tour step's title
embed-frame-title-step = Phong lighting and the normal matrix: { $step }
embed-full-page = Open the full page ↗
    .title = This scene on the full page, with its controls, in a new tab
embed-button = Embed
    .title = Copies an <iframe> for this scene (only the picture and its caption) to paste into a page or a slide
embed-code = Embed code
embed-copied = Embed code copied.
embed-copy-by-hand = Copy the embed code from the field (the clipboard is not available here).

## The protocol's replies: $path, $name: a place in the request (request.patch.lights[0]); $kind, $got: what
## kind of value was there (an embed-kind- message, or a number, true, false, null)

embed-too-large = { $name }: larger than the limit of { $limit } (each value counts 1, each string and key its length too); nothing changed
embed-not-plain-list = { $path }: { $kind } is not plain data
# $entry: the index of the missing entry
embed-holes = { $path }: a list with holes (entry { $entry } is missing); send every entry (an empty object keeps a light as it is)
embed-not-plain = { $path }: { $kind } is not plain data (send objects, lists, strings, numbers and booleans)
embed-bad-id = request: id must be a string of at most { $max } characters or a finite number, got { $got }; nothing changed
# $type: what the request's type said; $types: the request types, with commas
embed-unknown-type = request: unknown type "{ $type }" (requests: { $types }); nothing changed
embed-unknown-field = request: unknown field '{ $key }' ignored
embed-bad-name = request: name: expected a preset's name ({ $presets }), got { $got }; nothing changed
embed-bad-step = request: step: expected a step's number (1, 2, …), got { $got }; nothing changed
embed-no-patch = request: phong:set needs a patch, e.g. {"{"}"material": {"{"}"shininess": 10{"}"}{"}"}; nothing changed
embed-bad-patch = request: patch: expected an object, as window.demo.set takes, got { $got }; nothing changed
# $error: why, as the page's code said it
embed-failed = request: the page could not carry it out ({ $error })
# $step: the step asked for; $count: the lecture's number of steps
embed-step-range = request: step: { $step } is not a step of the lecture (1 to { $count }); nothing changed
# $text: the string, clipped
embed-kind-string = a string ("{ $text }")
embed-kind-list = a list
embed-kind-object = an object
# $name: JavaScript's name of the object's class (Map, Date…)
embed-kind-class = a { $name }

## The box a reader sees who opened the multi-file page from disk (file://), where the browser blocks its
## script: index.html's last script shows it, built in before the page's script would run. $link: a link to
## the single file, named phong-lighting.html; $command: the command npm run preview.
embed-file-warning = the browser blocks its script. Open { $link } (the single file beside it) instead, or serve this folder over http, e.g. { $command }.
    .heading = This page cannot run from a file on disk:
