// npm run bench: run time against error, in headless Chromium at 512×512 (a benchmark: it asserts
// nothing). For every mesh resolution, shading mode and light count: our median frame time, three.js'
// MeshPhongMaterial and the raster floor (same mesh, constant colour) timed interleaved in the same
// browser, and our error against the analytic sphere. Prints a markdown table and writes an SVG plot of
// time against error, with the Pareto frontier and the default settings marked, to bench-output/.
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage, screenshotCanvas, startSession } from '../browser/harness.js';
import { renderAnalyticSphere } from '../../src/reference/analytic-sphere.js';
import { compareImages, coverageOf, edgeBand } from '../../src/reference/metrics.js';
import { to8bit } from '../../src/reference/rasterizer.js';
import { validate } from '../../src/scene/state.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const OUT = path.join(ROOT, 'bench-output');
const list = (name, values) => (process.env[name] ? process.env[name].split(',').map((v) => (Number.isNaN(Number(v)) ? v : Number(v))) : values);
// BENCH_SEGMENTS=64 BENCH_LIGHTS=1,8 BENCH_SHADINGS=fragment run a part of the grid.
const SEGMENTS = list('BENCH_SEGMENTS', [8, 16, 32, 64, 128, 256]);
const SHADINGS = list('BENCH_SHADINGS', ['vertex', 'fragment']);
const LIGHTS = list('BENCH_LIGHTS', [1, 4, 8]);
const FRAMES = Number(process.env.BENCH_FRAMES ?? 30);

/** n directional lights around the viewer, dimmed so that their sum stays below 1. */
function lights(n) {
  return Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * i) / n;
    const k = Math.min(1, 1.2 / n);
    return { type: 'directional', position: [Math.cos(a) + 0.5, Math.sin(a) + 0.5, 1.5], diffuse: [0.8 * k, 0.8 * k, 0.8 * k], specular: [k, k, k], ambient: [0.2 / n, 0.2 / n, 0.2 / n] };
  });
}
const patchOf = (segments, shading, n) => ({ mesh: { kind: 'sphere', segments }, shading, lights: lights(n) });
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

async function main() {
  const session = await startSession();
  try {
    // Error against the analytic sphere, on the page itself.
    const { page: app } = await openPage(session.browser, `${session.url}?size=512`);
    const rows = [];
    for (const n of LIGHTS) for (const shading of SHADINGS) for (const segments of SEGMENTS) {
      const { state } = validate(patchOf(segments, shading, n));
      const scene = await app.evaluate(async (s) => { await window.demo.set(s); return window.demo.scene(); }, state);
      const gpu = await screenshotCanvas(app);
      const exact = renderAnalyticSphere(scene);
      const band = edgeBand(512, 512, coverageOf(gpu.data, scene.background.map(to8bit)), exact);
      const stats = compareImages(gpu.data, exact.rgba, band.map((b) => 1 - b));
      rows.push({ segments, shading, lights: n, max: stats.max, mean: stats.mean, psnr: stats.psnr });
    }
    // Time to first frame: navigation to window.demo.ready, after one warm-up load.
    const firstFrames = [];
    for (let i = 0; i < 6; i++) {
      const { page } = await openPage(session.browser, `${session.url}?size=512`);
      const t = await page.evaluate(() => window.demo.ready.then(() => performance.now()));
      if (i > 0) firstFrames.push(t);
      await page.close();
    }
    await app.close();

    // Frame times.
    const { page: bench } = await openPage(session.browser, `${session.url}tests/bench/bench.html`, { wait: false });
    await bench.waitForFunction(() => window.benchReady);
    for (const row of rows) {
      Object.assign(row, await bench.evaluate((p, f) => window.bench.time(p, f), patchOf(row.segments, row.shading, row.lights), FRAMES));
    }
    const [oneLight, eightOneOn] = await bench.evaluate((a, b, f) => window.bench.timeOurs([a, b], f),
      patchOf(64, 'fragment', 1), { ...patchOf(64, 'fragment', 8), lights: lights(8).map((l, i) => ({ ...l, enabled: i === 0 })) }, FRAMES * 2);
    const jsTime = await bench.evaluate((p) => window.bench.jsTime(p), patchOf(64, 'fragment', 1));

    report(rows, { firstFrame: median(firstFrames), oneLight, eightOneOn, jsTime });
  } finally {
    await session.close();
  }
}

function pareto(rows) {
  // A configuration is on the frontier when no other is both faster and more accurate.
  return rows.filter((r) => !rows.some((o) => o !== r && o.ours <= r.ours && o.mean <= r.mean && (o.ours < r.ours || o.mean < r.mean)));
}

