// The preset table of docs/links.md is what a link writer copies from: it must name every preset, and
// only presets that exist, numbered as the tour shows them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PRESETS } from '../../src/scene/presets.js';
import { STEPS } from '../../src/scene/tour.js';

test('docs/links.md lists every preset link, and only presets that exist, numbered in the tour\'s order', () => {
  const links = readFileSync(new URL('../../docs/links.md', import.meta.url), 'utf8');
  const listed = [...links.matchAll(/^\| (\d+) \| `#preset=([\w-]+)` \|/gm)].map((m) => [Number(m[1]), m[2]]);
  assert.deepEqual(listed.map(([, name]) => name).sort(), Object.keys(PRESETS).sort());
  assert.deepEqual(listed, STEPS.map((s, i) => [i + 1, s.preset]));
});
