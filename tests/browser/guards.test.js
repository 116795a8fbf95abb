// Every undefined operation in the lighting shader is guarded. First the GLSL itself, with exact inputs
// that hit each guard, read back from a float framebuffer so a NaN cannot hide behind the clamp, against
// the float64 twin (src/lighting/equation.js). Then whole scenes that reach the same cases, held to the
// reference renderer.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { lightingTerms, newTerms } from '../../src/lighting/equation.js';
import { validate } from '../../src/scene/state.js';
import { startSession } from './harness.js';
import { describeResult, measureState, openTarget } from './oracle.js';

let session;
let target;
before(async () => {
  // The probe imports the shader source and the renderer's modules into the page: the sources, not the build.
  session = await startSession({ source: 'the probe imports src/ modules and shaders/lighting.glsl into the page' });
  target = await openTarget(session.browser, session.sourceUrl, 256);
  await installProbe(target.page);
});
after(async () => { await session?.close(); });

const white = (k) => [k, k, k];
const light = (positionEye) => ({ positionEye, ambient: white(0.1), diffuse: white(0.7), specular: white(0.9) });
const base = {
  globalAmbient: [0.05, 0.06, 0.07],
  material: { ambient: [0.2, 0.3, 0.4], diffuse: [0.5, 0.6, 0.7], specular: [0.8, 0.9, 1], shininess: 32 },
  terms: { ambient: true, diffuse: true, specular: true },
};

/** Inputs that reach each guard exactly. Lights are in eye space: w = 0 direction, w = 1 point. */
const CASES = [
  { name: 'ĥ undefined: the light exactly opposite the viewer, l̂ = −v̂, with l̂·n̂ > 0',
    p: [0, 0, -2], n: [0, 0, -1], lights: [light([0, 0, -1, 0])] },
  { name: 'a point light at the surface point', p: [0.3, 0.2, -2], n: [0, 0, 1], lights: [light([0.3, 0.2, -2, 1])] },
  { name: 'a zero-length light direction', p: [0, 0, -2], n: [0, 0, 1], lights: [light([0, 0, 0, 0])] },
  { name: 'the eye at the surface point (p_eye = 0)', p: [0, 0, 0], n: [0, 0, 1], lights: [light([0, 1, 1, 0])] },
  { name: 'a zero normal (a surface squashed edge-on)', p: [0, 0, -2], n: [0, 0, 0], lights: [light([0, 1, 1, 0])] },
  { name: 'pow on a clamped base: ĥ·n̂ < 0 while l̂·n̂ > 0', p: [2, 0, 1], n: [0, 0, 1], lights: [light([1, 0, 0.1, 0])] },
  { name: 'shininess 1 at the highlight', p: [0, 0, -2], n: [0, 0, 1], lights: [light([0, 0, 1, 0])], shininess: 1 },
  { name: 'shininess 2048 at the highlight', p: [0, 0, -2], n: [0, 0, 1], lights: [light([0, 0, 1, 0])], shininess: 2048 },
  { name: 'shininess 2048 just off the highlight', p: [0, 0, -2], n: [0.01, 0, 1], lights: [light([0, 0, 1, 0])], shininess: 2048 },
  { name: 'shininess 2048, ĥ·n̂ = 0 (pow(0, s))', p: [0, 0, -2], n: [1, 0, 0], lights: [light([1, 0, 1, 0])], shininess: 2048 },
  { name: 'eight lights of both kinds', p: [0.1, -0.2, -2.5], n: [0.3, 0.4, 0.8],
    lights: Array.from({ length: 8 }, (_, i) => light([Math.cos(i), Math.sin(i), 1 + (i % 3), i % 2])) },
].map((c) => ({ ...c, scene: { ...base, material: { ...base.material, shininess: c.shininess ?? 32 }, lights: c.lights } }));

/**
 * Installs window.probe in the page: it compiles a fragment shader that includes shaders/lighting.glsl,
 * draws it into a width×1 RGBA32F framebuffer (so a NaN stays visible) once per set of uniforms, and
 * returns the RGB of every pixel and gl.getError() for each draw.
 */
function installProbe(page) {
  return page.evaluate(async () => {
    const { buildSource, createProgram } = await import('/src/gl/program.js');
    const lighting = (await import('/shaders/lighting.glsl?raw')).default;
    const vertex = '#version 300 es\nvoid main() {\n  vec2 corners[3] = vec2[3](vec2(-1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));\n  gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);\n}\n';
    window.probe = ({ fragment, defines = [], width, draws }) => {
      const gl = document.createElement('canvas').getContext('webgl2');
      if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no EXT_color_buffer_float');
      const { program, uniforms } = createProgram(gl, {
        name: 'probe', vertexName: 'probe.vert', fragmentName: 'probe.frag',
        vertex: buildSource(vertex),
        fragment: buildSource(`#version 300 es\nprecision highp float;\n#include <lighting>\n${fragment}`, defines, { lighting }),
      }, {});
      gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, 1);
      gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer());
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, gl.getParameter(gl.TEXTURE_BINDING_2D), 0);
      gl.viewport(0, 0, width, 1);
      gl.useProgram(program);
      return draws.map((values) => {
        for (const [name, value] of Object.entries(values)) {
          const u = uniforms.get(name);
          if (!u) continue; // compiled out
          if (u.type === gl.FLOAT) gl.uniform1f(u.location, value);
          else gl.uniform3fv(u.location, value);
        }
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        const pixels = new Float32Array(4 * width);
        gl.readPixels(0, 0, width, 1, gl.RGBA, gl.FLOAT, pixels);
        return { rgb: Array.from({ length: width }, (_, i) => Array.from(pixels.subarray(4 * i, 4 * i + 3))), error: gl.getError() };
      });
    };
  });
}

