// The layers of src/ point one way: each folder may import only from the folders listed for it below,
// so the float64 oracle (reference/) never depends on the renderer it checks, the UI never reaches
// into GL code, and the DOM-free core stays loadable by node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const SRC = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../src');

/** Each layer and the layers it may import from (packages from node_modules are always allowed). */
const ALLOWED = {
  core: [],
  // The page's words (messages, numbers in the locale): every layer that shows or says something asks it.
  i18n: [],
  math: ['core', 'i18n'],
  lighting: ['core', 'i18n', 'math'],
  scene: ['core', 'i18n', 'math', 'lighting'],
  reference: ['core', 'i18n', 'math', 'lighting', 'scene'],
  gl: ['core', 'i18n'],
  // The engine (render/engine.js) runs the inspector's float64 lookup beside the frame that shows it.
  render: ['core', 'i18n', 'math', 'lighting', 'scene', 'reference', 'gl', 'shaders'],
  // The practice exercises: generated and checked with the scene, the equation and the reference renderer.
  practice: ['core', 'i18n', 'math', 'lighting', 'scene', 'reference'],
  // A lecture's document and its playing: steps made of scenes, a prediction named by its preset.
  lecture: ['core', 'i18n', 'math', 'lighting', 'scene', 'reference', 'practice'],
  ui: ['core', 'i18n', 'math', 'lighting', 'scene', 'reference', 'practice', 'lecture'],
  app: ['core', 'i18n', 'math', 'lighting', 'scene', 'reference', 'gl', 'render', 'ui', 'lecture'],
  main: ['core', 'i18n', 'math', 'lighting', 'scene', 'reference', 'gl', 'render', 'ui', 'app', 'practice', 'lecture'],
};

/** The layer of a file: its folder under src/, `main` for src/main.js, `shaders` for ../shaders/. */
function layerOf(file) {
  const relative = path.relative(SRC, file).split(path.sep);
  if (relative[0] === '..') return relative[1] === 'shaders' ? 'shaders' : `outside src (${relative.join('/')})`;
  return relative.length === 1 ? path.basename(relative[0], '.js') : relative[0];
}

function sourceFiles(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) return sourceFiles(full);
    return entry.name.endsWith('.js') ? [full] : [];
  });
}

/**
 * Every relative module specifier of a file, with its line: static imports, re-exports and import().
 * @returns {{line: number, specifier: string}[]}
 */
export function importsOf(text) {
  const found = [];
  const pattern = /(?:^|[\s;])(?:import|export)\s[^'"`;]*?from\s*['"]([^'"]+)['"]|(?:^|[\s;])import\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g;
  for (const match of text.matchAll(pattern)) {
    const specifier = match[1] ?? match[2] ?? match[3];
    if (!specifier.startsWith('.')) continue;
    found.push({ line: text.slice(0, match.index).split('\n').length, specifier });
  }
  return found;
}

/** The arrows that break the table: `file:line imports target (layer → layer)`. */
export function violations(files, read = (file) => readFileSync(file, 'utf8')) {
  const out = [];
  for (const file of files) {
    const from = layerOf(file);
    if (!Object.hasOwn(ALLOWED, from)) {
      out.push(`${path.relative(SRC, file)} is in no layer: add its folder to ALLOWED in tests/unit/layers.test.js`);
      continue;
    }
    for (const { line, specifier } of importsOf(read(file))) {
      const target = path.resolve(path.dirname(file), specifier.replace(/\?.*$/, ''));
      const to = layerOf(target);
      if (to !== from && !ALLOWED[from].includes(to)) {
        out.push(`${path.relative(SRC, file)}:${line} imports ${specifier} (${from} → ${to})`);
      }
    }
  }
  return out;
}

test('every import in src/ points down the layers (reference/ never imports render/, ui/ never gl/ or render/)', () => {
  const files = sourceFiles(SRC);
  assert.ok(files.length > 30, `found only ${files.length} files under src/`);
  assert.deepEqual(violations(files), []);
});

test('the import check sees static imports, re-exports and dynamic imports, and flags an arrow that runs up', () => {
  const fake = {
    [path.join(SRC, 'reference/a.js')]: "import { x } from '../render/mesh-cache.js';\nimport { y } from '../scene/meshes.js';",
    [path.join(SRC, 'ui/b.js')]: "export { LINE_COLORS } from '../render/lines.js';\nconst m = await import('../gl/program.js');",
    [path.join(SRC, 'scene/c.js')]: "import {\n  z,\n} from '../app/app.js';\nimport './style.css';",
    [path.join(SRC, 'render/d.js')]: "import v from '../../shaders/phong.vert?raw';\nimport { mat4 } from 'gl-matrix';",
  };
  assert.deepEqual(violations(Object.keys(fake), (file) => fake[file]), [
    'reference/a.js:1 imports ../render/mesh-cache.js (reference → render)',
    'ui/b.js:1 imports ../render/lines.js (ui → render)',
    'ui/b.js:2 imports ../gl/program.js (ui → gl)',
    'scene/c.js:1 imports ../app/app.js (scene → app)',
  ]);
});
