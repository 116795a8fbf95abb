## Lecture files read back (src/lecture/format.js, pack.js, edit.js): what is wrong with a document.
## Field names in quotes ("format", "steps", title, controls.hidden) are the file's own JSON names and
## stay as they are in every language.

# A new lecture's title, written into the document
lecture-default-title = My lecture
# The title of a lecture document that has none
lecture-untitled = A lecture
# The title of a step that has none, written into the document
lecture-untitled-step = Untitled step
# A new step's title, before the author types one
lecture-new-step = A new step
# $size: a size already formatted, e.g. 1.2
lecture-size-mb = { $size } MB
lecture-size-kb = { $size } kB

# What the messages call a lecture when nothing names it
lecture-name-default = the lecture
lecture-name-kept = the lecture kept in this browser
lecture-name-editing = the lecture being edited
lecture-name-edit = lecture
lecture-name-link = the lecture in the link
lecture-name-other-window = the other window's lecture
# $name: a file's name as the reader gave it
lecture-name-file = the file "{ $name }"
# $name: the address ?lecture= gave
lecture-name-url = the lecture "{ $name }"

# Every message about a document: $name is one of the lecture-name-… messages, $message what is wrong
lecture-read-about = { $name }: { $message }
# A bad step: $number its place in the lecture (1, 2, …), $title its title as written, $message what is wrong
lecture-read-step = step { $number } ("{ $title }"): { $message }
lecture-read-step-untitled = step { $number }: { $message }
# $size, $limit: sizes such as "10.0 MB"
lecture-read-too-big = is { $size }, over the limit of { $limit } for a lecture; not opened
# $error: the browser's own words, in English
lecture-read-not-json = is not JSON ({ $error }); not opened. A lecture is the .json file that "Save lecture" writes.
# $format: the format's name, phong-lecture
lecture-read-not-lecture = is not a lecture (a lecture file says "format": "{ $format }"); not opened
# $version: what the file says; $newest: the newest format this page reads
lecture-read-bad-version = "version": { $version } is not a version of the lecture format (1 to { $newest }); not opened
lecture-read-newer = was written by a newer version of this page (lecture format { $version }; this page reads formats 1 to { $newest }); not opened. Open it in the page it was made with, or update this one.
# $field: a field's name in the file
lecture-read-unknown-field = unknown field "{ $field }" ignored
lecture-read-no-steps = has no "steps" list; not opened
# $count: the steps in the file; $limit: the most a lecture may have
lecture-read-too-many-steps = has { $count } steps, over the limit of { $limit }; opened the first { $limit }
lecture-read-no-step-opened = has no step that could be opened
# $field: the field's name in the file; $kind: the JSON type found (number, object, boolean)
lecture-read-not-text = { $field }: not a text ({ $kind }); ignored
# $length: the text's characters; $max: the most the field may have
lecture-read-text-too-long = { $field }: { $length } characters, over the limit of { $max }; cut there
lecture-read-rules-not-object = { $field }: not an object with "hidden" and "locked" lists; ignored
lecture-read-rules-not-list = { $field }: not a list; ignored
# $group: what the file says; $groups: the names a file may use
lecture-read-rules-unknown-group = { $field }: "{ $group }" is not one of the page's controls ({ $groups }); ignored
# $key: a field's name inside $field
lecture-read-unknown-subfield = { $field }: unknown field "{ $key }" ignored
lecture-read-step-not-object = not an object; left out
lecture-read-scene-missing = scene: missing (a step's scene is a link's hash, such as "v=3&preset=lecture"); left out
# $reason: why the page cannot open the scene's link
lecture-read-scene-bad = scene: { $reason }; left out
# $title: the title given instead (lecture-untitled-step)
lecture-read-title-missing = title: missing; called it "{ $title }"
# $panel: what the file says; $panels: the names a file may use
lecture-read-bad-panel = panel: "{ $panel }" is not a panel ({ $panels }); ignored
lecture-read-bad-values = values: only paths of the scene's state (such as "material.shininess") are shown; ignored the others
# $activity: what the file says; $activities: the names a file may use
lecture-read-bad-activity = activity: "{ $activity }" is not an activity ({ $activities }); ignored
lecture-read-predict-unknown = activity: "predict" asks about a step of the built-in tour, shown as its preset has it; ignored

# $length: the link's characters; $max: the most a link carries
lecture-pack-too-long = is { $length } characters long, over the { $max } a link carries; not opened
lecture-pack-unreadable = could not be read (was the link cut off or changed?); not opened. Ask for the link again, or for the lecture's file.

