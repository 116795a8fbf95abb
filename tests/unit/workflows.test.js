// The GitHub workflows, which cannot run here: their structure is checked instead. test.yml runs
// .ci/run in a Debian 12 container (the Node 20 image the project's machines match), caches npm and
// keeps test-output/ when it fails; pages.yml deploys dist/ to GitHub Pages only after those tests pass.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import YAML from 'yaml';

const DIR = new URL('../../.github/workflows/', import.meta.url);
const NAMES = ['test.yml', 'pages.yml'];

/** @returns {{text: string, doc: YAML.Document}} */
function read(name) {
  const text = readFileSync(new URL(name, DIR), 'utf8');
  return { text, doc: YAML.parseDocument(text, { prettyErrors: true }) };
}

/** Every workflow as plain data, by file name. */
function loadAll() {
  return Object.fromEntries(NAMES.map((name) => [name, read(name).doc.toJS()]));
}

/** `owner/repo@v4` → { name: 'owner/repo', ref: 'v4', major: 4 }; a local `./path` has no ref. */
function action(uses) {
  const at = uses.lastIndexOf('@');
  const name = at < 0 ? uses : uses.slice(0, at);
  const ref = at < 0 ? '' : uses.slice(at + 1);
  const major = /^v(\d+)$/.exec(ref);
  return { name, ref, major: major ? Number(major[1]) : NaN };
}

const steps = (job) => (Array.isArray(job.steps) ? job.steps : []);
const uses = (step, name) => typeof step.uses === 'string' && action(step.uses).name === name;
const runLines = (step) => (typeof step.run === 'string' ? step.run.split('\n').map((l) => l.trim()) : []);
/** An expression without its optional `${{ }}`. */
const expression = (value) => String(value ?? '').trim().replace(/^\$\{\{\s*([\s\S]*?)\s*\}\}$/, '$1');
const asList = (value) => (value == null ? [] : [value].flat());

function indexOf(job, what, predicate) {
  const i = steps(job).findIndex(predicate);
  assert.ok(i >= 0, `no step ${what}`);
  return i;
}

/**
 * A Debian 12 image: debian:bookworm, debian:12, or an image built on it that says so in its tag
 * (node:20-bookworm, node:20-bookworm-slim, …).
 */
function isBookworm(image) {
  const slash = image.lastIndexOf('/');
  const colon = image.indexOf(':', slash + 1);
  if (colon < 0) return false;
  const repo = image.slice(0, colon);
  const tag = image.slice(colon + 1);
  return /(^|[-.])bookworm([-.]|$)/.test(tag) || (/(^|\/)debian$/.test(repo) && /^12([-.]|$)/.test(tag));
}

/** The test job: in a Debian 12 container, checkout and npm's cache, then .ci/run, then test-output/ on failure. */
function checkTestJob(job) {
  const image = typeof job.container === 'string' ? job.container : job.container?.image;
  assert.equal(typeof image, 'string', 'the test job runs in a container');
  assert.ok(isBookworm(image), `the test job's container is Debian 12 (bookworm) based, not ${image}`);
  assert.match(String(job['runs-on']), /^ubuntu-/, 'a container job runs on a Linux runner');

  const run = indexOf(job, 'runs .ci/run', (s) => runLines(s).some((l) => /^(?:bash\s+|sh\s+)?(?:\.\/)?\.ci\/run(?:\s|$)/.test(l)));
  const checkout = indexOf(job, 'uses actions/checkout', (s) => uses(s, 'actions/checkout'));
  assert.ok(checkout < run, 'the repository is checked out before .ci/run');

  const cache = indexOf(job, 'caches npm', (s) =>
    (uses(s, 'actions/cache') && asList(s.with?.path).join('\n').split('\n').some((p) => p.trim() === '~/.npm') &&
      /hashFiles\([^)]*package-lock\.json[^)]*\)/.test(String(s.with?.key))) ||
    (uses(s, 'actions/setup-node') && s.with?.cache === 'npm'));
  assert.ok(cache < run, "npm's cache is restored before .ci/run runs npm ci");

  const upload = indexOf(job, 'uploads test-output/', (s) => uses(s, 'actions/upload-artifact') &&
    asList(s.with?.path).join('\n').split('\n').some((p) => /^(?:\.\/)?test-output\/?$/.test(p.trim())));
  assert.equal(expression(steps(job)[upload].if), 'failure()', 'test-output/ is uploaded if: failure()');
  assert.ok(run < upload, 'test-output/ is uploaded after the tests');
}

