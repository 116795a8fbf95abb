## Practice: the view, its answer forms, typed numbers, the score and the exercise's link.

practice-heading = Practice
practice-intro = Exercises drawn from the lecture and checked by this page. Each has a link of its own: copy it to hand the same exercise to someone else. Your score stays in this browser.
practice-kinds = Kinds of exercise
practice-hints-none = No more hints
# $count: the hints not yet shown
practice-hint-button = Hint ({ $count } left)
practice-show = Show the answer
practice-hints = Hints
practice-solution = The answer, step by step
# $practises: the lecture's slides the exercise comes from
practice-practises = Practises: { $practises }.
# $seed: the number that draws the exercise (also in its link)
practice-seed = Exercise { $seed }.
practice-new = New exercise
practice-copy-link = Copy link
practice-check-failed = The page could not check this answer.
# $step: the tour step's title
practice-back = Back to the step: { $step }
practice-again = Try again, ask for a hint, or show the answer.
practice-unread = Could not read the answer.
practice-right = ✓ Right.
practice-wrong = ✗ Not right.

practice-check = Check
# $name: the matrix's symbol (N, M⁻¹)
practice-cell-label = { $name } row { $row }, column { $column }
# $forms: practice-number-forms; $count: the matrix's entries
practice-cells-hint = Each cell: { $forms }. Pasting { $count } numbers into the first cell fills the grid.
practice-shortcuts = Or answer with a formula
practice-shortcuts-lead = Or answer with:
practice-scale-1 = 0 to 1
practice-scale-255 = 0 to 255
practice-rgb-red = I red
practice-rgb-green = I green
practice-rgb-blue = I blue
practice-scale = on a scale of
practice-channels-hint = Each channel: { $forms }.
# $name: the picture's letter (A, B, C)
practice-picture = Picture { $name }
practice-point-how = Click the picture where you expect the highlight, or focus it and use the arrow keys and Enter.
# $label: the form's label
practice-point-picture = { $label }: the picture to click
# $x, $y: the point in pixels from the picture's top left; $size: the picture's width (and height)
practice-point-at = Your point: x { $x }, y { $y } (of { $size } × { $size } pixels, from the top left). Enter or Check to answer.
practice-point-mark = your answer
# $name: the matrix's symbol
practice-matrix-label = { $name }, { $rows } by { $columns }

# $decimal: 0.25 written in the reader's locale
practice-number-forms = a decimal such as { $decimal }, a fraction such as 1/4, or a root such as √2/2
practice-parse-answer = the answer
# $what: which number (practice-cell, a colour channel, practice-parse-answer), capitalized; $forms: practice-number-forms
practice-parse-empty = { $what } is empty: type { $forms }.
# $typed: what the student typed
practice-parse-not-a-number = { $what }: "{ $typed }" is not a number; type { $forms }.
practice-parse-zero = { $what }: "{ $typed }" divides by zero.
practice-parse-too-large = { $what }: "{ $typed }" is too large to be an answer here.
practice-cell = row { $row }, column { $column }
practice-cells-none = No entries were typed: type the { $count } entries, row by row.
# $size: the matrix's rows (and columns)
practice-cells-not-a-row = Row { $row } is not a list of { $size } entries.
practice-cells-long-row = Row { $row } has { $count } entries; the matrix has { $size } columns.
practice-cells-rows = There are { $count } rows; the matrix has { $size }.
# $count: the things that could not be read, listed below the message
practice-unreadable = { $count ->
    [one] One thing could not be read (listed below): fix it; the answer was not checked yet.
   *[other] { $count } things could not be read (listed below): fix them; the answer was not checked yet.
}

practice-score-none = No exercise tried yet in this session.
# $right: exercises answered right; $tried: exercises tried; $firstTry: right on the first try
practice-score = This session: { $right } of { $tried ->
    [one] { $tried } exercise
   *[other] { $tried } exercises
} right, { $firstTry } on the first try.

# $key: a parameter the link has
practice-link-unreadable = practice link: a parameter could not be read; ignored it
practice-link-unknown = practice link: unknown parameter '{ $key }' ignored
practice-link-twice = practice link: '{ $key }' is given twice; used the first
# $kind: what the link asked; $opened: the kind opened instead; $kinds: every kind's id
practice-link-no-kind = practice link: no exercise kind "{ $kind }"; opened '{ $opened }' (kinds: { $kinds })
# $seed: what the link said; $max: the largest seed
practice-link-seed = practice link: seed "{ $seed }" is not a whole number from 1 to { $max }; drew a new exercise
