// The tangent argument on the picture: at the inspected point of the stretched sphere the page draws two
// tangents carried by M, and M·n, N·n and the surface's own perpendicular, and the inspector shows their
// numbers. Every expected number here is gl-matrix's, on the M the page reports (demo.scene()) and the
// n and t it shows, and the surface is the exact ellipsoid M·(unit sphere), not the mesh.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { colorCounts } from '../support/pixels.js';
import { mat3, mat4, vec3 } from 'gl-matrix';
import { openPage, readCanvasPixels, startSession } from './harness.js';
import { axeScan } from './axe.js';
import { TANGENT_COLORS, TANGENT_COLORS_ON_LIGHT } from '../../src/core/colors.js';

const SIZE = 512;
const f64 = (n) => new Float64Array(n);
const degrees = (radians) => (radians * 180) / Math.PI;
/** The angle between a direction and a plane given by its normal: 0 when the direction lies in it. */
const offPlane = (v, normal) => Math.abs(90 - degrees(vec3.angle(v, normal)));

let session;
let page;
let errors;
before(async () => {
  session = await startSession();
  ({ page, errors } = await openPage(session.browser, `${session.url}?size=${SIZE}#preset=tangent-argument`));
});
after(async () => { await session?.close(); });

const settled = () => page.evaluate(() => window.demo.settled());
const inspected = () => page.evaluate(() => window.demo.inspected());

/**
 * The exact surface at the inspected point, by gl-matrix: p_object = MV⁻¹·p_eye on the unit sphere, and
 * its normal in eye space, (M⁻¹)ᵀ·p_object.
 */
async function exactSurface(point) {
  const { objects: [{ modelView }] } = await page.evaluate(() => window.demo.scene());
  const mv = Float64Array.from(modelView);
  const inverse = mat4.invert(f64(16), mv);
  const object = vec3.transformMat4(f64(3), point, inverse);
  const M = mat3.fromMat4(f64(9), mv);
  const N = mat3.transpose(f64(9), mat3.invert(f64(9), M));
  return { M, N, object, normalEye: vec3.transformMat3(f64(3), object, N) };
}

/** The tangent section's rows: header text → the numbers in its cell. */
async function panelRows() {
  const rows = await page.$$eval('#inspector .tangent-table tr', (trs) => trs.map((tr) => [tr.querySelector('th').textContent, tr.querySelector('td').textContent]));
  return Object.fromEntries(rows.map(([k, v]) => [k.trim(), (v.match(/-?\d+(\.\d+)?(e[-+]?\d+)?/g) ?? []).map(Number)]));
}
const row = (rows, prefix) => {
  const key = Object.keys(rows).find((k) => k.startsWith(prefix));
  assert.ok(key, `a row ${prefix} in ${Object.keys(rows).join(' | ')}`);
  return rows[key];
};
const closeAll = (actual, expected, tolerance, what) => {
  assert.equal(actual.length, expected.length, `${what}: ${actual} against ${expected}`);
  actual.forEach((a, i) => assert.ok(Math.abs(a - expected[i]) <= tolerance, `${what}[${i}]: ${a} against ${expected[i]}`));
};

/**
 * The numbers the page shows (demo.inspected() and the panel) against gl-matrix's on the page's M and
 * its n and t: M·t, M·n, the direction of N·n, (M·t)·(M·n), (M·t)·(N·n) = 0 and the angle to the surface.
 */
