// Play on its own: a clock the test moves, and the scene the turn began from.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PLAY_MAX_STEP, PLAY_SPEED, createPlay } from '../../src/app/play.js';
import { presetState } from '../../src/scene/presets.js';

const snapshot = (state) => ({ state, preset: 'object-space-normals', base: 'object-space-normals' });

test('the first frame starts the clock, each later one turns by the time since the last, a stall by PLAY_MAX_STEP at most', () => {
  const clock = { ms: 1000 };
  const play = createPlay(() => clock.ms);
  const state = presetState('object-space-normals');
  assert.equal(play.advance(state), state, 'still: nothing turns');
  play.begin(snapshot(state));
  assert.equal(play.on, true);
  assert.equal(play.advance(state), state, 'the first frame turns nothing');
  clock.ms += 100;
  const once = play.advance(state);
  assert.ok(Math.abs(once.transform.rotate[1] - (state.transform.rotate[1] + 0.1 * PLAY_SPEED)) < 1e-9);
  assert.equal(play.advance(once), once, 'no time passed: the same state');
  clock.ms += 60_000;
  const stalled = play.advance(once);
  assert.ok(Math.abs(stalled.transform.rotate[1] - once.transform.rotate[1] - PLAY_MAX_STEP * PLAY_SPEED) < 1e-9);
  clock.ms -= 5000;
  assert.equal(play.advance(stalled), stalled, 'a clock that goes back turns nothing');
});

test('the turn keeps the scene it began from until it is rebased; stop forgets it', () => {
  const play = createPlay(() => 0);
  const first = snapshot(presetState('object-space-normals'));
  const later = snapshot(presetState('lecture'));
  assert.equal(play.start, null);
  play.rebase(later);
  assert.equal(play.start, null, 'rebase while still does not start a turn');
  play.begin(first);
  assert.equal(play.start, first);
  play.rebase(later);
  assert.equal(play.start, later);
  play.stop();
  assert.equal(play.on, false);
  assert.equal(play.start, null);
});
