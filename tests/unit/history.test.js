// Undo and redo on their own: snapshots in, snapshots out, with groups that join one step.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HISTORY_LIMIT, createHistory } from '../../src/app/history.js';

/** A snapshot whose state is only a label: the history never looks inside. */
const at = (label) => ({ state: /** @type {any} */ ({ label }), preset: null, base: 'lecture' });

test('undo gives back the scene before each change, redo the one undone, and each leaves the current one behind', () => {
  const history = createHistory();
  const [a, b, c] = [at('a'), at('b'), at('c')];
  history.record(a);
  history.record(b);
  assert.deepEqual(history.counts, { undo: 2, redo: 0 });
  assert.equal(history.undo(c), b);
  assert.equal(history.undo(b), a);
  assert.equal(history.undo(a), null, 'nothing left to undo');
  assert.deepEqual(history.counts, { undo: 0, redo: 2 });
  assert.equal(history.redo(a), b);
  assert.equal(history.redo(b), c);
  assert.equal(history.redo(c), null);
});

test('changes of one group are one step until the group ends; another group or none ends it too', () => {
  const history = createHistory();
  for (let i = 0; i < 10; i++) history.record(at(`drag ${i}`), 'slider');
  assert.deepEqual(history.counts, { undo: 1, redo: 0 });
  assert.equal(history.undo(at('now')).state.label, 'drag 0', 'the step is the scene before the drag');
  history.record(at('x'), 'slider');
  history.record(at('y'), 'slider');
  history.endGroup();
  history.record(at('z'), 'slider');
  history.record(at('w'), 'canvas');
  history.record(at('v'));
  history.record(at('u'));
  assert.deepEqual(history.counts, { undo: 5, redo: 0 });
});

test('a new change drops the redo steps; undo ends the open group', () => {
  const history = createHistory();
  history.record(at('a'), 'slider');
  history.undo(at('b'));
  assert.deepEqual(history.counts, { undo: 0, redo: 1 });
  history.record(at('a'), 'slider');
  history.record(at('c'), 'slider');
  assert.deepEqual(history.counts, { undo: 1, redo: 0 });
  history.undo(at('d'));
  history.record(at('a'), 'slider');
  assert.deepEqual(history.counts, { undo: 1, redo: 0 }, 'redo dropped');
  history.redo(at('e'));
  history.record(at('f'), 'slider');
  assert.deepEqual(history.counts, { undo: 1, redo: 0 }, 'nothing to redo, and the slider started a step of its own');
});

test('the history keeps the latest `limit` steps, the oldest go first', () => {
  const history = createHistory(3);
  for (const label of ['a', 'b', 'c', 'd', 'e']) history.record(at(label));
  assert.deepEqual(history.counts, { undo: 3, redo: 0 });
  const labels = [];
  for (let snapshot = history.undo(at('now')); snapshot; snapshot = history.undo(snapshot)) labels.push(snapshot.state.label);
  assert.deepEqual(labels, ['e', 'd', 'c']);
  assert.equal(HISTORY_LIMIT, 100);
});