/** Runs lightingTerms() of shaders/lighting.glsl on the GPU for each case; returns [ambient, diffuse, specular]. */
function gpuTerms(page, cases) {
  return page.evaluate(async (cases) => {
    const { writeLightingUniforms } = await import('/src/render/renderer.js');
    const fragment = 'uniform vec3 u_p;\nuniform vec3 u_n;\nout vec4 color;\n' +
      'void main() {\n  Terms t = lightingTerms(u_p, u_n);\n  int i = int(gl_FragCoord.x);\n  color = vec4(i == 0 ? t.ambient : i == 1 ? t.diffuse : t.specular, 1.0);\n}\n';
    return cases.map(({ p, n, scene }) => {
      // One variant per case: every term compiled in, the case's lights and types.
      const [{ rgb, error }] = window.probe({
        fragment,
        width: 3,
        defines: [
          `NUM_LIGHTS ${scene.lights.length}`,
          `LIGHT_POINT_MASK ${scene.lights.reduce((m, l, i) => m | (l.positionEye[3] === 1 ? 1 << i : 0), 0)}`,
          'USE_AMBIENT', 'USE_DIFFUSE', 'USE_SPECULAR',
        ],
        draws: [{ u_p: p, u_n: n, ...Object.fromEntries(writeLightingUniforms(scene)) }], // as the renderer uploads them
      });
      return { terms: rgb, error };
    });
  }, cases);
}

test('safeNormalize() in GLSL gives 0 for a zero vector, not NaN, and a unit vector otherwise', async () => {
  const inputs = [[0, 0, 0], [3, 4, 0], [0, -2, 0]];
  const results = await target.page.evaluate((inputs) => window.probe({
    fragment: 'uniform vec3 u_x;\nout vec4 color;\nvoid main() { color = vec4(safeNormalize(u_x), 1.0); }\n',
    width: 1,
    draws: inputs.map((x) => ({ u_x: x })),
  }), inputs);
  const expected = [[0, 0, 0], [0.6, 0.8, 0], [0, -1, 0]];
  results.forEach(({ rgb: [got], error }, i) => {
    assert.equal(error, 0);
    got.forEach((v, c) => assert.ok(Math.abs(v - expected[i][c]) < 1e-6, `${got} for ${expected[i]}`));
  });
});

test('the GLSL lighting terms are finite and equal the float64 equation where every guard is hit', async () => {
  const results = await gpuTerms(target.page, CASES.map(({ p, n, scene }) => ({ p, n, scene })));
  const problems = [];
  CASES.forEach((c, k) => {
    const expected = lightingTerms(newTerms(), c.p, c.n, c.scene);
    const { terms, error } = results[k];
    if (error !== 0) problems.push(`${c.name}: gl.getError() ${error}`);
    ['ambient', 'diffuse', 'specular'].forEach((term, i) => {
      terms[i].forEach((got, channel) => {
        const want = expected[term][channel];
        // float32 rounding; pow(x, 2048) multiplies the relative error of x by 2048.
        const tolerance = Math.max(1e-5, 3e-4 * Math.abs(want));
        if (!Number.isFinite(got) || Math.abs(got - want) > tolerance) {
          problems.push(`${c.name}: ${term}[${channel}] is ${got} on the GPU, ${want} in float64`);
        }
      });
    });
  });
  assert.deepEqual(problems, []);
});

/** Whole scenes that reach the guarded cases, set through window.demo.set. */
const SCENES = {
  'a directional light opposite the viewer': { lights: [{ position: [0, 0, -1] }] },
  'a point light on the surface of the sphere': { lights: [{ type: 'point', position: [0, 0, 1] }] },
  'a point light inside the sphere': { lights: [{ type: 'point', position: [0, 0, 0] }] },
  'a zero-length light direction': { lights: [{ position: [0, 0, 0] }, { position: [1, 1, 1], diffuse: [0.3, 0.3, 0.3] }] },
  'the camera inside the sphere': { transform: { translate: [0, 0, 3.5], scale: [1.5, 1.5, 1.5] } },
  'the camera inside the torus tube, per-vertex': { mesh: { kind: 'torus' }, transform: { translate: [0.7, 0, 3.95] }, shading: 'vertex' },
  'shininess 1': { material: { shininess: 1 } },
  'shininess 2048': { material: { shininess: 2048 }, lights: [{ type: 'point', position: [0.5, 0.5, 3] }] },
  'shininess 2048, per-vertex': { material: { shininess: 2048 }, shading: 'vertex', mesh: { segments: 128 } },
  'a flattened cube lit edge-on': { mesh: { kind: 'cube' }, transform: { scale: [1, 0, 1], rotate: [30, 0, 0] }, lights: [{ position: [1, 0, 0] }] },
};

for (const [name, patch] of Object.entries(SCENES)) {
  test(`scene: ${name} matches the reference, with no GL or console errors`, async () => {
    const { state, messages } = validate(patch);
    assert.deepEqual(messages, []);
    const result = await measureState(target, `guard-${name.replaceAll(/[^a-z0-9]+/gi, '-')}`, state);
    assert.ok(result.ok, `${name}: ${describeResult(result)}`);
    assert.deepEqual(target.errors, []);
  });
}
