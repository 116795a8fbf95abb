import { test } from 'node:test';
import assert from 'node:assert/strict';
import { LINES, modeOf, shows } from '../../src/ui/equation-source.js';
import { t } from '../../src/i18n/i18n.js';

const MODES = ['blinn', 'phong'].flatMap((specularModel) => ['correct', 'naive', 'object'].flatMap((normalMatrix) =>
  ['fragment', 'vertex'].flatMap((shading) => ['shaded', 'normal-error'].map((output) => ({ specularModel, normalMatrix, shading, output })))));
// A piece's TeX, or its prose (in English) with the TeX of the formulas placed in it.
const piece = (p) => p.tex ?? [t(p.id), ...Object.values(p.slots ?? {}).map(piece)].join(' ');
const tex = (line) => line.formulas.map(piece).join(' ');

test('modeOf reads the four choices the equation follows from a state', () => {
  const state = { specularModel: 'phong', shading: 'vertex', view: { normalMatrix: 'naive', output: 'normal-error', normals: true, axes: false } };
  assert.deepEqual(modeOf(state), { specularModel: 'phong', normalMatrix: 'naive', shading: 'vertex', output: 'normal-error' });
});

test('in every mode the equation shows one n̂, one specular line, and either where it is evaluated or the error angle', () => {
  assert.equal(MODES.length, 24);
  for (const mode of MODES) {
    const shown = LINES.filter((line) => shows(line, mode));
    const label = JSON.stringify(mode);
    const normals = shown.filter((line) => line.when?.normalMatrix);
    assert.equal(normals.length, 1, label);
    assert.match(tex(normals[0]), { correct: /normalize}\(N\\, /, naive: /normalize}\(M\\, /, object: /normalize}\(\\mathbf\{n\}/ }[mode.normalMatrix], label);
    assert.equal(shown.filter((line) => line.term === 'specular').length, 1, label);
    assert.match(tex(shown.find((line) => line.term === 'specular')), mode.specularModel === 'phong' ? /\\hat\{r\}_i \\cdot \\hat\{v\}/ : /\\hat\{h\}_i \\cdot \\hat\{n\}/);
    const where = shown.filter((line) => line.when?.shading);
    const angle = shown.filter((line) => /\\theta/.test(tex(line)));
    if (mode.output === 'shaded') {
      assert.deepEqual([where.length, angle.length], [1, 0], label);
      assert.match(tex(where[0]), mode.shading === 'fragment' ? /per fragment/ : /per vertex \(Gouraud/, label);
    } else {
      assert.deepEqual([where.length, angle.length], [0, 1], label);
    }
  }
});

test('a line without `when` is always shown; the lighting lines are the ones the error view dims', () => {
  for (const line of LINES.filter((l) => !l.when)) for (const mode of MODES) assert.ok(shows(line, mode));
  assert.deepEqual(LINES.filter((l) => l.term).map((l) => l.lighting), [true, true, true, true]);
  assert.ok(LINES.filter((l) => l.when?.normalMatrix || l.when?.output).every((l) => !l.lighting), 'the normal and the angle are not dimmed');
});
