import { test } from 'node:test';
import assert from 'node:assert/strict';
import { COMPONENTS, CONTROLS, LIGHT_CONTROLS, PANEL_SECTIONS, SKIP_LINKS, controlName, sliderValueText } from '../../src/ui/control-table.js';
import { LIGHT_SCHEMA, SCHEMA, schemaAt, validate } from '../../src/scene/state.js';
import { createGestures } from '../../src/app/gestures.js';
import { lightHandles } from '../../src/scene/light-handles.js';
import { buildScene } from '../../src/scene/scene.js';
import { decodeHash, encodeHash } from '../../src/scene/url.js';

const LEAF_TYPES = ['number', 'vector', 'enum', 'boolean'];
const key = (path) => path.join('.');

/** Every leaf of a schema as a path; a list of lights stands for LIGHT_SCHEMA's leaves. */
function leaves(schema, path = []) {
  if (schema.type === 'object') return Object.entries(schema.fields).flatMap(([k, s]) => leaves(s, [...path, k]));
  if (schema.type === 'array') {
    assert.equal(schema.item, LIGHT_SCHEMA, `${key(path)}: the only list is the lights, with their own table`);
    return [];
  }
  return [path];
}

const tables = [['CONTROLS', CONTROLS, SCHEMA], ['LIGHT_CONTROLS', LIGHT_CONTROLS, LIGHT_SCHEMA]];

test('every entry\'s path is a leaf of the schema, and every leaf has exactly one entry', () => {
  for (const [name, table, schema] of tables) {
    const entries = table.filter((e) => e.path);
    for (const entry of entries) {
      assert.ok(LEAF_TYPES.includes(schemaAt(entry.path, schema)?.type), `${name}: ${key(entry.path)} is not a leaf of the schema`);
    }
    const counts = new Map(leaves(schema).map((path) => [key(path), 0]));
    for (const entry of entries) counts.set(key(entry.path), (counts.get(key(entry.path)) ?? 0) + 1);
    const wrong = [...counts].filter(([, n]) => n !== 1);
    assert.deepEqual(wrong, [], `${name}: leaves without exactly one control (path, entries)`);
  }
});

test('no entry types a range: min, max and whole numbers come from the schema', () => {
  for (const [name, table] of tables) {
    for (const entry of table) {
      for (const field of ['min', 'max', 'integer', 'values', 'default']) {
        assert.equal(Object.hasOwn(entry, field), false, `${name}: ${entry.id ?? entry.slot} has its own ${field}`);
      }
    }
  }
});

test('each entry has what its kind of control needs', () => {
  const ids = new Set();
  for (const [name, table, schema] of tables) {
    for (const entry of table) {
      const where = `${name}: ${entry.id ?? entry.slot}`;
      assert.ok(Object.hasOwn(PANEL_SECTIONS, entry.group), `${where}: unknown section ${entry.group}`);
      if (entry.slot) {
        assert.equal(entry.path, undefined, `${where}: a slot sets no path itself`);
        continue;
      }
      assert.ok(entry.id && !ids.has(`${name}:${entry.id}`), `${where}: an id, used once`);
      ids.add(`${name}:${entry.id}`);
      assert.ok(typeof entry.label === 'string' && entry.label.length > 0, `${where}: a label`);
      const field = schemaAt(entry.path, schema);
      if (field.type === 'number' || field.type === 'vector') {
        assert.ok(['linear', 'log'].includes(entry.scale), `${where}: scale`);
        assert.ok(entry.step > 0, `${where}: step`);
        if (entry.scale === 'log') assert.ok(field.min > 0, `${where}: a log scale needs a positive minimum`);
        if (entry.reach !== undefined) assert.ok(entry.reach > 0 && -entry.reach >= field.min && entry.reach <= field.max, `${where}: the reach is inside the schema's range`);
      }
      if (field.type === 'vector') {
        assert.equal(COMPONENTS[entry.components]?.length, field.default.length, `${where}: one name per component`);
      }
      if (field.type === 'enum' && entry.options) {
        assert.deepEqual(entry.options.map(([value]) => value), field.values, `${where}: the options are the schema's values`);
      }
    }
  }
});

const byId = (table, id) => table.find((entry) => entry.id === id);

