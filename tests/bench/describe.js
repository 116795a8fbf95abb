// What one description of the picture costs (src/reference/describe.js): for each preset, the median of
// 20 describePicture() calls on one SceneBuilder, as the page makes them, after one warm-up call.
//   node tests/bench/describe.js
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { SceneBuilder } from '../../src/scene/scene.js';
import { describePicture } from '../../src/reference/describe.js';

const RUNS = Number(process.env.BENCH_DESCRIBE_RUNS ?? 20);
const medians = [];
for (const name of Object.keys(PRESETS)) {
  const state = presetState(name);
  const builder = new SceneBuilder();
  describePicture(state, { builder });
  const times = [];
  for (let i = 0; i < RUNS; i++) {
    const start = performance.now();
    describePicture(state, { builder });
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  const median = times[Math.floor(times.length / 2)];
  medians.push(median);
  console.log(`${name.padEnd(24)} ${median.toFixed(1)} ms`);
}
medians.sort((a, b) => a - b);
console.log(`all presets: median ${medians[Math.floor(medians.length / 2)].toFixed(1)} ms, slowest ${medians.at(-1).toFixed(1)} ms`);
