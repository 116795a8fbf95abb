import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat4, vec3 } from 'gl-matrix';
import { buildScene, CAMERA } from '../../src/scene/scene.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';

const near = (a, b, eps = 1e-6) => assert.ok(a.every((v, i) => Math.abs(v - b[i]) <= eps), `${a} != ${b}`);

test('the default camera sits at (0, 0, 4) looking at the origin: MV is that translation', () => {
  const scene = buildScene(presetState('lecture'), [512, 512]);
  near(scene.modelView, Array.from(mat4.fromTranslation([], [0, 0, -4])));
  near(scene.normalMatrix, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  assert.equal(scene.frontFace, 1);
});

test('the projection is a 45° perspective with the canvas aspect ratio', () => {
  const scene = buildScene(presetState('lecture'), [800, 400]);
  const expected = mat4.perspective([], CAMERA.fovy, 2, 0.1, 100);
  near(scene.projection, Array.from(expected));
  assert.deepEqual(scene.viewport, [800, 400]);
});

test('lights go to eye coordinates: a point light by V, a direction by V\'s rotation only', () => {
  const { state } = validate({
    lights: [
      { type: 'point', position: [1, 2, 3] },
      { type: 'directional', position: [0, 0, 1] },
      { enabled: false },
    ],
  });
  const scene = buildScene(state, [512, 512]);
  assert.equal(scene.lights.length, 2, 'only enabled lights are drawn');
  near(scene.lights[0].positionEye, [1, 2, -1, 1]);
  near(scene.lights[1].positionEye, [0, 0, 1, 0]);
});

test('MV = V · T · Rx · Ry · Rz · S, and N follows it', () => {
  const { state } = validate({ transform: { translate: [0.5, 0, 0], rotate: [10, 20, 30], scale: [2, 1, 0.5] } });
  const scene = buildScene(state, [512, 512]);
  const d = Math.PI / 180;
  const m = mat4.fromTranslation([], [0, 0, -4]);
  mat4.translate(m, m, [0.5, 0, 0]);
  mat4.rotateX(m, m, 10 * d);
  mat4.rotateY(m, m, 20 * d);
  mat4.rotateZ(m, m, 30 * d);
  mat4.scale(m, m, [2, 1, 0.5]);
  near(scene.modelView, Array.from(m));
  // N·n is perpendicular to M·t for a tangent t of n.
  const n = [0, 0, 1];
  const t = [1, 0, 0];
  const N = scene.normalMatrix;
  const nEye = vec3.transformMat3([], n, N);
  const tEye = vec3.transformMat3([], t, [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]);
  assert.ok(Math.abs(vec3.dot(nEye, tEye)) < 1e-6);
});

test('a mirrored preset flips the front face; a flattened one keeps a finite normal matrix', () => {
  assert.equal(buildScene(presetState('mirrored'), [512, 512]).frontFace, -1);
  const flat = buildScene(presetState('flattened'), [512, 512]);
  assert.equal(flat.frontFace, 1);
  assert.ok(flat.normalMatrix.every(Number.isFinite) && flat.normalMatrix.some((v) => v !== 0));
});

test('the scene is plain JSON numbers', () => {
  const scene = buildScene(presetState('two-lights'), [512, 512]);
  assert.deepEqual(JSON.parse(JSON.stringify(scene)), scene);
});
