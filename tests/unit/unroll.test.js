import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { unrollLoops } from '../../src/gl/unroll.js';
import { buildSource } from '../../src/gl/program.js';
import { MAX_LIGHTS } from '../../src/scene/state.js';

const shader = (name) => readFileSync(new URL(`../../shaders/${name}`, import.meta.url), 'utf8');

/** A function whose body is one unrolled loop to `bound`. */
const loop = (bound, body = '    f(i);') =>
  `void g() {\n  #pragma unroll_loop_start\n  for (int i = 0; i < ${bound}; i++) {\n${body}\n  }\n  #pragma unroll_loop_end\n}`;
const calls = (n) => ['void g() {', ...Array.from({ length: n }, (_, k) => `  f(${k});`), '}'].join('\n');

test('a loop becomes its body once per iteration, with the index a constant; zero iterations leave nothing', () => {
  for (const n of [0, 1, 3, 8]) assert.equal(unrollLoops(loop(n)), calls(n), `${n} iterations`);
});

test('text outside the pragmas is kept as it is, and every block is expanded', () => {
  const source = `#version 300 es\n// i\nint i;\n${loop(2)}\n${loop(1, '    h(i, i);')}\n`;
  assert.equal(unrollLoops(source), `#version 300 es\n// i\nint i;\n${calls(2)}\nvoid g() {\n  h(0, 0);\n}\n`);
  assert.equal(unrollLoops('void main() {}\n#pragma optimize(on)\n'), 'void main() {}\n#pragma optimize(on)\n');
});

test('a macro bound comes from the defines, ahead of a #define line in the source', () => {
  assert.equal(unrollLoops(loop('N'), ['PER_VERTEX', 'N 3']), calls(3));
  assert.equal(unrollLoops(`#define N 5\n${loop('N')}`, ['N 2']), `#define N 5\n${calls(2)}`);
});

test('a macro bound not in the defines comes from its #define line in the source', () => {
  assert.equal(unrollLoops(`#ifndef N\n#define N 4\n#endif\n${loop('N')}`), `#ifndef N\n#define N 4\n#endif\n${calls(4)}`);
  assert.equal(unrollLoops(`#define N 0\n${loop('N')}`, ['M 3']), `#define N 0\n${calls(0)}`);
});

test('the loop variable is replaced as a whole word only, whatever its name', () => {
  const body = '    t += lights[i] * min(i2, i) + s.i + pi + i_;\n    // light i';
  assert.equal(unrollLoops(loop(3, body)).split('\n')[5], '  t += lights[2] * min(i2, 2) + s.i + pi + i_;');
  assert.equal(unrollLoops(loop(3, body)).split('\n')[6], '  // light 2');
  const named = '  #pragma unroll_loop_start\n  for (int light = 0; light < 2; ++light) {\n    f(light, i);\n  }\n  #pragma unroll_loop_end';
  assert.equal(unrollLoops(named), '  f(0, i);\n  f(1, i);');
});

test('the body keeps its own lines, one level less indented, preprocessor lines where they were', () => {
  const body = '    if (x[i] > 0.0) {\n      y += x[i];\n    }\n#ifdef Z\n    z(i);\n#endif';
  assert.equal(unrollLoops(loop(2, body)), [
    'void g() {',
    '  if (x[0] > 0.0) {', '    y += x[0];', '  }', '#ifdef Z', '  z(0);', '#endif',
    '  if (x[1] > 0.0) {', '    y += x[1];', '  }', '#ifdef Z', '  z(1);', '#endif',
    '}'].join('\n'));
});

