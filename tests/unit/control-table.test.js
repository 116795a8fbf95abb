import { test } from 'node:test';
import assert from 'node:assert/strict';
import { COMPONENTS, CONTROLS, LIGHT_CONTROLS, SECTIONS, SKIP_LINKS, controlName, sliderValueText } from '../../src/ui/control-table.js';
import { LIGHT_SCHEMA, SCHEMA, schemaAt } from '../../src/scene/state.js';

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
      assert.ok(Object.hasOwn(SECTIONS, entry.group), `${where}: unknown section ${entry.group}`);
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
  for (const key of SKIP_LINKS) assert.ok(Object.hasOwn(SECTIONS, key), `${key} is not a section`);
  assert.equal(new Set(SKIP_LINKS).size, SKIP_LINKS.length);
  assert.ok(SKIP_LINKS.includes('material') && SKIP_LINKS.includes('lights'));
});