/** The checks of each job that runs the tests: its own steps, or a local reusable workflow's jobs. */
function testJobErrors(files, job) {
  if (typeof job.uses === 'string') {
    const called = files[job.uses.replace(/^\.\/\.github\/workflows\//, '')];
    if (!job.uses.startsWith('./.github/workflows/') || !called) return [`${job.uses} is not one of ${NAMES}`];
    if (!Object.hasOwn(called.on ?? {}, 'workflow_call')) return [`${job.uses} has no workflow_call trigger`];
    const errors = Object.values(called.jobs ?? {}).map((j) => testJobErrors(files, j));
    return errors.some((e) => e.length === 0) ? [] : errors.flat();
  }
  try {
    checkTestJob(job);
    return [];
  } catch (error) {
    return [error.message];
  }
}

function checkTestWorkflow(files) {
  const wf = files['test.yml'];
  for (const event of ['push', 'pull_request']) assert.ok(Object.hasOwn(wf.on ?? {}, event), `test.yml runs on ${event}`);
  const errors = Object.entries(wf.jobs ?? {}).map(([id, job]) => [id, testJobErrors(files, job)]);
  assert.ok(errors.some(([, e]) => e.length === 0),
    `test.yml has no test job (${errors.map(([id, e]) => `${id}: ${e.join(', ')}`).join('; ')})`);
}

/** The jobs that `id` waits for, directly or through others. */
function allNeeds(jobs, id, seen = new Set()) {
  for (const need of asList(jobs[id]?.needs)) {
    if (!seen.has(need)) allNeeds(jobs, need, seen.add(need));
  }
  return seen;
}

function checkPagesWorkflow(files) {
  const wf = files['pages.yml'];
  assert.ok(asList(wf.on?.push?.branches).includes('main'), 'pages.yml runs on a push to main');
  assert.ok(Object.hasOwn(wf.on ?? {}, 'workflow_dispatch'), 'pages.yml can be started by hand');
  const jobs = wf.jobs ?? {};

  const testIds = Object.keys(jobs).filter((id) => testJobErrors(files, jobs[id]).length === 0);
  const why = Object.entries(jobs).map(([id, job]) => `${id}: ${testJobErrors(files, job).join(', ')}`);
  assert.ok(testIds.length > 0, `pages.yml has no test job (${why.join('; ')})`);

  const deployIds = Object.keys(jobs).filter((id) => steps(jobs[id]).some((s) => uses(s, 'actions/deploy-pages')));
  assert.equal(deployIds.length, 1, 'one job deploys to GitHub Pages');
  const [id] = deployIds;
  const deploy = jobs[id];
  assert.ok(testIds.some((t) => allNeeds(jobs, id).has(t)), `the ${id} job needs the tests (${testIds})`);

  const pinned = (name, min) => indexOf(deploy, `uses ${name}@v${min} or later`,
    (s) => uses(s, name) && action(s.uses).major >= min);
  const npmCi = indexOf(deploy, 'runs npm ci', (s) => runLines(s).some((l) => /^npm ci(\s|$)/.test(l)));
  const build = indexOf(deploy, 'runs npm run build', (s) => runLines(s).some((l) => /^npm run build(\s|$)/.test(l)));
  const configure = pinned('actions/configure-pages', 5);
  const upload = pinned('actions/upload-pages-artifact', 3);
  const deployStep = pinned('actions/deploy-pages', 4);
  assert.ok(npmCi < build && build < upload, 'npm ci, then npm run build, then the upload');
  assert.ok(configure < upload && upload < deployStep, 'configure-pages, upload-pages-artifact, deploy-pages in this order');
  assert.match(String(steps(deploy)[upload].with?.path), /^(?:\.\/)?dist\/?$/, 'the Pages artifact is dist/');

  const stepId = steps(deploy)[deployStep].id;
  assert.equal(deploy.environment?.name, 'github-pages', 'the deploy job is in the github-pages environment');
  assert.equal(expression(deploy.environment?.url), `steps.${stepId}.outputs.page_url`, "the environment's URL is the deployment's");

  const permissions = deploy.permissions ?? wf.permissions;
  assert.equal(typeof permissions, 'object', 'the deploy job has its permissions spelled out');
  assert.equal(permissions.pages, 'write', 'the deploy job has pages: write');
  assert.equal(permissions['id-token'], 'write', 'the deploy job has id-token: write (the deployment proves where it comes from)');
  assert.ok(['read', 'write'].includes(permissions.contents), 'the deploy job can read the repository');

  const concurrency = deploy.concurrency ?? wf.concurrency;
  const group = typeof concurrency === 'string' ? concurrency : concurrency?.group;
  assert.match(String(group), /pages/, 'deployments are serialized in a concurrency group for pages');
}

/** Every action that is not in this repository names a major version (or a full commit). */
function checkPinned(files) {
  for (const [name, wf] of Object.entries(files)) {
    for (const [id, job] of Object.entries(wf.jobs ?? {})) {
      for (const u of [job.uses, ...steps(job).map((s) => s.uses)].filter((x) => typeof x === 'string')) {
        if (u.startsWith('./')) continue;
        const { ref, major } = action(u);
        assert.ok(Number.isInteger(major) || /^[0-9a-f]{40}$/.test(ref), `${name}, job ${id}: ${u} is pinned to a major version`);
      }
    }
  }
}

function checkAll(files) {
  checkTestWorkflow(files);
  checkPagesWorkflow(files);
  checkPinned(files);
}

test('the workflows are YAML without tabs, errors or warnings', () => {
  for (const name of NAMES) {
    const { text, doc } = read(name);
    assert.ok(!text.includes('\t'), `${name} has a tab`);
    assert.deepEqual(doc.errors.map(String), [], `${name} parses`);
    assert.deepEqual(doc.warnings.map(String), [], `${name} parses without warnings`);
    assert.equal(typeof doc.toJS()?.jobs, 'object', `${name} has jobs`);
  }
});

test('test.yml runs .ci/run in a Debian 12 container on push and pull request, with npm cached and test-output/ kept on failure', () => {
  checkTestWorkflow(loadAll());
});

test('pages.yml deploys dist/ to GitHub Pages from main, with the official actions, only after the tests', () => {
  checkPagesWorkflow(loadAll());
});

test('every action is pinned to a major version', () => {
  checkPinned(loadAll());
});

// The checks above must be able to fail: each of these breaks one point in a copy of the workflows.
const BREAKAGES = {
  'no needs on the deploy job': (f) => delete f['pages.yml'].jobs.deploy.needs,
  'an Ubuntu container': (f) => { f['test.yml'].jobs.test.container.image = 'ubuntu:24.04'; },
  'no container': (f) => delete f['test.yml'].jobs.test.container,
  'npm test instead of .ci/run': (f) => { stepWith(f['test.yml'].jobs.test, '.ci/run').run = 'npm ci && npm test'; },
  'no npm cache': (f) => dropStep(f['test.yml'].jobs.test, 'actions/cache'),
  'no upload step': (f) => dropStep(f['test.yml'].jobs.test, 'actions/upload-artifact'),
  'upload if: always()': (f) => { stepUsing(f['test.yml'].jobs.test, 'actions/upload-artifact').if = 'always()'; },
  'test.yml not callable': (f) => delete f['test.yml'].on.workflow_call,
  'no pull_request trigger': (f) => delete f['test.yml'].on.pull_request,
  'pages from another branch': (f) => { f['pages.yml'].on.push.branches = ['release']; },
  'build/ as the Pages artifact': (f) => { stepUsing(f['pages.yml'].jobs.deploy, 'actions/upload-pages-artifact').with.path = 'build'; },
  'no deploy-pages': (f) => dropStep(f['pages.yml'].jobs.deploy, 'actions/deploy-pages'),
  'no id-token permission': (f) => delete (f['pages.yml'].jobs.deploy.permissions ?? f['pages.yml'].permissions)['id-token'],
  'an unpinned action': (f) => { stepUsing(f['pages.yml'].jobs.deploy, 'actions/checkout').uses = 'actions/checkout@main'; },
};

function stepUsing(job, name) {
  return steps(job).find((s) => uses(s, name));
}
function stepWith(job, text) {
  return steps(job).find((s) => String(s.run).includes(text));
}
function dropStep(job, name) {
  job.steps = steps(job).filter((s) => !uses(s, name));
}

test('each broken copy of the workflows fails the checks', () => {
  const files = loadAll();
  checkAll(files);
  for (const [what, breakIt] of Object.entries(BREAKAGES)) {
    const copy = structuredClone(files);
    breakIt(copy);
    assert.throws(() => checkAll(copy), assert.AssertionError, `the checks pass with ${what}`);
  }
});