async function assertNumbersAgree() {
  const { tangent } = await inspected();
  assert.ok(tangent, 'the inspection has the tangent argument');
  const { M: pageM, n, t } = tangent;
  const { objects: [{ modelView }] } = await page.evaluate(() => window.demo.scene());
  const M = mat3.fromMat4(f64(9), Float64Array.from(modelView));
  closeAll(pageM, Array.from(M), 0, 'the argument\'s M is the displayed MV\'s upper-left 3×3');
  const N = mat3.transpose(f64(9), mat3.invert(f64(9), M));
  for (const v of t) {
    assert.ok(Math.abs(vec3.length(v) - 1) < 1e-12 && Math.abs(vec3.dot(v, n)) < 1e-12, 'each t is a unit tangent of n');
  }
  const Mt = t.map((v) => vec3.transformMat3(f64(3), v, M));
  const Mn = vec3.transformMat3(f64(3), n, M);
  const Nn = vec3.transformMat3(f64(3), n, N);
  const naive = Mt.map((v) => vec3.dot(v, Mn));
  const angle = degrees(vec3.angle(Mn, Nn));
  tangent.Mt.forEach((v, i) => closeAll(v, Array.from(Mt[i]), 1e-12, `M·t${i + 1}`));
  closeAll(tangent.Mn, Array.from(Mn), 1e-12, 'M·n');
  // Parallel and the same way (the sine by the cross product: gl-matrix's acos loses 1e-8 near 0).
  const sine = vec3.length(vec3.cross(f64(3), tangent.Nn, Nn)) / (vec3.length(tangent.Nn) * vec3.length(Nn));
  assert.ok(sine < 1e-12 && vec3.dot(tangent.Nn, Nn) > 0, `N·n is along (M⁻¹)ᵀ·n (sine ${sine})`);
  closeAll(tangent.naiveDots, naive, 1e-12, '(M·t)·(M·n)');
  tangent.correctDots.forEach((d) => assert.ok(Math.abs(d) < 1e-12, `(M·t)·(N·n) = ${d}`));
  assert.ok(Math.abs(tangent.angleToPerpendicular - angle) < 1e-6, `angle ${tangent.angleToPerpendicular} against ${angle}`);
  assert.ok(Math.abs(tangent.angleToSurface - (90 - angle)) < 1e-6);
  // What the panel says, to its 4 decimals.
  const rows = await panelRows();
  closeAll(row(rows, 'n (object'), Array.from(n), 5e-5, 'panel n');
  closeAll(row(rows, 'M·t₁, M·t₂'), Mt.flatMap((v) => Array.from(v)), 5e-5, 'panel M·t');
  closeAll(row(rows, 'M·n'), Array.from(Mn), 5e-5, 'panel M·n');
  closeAll(row(rows, '(M·t₁)·(M·n)'), naive, 5e-5, 'panel (M·t)·(M·n)');
  row(rows, '(M·t₁)·(N·n)').forEach((d) => assert.ok(Math.abs(d) < 1e-12, `panel (M·t)·(N·n) = ${d}`));
  closeAll(row(rows, 'angle between M·n and ⊥'), [angle], 5e-3, 'panel angle to ⊥');
  closeAll(row(rows, 'angle between M·n and the surface'), [90 - angle], 5e-3, 'panel angle to the surface');
  const proof = await page.$eval('#inspector .tangent-proof', (p) => p.textContent);
  assert.match(proof, /^\(N·n\)ᵀ\(M·t₁\) = nᵀ·NᵀM·t₁ = /);
  assert.ok(!/NaN|Infinity|undefined/.test(await page.$eval('#inspector', (el) => el.textContent)), 'no NaN in the panel');
  return { tangent, naive, angle };
}

/** Pixels of each of the tangent argument's colours (exactly, in 8 bits) within `radius` of `center`, and in all. */
async function linePixels(center, radius, colors = TANGENT_COLORS) {
  const { near, all } = colorCounts(await readCanvasPixels(page), colors, center, radius);
  return { near, all };
}

test('the step shows the argument without a click: a point where M·n is well off, its four lines and their key', async () => {
  const { pixel, tangent, hit } = await inspected();
  assert.ok(hit && tangent, `a point on the sphere is inspected: ${JSON.stringify(pixel)}`);
  assert.ok(tangent.angleToPerpendicular > 15, `M·n is ${tangent.angleToPerpendicular}° off the perpendicular`);
  const { near, all } = await linePixels(pixel, 110);
  for (const key of Object.keys(TANGENT_COLORS)) {
    assert.ok(near[key] >= 10, `${key}: ${near[key]} pixels near the point`);
    // White is also the highlight's colour: the others appear only as the lines.
    if (key !== 'perpendicular') assert.equal(all[key], near[key], `${key}: only near the point`);
  }
  const key = await page.$eval('#overlay-key [data-key="tangents"]', (li) => li.textContent);
  assert.match(key, /M·t.*M·n.*N·n.*⊥.*perpendicular/);
  assert.equal(await page.$('#overlay-key [data-key="arrows"]'), null, 'the pixel\'s own arrows give way');
  assert.deepEqual(errors, []);
});

