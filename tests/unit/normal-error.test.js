import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { NORMAL_ERROR_RAMP, angleDegrees, normalErrorColor } from '../../src/lighting/normal-error.js';

test('angleDegrees: right angles, opposite and tiny angles, any length, and 90° for a zero vector', () => {
  assert.equal(angleDegrees([1, 0, 0], [0, 3, 0]), 90);
  assert.equal(angleDegrees([2, 0, 0], [-1, 0, 0]), 180);
  assert.equal(angleDegrees([1, 1, 0], [5, 5, 0]), 0);
  const tiny = angleDegrees([1, 0, 0], [1, 1e-9, 0]);
  assert.ok(Math.abs(tiny - (1e-9 * 180) / Math.PI) < 1e-20, `${tiny}`); // acos(a·b) would give 0 here
  assert.equal(angleDegrees([0, 0, 0], [0, 0, 1]), 90);
});

test('the ramp runs through its stops at 0°, 22.5°, … 90° and clamps beyond', () => {
  NORMAL_ERROR_RAMP.forEach((stop, i) => assert.deepEqual(normalErrorColor([0, 0, 0], i * 22.5), stop));
  assert.deepEqual(normalErrorColor([0, 0, 0], 170), NORMAL_ERROR_RAMP.at(-1));
  assert.deepEqual(normalErrorColor([0, 0, 0], -5), NORMAL_ERROR_RAMP[0]);
  const half = normalErrorColor([0, 0, 0], 11.25);
  half.forEach((c, k) => assert.ok(Math.abs(c - (NORMAL_ERROR_RAMP[0][k] + NORMAL_ERROR_RAMP[1][k]) / 2) < 1e-12));
});

test('the GLSL ramp has the same stops as the JS twin', () => {
  const glsl = readFileSync(new URL('../../shaders/normal-error.glsl', import.meta.url), 'utf8');
  const stops = [...glsl.matchAll(/vec3 c\d = vec3\(([^)]*)\);/g)].map((m) => m[1].split(',').map(Number));
  assert.deepEqual(stops, NORMAL_ERROR_RAMP);
});
