import { test } from 'node:test';
import assert from 'node:assert/strict';
import { NEAR_BLACK, emptyPicture } from '../../src/scene/explain.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { renderReference } from '../../src/reference/rasterizer.js';
import { randomState } from '../support/random-state.js';
import { objectOf, withObjects } from '../support/objects.js';

const SIZE = 64;
const sceneOf = (patch) => buildScene(validate(patch).state, [SIZE, SIZE]);
/** What the float64 reference renderer draws: pixels covered, how many are not black, and the brightest channel (0..255). */
function drawn(scene) {
  const image = renderReference(scene);
  let covered = 0, lit = 0, brightest = 0;
  for (let i = 0; i < SIZE * SIZE; i++) {
    if (!image.coverage[i]) continue;
    covered++;
    if (image.rgba[4 * i] || image.rgba[4 * i + 1] || image.rgba[4 * i + 2]) lit++;
    brightest = Math.max(brightest, image.rgba[4 * i], image.rgba[4 * i + 1], image.rgba[4 * i + 2]);
  }
  return { covered, lit, brightest };
}

test('no preset has an empty picture, so none gets a message', () => {
  for (const name of Object.keys(PRESETS)) assert.deepEqual(emptyPicture(buildScene(presetState(name), [512, 512])), [], name);
});