test('Escape lets go of the argument\'s point for good; the argument turned off takes its own point away', async () => {
  const { page: own, errors: ownErrors } = await openPage(session.browser, `${session.url}?size=${SIZE}#preset=tangent-argument`);
  try {
    const look = () => own.evaluate(() => window.demo.inspected());
    const marker = () => own.$eval('#marker', (m) => m.hidden);
    assert.ok((await look())?.tangent, 'the step starts with its point');
    await own.focus('#view');
    await own.keyboard.press('Escape');
    await own.evaluate(() => window.demo.settled());
    assert.equal(await look(), null, 'let go');
    await own.evaluate(() => window.demo.set({ material: { shininess: 32 } })); // another frame
    assert.equal(await look(), null, 'and no new point is picked while the argument stays on');
    assert.equal(await marker(), true);
    await own.evaluate(() => window.demo.set({ view: { tangents: false } }));
    await own.evaluate(() => window.demo.set({ view: { tangents: true } }));
    assert.ok((await look())?.tangent, 'turned on again: its point again');
    assert.equal(await marker(), false);
    await own.evaluate(() => window.demo.set({ view: { tangents: false } }));
    assert.equal(await look(), null, 'turned off: the argument\'s own point goes');
    assert.equal(await marker(), true, 'and its marker with it');
    assert.deepEqual(ownErrors, []);
  } finally {
    await own.close();
  }
});

test('a resized picture keeps the argument\'s point where M·n is most wrong, as a page opened at that size has it', async () => {
  const open = (width) => openPage(session.browser, `${session.url}#preset=tangent-argument`, {
    before: (p) => p.setViewport({ width, height: 800, deviceScaleFactor: 1 }),
  });
  const sized = (p) => p.waitForFunction(() => {
    const c = document.getElementById('view');
    return c.width === Math.round(c.clientWidth * devicePixelRatio);
  }).then(() => p.evaluate(() => window.demo.settled()));
  const look = (p) => p.evaluate(() => ({ pixel: window.demo.inspected()?.pixel, viewport: window.demo.scene().viewport }));
  const [{ page: resized, errors: e1 }, { page: direct, errors: e2 }] = await Promise.all([open(200), open(1920)]);
  try {
    await sized(resized);
    await resized.setViewport({ width: 1920, height: 800, deviceScaleFactor: 1 });
    await sized(resized);
    await sized(direct);
    const [a, b] = [await look(resized), await look(direct)];
    assert.deepEqual(a.viewport, b.viewport, 'the same picture size');
    assert.deepEqual(a.pixel, b.pixel, 'the same point');
    assert.deepEqual([...e1, ...e2], []);
  } finally {
    await resized.close();
    await direct.close();
  }
});