test('a slider\'s accessible name says its group: the light, the symbol, the label without its note, the component', () => {
  assert.equal(controlName(byId(CONTROLS, 'scale'), { component: 0 }), 'scale S, x');
  assert.equal(controlName(byId(CONTROLS, 'translate'), { component: 1 }), 'translate T, y');
  assert.equal(controlName(byId(CONTROLS, 'rotate'), { component: 2 }), 'rotate R, z');
  assert.equal(controlName(byId(CONTROLS, 'material-diffuse'), { component: 0 }), 'm_d diffuse, red');
  assert.equal(controlName(byId(CONTROLS, 'shininess')), 's shininess');
  assert.equal(controlName(byId(LIGHT_CONTROLS, 'position'), { n: 1, component: 2 }), 'light 1 position, z');
  assert.equal(controlName(byId(LIGHT_CONTROLS, 'specular'), { n: 2, component: 2 }), 'light 2 l_s,2 specular, blue');
  assert.equal(controlName(byId(LIGHT_CONTROLS, 'enabled'), { n: 3 }), 'light 3 on');
});

test('no two sliders share a name, across the panel and two lights', () => {
  const names = [];
  const add = (entry, n) => {
    if (!entry.scale) return;
    if (entry.components) names.push(...COMPONENTS[entry.components].map((_, k) => controlName(entry, { n, component: k })));
    else names.push(controlName(entry, { n }));
  };
  for (const entry of CONTROLS) add(entry);
  for (const n of [1, 2]) for (const entry of LIGHT_CONTROLS) add(entry, n);
  assert.deepEqual(names.filter((name, i) => names.indexOf(name) !== i), []);
});

test('a slider\'s value text is the number shown, with the symbol of a one-number control or the unit', () => {
  assert.equal(sliderValueText(byId(CONTROLS, 'shininess'), '64.00'), 's = 64', 'the shininess slider sits at log2 s');
  assert.equal(sliderValueText(byId(CONTROLS, 'shininess'), '1024'), 's = 1024');
  assert.equal(sliderValueText(byId(CONTROLS, 'rotate'), '30'), '30 degrees');
  assert.equal(sliderValueText(byId(CONTROLS, 'camera-yaw'), '-15'), '-15 degrees');
  assert.equal(sliderValueText(byId(CONTROLS, 'material-diffuse'), '0.80'), '0.8');
  assert.equal(sliderValueText(byId(CONTROLS, 'segments'), '64'), '64');
});

test('the skip links go to sections that exist, once each', () => {
  for (const key of SKIP_LINKS) assert.ok(Object.hasOwn(PANEL_SECTIONS, key), `${key} is not a section`);
  assert.equal(new Set(SKIP_LINKS).size, SKIP_LINKS.length);
  assert.ok(SKIP_LINKS.includes('material') && SKIP_LINKS.includes('lights'));
});

test('controlLabel says a state path in the lecture\'s words: symbol, label, component, light', async () => {
  const { controlLabel } = await import('../../src/ui/control-table.js');
  assert.equal(controlLabel(['globalAmbient', 0]), 'g_a (global ambient), red');
  assert.equal(controlLabel(['globalAmbient'], 'intensity'), 'g_a (global ambient), intensity');
  assert.equal(controlLabel(['lights', 1, 'diffuse', 2]), 'light 2 l_d,2 (diffuse), blue');
  assert.equal(controlLabel(['lights', 0, 'position', 1]), 'light 1 position, y');
  assert.equal(controlLabel(['transform', 'scale', 0]), 'scale S, x');
  assert.equal(controlLabel(['material', 'shininess']), 's (shininess)');
  assert.equal(controlLabel(['mesh', 'nothing']), undefined);
});

test('a typed number reads a decimal comma as a point; text that is no number stays text', async () => {
  const { readNumber } = await import('../../src/ui/control-table.js');
  const cases = { '1,5': 1.5, ' ,25 ': 0.25, '-1,5': -1.5, '1.5': 1.5, '−5': -5, '12': 12, '1e309': Infinity, '1,5,3': '1,5,3', '1.000,5': '1.000,5', abc: 'abc', '': '' };
  for (const [text, value] of Object.entries(cases)) assert.equal(readNumber(text), value, JSON.stringify(text));
  assert.ok(Object.is(readNumber('-0'), -0));
});

test('each control keeps numbers at the precision it shows: its digits, or its step\'s decimals', async () => {
  const { precision, roundAt, roundTo } = await import('../../src/ui/control-table.js');
  assert.equal(precision(byId(CONTROLS, 'camera-yaw')), 0, 'whole degrees: step 1');
  assert.equal(precision(byId(CONTROLS, 'camera-distance')), 2);
  assert.equal(precision(byId(LIGHT_CONTROLS, 'position')), 2);
  assert.deepEqual(roundAt(['lights', 3, 'position'], [-0.19403555987205384, 1.006, 12]), [-0.19, 1.01, 12]);
  assert.equal(roundAt(['camera', 'yaw'], -20.5), -20);
  assert.equal(roundAt(['globalAmbient', 1], 0.123456), 0.12);
  assert.equal(roundAt(['view', 'normals'], true), true, 'a checkbox has no precision');
  assert.equal(roundTo(1e308, 2), 1e308, 'too large to round: as it is');
});

