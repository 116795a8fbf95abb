// The shape of a practice exercise, shared by every kind (src/practice/kinds.js lists them) and the
// page's practice view (src/ui/practice.js), which draws any exercise from these plain data alone.
// An exercise is JSON: the same seed gives the same exercise, compared as JSON, in node and the browser.

/**
 * What the page shows, in order. Numbers in `rows` and `values` are display strings (format.js exact()).
 * @typedef {{type: 'text', text: string}} TextBlock
 * @typedef {{type: 'matrix', label: string, rows: string[][]}} MatrixBlock a matrix, row by row
 * @typedef {{type: 'vector', label: string, values: string[]}} VectorBlock a vector or a colour
 * @typedef {{type: 'picture', label: string, picture: PictureSpec}} PictureBlock
 * @typedef {TextBlock|MatrixBlock|VectorBlock|PictureBlock} Block
 *
 * A picture the page draws with the float64 reference renderer (src/practice/pictures.js).
 * @typedef {object} PictureSpec
 * @property {import('../scene/state.js').State} state a valid state (validate()d)
 * @property {number} size the picture's width and height in pixels
 * @property {'correct'|'naive'|'object'|'unsigned'} normals the matrix the normals are transformed with:
 *   N, M, none, or N without the sign of det M (a mirror's normals turned inward)
 * @property {'shaded'|'normal-error'} output the lighting, or the normal-error view
 * @property {Array<{x: number, y: number, label: string}>} [marks] points drawn over the picture, in its pixels from the top left
 *
 * How the student answers.
 * @typedef {{type: 'matrix', size: 3|4, label: string, shortcuts?: Array<{id: string, label: string}>}} MatrixForm
 *   a size×size grid of typed numbers, or one of the shortcuts ("N = M", "N = M⁻¹", …)
 * @typedef {{type: 'rgb', label: string}} RgbForm three typed channels, on a 0–1 or a 0–255 scale
 * @typedef {{type: 'choice', label: string, options: Array<{id: string, label: string, picture: PictureSpec}>}} ChoiceForm
 *   one of the pictures
 * @typedef {{type: 'point', label: string, picture: PictureSpec}} PointForm a point in the picture
 * @typedef {MatrixForm|RgbForm|ChoiceForm|PointForm} Form
 *
 * The student's answer, as typed (strings: the kind parses them, with src/practice/parse.js).
 * @typedef {{type: 'matrix', cells: string[][]}|{type: 'shortcut', id: string}} MatrixAnswer cells row by row
 * @typedef {{type: 'rgb', channels: string[], scale: 1|255}} RgbAnswer
 * @typedef {{type: 'choice', id: string}} ChoiceAnswer
 * @typedef {{type: 'point', x: number, y: number}} PointAnswer pixels from the picture's top left
 * @typedef {MatrixAnswer|RgbAnswer|ChoiceAnswer|PointAnswer} Answer
 *
 * One generated exercise.
 * @typedef {object} Exercise
 * @property {string} kind the kind's id, e.g. 'normal-matrix'
 * @property {number} seed
 * @property {string} title e.g. 'Compute N'
 * @property {string} practises what it practises: the lecture's slide it comes from
 * @property {Block[]} prompt the question
 * @property {Form} form
 * @property {string[]} hints shown one at a time, on request
 * @property {Block[]} solution the answer explained step by step (shown after a right answer, or on request)
 * @property {any} key what the checker needs (the exact answer and its parts); not shown
 *
 * A checked answer. A malformed one (`errors`) is not counted as a try.
 * @typedef {object} Verdict
 * @property {boolean} right
 * @property {string} message right or wrong, and why: for a common mistake, which one it is
 * @property {string[]} [errors] what could not be read (the answer was not checked)
 *
 * A kind of exercise.
 * @typedef {object} ExerciseKind
 * @property {string} id used in links: #practice=<id>&seed=<n>
 * @property {string} title
 * @property {(seed: number) => Exercise} generate deterministic in the seed
 * @property {(exercise: Exercise, answer: Answer) => Verdict} check never throws
 */

export {};
