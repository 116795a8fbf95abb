import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PRESETS } from '../../src/scene/presets.js';
import { STEPS } from '../../src/scene/tour.js';

test('the README lists every preset link, and only presets that exist, numbered in the tour\'s order', () => {
  const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
  const listed = [...readme.matchAll(/^\| (\d+) \| `#preset=([\w-]+)` \|/gm)].map((m) => [Number(m[1]), m[2]]);
  assert.deepEqual(listed.map(([, name]) => name).sort(), Object.keys(PRESETS).sort());
  assert.deepEqual(listed, STEPS.map((s, i) => [i + 1, s.preset]));
});