test('anything it cannot read is an error that names the line, never a loop left in place', () => {
  const errors = [
    // a pragma without its loop or its partner
    ['#pragma unroll_loop_start\nint x;\n#pragma unroll_loop_end', /line 2: .*must be followed by a loop/],
    ['#pragma unroll_loop_start\n#pragma unroll_loop_end', /line 2: .*must be followed by a loop/],
    ['int x;\n#pragma unroll_loop_end', /line 2: #pragma unroll_loop_end without a #pragma unroll_loop_start/],
    ['int x;\n#pragma unroll_loop_start\nfor (int i = 0; i < 2; i++) {\n}', /line 2: #pragma unroll_loop_start without a #pragma unroll_loop_end/],
    [`${loop(2)}\n#pragma unroll_loop_end`, /line 8: #pragma unroll_loop_end without/],
    ['#pragma unroll_loop_start\n#pragma unroll_loop_start\n#pragma unroll_loop_end', /line 2: #pragma unroll_loop_start inside the loop started at line 1/],
    ['#pragma unroll_loops\n', /line 1: unknown #pragma unroll_loops/],
    // loops it does not read
    [loop(2).replace('int i = 0', 'int i = 1'), /line 3: .*must be followed by a loop/],
    [loop(2).replace('i < 2', 'i <= 2'), /line 3: .*must be followed by a loop/],
    [loop(2).replace('i++', 'j++'), /line 3: .*must be followed by a loop/],
    [loop(2).replace('i++) {', 'i++)\n  {'), /line 3: .*must be followed by a loop/],
    ['#pragma unroll_loop_start\nfor (int i = 0; i < 2; i++) {\n  f(i); }\n\n#pragma unroll_loop_end',
      /line 5: #pragma unroll_loop_end must follow a line holding only the loop's closing "}"/],
    ['#pragma unroll_loop_start\nfor (int i = 0; i < 2; i++) {\n#pragma unroll_loop_end', /line 3: #pragma unroll_loop_end must follow/],
    [loop(2, '    if (x) {\n    f(i);'), /lines 4-5: the loop's body has unbalanced braces/],
    // bounds it cannot read
    [loop('N'), /line 3: the loop bound N is not defined/],
    [loop('N').replace('< N', '< 2.0'), /line 3: .*must be followed by a loop/],
    [`#define N 2.0\n${loop('N')}`, /line 4: the loop bound N is "2.0", not a non-negative integer/],
    [`#define N M\n${loop('N')}`, /line 4: the loop bound N is "M", not a non-negative integer/],
    [`#define N\n${loop('N')}`, /line 4: the loop bound N is "", not a non-negative integer/],
    [`#ifdef A\n#define N 1\n#else\n#define N 2\n#endif\n${loop('N')}`, /line 8: the loop bound N is #defined with several values \(1, 2\)/],
  ];
  for (const [source, message] of errors) assert.throws(() => unrollLoops(source), message, source);
  assert.throws(() => unrollLoops(loop('N'), ['N']), /line 3: the loop bound N is "", not a non-negative integer/);
  assert.throws(() => unrollLoops(loop('N'), ['N -1']), /the loop bound N is "-1"/);
});

test('the lighting chunk, built as the renderer builds it, calls addLight once per light with constant indices', () => {
  const chunks = { lighting: shader('lighting.glsl'), 'normal-error': shader('normal-error.glsl') };
  for (let n = 0; n <= MAX_LIGHTS; n++) {
    for (const terms of [['USE_DIFFUSE'], ['USE_AMBIENT', 'USE_DIFFUSE', 'USE_SPECULAR', 'PHONG_SPECULAR']]) {
      const frag = buildSource(shader('phong.frag'), [`NUM_LIGHTS ${n}`, 'LIGHT_POINT_MASK 0', ...terms], chunks);
      const indices = [...frag.matchAll(/^[ \t]*addLight\((\w+),/gm)].map((m) => m[1]);
      assert.deepEqual(indices, Array.from({ length: n }, (_, k) => String(k)), `NUM_LIGHTS ${n}`);
      assert.equal(frag.match(/^ *addLight\(\d, positionEye, n, v, t\);$/gm)?.length ?? 0, n);
      assert.doesNotMatch(frag, /#pragma unroll|for \(/);
    }
  }
  // The count lives in JS alone: the chunk has no light count and no call per light written out.
  assert.doesNotMatch(shader('lighting.glsl'), /\b8\b|addLight\(\d/);
});