function report(rows, extra) {
  const f = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : String(x));
  const lines = [
    `Headless Chromium (SwiftShader), 512×512, sphere; median of ${FRAMES} interleaved frames, each synchronised by a 1-pixel readPixels.`,
    'Error: our picture against the analytic sphere, pixels inside the silhouette band excluded (8-bit levels).',
    '',
    '| lights | shading | segments | ours ms | three.js ms | floor ms | ours / three.js | ours / floor | max error | mean error | PSNR dB |',
    '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |',
    ...rows.map((r) => `| ${r.lights} | ${r.shading} | ${r.segments} | ${f(r.ours)} | ${f(r.three)} | ${f(r.floor)} | ${f(r.ours / r.three)} | ${f(r.ours / r.floor)} | ${r.max} | ${f(r.mean, 3)} | ${f(r.psnr, 1)} |`),
    '',
    `Time from navigation to the first frame (median of 5 loads, dev server): ${f(extra.firstFrame, 0)} ms`,
    `JS per frame for a one-slider change (validate, scene, uniforms, draw call; no GPU sync): ${f(extra.jsTime * 1000, 0)} µs`,
    `8 lights with 7 disabled: ${f(extra.eightOneOn)} ms against ${f(extra.oneLight)} ms for 1 light (ratio ${f(extra.eightOneOn / extra.oneLight)})`,
  ];
  const frontier = pareto(rows.filter((r) => r.lights === 1));
  const isDefault = (r) => r.lights === 1 && r.shading === 'fragment' && r.segments === 64;
  lines.push(`Default (1 light, per-fragment, 64 segments) on the Pareto frontier of time against mean error (1 light): ${frontier.some(isDefault) ? 'yes' : 'no'}`);
  console.log(lines.join('\n'));
  mkdirSync(OUT, { recursive: true });
  writeFileSync(path.join(OUT, 'bench.md'), `${lines.join('\n')}\n`);
  writeFileSync(path.join(OUT, 'plot.svg'), plot(rows.filter((r) => r.lights === 1), frontier, isDefault));
  console.log(`\nwrote ${path.join(OUT, 'bench.md')} and ${path.join(OUT, 'plot.svg')}`);
}

/** Frame time (x) against mean error (y, log scale) for 1 light; the frontier joined, the default ringed. */
function plot(rows, frontier, isDefault) {
  const W = 640, H = 420, L = 70, R = 20, T = 30, B = 50;
  const xs = rows.map((r) => r.ours);
  const ys = rows.map((r) => Math.max(r.mean, 1e-3));
  const x0 = 0, x1 = Math.max(...xs) * 1.1;
  const y0 = Math.log10(Math.min(...ys)) - 0.2, y1 = Math.log10(Math.max(...ys)) + 0.2;
  const X = (v) => L + ((v - x0) / (x1 - x0)) * (W - L - R);
  const Y = (v) => T + (1 - (Math.log10(Math.max(v, 1e-3)) - y0) / (y1 - y0)) * (H - T - B);
  const colour = { vertex: '#e07a30', fragment: '#3a7bd5' };
  const front = [...frontier].sort((a, b) => a.ours - b.ours);
  const parts = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
    `<text x="${W / 2}" y="18" text-anchor="middle" font-size="14">Frame time against error (1 light, 512×512, SwiftShader)</text>`,
    `<line x1="${L}" y1="${H - B}" x2="${W - R}" y2="${H - B}" stroke="black"/><line x1="${L}" y1="${T}" x2="${L}" y2="${H - B}" stroke="black"/>`,
    `<text x="${(L + W - R) / 2}" y="${H - 12}" text-anchor="middle">median frame time (ms)</text>`,
    `<text x="16" y="${(T + H - B) / 2}" text-anchor="middle" transform="rotate(-90 16 ${(T + H - B) / 2})">mean error vs analytic sphere (8-bit levels, log)</text>`,
  ];
  for (let k = 0; k <= 5; k++) {
    const v = x0 + ((x1 - x0) * k) / 5;
    parts.push(`<text x="${X(v)}" y="${H - B + 16}" text-anchor="middle">${v.toFixed(1)}</text>`);
  }
  for (let e = Math.ceil(y0); e <= Math.floor(y1); e++) {
    parts.push(`<line x1="${L - 4}" y1="${Y(10 ** e)}" x2="${W - R}" y2="${Y(10 ** e)}" stroke="#ddd"/><text x="${L - 8}" y="${Y(10 ** e) + 4}" text-anchor="end">${10 ** e}</text>`);
  }
  parts.push(`<polyline fill="none" stroke="#888" stroke-dasharray="4 3" points="${front.map((r) => `${X(r.ours)},${Y(r.mean)}`).join(' ')}"/>`);
  for (const r of rows) {
    parts.push(`<circle cx="${X(r.ours)}" cy="${Y(r.mean)}" r="5" fill="${colour[r.shading]}"/>`);
    parts.push(`<text x="${X(r.ours) + 7}" y="${Y(r.mean) - 6}" font-size="10">${r.segments}</text>`);
    if (isDefault(r)) parts.push(`<circle cx="${X(r.ours)}" cy="${Y(r.mean)}" r="10" fill="none" stroke="black" stroke-width="2"/>`);
  }
  parts.push(`<g transform="translate(${W - R - 190},${T + 10})"><circle r="5" fill="${colour.fragment}"/><text x="10" y="4">per-fragment (label: segments)</text>`,
    `<circle cy="18" r="5" fill="${colour.vertex}"/><text x="10" y="22">per-vertex</text>`,
    `<line x1="-5" y1="36" x2="5" y2="36" stroke="#888" stroke-dasharray="4 3"/><text x="10" y="40">Pareto frontier</text>`,
    `<circle cy="54" r="8" fill="none" stroke="black" stroke-width="2"/><text x="10" y="58">default settings</text></g>`, '</svg>');
  return parts.join('\n');
}

await main();
