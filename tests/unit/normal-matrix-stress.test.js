// The bounds of the normal-matrix stress suite (tests/stress/normal-matrix.js; `npm run stress`
// prints the whole table) for the page's method, and where the other methods break.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runStress } from '../stress/normal-matrix.js';
import { validate } from '../../src/scene/state.js';

const OURS = 'cofactor (ours)';
const rows = runStress();

test('the cofactor normal matrix is never null, NaN, Infinity or zero, and never gives the shader a broken normal', () => {
  for (const row of rows) assert.equal(row.results[OURS].failures, 0, row.name);
});

test('median error < 1e-5°, max < 1e-5·κ degrees, for κ from 1 to 1e8, mirrored or not, tiny, huge or translated', () => {
  for (const row of rows.filter((r) => r.kind === 'regular')) {
    const { median, max } = row.results[OURS];
    assert.ok(median < 1e-5, `${row.name}: median ${median}°`);
    assert.ok(max < 1e-5 * row.kappa, `${row.name}: max ${max}° (bound ${1e-5 * row.kappa}°)`);
  }
});

test('for a singular M the normal is within 0.2° of the limit direction', () => {
  for (const row of rows.filter((r) => r.kind === 'singular')) {
    assert.ok(row.results[OURS].max < 0.2, `${row.name}: max ${row.results[OURS].max}°`);
  }
});

test('where the other methods break: singular M, scales of 1e±30 and subnormals', () => {
  const failures = (name, method) => rows.find((r) => r.name === name).results[method].failures;
  assert.ok(failures('singular, axis-aligned', 'gl-matrix normalFromMat4') > 0, 'gl-matrix returns null');
  assert.ok(failures('singular, axis-aligned', 'three.js invert+transpose') > 0, 'three.js returns a zero matrix');
  assert.ok(failures('uniform scale 1e+30', 'three.js invert+transpose') > 0, 'the shader\'s normalize underflows');
  assert.ok(rows.find((r) => r.name === 'κ = 1e2').results['naive mat3(MV)'].max > 45, 'mat3(MV) is wrong under non-uniform scale');
});

test('non-finite transforms are stopped at the state boundary with the field named, never uploaded', () => {
  const { state, messages } = validate({ transform: { scale: [NaN, Infinity, 1], rotate: [0, -Infinity, 0] } });
  assert.deepEqual(state.transform.scale, [1, 1, 1]);
  assert.deepEqual(state.transform.rotate, [0, 0, 0]);
  assert.match(messages.join('\n'), /state\.transform\.scale\[0\].*NaN/);
  assert.match(messages.join('\n'), /state\.transform\.scale\[1\].*Infinity/);
  assert.match(messages.join('\n'), /state\.transform\.rotate\[1\].*-Infinity/);
});
