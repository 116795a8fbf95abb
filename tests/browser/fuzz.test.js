// The first half of the fuzzed scenes, or every scene FUZZ_SEED and FUZZ_STATES ask for (tests/browser/fuzz-run.js).
import { fuzzScenes } from './fuzz-run.js';

fuzzScenes(0);