test('the drawn tangents lie in the exact surface at the point; M·n stands off it and N·n on it', async () => {
  const { tangent } = await inspected();
  const { object, normalEye } = await exactSurface(tangent.point);
  // The point is on the mesh, within its flatness of the unit sphere (64 segments: under 0.2%).
  assert.ok(Math.abs(vec3.length(object) - 1) < 2e-3, `|p_object| = ${vec3.length(object)}`);
  // The mesh's interpolated normal differs from the exact one by a fraction of a degree at 64 segments;
  // M·n is tens of degrees off, so the bound tells the two apart.
  for (const [i, Mt] of tangent.Mt.entries()) {
    assert.ok(offPlane(Mt, normalEye) < 0.5, `M·t${i + 1} is ${offPlane(Mt, normalEye)}° out of the exact tangent plane`);
  }
  assert.ok(degrees(vec3.angle(tangent.Nn, normalEye)) < 0.5, 'N·n is along the exact normal');
  assert.ok(degrees(vec3.angle(tangent.perpendicular, normalEye)) < 0.5, 'the drawn perpendicular is the exact normal');
  assert.ok(degrees(vec3.angle(tangent.Mn, normalEye)) > 15, 'M·n is not');
  // And the lines drawn are these vectors: 0.3 eye units along each way (the lines are longer), projected
  // by the page's P, is a pixel of the tangents' colour, give or take a pixel.
  const { projection } = await page.evaluate(() => window.demo.scene());
  const png = await readCanvasPixels(page);
  const [r, g, b] = TANGENT_COLORS.tangent.map((x) => Math.round(x * 255));
  const isTangent = (x, y) => {
    for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
      const i = 4 * ((y + dy) * SIZE + x + dx);
      if (png.data[i] === r && png.data[i + 1] === g && png.data[i + 2] === b) return true;
    }
    return false;
  };
  let hits = 0;
  for (const Mt of tangent.Mt) {
    for (const side of [1, -1]) {
      const p = vec3.scaleAndAdd(f64(3), tangent.point, vec3.normalize(f64(3), Mt), 0.3 * side);
      const clip = vec3.transformMat4(f64(3), p, Float64Array.from(projection));
      const [x, y] = [Math.floor(((clip[0] + 1) / 2) * SIZE), Math.floor(((1 - clip[1]) / 2) * SIZE)];
      if (isTangent(x, y)) hits++;
    }
  }
  // The tangents are drawn last, over the normals: every one of the four points shows their colour.
  assert.ok(hits === 4, `${hits} of 4 points along the tangents are drawn in the tangents' colour`);
});

test('the numbers shown equal gl-matrix\'s on the displayed M and t', async () => {
  const { naive, angle } = await assertNumbersAgree();
  assert.ok(Math.abs(naive[0]) > 0.1, `(M·t₁)·(M·n) = ${naive[0]} is not 0 under the non-uniform scale`);
  assert.ok(angle > 15);
});

test('the arrow keys move the point, and the lines and numbers follow', async () => {
  const before = await inspected();
  await page.focus('#view');
  for (let i = 0; i < 4; i++) await page.keyboard.down('Shift').then(() => page.keyboard.press('ArrowLeft')).then(() => page.keyboard.up('Shift'));
  await page.keyboard.press('ArrowDown');
  await settled();
  const after = await inspected();
  assert.deepEqual(after.pixel, [before.pixel[0] - 40, before.pixel[1] + 1]);
  assert.notDeepEqual(after.tangent.n, before.tangent.n, 'a new point, a new normal');
  await assertNumbersAgree();
  const { near } = await linePixels(after.pixel, 110);
  for (const key of ['tangent', 'naive', 'correct']) assert.ok(near[key] >= 10, `${key} drawn at the new point`);
});

test('a mirrored M: N·n still stands on the surface, and the panel says why', async () => {
  await page.evaluate(() => window.demo.set({ transform: { scale: [-1.5, 0.6, 1] } }));
  const { tangent } = await assertNumbersAgree();
  assert.equal(tangent.kind, 'mirrored');
  assert.ok(tangent.det < 0);
  const { normalEye } = await exactSurface(tangent.point);
  // Outward: (M⁻¹)ᵀ·p_object points away from the ellipsoid's centre, and so does N·n (and ⊥ with it).
  assert.ok(degrees(vec3.angle(tangent.Nn, normalEye)) < 0.5 && degrees(vec3.angle(tangent.perpendicular, normalEye)) < 0.5);
  assert.match(await page.$$eval('#inspector .note', (ps) => ps.map((p) => p.textContent).join(' ')), /M mirrors/);
});