const NOTHING = {
  'behind the camera': [{ transform: { translate: [0, 0, 5] } }, /behind the camera.*translate T/],
  'behind the orbited camera': [{ camera: { yaw: 180, pitch: 0 }, transform: { translate: [0, 0, -5] } }, /behind the camera/],
  'nearer than the near plane': [{ transform: { translate: [0, 0, 3.95], scale: [0.04, 0.04, 0.04] } }, /behind the camera \(or nearer than its near plane, 0\.1/],
  'around the camera, a sphere': [{ transform: { translate: [0, 0, 3.5] } }, /the object is around the camera.*culled.*translate T/],
  'around the camera, a coarse sphere': [{ mesh: { segments: 6 }, transform: { translate: [0, 0, 3.3] } }, /around the camera/],
  'around the orbited camera, a cube': [{ mesh: { kind: 'cube' }, camera: { yaw: 40, pitch: 30 }, transform: { translate: [2.3, 1.7, 2.4], rotate: [10, 20, 30] } }, /around the camera/],
  'left of the view': [{ transform: { translate: [-5, 0, 0] } }, /outside the view.*translate T, or turn the camera/],
  'above the view, a torus': [{ mesh: { kind: 'torus' }, transform: { translate: [0, 3, 0] } }, /outside the view/],
  'squashed to a line': [{ transform: { scale: [0, 0, 1.5], rotate: [30, 20, 0] } }, /squashes the object to a line \(M has rank 1\).*non-zero/],
  'squashed to a point': [{ transform: { scale: [0, 0, 0] } }, /squashes the object to a point \(M = 0\)/],
  'the arm scene squashed to a line': [{ scene: 'arm', transform: { scale: [0, 1, 0] } }, /squashes the base and the arm to a line/],
  'the arm scene behind the camera': [{ scene: 'arm', transform: { translate: [0, 0, 5] } }, /the base and the arm are behind the camera/],
  // One zero scale leaves a flat disc; with scale x = 0 its plane is x = 0, which holds the eye on the z axis.
  'scale x = 0, the disc seen edge-on': [{ transform: { scale: [0, 1, 1] } }, /flattens the object into a plane \(M has rank 2\).*edge-on.*rotate R/],
  'scale x = −0, the disc seen edge-on': [{ transform: { scale: [-0, 1, 1] } }, /edge-on/],
  'scale y = 0 on a torus, edge-on': [{ mesh: { kind: 'torus' }, transform: { scale: [1, 0, 1] } }, /edge-on/],
  'scale z = 0 turned 90° about y, edge-on': [{ transform: { scale: [1, 1, 0], rotate: [0, 90, 0] } }, /edge-on/],
};

/** The scene of a patch, after checking that it gets exactly one message, matching `message`. */
function withOneMessage(patch, message) {
  const scene = sceneOf(patch);
  const messages = emptyPicture(scene);
  assert.equal(messages.length, 1, JSON.stringify(messages));
  assert.match(messages[0], message);
  return scene;
}

for (const [name, [patch, message]] of Object.entries(NOTHING)) {
  test(`nothing to see, ${name}: one message says why and what to change`, () => {
    assert.equal(drawn(withOneMessage(patch, message)).covered, 0, 'the reference renderer draws nothing either');
  });
}

test('objects that show a little, or are flattened to a disc, get no message', () => {
  const visible = {
    'at the left edge': { transform: { translate: [-2.5, 0, 0] } },
    'reaching past the near plane': { mesh: { kind: 'cube' }, transform: { translate: [0, 0, 3.1] } },
    // Four segments make an octahedron: the eye, 0.7 from its centre, is outside the face it looks at.
    'the eye inside the unit sphere but outside the coarse one': { mesh: { segments: 4 }, transform: { translate: [0, 0, 3.3], rotate: [35.26, 45, 0] } },
    // The ring stands edge-on around the view axis and through the eye: its far side is ahead.
    'the eye inside a torus': { mesh: { kind: 'torus' }, transform: { translate: [0, 0, 3.3], rotate: [0, 90, 0] } },
    'flattened to a disc (rank 2)': { transform: { scale: [1, 1, 0], rotate: [-50, 0, 0] } },
    'a mirrored letter': { mesh: { kind: 'letter-f' }, transform: { scale: [-1, 1, 1] } },
    // The plane x = 0 no longer holds the eye once the camera orbits: a thin disc shows.
    'scale x = 0, the camera orbited': { transform: { scale: [0, 1, 1] }, camera: { yaw: 30 } },
    'scale x = 0, turned': { transform: { scale: [0, 1, 1], rotate: [0, 30, 0] } },
    'small, yet a few pixels': { transform: { scale: [0.1, 0.1, 0.1] } },
  };
  for (const [name, patch] of Object.entries(visible)) {
    const scene = sceneOf(patch);
    assert.deepEqual(emptyPicture(scene), [], name);
    assert.ok(drawn(scene).covered > 0, `${name}: something is drawn`);
  }
});

test('one object out of sight is no empty picture while another shows', () => {
  const shown = sceneOf({});
  const behind = sceneOf({ transform: { translate: [0, 0, 5] } });
  const squashed = sceneOf({ transform: { scale: [0, 1, 0] } });
  const both = withObjects(shown, [objectOf(behind, 'behind'), objectOf(shown, 'shown'), objectOf(squashed, 'squashed')]);
  assert.deepEqual(emptyPicture(both), []);
  assert.ok(drawn(both).covered > 0);
  // Without the one that shows, each reason is named once.
  const neither = withObjects(shown, [objectOf(behind, 'behind'), objectOf(squashed, 'squashed'), objectOf(behind, 'again')]);
  const messages = emptyPicture(neither);
  assert.equal(messages.length, 2, JSON.stringify(messages));
  assert.match(messages[0], /the base and the arm are behind the camera/);
  assert.match(messages[1], /to a line/);
});

test('an object smaller than a pixel says so, and the reference covers at most a pixel', () => {
  const tiny = {
    'scale 0.001': { transform: { scale: [0.001, 0.001, 0.001] } },
    'scale 0.01 at distance 20': { transform: { scale: [0.01, 0.01, 0.01] }, camera: { distance: 20 } },
  };
  for (const [name, patch] of Object.entries(tiny)) {
    const scene = withOneMessage(patch, /^Almost nothing to see: the object is smaller than one pixel.*scale S larger.*distance/);
    assert.ok(drawn(scene).covered <= 1, name);
  }
});

const BLACK = {
  'every light off, g_a = 0': [{ lights: [{ enabled: false }], globalAmbient: [0, 0, 0] }, /black.*no light is on, and the global ambient g_a is 0.*Turn a light on/],
  'no lights, the ambient term off': [{ lights: [], terms: { ambient: false } }, /black.*no light is on, and the ambient term is off/],
  'all three terms off': [{ terms: { ambient: false, diffuse: false, specular: false } }, /black: all three terms .* are switched off\. Switch a term on/],
  'black light colours, g_a = 0': [{ lights: [{ ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0, 0, 0] }], globalAmbient: [0, 0, 0] }, /each light's colours times the material's are 0/],
  'a black material': [{ material: { ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0, 0, 0] }, globalAmbient: [0, 0, 0] }, /black/],
  'diffuse only, a light with no diffuse colour': [{ terms: { ambient: false, specular: false }, lights: [{ diffuse: [0, 0, 0] }] }, /black/],
};