# Edits the editor refuses (src/lecture/edit.js). $max: characters
lecture-edit-too-big = this edit would make the lecture longer than the { $max } characters a lecture may have; not made
lecture-edit-not-made = the edit was not made
lecture-edit-keeps-scene = the step keeps its scene
# $number: a step's place, 1, 2, …
lecture-edit-no-step = there is no step { $number }
# $max: the most steps a lecture may have
lecture-edit-too-many = a lecture has at most { $max } steps; no step added
# $field: what the code asked for
lecture-edit-no-field = a step has no field "{ $field }" the editor sets
lecture-edit-not-text = step { $number }: { $field }: not a text; not changed
lecture-edit-bad-panel = step { $number }: panel: "{ $panel }" is not a panel ({ $panels }); not changed
lecture-edit-title-not-text = title: not a text; not changed

## ?lecture= in the address (src/app/lectures.js). "URL: lecture:" names the address's parameter and
## stays as it is; $name is lecture-name-url.
lecture-url-no-draft = URL: lecture=draft: no lecture is being edited in this browser (a draft lives in the browser it was made in); showed the built-in tour
lecture-url-empty = URL: lecture: { $name } is empty (?lecture= takes the address of a lecture's .json file beside the page); showed the built-in tour
lecture-url-not-beside = URL: lecture: { $name } is not an address beside the page: ?lecture= takes a relative address such as lectures/week3.json (or a lecture packed in the link); showed the built-in tour
lecture-url-from-file = URL: lecture: { $name } cannot be fetched by a page opened from a file: open it with "Open lecture" instead; showed the built-in tour
lecture-url-other-origin = URL: lecture: { $name } is not beside the page; showed the built-in tour
# $error: the browser's own words, in English
lecture-url-fetch-failed = URL: lecture: { $name } could not be fetched ({ $error }); showed the built-in tour
lecture-url-not-found = URL: lecture: { $name } was not found (HTTP 404); showed the built-in tour
# $status: the server's HTTP status, e.g. 500
lecture-url-http-error = URL: lecture: { $name } could not be fetched (HTTP { $status }); showed the built-in tour
lecture-url-too-big = URL: lecture: { $name } is { $size }, over the limit of { $limit } for a lecture; showed the built-in tour
# $message: what is wrong with the document (lecture-read-about)
lecture-url-message = URL: lecture: { $message }
lecture-url-showed-tour = URL: lecture: showed the built-in tour

## "Your lecture": the lecture editor in Explore (src/ui/lecture-editor.js).

# After the panel's title: how many steps the lecture has
lecture-count = ({ $count ->
    [one] { $count } step
   *[other] { $count } steps
})
lecture-no-storage = this browser gives the page no storage
# $reason: why the browser refused, in its own words (often English)
lecture-storage-refused = lecture: this browser refused to keep the draft ({ $reason }): save the lecture to a file before you leave the page, or it is lost
lecture-playing-empty = The lecture has no steps: the tour shows the built-in tour.
lecture-undone = Undone.
lecture-nothing-to-undo = Nothing to undo.
lecture-redone = Redone.
lecture-nothing-to-redo = Nothing to redo.
# $number: the new step's place, 1, 2, …
lecture-added = Added the scene as step { $number }.
# $from, $to: the step's places before and after, 1, 2, …
lecture-moved = Step { $from } moved to { $to }.
# $title: the step's title, as the author wrote it
lecture-deleted = Deleted step { $number } ("{ $title }"): Undo brings it back.
lecture-play-empty = The lecture has no steps yet: add the scene on the page as a step first.
# $title: the lecture's title, as the author wrote it
lecture-playing = Playing "{ $title }" in the tour's box: Next and Previous (or Page Down and Page Up) step through it.
lecture-builtin-again = The tour's box plays the built-in tour again; your lecture stays here.
# $file: the saved file's name; ?lecture= is the address's parameter and stays as it is
lecture-saved = Saved as { $file }: put it beside the page and open it with ?lecture={ $file }, or open it here with "Open lecture…".
lecture-file-too-big = is { $size }, over the limit of { $limit } for a lecture; not read, not opened
# $error: the browser's own words, often English
lecture-file-unreadable = could not be read ({ $error }); not opened
# $file: the file's name; $count: its steps; $replaced: yes when the editor held a lecture before
lecture-opened = { $replaced ->
    [yes] Opened { $file } ({ $count ->
        [one] { $count } step
       *[other] { $count } steps
    }); your previous lecture is one Undo away (in "Your lecture").
   *[no] Opened { $file } ({ $count ->
        [one] { $count } step
       *[other] { $count } steps
    }).
}
lecture-link-empty = The lecture has no steps yet: there is nothing to link to.
# $file: the file name "Save lecture" gives it
lecture-link-too-long = This lecture is too long for a link. Save it ("Save lecture"), put { $file } beside the page and share the page's address with ?lecture={ $file }.
# $length: the link's characters
lecture-link-copied = Link copied: it carries the lecture itself ({ $length } characters) and opens at the scene on the page.

lecture-intro = A lecture of your own: the scenes in your order, with your words. It is kept in this browser as you work; save it to keep it anywhere.
lecture-title = Lecture title
lecture-add = Add this scene as a step
lecture-from-tour = Start from the built-in tour
# $count: the built-in tour's steps
lecture-copied-tour = Copied the built-in tour's { $count } steps: Undo brings back the lecture before.
lecture-new = New empty lecture
lecture-new-done = A new empty lecture: Undo brings back the one before.
lecture-undo = ↶ Undo
    .title = Undo the last edit of the lecture (Ctrl+Z in this panel)
lecture-redo = ↷ Redo
    .title = Redo (Ctrl+Shift+Z in this panel)
lecture-play = Play this lecture
lecture-builtin = Back to the built-in tour
lecture-save = Save lecture
lecture-open = Open lecture…
lecture-file =
    .aria-label = Lecture file to open
lecture-link = Copy lecture link
lecture-steps =
    .aria-label = The lecture's steps (Alt+↑ and Alt+↓ move the focused step)
lecture-empty = No steps yet: choose a scene (the step menu, the sliders) and add it, or start from the built-in tour.

# The fieldset of the selected step; $number: its place, 1, 2, …
lecture-step-words = Step { $number }: its words
lecture-field-title = Title
lecture-field-caption = Caption
lecture-field-caption-hint = (what the audience reads; empty: the preset's own)
lecture-field-notes = Presenter notes
lecture-field-notes-hint = (only in the presenter's window)
lecture-field-section = Section
lecture-field-panel = Panel that carries the point
lecture-panel-none = none
# $title: lecture-untitled-step
lecture-title-needed = A step needs a title: it is called "{ $title }" until you give it one.
lecture-use-scene = Use the scene on the page
lecture-used-scene = Step { $number } now shows the scene on the page.

# The symbols' buttons: the value is what a screen reader calls the symbol (the button's title), the
# aria-label what the button does.
lecture-symbols =
    .aria-label = Insert a symbol at the caret
lecture-symbol-n-hat = n hat, the normal
    .aria-label = Insert n hat, the normal
lecture-symbol-l-hat = l hat, toward the light
    .aria-label = Insert l hat, toward the light
lecture-symbol-h-hat = h hat, the half vector
    .aria-label = Insert h hat, the half vector
lecture-symbol-v-hat = v hat, toward the eye
    .aria-label = Insert v hat, toward the eye
lecture-symbol-dot = dot
    .aria-label = Insert dot
lecture-symbol-inverse = inverse, superscript minus one
    .aria-label = Insert inverse, superscript minus one
lecture-symbol-transpose = transpose, superscript T
    .aria-label = Insert transpose, superscript T
lecture-symbol-sum = sum, sigma
    .aria-label = Insert sum, sigma
lecture-symbol-degrees = degrees
    .aria-label = Insert degrees
lecture-symbol-at-most = at most
    .aria-label = Insert at most

# One step in the list. $number: its place; $title: its title as written; $selected: yes or no
lecture-item = { $selected ->
    [yes] Step { $number }. { $title }, selected
   *[no] Step { $number }. { $title }
}
lecture-grip = Drag to move
lecture-item-open = Open
    .title = Show
    .aria-label = Show step { $number }
lecture-item-up =
    .title = Move up
    .aria-label = Move up step { $number }
lecture-item-down =
    .title = Move down
    .aria-label = Move down step { $number }
lecture-item-duplicate = Duplicate
    .title = Duplicate
    .aria-label = Duplicate step { $number }
lecture-item-delete = Delete
    .title = Delete
    .aria-label = Delete step { $number }
# $number: the step duplicated; $copy: the copy's place
lecture-duplicated = Step { $number } duplicated as step { $copy }.

# What the audience sees: the rules
lecture-rules = What the audience sees
lecture-rules-hint = While this part is open the page shows these rules, so you see what the audience will.
lecture-rules-for = Rules for
lecture-rules-all = the whole lecture
lecture-rules-step = the selected step only
lecture-scope-all = Every step without rules of its own.
lecture-scope-own = Step { $number } has rules of its own.
lecture-scope-follows = Step { $number } follows the lecture's rules; a change gives it its own.
lecture-rules-follow = This step follows the lecture's rules
lecture-follows-rules = Step { $number } follows the lecture's rules.
lecture-rule-shown = Shown
lecture-rule-hidden = Hidden
lecture-rule-locked = Locked
# The groups a rule hides or locks: the control panel's sections and the page's panels
lecture-group-scene = Scene
lecture-group-object = Object
lecture-group-normals = Normals and axes
lecture-group-transform = Transform (MV = V·T·Rx·Ry·Rz·S·R₂)
lecture-group-camera = Camera (V)
lecture-group-material = Material
lecture-group-ambient = Global ambient
lecture-group-lights = Lights
lecture-group-equation = The equation panel
lecture-group-matrices = Matrices panel
lecture-group-stack = Matrix stack panel
lecture-group-inspector = Pixel inspector
# The note under a locked group's title (src/ui/control-rules.js)
lecture-locked-note = Locked in this step of the lecture: shown, not changed.

## The presenter view (src/ui/presenter.js): the second window's clock, notes and next step, and its button.

# The presenter window's title; $title: the page's own title
lecture-presenter-window-title = Presenter view · { $title }
lecture-presenter-bar =
    .aria-label = Presenter view: clock and steps
# Before the time of day
lecture-presenter-time = Time
# Before the time since the lecture started (m:ss)
lecture-presenter-elapsed = Elapsed
    .aria-label = Time since the lecture started
lecture-presenter-restart = Restart clock
lecture-presenter-previous = ← Previous
lecture-presenter-next = Next →
lecture-presenter-connected = The audience window follows this one.
lecture-presenter-alone = No audience window is open: open this page in another window to present it.
lecture-presenter-notes = Notes
lecture-presenter-no-notes = No notes for this step.
lecture-presenter-coming = Next step
lecture-presenter-last = This is the last step.
# N is the key that opens it
lecture-presenter-open = Presenter (N)
    .title = Presenter view: a second window for you with this step and the next, your notes and a clock; this window follows it
lecture-presenter-no-channel = presenter view: this browser cannot keep two windows in step (it has no BroadcastChannel)
# $url: the presenter window's address
lecture-presenter-blocked = presenter view: the browser blocked the new window; allow pop-ups for this page, or open { $url } in a new window

## The room's QR code: which address it carries (src/app/share-address.js). Addresses and schemes
## ($host: a host such as localhost or 127.0.0.1, or a scheme such as blob:) stay as they are.

# Why phones cannot reach the page, as the end of a sentence (no full stop)
lecture-share-runs-file = this page runs from file: (a file on this computer)
lecture-share-runs-scheme = this page runs from { $host }
lecture-share-runs-own = this page runs from { $host }, this computer's own address
lecture-share-runs-nowhere = this page runs from { $host }, which no phone can open
lecture-share-runs-bare = this page runs from "{ $host }", a name without a dot that phones cannot look up
# The same, said of a typed public address (inside lecture-share-unreachable's brackets)
lecture-share-is-file = it is file: (a file on this computer)
lecture-share-is-scheme = it is { $host }
lecture-share-is-own = it is { $host }, this computer's own address
lecture-share-is-nowhere = it is { $host }, which no phone can open
lecture-share-is-bare = it is "{ $host }", a name without a dot that phones cannot look up
# $why: a lecture-share-runs-… message, its first letter a capital
lecture-share-no-code = { $why }; set the public address of the published page to get a code.
# $base: the public address the code carries
lecture-share-public-note = { $why }: the code carries the public address, { $base }, with this scene on it.
lecture-share-draft-note = The lecture you are editing lives only in this browser: the code opens this scene alone, without the lecture.
# $shown: what the reader typed (cut at 80 characters)
lecture-share-not-address = public address: "{ $shown }" is not a web address; give the published page's, starting with https://
# $scheme: the typed address's scheme, such as ftp:
lecture-share-not-web = public address: "{ $shown }" is a { $scheme } address, not a web page's; give the published page's, starting with https://
# $why: a lecture-share-is-… message
lecture-share-unreachable = public address: phones cannot open "{ $shown }" ({ $why }); give the published page's

## The room's QR code dialog (src/ui/qr-code.js)

# Q is the key that opens it
lecture-qr-open = QR code (Q)
    .title = This step's link as a large QR code, for the phones in the room
# The same button in presentation mode's row of buttons: as short as it can be
lecture-qr-open-short = QR (Q)
lecture-qr-title = Open this scene on a phone
lecture-qr-copy = Copy address
lecture-qr-copied = Address copied.
lecture-qr-no-clipboard = Select the address and copy it (the clipboard is not available here).
lecture-qr-public = Public address of the published page
lecture-qr-save = Save
lecture-qr-public-hint = Used when this page runs from a file or from this computer's own address, which phones cannot open; kept in this browser. Empty forgets it.
lecture-qr-saved = Saved in this browser.
lecture-qr-forgotten = Forgotten.
lecture-qr-not-kept = This browser refuses to keep it: it holds until the page is closed.
lecture-qr-close = Close (Esc)
# $address: the address the code carries
lecture-qr-code =
    .aria-label = QR code of the address { $address }
lecture-qr-scene-only = The lecture makes the link too long for a code: the code opens this scene alone, without the lecture.
# $length: the link's characters
lecture-qr-too-long = This link is too long for a QR code ({ $length } characters): copy it, or share a shorter scene.
# $error: the browser's own words, often English
lecture-qr-no-encoder = The QR code's encoder could not be loaded ({ $error }).
