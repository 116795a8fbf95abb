// node tests/bench/inspect.js: how long the pixel inspector's lookup takes in node (a benchmark: it
// asserts nothing). For each segment count, inspectPixel() at the centre of a 512×512 sphere scene with
// 4 sub-pixel bits (SwiftShader's), three calls in a row: right after the geometry changed (a new
// rotation each time, what a transform slider does), then twice with only the material changed (what
// a lighting slider does; the first of them bins the geometry into the locator's grid). Prints the
// median of each over BENCH_RUNS rounds (41 unless set) for each of BENCH_SEGMENTS (64,256 unless set).
import { performance } from 'node:perf_hooks';
import { inspectPixel } from '../../src/reference/rasterizer.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';

const SEGMENTS = (process.env.BENCH_SEGMENTS ?? '64,256').split(',').map(Number);
const RUNS = Number(process.env.BENCH_RUNS ?? 41);
const SIZE = 512;
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

function time(f) {
  const t = performance.now();
  f();
  return performance.now() - t;
}

for (const segments of SEGMENTS) {
  const calls = [[], [], []];
  for (let i = -5; i < RUNS; i++) { // the first 5 rounds warm up the JIT and the mesh cache
    const patch = { mesh: { segments }, transform: { rotate: [10, i, 0] } };
    const scenes = [patch, { ...patch, material: { shininess: 20 } }, { ...patch, material: { shininess: 30 } }]
      .map((p) => buildScene(validate(p).state, [SIZE, SIZE]));
    const times = scenes.map((scene) => time(() => inspectPixel(scene, SIZE / 2, SIZE / 2, { subpixelBits: 4 })));
    if (i >= 0) times.forEach((t, k) => calls[k].push(t));
  }
  const [geometry, second, third] = calls.map((ts) => `${median(ts).toFixed(3)} ms`);
  console.log(`${segments} segments: new geometry ${geometry}; material changed: ${second}, again ${third} (medians of ${RUNS})`);
}
