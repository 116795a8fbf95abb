import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat4 } from 'gl-matrix';
import { MatrixStack } from '../../src/math/matrix-stack.js';

const close = (a, b, eps = 1e-12) => assert.ok(Array.from(a).every((v, i) => Math.abs(v - b[i]) <= eps), `${Array.from(a)} != ${Array.from(b)}`);

test('push copies the current matrix, so later operations do not change the saved one', () => {
  const ms = new MatrixStack();
  ms.translate([1, 2, 3]);
  const saved = Array.from(ms.current());
  ms.push();
  ms.scale([5, 5, 5]).rotate(1, [0, 1, 0]);
  ms.pop();
  close(ms.current(), saved);
});

test('pop on an empty stack throws a clear error', () => {
  const ms = new MatrixStack();
  assert.throws(() => ms.pop(), /stack is empty/);
  ms.push();
  ms.pop();
  assert.throws(() => ms.pop(), /stack is empty/);
});

test('nested push/pop restore in last-in first-out order', () => {
  const ms = new MatrixStack();
  ms.translate([1, 0, 0]).push();
  ms.translate([0, 1, 0]).push();
  ms.translate([0, 0, 1]);
  assert.equal(ms.depth, 2);
  ms.pop();
  close(mat4.getTranslation([], ms.current()), [1, 1, 0]);
  ms.pop();
  close(mat4.getTranslation([], ms.current()), [1, 0, 0]);
  assert.equal(ms.depth, 0);
});

test('translate, rotate and scale post-multiply: current = current · T · R · S', () => {
  const ms = new MatrixStack();
  ms.translate([1, 2, 3]).rotate(0.7, [0, 0, 1]).scale([2, 3, 4]);
  const expected = mat4.create();
  mat4.multiply(expected, mat4.fromTranslation(mat4.create(), [1, 2, 3]), mat4.fromZRotation(mat4.create(), 0.7));
  mat4.multiply(expected, expected, mat4.fromScaling(mat4.create(), [2, 3, 4]));
  close(ms.current(), expected, 1e-6);
});

test('load copies its argument and mult post-multiplies', () => {
  const ms = new MatrixStack();
  const m = mat4.fromTranslation(new Float64Array(16), [4, 5, 6]);
  ms.load(m);
  m[12] = 99;
  assert.equal(ms.current()[12], 4);
  ms.mult(mat4.fromScaling(new Float64Array(16), [2, 2, 2]));
  assert.equal(ms.current()[0], 2);
  assert.equal(ms.current()[12], 4);
  ms.loadIdentity();
  close(ms.current(), mat4.create());
});

test('rotate about a zero axis throws instead of silently doing nothing', () => {
  assert.throws(() => new MatrixStack().rotate(1, [0, 0, 0]), /zero vector/);
});
