// The guard every kind's check() shares (src/practice/check.js): a damaged exercise, or none at all,
// gets a verdict in the kind's words, never an exception.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { KINDS } from '../../src/practice/kinds.js';
import { guardedCheck } from '../../src/practice/check.js';

/** An answer of the right shape for the exercise's form, so that the judge gets as far as the key. */
function answerFor(exercise) {
  const form = exercise.form;
  switch (form.type) {
    case 'matrix': return { type: 'matrix', cells: Array.from({ length: form.size }, () => Array(form.size).fill('0')) };
    case 'rgb': return { type: 'rgb', channels: ['0', '0', '0'], scale: 1 };
    case 'choice': return { type: 'choice', id: form.options[0].id };
    case 'point': return { type: 'point', x: 1, y: 1 };
    default: throw new Error(`no answer for a ${form.type} form`);
  }
}

test('every kind checks a damaged exercise without throwing, and says it could not check it', () => {
  for (const kind of KINDS) {
    const exercise = kind.generate(7);
    const answer = answerFor(exercise);
    for (const damaged of [null, { ...exercise, key: null }]) {
      let verdict;
      assert.doesNotThrow(() => { verdict = kind.check(damaged, answer); }, kind.id);
      assert.equal(verdict.right, false, kind.id);
      assert.equal(typeof verdict.message, 'string', kind.id);
    }
    // With no exercise at all there is nothing to judge: the verdict is the kind's "could not be checked".
    const none = kind.check(null, answer);
    assert.ok(Array.isArray(none.errors) && none.errors.length === 1, `${kind.id}: ${JSON.stringify(none)}`);
    assert.match(none.message, /could not be checked/, kind.id);
  }
});

test('the guard passes the key, the answer and the exercise to the judge, and its verdict back', () => {
  const seen = [];
  const check = guardedCheck((key, answer, exercise) => {
    seen.push([key, answer, exercise]);
    return { right: key.right === answer.id, message: 'judged' };
  }, { message: 'not checked', error: 'damaged' });
  const exercise = { key: { right: 'b' } };
  assert.deepEqual(check(exercise, { id: 'b' }), { right: true, message: 'judged' });
  assert.deepEqual(seen, [[exercise.key, { id: 'b' }, exercise]]);
  assert.deepEqual(check({ key: null }, { id: 'b' }), { right: false, message: 'not checked', errors: ['damaged'] });
});
