import { test } from 'node:test';
import assert from 'node:assert/strict';
import { valueAt } from '../../src/ui/state-path.js';
import { DEFAULT_STATE } from '../../src/scene/state.js';

test('valueAt reads a field, a list entry and a vector component of the state', () => {
  assert.equal(valueAt(DEFAULT_STATE, ['material', 'shininess']), 64);
  assert.equal(valueAt(DEFAULT_STATE, ['lights', 0, 'type']), 'directional');
  assert.equal(valueAt(DEFAULT_STATE, ['globalAmbient', 2]), 0.05);
});

test('valueAt is undefined where the path leaves the state, instead of throwing', () => {
  assert.equal(valueAt(DEFAULT_STATE, ['lights', 3, 'position', 0]), undefined);
  assert.equal(valueAt(DEFAULT_STATE, ['camera', 'yaw', 'deeper']), undefined);
  assert.equal(valueAt(null, ['scene']), undefined);
});
