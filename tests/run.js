#!/usr/bin/env node
// The test run (`npm test` after lint and typecheck): builds the site once into dist/, serves it once,
// starts one pinned Chromium and one Vite dev server (for the few files that need the sources), checks
// that the browser is the one the reference images were made with, then runs node's test runner over
// the given files or folders (default: every unit and browser test), files side by side. Each browser
// test file connects to the shared browser through PHONG_TEST_RUN and takes a context of its own
// (tests/browser/harness.js, startSession).
//
//   node tests/run.js [files or folders…] [--node-test-options…]
//   e.g. node tests/run.js tests/browser/lecture.test.js --test-name-pattern=presentation
//
// TEST_CONCURRENCY sets how many files run at once (default: two per core).
// ANY_BROWSER=1 runs under a browser other than the recorded one; UPDATE_REFERENCES=1 (npm run
// test:update) rewrites the reference images, and tests/reference/BROWSER with this browser's version.
import { spawn } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { browserMismatch, startRun } from './browser/harness.js';
import { BROWSER_FILE } from './browser/pinned-browser.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const options = args.filter((a) => a.startsWith('--'));
const targets = args.filter((a) => !a.startsWith('--'));
const files = targets.length > 0 ? targets : ['tests/unit/', 'tests/browser/'];
// Two files per core: a browser test file waits for the browser about half the time (on 2 cores, 4 files
// at a time ran the suite in 5:49, 2 in 12:58 and 6 in 6:39).
const concurrency = Number(process.env.TEST_CONCURRENCY) || 2 * availableParallelism();

const needsBrowser = files.some((f) => !path.resolve(ROOT, f).startsWith(path.join(ROOT, 'tests/unit')));
const BROWSER_LOG = path.join(ROOT, 'test-output/browser.log');

/**
 * Stops the run before anything is built when the browser is not the one the references were made with
 * (unless ANY_BROWSER=1); under UPDATE_REFERENCES=1 records this browser as theirs instead.
 * @param {import('puppeteer').Browser} browser
 */
async function checkBrowser(browser) {
  const version = await browser.version();
  const mismatch = browserMismatch(version);
  if (mismatch && process.env.UPDATE_REFERENCES === '1') {
    writeFileSync(BROWSER_FILE, `${version}\n`);
    console.log(`${path.relative(ROOT, BROWSER_FILE)} now says ${version}: the references written now are this browser's.`);
  } else if (mismatch && process.env.ANY_BROWSER !== '1') {
    throw new Error(mismatch);
  } else if (mismatch) {
    console.warn(`Warning (ANY_BROWSER=1): ${mismatch}`);
  }
  console.log(`Browser ${version}; ${concurrency} files at a time`);
}

let run = null;
if (needsBrowser) {
  try {
    run = await startRun({ dist: path.join(ROOT, 'dist'), source: true, log: BROWSER_LOG, checkBrowser });
  } catch (error) {
    console.error(error instanceof Error ? error.message : error);
    process.exit(1);
  }
}
let closing = false;
run?.browser.on('disconnected', () => {
  if (!closing) console.error(`The shared browser exited during the run; what it wrote is in ${path.relative(ROOT, BROWSER_LOG)}`);
});

/** Runs the tests; returns the runner's exit code. */
async function main() {
  if (run) console.log(`The site is built into dist/ and served at ${run.description.origin}/`);
  const child = spawn(process.execPath, ['--test', `--test-concurrency=${concurrency}`, ...options, ...files], {
    cwd: ROOT,
    stdio: 'inherit',
    env: { ...process.env, ...(run ? { PHONG_TEST_RUN: JSON.stringify(run.description) } : {}) },
  });
  return new Promise((resolve) => { child.on('exit', (status, signal) => resolve(status ?? (signal ? 1 : 0))); });
}

let code;
try {
  code = await main();
} finally {
  closing = true;
  await run?.close();
}
process.exit(code);
