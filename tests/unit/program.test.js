import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { addLineNumbers, buildSource } from '../../src/gl/program.js';

const shader = (name) => readFileSync(new URL(`../../shaders/${name}`, import.meta.url), 'utf8');

test('defines go right after #version, and includes are replaced by their chunk', () => {
  const out = buildSource('#version 300 es\nvoid main() {}\n#include <x>\n', ['PER_VERTEX'], { x: '// chunk x\n' });
  assert.equal(out, '#version 300 es\n#define PER_VERTEX\nvoid main() {}\n// chunk x\n');
});

test('an unknown chunk or a missing #version is an error, not a silent gap', () => {
  assert.throws(() => buildSource('#version 300 es\n#include <nope>'), /no such shader chunk/);
  assert.throws(() => buildSource('void main() {}'), /#version/);
});

test('the real shaders build in both shading modes with the lighting chunk inside', () => {
  const chunks = { lighting: shader('lighting.glsl'), 'normal-error': shader('normal-error.glsl') };
  for (const defines of [[], ['PER_VERTEX']]) {
    const vert = buildSource(shader('phong.vert'), defines, chunks);
    const frag = buildSource(shader('phong.frag'), defines, chunks);
    assert.ok(!/#include/.test(vert + frag));
    assert.match(vert + frag, /vec3 lighting\(vec3 positionEye, vec3 normalEye\)/);
  }
});

test('line numbers count from 1, as compiler logs do', () => {
  assert.equal(addLineNumbers('a\nb'), '1: a\n2: b');
  assert.match(addLineNumbers(Array(12).fill('x').join('\n')), /^ 1: x\n[\s\S]*\n12: x$/);
});

test('the lighting is computed in highp in the fragment shader', () => {
  // SwiftShader computes mediump in float32 anyway (while reporting 10 bits), so the pictures cannot
  // catch a mediump lighting shader there; a GPU with real half floats would draw wrong highlights.
  assert.match(shader('phong.frag'), /^precision highp float;$/m);
  assert.doesNotMatch(shader('phong.frag') + shader('lighting.glsl') + shader('normal-error.glsl'), /mediump|lowp/);
});
