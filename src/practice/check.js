// The one check() every exercise kind exports: the kind's judge, pure maths and its own words, run on
// the exercise's key, behind a guard. An exercise rebuilt from a damaged link or bad JSON can make a
// judge throw (a key that is null or missing its numbers); the student then gets a verdict that says
// so in the kind's words, never an exception.

/**
 * @typedef {import('./exercise.js').Exercise} Exercise
 * @typedef {import('./exercise.js').Verdict} Verdict
 *
 * What a kind says when its exercise cannot be read: the verdict's message and its one error.
 * @typedef {{message: string, error: string}} DamagedWords
 */

/**
 * An ExerciseKind's check() from the kind's judge.
 * @template Key the kind's key (Exercise.key as its generate() writes it)
 * @param {(key: Key, answer: any, exercise: Exercise) => Verdict} judge answer is untrusted: any
 *   value may arrive (a message from an embedding page, a hand-edited link), and the judge reads it
 *   field by field
 * @param {DamagedWords} damaged
 * @returns {import('./exercise.js').ExerciseKind['check']}
 */
export function guardedCheck(judge, damaged) {
  return (exercise, answer) => {
    try {
      return judge(/** @type {Key} */ (exercise.key), answer, exercise);
    } catch {
      return { right: false, message: damaged.message, errors: [damaged.error] };
    }
  };
}