test('a singular M: M⁻¹ does not exist, the cofactor form still gives a perpendicular, and nothing is NaN', async () => {
  await page.evaluate(() => window.demo.set({ transform: { scale: [1.5, 0.6, 0] } }));
  // The argument turned off and on again picks its own point, where M·n is most wrong on the flat disc.
  await page.evaluate(() => window.demo.set({ view: { tangents: false } }));
  const kept = await inspected();
  assert.ok(kept && !kept.tangent, 'the point the arrow keys chose stays, without the argument');
  await page.evaluate(() => window.demo.set({ view: { tangents: true } }));
  const { tangent, hit } = await inspected();
  assert.ok(hit && tangent, 'a point of the disc is inspected');
  assert.equal(tangent.kind, 'singular');
  tangent.correctDots.forEach((d) => assert.ok(Math.abs(d) < 1e-9, `(M·t)·(N·n) = ${d}`));
  // The disc lies in the eye's xy plane turned about z: its normal is ±z, and N·n is along it.
  const { objects: [{ modelView }] } = await page.evaluate(() => window.demo.scene());
  const [a, b] = [[modelView[0], modelView[1], modelView[2]], [modelView[4], modelView[5], modelView[6]]];
  const flat = vec3.cross(f64(3), a, b);
  assert.ok(degrees(Math.min(vec3.angle(tangent.Nn, flat), Math.PI - vec3.angle(tangent.Nn, flat))) < 1e-6, 'N·n is the flat side\'s normal');
  const text = await page.$eval('#inspector', (el) => el.textContent);
  assert.match(text, /M⁻¹ does not exist/);
  assert.match(text, /cof\(M\)ᵀ·M = det M·I/);
  assert.ok(!/NaN|Infinity/.test(text), 'no NaN in the panel');
});

test('a uniform scale: M·n is a normal too, its dot products are 0, and the words say so', async () => {
  await page.evaluate(() => window.demo.set({ transform: { scale: [1.2, 1.2, 1.2] } }));
  const { tangent } = await inspected();
  assert.equal(tangent.kind, 'rotation');
  tangent.naiveDots.forEach((d) => assert.ok(Math.abs(d) < 1e-6, `(M·t)·(M·n) = ${d}`));
  assert.ok(tangent.angleToPerpendicular < 1e-4, `${tangent.angleToPerpendicular}°`);
  assert.match(await page.$eval('#inspector .tangent-proof', (p) => p.textContent), /here M·n is a normal too/);
  // The pixel's own arrows are not drawn, so their key is not shown either.
  assert.equal(await page.$('#inspector .arrow-key'), null);
});

test('the checkbox in "Normals and axes" turns the argument on and off by keyboard, in any step', async () => {
  const { page: own, errors: ownErrors } = await openPage(session.browser, `${session.url}?size=${SIZE}#preset=non-uniform-scale`);
  try {
    const name = await own.evaluate(() => {
      const box = document.getElementById('show-tangents');
      return box.labels[0]?.textContent ?? '';
    });
    assert.match(name, /tangent argument/);
    assert.equal(await own.evaluate(() => window.demo.inspected()), null);
    await own.focus('#show-tangents');
    await own.keyboard.press('Space');
    await own.evaluate(() => window.demo.settled());
    assert.equal((await own.evaluate(() => window.demo.get())).view.tangents, true);
    assert.ok((await own.evaluate(() => window.demo.inspected()))?.tangent, 'its point and numbers, without a click');
    await own.keyboard.press('Space');
    await own.evaluate(() => window.demo.settled());
    assert.equal(await own.evaluate(() => window.demo.inspected()), null, 'off again: its point goes');
    assert.deepEqual(ownErrors, []);
  } finally {
    await own.close();
  }
});

for (const scheme of ['dark', 'light']) {
  test(`axe finds nothing in the ${scheme} theme with the tangent argument shown; the lines take the theme's colours`, async () => {
    const opened = await openPage(session.browser, `${session.url}?size=${SIZE}#preset=tangent-argument`, { scheme });
    try {
      await opened.page.waitForSelector('#inspector .tangent-table', { visible: true });
      const results = await axeScan(opened.page);
      assert.deepEqual(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), []);
      assert.ok(results.passes.some((rule) => rule.id === 'color-contrast'), 'axe checked the colours\' contrast');
      const previous = page;
      page = opened.page;
      try {
        const { pixel } = await inspected();
        const { near } = await linePixels(pixel, 110, scheme === 'light' ? TANGENT_COLORS_ON_LIGHT : TANGENT_COLORS);
        for (const [key, count] of Object.entries(near)) assert.ok(count >= 10, `${scheme}: ${key} drawn in its colour (${count} pixels)`);
      } finally {
        page = previous;
      }
      assert.deepEqual(opened.errors, []);
    } finally {
      await opened.page.close();
    }
  });
}
