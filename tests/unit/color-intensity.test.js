import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fromHex, fromHue, hueOf, intensityOf, toHex } from '../../src/ui/color-intensity.js';

test('a colour is its hue at full intensity times its largest component', () => {
  const rgb = [0.2, 0.35, 0.7];
  assert.equal(intensityOf(rgb), 0.7);
  const hue = hueOf(rgb);
  assert.equal(Math.max(...hue), 1);
  assert.ok(Math.abs(hue[0] - 0.2 / 0.7) < 1e-12 && hue[1] === 0.5);
  assert.deepEqual(fromHue(hue, 0.7), rgb, 'back exactly');
  assert.deepEqual(fromHue(hue, 0.35), [0.1, 0.175, 0.35]);
  assert.deepEqual(hueOf([0, 0, 0]), [1, 1, 1], 'black has no hue: white');
});

test('an intensity step up and back down returns the colour exactly', () => {
  for (const rgb of [[0.2, 0.35, 0.7], [0.8, 0.8, 0.8], [0.13, 0.02, 0.41], [1, 0.3, 0]]) {
    const hue = hueOf(rgb);
    const i = intensityOf(rgb);
    const down = Math.round((i - 0.01) * 100) / 100;
    assert.deepEqual(fromHue(hue, i), rgb, `${rgb}`);
    assert.deepEqual(fromHue(hueOf(fromHue(hue, down)), i), rgb, `${rgb}: down a step, up again from the new colour`);
  }
});

test('a picker colour keeps the intensity: the picker gives the hue only', () => {
  assert.deepEqual(fromHue(fromHex('#ff8000'), 0.5), [0.5, 0.251, 0]);
  assert.deepEqual(fromHue(fromHex('#804020'), 0.6), fromHue(fromHex('#402010'), 0.6), 'a darker pick is the same hue');
  assert.deepEqual(fromHue(fromHex('#804020'), 0.6), [0.6, 0.3, 0.15]);
  assert.deepEqual(fromHue(fromHex('#000000'), 0.5), [0, 0, 0], 'black picked: black');
  assert.equal(toHex(hueOf([0.2, 0.35, 0.7])), '#4980ff');
  assert.equal(toHex([1, 1, 1]), '#ffffff');
  assert.deepEqual(fromHex('#6680ff'), [0x66 / 255, 0x80 / 255, 1]);
});
