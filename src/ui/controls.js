// The control panel: one labelled control for every symbol of the lighting equation and every
// transform, generated from the state's paths. Controls never keep state of their own: an input
// event sends an update, and sync() writes the current state back into every control.
import { h, symbol } from './dom.js';
import { MAX_LIGHTS, LIGHT_SCHEMA, SCHEMA, defaults } from '../scene/state.js';
import { MESH_KINDS } from '../scene/meshes.js';
import { PRESETS } from '../scene/presets.js';
import { LINE_COLORS } from '../core/colors.js';

/** A small colour sample for a legend. @param {number[]} rgb in [0, 1] */
const swatch = (rgb) => {
  const el = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  el.style.background = `rgb(${rgb.map((c) => Math.round(c * 255)).join(' ')})`;
  return el;
};
const read = (state, path) => path.reduce((o, k) => o[k], state);
const write = (state, path, value) => { read(state, path.slice(0, -1))[path.at(-1)] = value; };
const fixed = (digits) => (v) => v.toFixed(digits);
const RGB = ['R', 'G', 'B'];
const XYZ = ['x', 'y', 'z'];

/**
 * @param {HTMLElement} root the panel element
 * @param {object} app
 * @param {() => object} app.getState
 * @param {(mutate: (draft: object) => void) => void} app.update applies a change to a copy of the state
 * @param {(name: string) => void} app.loadPreset
 * @returns {{sync: (state: object, preset: string|null) => void}}
 */