/** The canvas' gestures over a state, as the page drives them: every update validated like the app's. */
function gesturesOver(patch) {
  const page = { state: validate(patch).state };
  const host = {
    getState: () => page.state,
    getScene: () => buildScene(page.state, [400, 400]),
    update: (p) => { page.state = validate(p, page.state).state; },
    resetView: () => {},
    rect: () => ({ left: 0, top: 0, width: 400, height: 400 }),
    size: () => /** @type {[number, number]} */ ([400, 400]),
  };
  return { page, gestures: createGestures(host) };
}

/** The link the page writes for a state, and what it opens. */
const linked = (state) => {
  const hash = encodeHash(state, 'lecture');
  return { hash, opened: decodeHash(`#${hash}`).state };
};

test('a light handle\'s drag writes the position sliders\' numbers: the state, the link and the sliders agree exactly', () => {
  const { page, gestures } = gesturesOver({ view: { lights: true } });
  const [handle] = lightHandles(buildScene(page.state, [400, 400]), page.state.lights);
  gestures.down({ pointerId: 1, clientX: handle.pixel[0], clientY: handle.pixel[1], pointerType: 'mouse' });
  gestures.move({ pointerId: 1, clientX: handle.pixel[0] + 37.3, clientY: handle.pixel[1] - 11.7 });
  gestures.up({ pointerId: 1, clientX: handle.pixel[0] + 37.3, clientY: handle.pixel[1] - 11.7 });
  const { position } = page.state.lights[0];
  assert.notDeepEqual(position, [1, 1, 1], 'the light moved');
  for (const v of position) assert.equal(Number(v.toFixed(2)), v, `${v} is what its slider shows`);
  const { hash, opened } = linked(page.state);
  assert.deepEqual(opened, page.state);
  assert.doesNotMatch(decodeURIComponent(hash), /\d\.\d{3}/, hash);
});

test('an orbit writes whole degrees and the wheel hundredths, as the camera sliders show; a trackpad\'s small steps still zoom', () => {
  const { page, gestures } = gesturesOver({ camera: { distance: 1.5 } });
  gestures.down({ pointerId: 1, clientX: 100, clientY: 100 });
  gestures.move({ pointerId: 1, clientX: 107.4, clientY: 90.6 });
  const { yaw, pitch } = page.state.camera;
  assert.ok(yaw !== 0 && Number.isInteger(yaw) && Number.isInteger(pitch), JSON.stringify(page.state.camera));
  gestures.up({ pointerId: 1, clientX: 107.4, clientY: 90.6 });
  for (let i = 0; i < 40; i++) gestures.wheel({ deltaY: 1 });
  const { distance } = page.state.camera;
  assert.ok(distance > 1.55, `40 one-pixel wheel steps move the eye out from 1.5: ${distance}`);
  assert.equal(Number(distance.toFixed(2)), distance);
  assert.deepEqual(linked(page.state).opened, page.state);
});

test('in German a typed decimal comma is read, a point too; the field and the spoken value show a comma', async (t) => {
  const { setLanguage } = await import('../../src/i18n/i18n.js');
  const { readNumber, fieldNumber } = await import('../../src/ui/control-table.js');
  t.after(() => setLanguage('en'));
  setLanguage('de');
  assert.equal(readNumber('0,5'), 0.5);
  assert.equal(readNumber('0.5'), 0.5);
  assert.equal(readNumber('−0,25'), -0.25);
  assert.equal(readNumber('1.000,5'), '1.000,5', 'a point never groups digits: no number');
  assert.equal(fieldNumber(0.5, 2), '0,50');
  assert.equal(fieldNumber(-0.5, 2), '-0,50', 'the field shows the minus a reader types');
  assert.equal(sliderValueText(byId(CONTROLS, 'material-diffuse'), '0,80'), '0,8');
  assert.equal(sliderValueText(byId(CONTROLS, 'rotate'), '30'), '30 Grad');
  assert.equal(byId(CONTROLS, 'shininess').label, 'Glanzexponent', 'a label is read in the page\'s language');
  assert.deepEqual(byId(LIGHT_CONTROLS, 'type').options, [['directional', 'Richtungslicht'], ['point', 'Punktlicht']]);
  assert.equal(controlName(byId(LIGHT_CONTROLS, 'specular'), { n: 2, component: 2 }), 'Licht 2 l_s,2 spekular, Blau');
  assert.equal(PANEL_SECTIONS.lights, 'Lichtquellen');
  setLanguage('en');
  assert.equal(readNumber('0.5'), 0.5);
  assert.equal(fieldNumber(0.5, 2), '0.50');
  assert.equal(byId(CONTROLS, 'shininess').label, 'shininess');
});
