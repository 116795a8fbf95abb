import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4, vec3 } from 'gl-matrix';
import { buildScene, CAMERA, SceneBuilder } from '../../src/scene/scene.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { random } from '../support/random.js';

const near = (a, b, eps = 1e-6) => assert.ok(a.every((v, i) => Math.abs(v - b[i]) <= eps), `${a} != ${b}`);

test('the default camera sits at (0, 0, 4) looking at the origin: MV is that translation', () => {
  const scene = buildScene(presetState('lecture'), [512, 512]);
  near(scene.objects[0].modelView, Array.from(mat4.fromTranslation([], [0, 0, -4])));
  near(scene.objects[0].normalMatrix, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  assert.equal(scene.objects[0].frontFace, 1);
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
  near(scene.objects[0].modelView, Array.from(m));
  // N·n is perpendicular to M·t for a tangent t of n.
  const n = [0, 0, 1];
  const t = [1, 0, 0];
  const N = scene.objects[0].normalMatrix;
  const nEye = vec3.transformMat3([], n, N);
  const tEye = vec3.transformMat3([], t, [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]);
  assert.ok(Math.abs(vec3.dot(nEye, tEye)) < 1e-6);
});

test('a mirrored preset flips the front face; a flattened one keeps a finite normal matrix', () => {
  assert.equal(buildScene(presetState('mirrored'), [512, 512]).objects[0].frontFace, -1);
  const flat = buildScene(presetState('flattened'), [512, 512]);
  assert.equal(flat.objects[0].frontFace, 1);
  assert.ok(flat.objects[0].normalMatrix.every(Number.isFinite) && flat.objects[0].normalMatrix.some((v) => v !== 0));
});

test('the scene is plain JSON numbers', () => {
  const scene = buildScene(presetState('two-lights'), [512, 512]);
  assert.deepEqual(JSON.parse(JSON.stringify(scene)), scene);
});

test('the camera orbits the origin: yaw 90° puts the eye on +x, and the lights stay in the world', () => {
  const { state } = validate({ camera: { yaw: 90, pitch: 0 }, lights: [{ type: 'point', position: [4, 0, 0] }] });
  const scene = buildScene(state, [512, 512]);
  const V = mat4.lookAt([], [4, 0, 0], [0, 0, 0], [0, 1, 0]);
  near(scene.viewMatrix, Array.from(V));
  near(scene.lights[0].positionEye, [0, 0, 0, 1], 1e-5); // a light at the eye
  near(scene.objects[0].modelView, Array.from(V));
  const pitched = buildScene(validate({ camera: { yaw: 0, pitch: 30 } }).state, [512, 512]);
  const eye = [0, 4 * Math.sin(Math.PI / 6), 4 * Math.cos(Math.PI / 6)];
  near(pitched.viewMatrix, Array.from(mat4.lookAt([], eye, [0, 0, 0], [0, 1, 0])));
  const both = buildScene(validate({ camera: { yaw: 90, pitch: 30 } }).state, [512, 512]);
  near(both.viewMatrix, Array.from(mat4.lookAt([], [eye[2], eye[1], 0], [0, 0, 0], [0, 1, 0])));
});

test('MV = V · T · Rx · Ry · Rz · S · R₂: preRotate turns the object before it is scaled', () => {
  const { state } = validate({ transform: { rotate: [0, 0, 30], scale: [2, 0.5, 1], preRotate: [0, 0, 45] } });
  const scene = buildScene(state, [512, 512]);
  const d = Math.PI / 180;
  const m = mat4.fromTranslation([], [0, 0, -4]);
  mat4.rotateZ(m, m, 30 * d);
  mat4.scale(m, m, [2, 0.5, 1]);
  mat4.rotateZ(m, m, 45 * d);
  near(scene.objects[0].modelView, Array.from(m));
  assert.deepEqual(scene.operations.map((o) => o.text), ['load V', 'rotate(30°, z)', 'scale(2, 0.5, 1)', 'rotate(45°, z)', 'draw object (sphere)']);
});

test('the normal-matrix modes: correct N, the naive upper-left 3×3 of MV, or the identity', () => {
  const patch = (mode) => validate({ transform: { rotate: [10, 20, 30], scale: [2, 1, 0.5] }, view: { normalMatrix: mode } }).state;
  const correct = buildScene(patch('correct'), [64, 64]).objects[0];
  const naive = buildScene(patch('naive'), [64, 64]).objects[0];
  const object = buildScene(patch('object'), [64, 64]).objects[0];
  const mv = correct.modelView;
  const upperLeft = [mv[0], mv[1], mv[2], mv[4], mv[5], mv[6], mv[8], mv[9], mv[10]];
  assert.deepEqual(correct.normalMatrix, correct.correctNormalMatrix);
  assert.deepEqual(naive.normalMatrix, upperLeft);
  assert.deepEqual(naive.naiveNormalMatrix, upperLeft);
  assert.deepEqual(naive.correctNormalMatrix, correct.correctNormalMatrix, 'the correct N is always there for the error view');
  assert.deepEqual(object.normalMatrix, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  // The correct N is (M⁻¹)ᵀ up to a positive factor.
  const inverseTranspose = mat3.transpose([], mat3.invert([], upperLeft));
  const k = correct.normalMatrix[0] / inverseTranspose[0];
  assert.ok(k > 0);
  near(correct.normalMatrix, inverseTranspose.map((x) => x * k), 1e-5);
});

test('the arm scene: the base\'s scale stays between its push and pop, the arm inherits the turn and the joint', () => {
  const { state } = validate({ scene: 'arm', arm: { base: 30, elbow: 40 }, mesh: { kind: 'sphere', segments: 16 } });
  const scene = buildScene(state, [512, 512]);
  assert.deepEqual(scene.objects.map((o) => [o.name, o.mesh.kind]), [['base', 'cube'], ['arm', 'sphere']]);
  const d = Math.PI / 180;
  const root = mat4.fromTranslation([], [0, 0, -4]);
  mat4.rotateY(root, root, 30 * d);
  const base = mat4.scale([], mat4.translate([], root, [0, -0.95, 0]), [0.9, 0.2, 0.9]);
  const joint = mat4.translate([], mat4.rotateZ([], mat4.translate([], root, [0, -0.75, 0]), 40 * d), [0, 0.8, 0]);
  const arm = mat4.scale([], joint, [0.25, 0.8, 0.25]);
  near(scene.objects[0].modelView, Array.from(base));
  near(scene.objects[1].modelView, Array.from(arm));
  const ops = scene.operations;
  assert.deepEqual(ops.filter((o) => o.text === 'push').length, 2);
  assert.deepEqual(ops.filter((o) => o.text === 'pop').length, 2);
  assert.ok(ops.every((o) => (o.text.startsWith('draw') ? o.depth === 1 : true)), 'both draws happen one push deep');
  const popped = ops[ops.findIndex((o) => o.text.startsWith('draw base')) + 1];
  assert.equal(popped.text, 'pop');
  near(popped.matrix, Array.from(root), 1e-6); // pop restored the matrix from before the base
  assert.equal(ops.at(-1).depth, 0, 'every push has its pop');
});

test('the scene records M = R1·S·R2 from the sliders: R1 = V·Rx·Ry·Rz, S the scale as set, R2 = R₂; none for the arm', () => {
  const rand = random(5);
  const angle = () => 720 * rand() - 360;
  for (let i = 0; i < 50; i++) {
    const scale = [0, 1, 2].map(() => 8 * rand() - 4);
    const [rotate, preRotate] = [[angle(), angle(), angle()], [angle(), angle(), angle()]];
    const transform = { translate: [rand(), rand(), rand()], rotate, scale, preRotate };
    const { state } = validate({ transform, camera: { yaw: angle() / 2, pitch: angle() / 4 } });
    const object = buildScene(state, [64, 64]).objects[0];
    const { R1, S, R2 } = object.factors;
    assert.deepEqual(S, scale, 'a negative scale stays negative in S');
    const product = mat3.multiply([], mat3.multiply([], R1, [S[0], 0, 0, 0, S[1], 0, 0, 0, S[2]]), R2);
    near(product, object.naiveNormalMatrix, 1e-5 * Math.max(1, ...scale.map(Math.abs)));
    for (const R of [R1, R2]) {
      near(mat3.multiply([], R, mat3.transpose([], R)), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-12);
      assert.ok(Math.abs(mat3.determinant(R) - 1) < 1e-12, 'a rotation');
    }
  }
  const identity = buildScene(presetState('lecture'), [64, 64]).objects[0].factors;
  assert.deepEqual(identity, { R1: [1, 0, 0, 0, 1, 0, 0, 0, 1], S: [1, 1, 1], R2: [1, 0, 0, 0, 1, 0, 0, 0, 1] });
  const arm = buildScene(presetState('matrix-stack'), [64, 64]);
  assert.deepEqual(arm.objects.map((o) => o.factors), [null, null], 'the arm scene\'s M is a longer product');
});

test('the scene builder recomputes MV and N for a new camera, scene or mode, and not for a new colour', () => {
  const builder = new SceneBuilder();
  const base = validate({}).state;
  builder.build(base, [64, 64]);
  const count = () => builder.stats.modelViews;
  builder.build(validate({ material: { diffuse: [1, 0, 0] } }, base).state, [64, 64]);
  assert.equal(count(), 1);
  for (const patch of [{ camera: { yaw: 10 } }, { scene: 'arm' }, { view: { normalMatrix: 'naive' } }, { transform: { preRotate: [0, 5, 0] } }]) {
    const before = count();
    builder.build(validate(patch, base).state, [64, 64]);
    assert.equal(count(), before + 1, JSON.stringify(patch));
  }
});