export function createControls(root, app) {
  const syncs = [];
  const update = (path, value) => app.update((draft) => write(draft, path, value));

  function control(input, path, { toUi = (v) => v, fromUi = (v) => v, format = String, output } = {}) {
    input.addEventListener('input', () => update(path, fromUi(input.type === 'checkbox' ? input.checked : input.type === 'range' ? Number(input.value) : input.value)));
    syncs.push((state) => {
      const value = read(state, path);
      if (input.type === 'checkbox') input.checked = value;
      else input.value = String(toUi(value));
      if (output) output.value = format(value);
    });
    return input;
  }

  function slider(id, label, path, { min, max, step, ...options }) {
    const input = h('input', { type: 'range', id, min, max, step });
    const output = h('output', { for: id });
    control(input, path, { ...options, output });
    return h('div', { class: 'slider' }, h('label', { for: id }, label), input, output);
  }

  function schemaOf(path) {
    let schema = SCHEMA;
    for (const key of path) schema = schema.type === 'array' ? schema.item : schema.fields[key];
    return schema;
  }

  function vectorControl(id, legend, path, names, { step = 0.01, digits = 2, ...options } = {}) {
    const { min, max } = schemaOf(path);
    const swatch = options.swatch ? h('span', { class: 'swatch', 'aria-hidden': 'true' }) : null;
    if (swatch) {
      syncs.push((state) => {
        const [r, g, b] = read(state, path).map((c) => Math.round(c * 255));
        swatch.style.background = `rgb(${r} ${g} ${b})`;
      });
    }
    return h('fieldset', { class: 'vector' },
      h('legend', {}, legend, swatch),
      ...names.map((name, i) => slider(`${id}-${i}`, name, [...path, i], { min, max, step, format: fixed(digits) })));
  }

  const colorControl = (id, sym, words, path) =>
    vectorControl(id, h('span', {}, symbol(sym), ` ${words}`), path, RGB, { swatch: true });

  const section = (title, ...children) => h('details', { class: 'section', open: true }, h('summary', {}, title), ...children);

  // Presets and links.
  const presetSelect = h('select', { id: 'preset' },
    ...Object.keys(PRESETS).map((name) => h('option', { value: name }, name)),
    h('option', { value: '', disabled: true }, 'custom (modified)'));
  presetSelect.addEventListener('change', () => app.loadPreset(presetSelect.value));
  const copied = h('span', { class: 'hint', role: 'status' });
  const copyButton = h('button', { type: 'button', onclick: () => copyLink(copied) }, 'Copy link');

  // Object.
  const meshSelect = control(h('select', { id: 'mesh-kind' }, ...MESH_KINDS.map((k) => h('option', { value: k }, k))), ['mesh', 'kind']);
  const shading = control(h('select', { id: 'shading' },
    h('option', { value: 'fragment' }, 'per-fragment (Phong shading)'),
    h('option', { value: 'vertex' }, 'per-vertex (Gouraud shading)')), ['shading']);
  const term = (key, sym, words) => h('label', { class: 'toggle' },
    control(h('input', { type: 'checkbox', id: `term-${key}` }), ['terms', key]), symbol(sym), ` ${words}`);
  const select = (id, path, options) =>
    control(h('select', { id }, ...options.map(([value, text]) => h('option', { value }, text))), path);
  const checkbox = (id, path, label) => h('label', { class: 'toggle' }, control(h('input', { type: 'checkbox', id }), path), ` ${label}`);

  // The arm scene's own angles, shown only for that scene.
  const armControls = h('div', { id: 'arm-controls' },
    slider('arm-base', 'arm: base°', ['arm', 'base'], { min: -180, max: 180, step: 1 }),
    slider('arm-elbow', 'arm: joint°', ['arm', 'elbow'], { min: -150, max: 150, step: 1 }));
  syncs.push((state) => { armControls.hidden = state.scene !== 'arm'; });

  // One term alone, or all three: a shortcut for the three term switches.
  const TERM_VIEWS = { all: [true, true, true], ambient: [true, false, false], diffuse: [false, true, false], specular: [false, false, true] };
  const termView = h('select', { id: 'term-view' },
    ...Object.keys(TERM_VIEWS).map((k) => h('option', { value: k }, k === 'all' ? 'all terms' : `${k} alone`)),
    h('option', { value: '', disabled: true }, 'other mix'));
  termView.addEventListener('change', () => app.update((draft) => {
    const [ambient, diffuse, specular] = TERM_VIEWS[termView.value];
    draft.terms = { ambient, diffuse, specular };
  }));
  syncs.push((state) => {
    const { ambient, diffuse, specular } = state.terms;
    const match = Object.entries(TERM_VIEWS).find(([, t]) => t[0] === ambient && t[1] === diffuse && t[2] === specular);
    termView.value = match ? match[0] : '';
  });

  // Material: shininess on a log2 slider, 1 to 2048.
  const shininess = slider('shininess', h('span', {}, symbol('s'), ' shininess'), ['material', 'shininess'], {
    min: 0, max: 11, step: 0.01,
    toUi: (s) => Math.log2(s),
    fromUi: (t) => Math.round(2 ** t * 100) / 100,
    format: (s) => (s >= 100 ? s.toFixed(0) : s.toFixed(2)),
  });

  const lightsBox = h('div', { class: 'lights' });
  const addLight = h('button', {
    type: 'button',
    onclick: () => app.update((draft) => { if (draft.lights.length < MAX_LIGHTS) draft.lights.push(defaults(LIGHT_SCHEMA)); }),
  }, 'Add a light');
  let lightCount = -1;
  const lightSyncs = [];

  function buildLights(count) {
    lightsBox.replaceChildren();
    lightSyncs.length = 0;
    for (let i = 0; i < count; i++) {
      const n = i + 1;
      const before = syncs.length;
      const enabled = control(h('input', { type: 'checkbox', id: `light-${i}-enabled` }), ['lights', i, 'enabled']);
      const type = control(h('select', { id: `light-${i}-type` },
        h('option', { value: 'directional' }, 'directional'),
        h('option', { value: 'point' }, 'point')), ['lights', i, 'type']);
      const remove = h('button', {
        type: 'button',
        'aria-label': `Remove light ${n}`,
        onclick: () => app.update((draft) => { draft.lights.splice(i, 1); }),
      }, 'Remove');
      lightsBox.append(h('details', { class: 'light', open: i === 0 },
        h('summary', {}, `Light ${n}`),
        h('div', { class: 'row' },
          h('label', { class: 'toggle' }, enabled, ' on'),
          h('label', { for: `light-${i}-type` }, 'type '), type, remove),
        vectorControl(`light-${i}-position`, `position (world; for a directional light, the direction toward it)`,
          ['lights', i, 'position'], XYZ),
        colorControl(`light-${i}-ambient`, `l_{a,${n}}`, 'ambient', ['lights', i, 'ambient']),
        colorControl(`light-${i}-diffuse`, `l_{d,${n}}`, 'diffuse', ['lights', i, 'diffuse']),
        colorControl(`light-${i}-specular`, `l_{s,${n}}`, 'specular', ['lights', i, 'specular'])));
      // The light's syncs belong to this build of the list; move them out of the fixed ones.
      lightSyncs.push(...syncs.splice(before));
    }
  }

  root.replaceChildren(
    section('Scene',
      h('div', { class: 'row' }, h('label', { for: 'preset' }, 'preset '), presetSelect, copyButton, copied)),
    section('Object',
      h('div', { class: 'row' }, h('label', { for: 'scene-kind' }, 'scene '),
        select('scene-kind', ['scene'], [['single', 'one object'], ['arm', 'base and arm (push/pop)']])),
      h('div', { class: 'row' }, h('label', { for: 'mesh-kind' }, 'mesh '), meshSelect),
      slider('segments', 'segments', ['mesh', 'segments'], { min: 3, max: 256, step: 1 }),
      h('div', { class: 'row' }, h('label', { for: 'shading' }, 'shading '), shading),
      h('div', { class: 'row terms' }, term('ambient', 'I_a', 'ambient'), term('diffuse', 'I_d', 'diffuse'), term('specular', 'I_s', 'specular')),
      h('div', { class: 'row' }, h('label', { for: 'term-view' }, 'show '), termView),
      h('div', { class: 'row' }, h('label', { for: 'specular-model' }, 'specular '),
        select('specular-model', ['specularModel'], [['blinn', 'Blinn: (ĥ·n̂)^s, half-angle'], ['phong', 'Phong: (r̂·v̂)^s, reflection']]))),
    section('Normals and axes',
      h('div', { class: 'row' }, h('label', { for: 'normal-matrix' }, 'normals transformed by '),
        select('normal-matrix', ['view', 'normalMatrix'], [['correct', 'N = (M⁻¹)ᵀ (correct)'], ['naive', 'M (naive)'], ['object', 'nothing (object space)']])),
      h('div', { class: 'row' }, h('label', { for: 'output' }, 'picture '),
        select('output', ['view', 'output'], [['shaded', 'lit'], ['normal-error', 'normal error (degrees)']])),
      h('div', { class: 'row' }, checkbox('show-normals', ['view', 'normals'], 'normal vectors:'),
        h('span', { class: 'hint' }, swatch(LINE_COLORS.correct), ' N·n (correct), ', swatch(LINE_COLORS.naive), ' M·n (naive)')),
      h('div', { class: 'row' }, checkbox('show-axes', ['view', 'axes'], 'axes:'),
        h('span', { class: 'hint' }, 'x ', swatch(LINE_COLORS.axes[0]), ' y ', swatch(LINE_COLORS.axes[1]), ' z ', swatch(LINE_COLORS.axes[2]),
          '; the object\'s bright, the world\'s dim, the eye\'s lower left'))),
    section('Transform (MV = V·T·Rx·Ry·Rz·S·R₂)',
      vectorControl('translate', 'translate T', ['transform', 'translate'], XYZ),
      vectorControl('rotate', 'rotate R (degrees)', ['transform', 'rotate'], XYZ, { step: 1, digits: 0 }),
      vectorControl('scale', 'scale S (through 0 to negative: flattened, mirrored)', ['transform', 'scale'], XYZ),
      vectorControl('pre-rotate', 'rotate R₂ before scaling (degrees)', ['transform', 'preRotate'], XYZ, { step: 1, digits: 0 }),
      armControls),
    section('Camera (V)',
      slider('camera-yaw', 'yaw°', ['camera', 'yaw'], { min: -180, max: 180, step: 1 }),
      slider('camera-pitch', 'pitch°', ['camera', 'pitch'], { min: -85, max: 85, step: 1 })),
    section('Material',
      colorControl('material-ambient', 'm_a', 'ambient', ['material', 'ambient']),
      colorControl('material-diffuse', 'm_d', 'diffuse', ['material', 'diffuse']),
      colorControl('material-specular', 'm_s', 'specular', ['material', 'specular']),
      shininess),
    section('Global ambient', colorControl('global-ambient', 'g_a', 'global ambient', ['globalAmbient'])),
    section('Lights', lightsBox, addLight),
  );

  return {
    sync(state, preset) {
      if (state.lights.length !== lightCount) {
        lightCount = state.lights.length;
        buildLights(lightCount);
      }
      presetSelect.value = preset ?? '';
      addLight.disabled = state.lights.length >= MAX_LIGHTS;
      for (const s of syncs) s(state);
      for (const s of lightSyncs) s(state);
    },
  };
}

async function copyLink(status) {
  try {
    await navigator.clipboard.writeText(location.href);
    status.textContent = 'Link copied.';
  } catch {
    status.textContent = 'Copy the address from the address bar (the clipboard is not available here).';
  }
}