for (const [name, [patch, message]] of Object.entries(BLACK)) {
  test(`a black object, ${name}: one message says why and what to change`, () => {
    const { covered, lit } = drawn(withOneMessage(patch, message));
    assert.ok(covered > 0 && lit === 0, `the reference draws ${covered} pixels, ${lit} of them not black`);
  });
}

const NEARLY_BLACK = {
  // The tour's step 7 with both lights off: only g_a·m_a = 0.02·0.3 is left.
  'step 7, both lights off': [validate({ lights: [{ enabled: false }, { enabled: false }] }, presetState('two-lights')).state,
    /^The object is nearly black: no pixel can be brighter than 0\.006 of 1.*no light is on, and g_a·m_a is only 0\.006.*Turn a light on \(its "on" box under Lights\), or raise g_a/],
  'a dim light, g_a = 0': [validate({ globalAmbient: [0, 0, 0], lights: [{ ambient: [0, 0, 0], diffuse: [0.02, 0.02, 0.02], specular: [0, 0, 0] }] }).state,
    /nearly black.*the lights add at most \(0\.004, 0\.007, 0\.014\).*Raise a light's l_d,i \(diffuse\) or the material's m_d/],
  'a faint specular colour, the ambient term off': [validate({ lights: [{ ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0.01, 0.01, 0.01] }], terms: { ambient: false } }).state,
    /nearly black.*the lights add at most 0\.008.*and the ambient term is off.*or switch the ambient term I_a on/],
};

for (const [name, [state, message]] of Object.entries(NEARLY_BLACK)) {
  test(`a nearly black object, ${name}: one message says what is dark and what brings light back`, () => {
    const scene = buildScene(state, [SIZE, SIZE]);
    const messages = emptyPicture(scene);
    assert.equal(messages.length, 1, JSON.stringify(messages));
    assert.match(messages[0], message);
    const { covered, brightest } = drawn(scene);
    assert.ok(covered > 0 && brightest < NEAR_BLACK * 255, `the reference draws ${covered} pixels, the brightest channel ${brightest}`);
  });
}

test('lit by something, or in the normal-error view, the object is not black: no message', () => {
  const fine = {
    'every light off but g_a > 0': { lights: [{ enabled: false }] },
    'the ambient term alone, from a light': { terms: { diffuse: false, specular: false }, globalAmbient: [0, 0, 0] },
    'the specular term alone': { terms: { ambient: false, diffuse: false } },
    'the second light of two on': { lights: [{ enabled: false }, { position: [0, 0, 1] }], globalAmbient: [0, 0, 0] },
    // g_a·m_a = 0.05·0.7 = 0.035 in blue: dark, yet above NEAR_BLACK.
    'every light off, the default g_a': { lights: [{ enabled: false }] },
    'no light in the normal-error view': { lights: [], globalAmbient: [0, 0, 0], view: { output: 'normal-error', normalMatrix: 'naive' } },
  };
  for (const [name, patch] of Object.entries(fine)) {
    const scene = sceneOf(patch);
    assert.deepEqual(emptyPicture(scene), [], name);
    assert.ok(drawn(scene).lit > 0, `${name}: some pixels are not black`);
  }
});

test('over 300 random scenes a message agrees with the reference renderer: nothing drawn, or nothing lit', () => {
  const seen = { nothing: 0, black: 0, none: 0 };
  for (let seed = 1; seed <= 300; seed++) {
    const scene = buildScene(randomState(seed), [SIZE, SIZE]);
    const messages = emptyPicture(scene);
    const { covered, lit } = drawn(scene);
    const why = `seed ${seed}: ${JSON.stringify(messages)}, ${covered} covered, ${lit} lit`;
    if (messages.some((m) => m.startsWith('Nothing to see'))) { seen.nothing++; assert.equal(covered, 0, why); }
    else if (messages.some((m) => m.startsWith('The object is black'))) { seen.black++; assert.equal(lit, 0, why); }
    else if (messages.some((m) => m.startsWith('The object is nearly black'))) { seen.black++; assert.ok(drawn(scene).brightest < NEAR_BLACK * 255, why); }
    else seen.none++;
  }
  assert.ok(seen.nothing > 0 && seen.black > 0 && seen.none > 200, JSON.stringify(seen));
});
