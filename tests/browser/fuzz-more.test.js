// The second half of the fuzzed scenes, in a file of its own so that a run draws both halves at once
// (tests/browser/fuzz-run.js); none when FUZZ_SEED or FUZZ_STATES ask for scenes (fuzz.test.js runs those).
import { fuzzScenes } from './fuzz-run.js';

fuzzScenes(1);
