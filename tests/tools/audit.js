// `npm run audit`: Lighthouse (pinned, a devDependency: see docs/speed.md, "The audit") on the built site, in its mobile
// and desktop profiles, and a table of the scores and figures, each against its target (TARGETS below).
//   node tests/tools/audit.js [--runs N] [--no-build] [--json out.json] [--keep dir] [--baseline <git rev>]
// The site is built (npm run build) and served from dist/ on loopback with gzip, as any web host serves it.
// --baseline (or BENCH_BASELINE) also builds that commit of the page (tests/bench/baseline.js), serves it the
// same way on a port of its own and audits it in the same browser, the two taking turns going first, so the
// table holds both pages' medians side by side.
// Lighthouse's throttling is simulated (its default): the figures are those of its model phone and
// desktop on this machine's Chromium with software WebGL, so they move from run to run and machine to
// machine; the table gives each run and the median.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import * as chromeLauncher from 'chrome-launcher';
import { LAUNCH_ARGS, findBrowser } from '../browser/harness.js';
import { baselineRev, buildBaseline } from '../bench/baseline.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const DIST = path.join(ROOT, 'dist');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const RUNS = Number(option('--runs', '3'));
const KEEP = option('--keep', null);
const JSON_OUT = option('--json', null);
const BASELINE = baselineRev(args);

/** The targets a phone and a desktop are held to (docs/speed.md): a score is at least, a time or a shift at most. */
const TARGETS = {
  mobile: { performance: 90, accessibility: 100, cls: 0.1, tbt: 200 },
  desktop: { performance: 98, accessibility: 100 },
};

if (!args.includes('--no-build')) execFileSync('npm', ['run', 'build'], { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
if (!existsSync(path.join(DIST, 'index.html'))) throw new Error('dist/index.html is missing: run npm run build');
const baselineDir = BASELINE ? mkdtempSync(path.join(tmpdir(), 'phong-audit-baseline-')) : null;
/** @type {{commit: string, subject: string}|null} */
let baseline = null;
if (BASELINE && baselineDir) {
  try {
    baseline = buildBaseline(BASELINE, baselineDir);
  } catch (error) {
    rmSync(baselineDir, { recursive: true, force: true });
    throw error;
  }
}

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf', '.png': 'image/png', '.json': 'application/json',
};
const COMPRESS = new Set(['.html', '.js', '.css', '.svg', '.json']);
/** A folder as a web host serves it: gzip for text, and the hashed assets cached for a year. */
async function serve(root) {
  const server = createServer((request, response) => {
    const { pathname } = new URL(request.url, 'http://localhost');
    const file = path.resolve(root, `.${pathname.endsWith('/') ? `${pathname}index.html` : pathname}`);
    if (!file.startsWith(root) || !existsSync(file)) return response.writeHead(404).end();
    const ext = path.extname(file);
    let body = readFileSync(file);
    const headers = {
      'content-type': TYPES[ext] ?? 'application/octet-stream',
      'cache-control': pathname.startsWith('/assets/') ? 'public, max-age=31536000, immutable' : 'no-cache',
    };
    if (COMPRESS.has(ext) && /\bgzip\b/.test(request.headers['accept-encoding'] ?? '')) {
      body = gzipSync(body);
      headers['content-encoding'] = 'gzip';
    }
    response.writeHead(200, headers).end(body);
  });
  await new Promise((resolve) => { server.listen(0, '127.0.0.1', resolve); });
  return { server, url: `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}/` };
}
// Each page on an origin of its own, so neither finds the other's files in the cache.
const PAGES = [{ key: 'current', label: 'current', ...(await serve(DIST)) }];
if (baseline) PAGES.push({ key: 'baseline', label: `baseline ${baseline.commit.slice(0, 7)}`, ...(await serve(baselineDir)) });

const browser = await findBrowser();
const chrome = await chromeLauncher.launch({
  chromePath: browser.executablePath,
  envVars: { ...process.env, ...browser.env },
  chromeFlags: [browser.pinned ? '--headless' : '--headless=new', '--disable-sync', ...LAUNCH_ARGS],
});

const ms = (audits, id) => audits[id]?.numericValue ?? NaN;
/** The figures of one Lighthouse report. */
function figures(lhr) {
  const { audits, categories } = lhr;
  const work = Object.fromEntries((audits['mainthread-work-breakdown']?.details?.items ?? [])
    .map((item) => [item.group, item.duration]));
  return {
    performance: Math.round(categories.performance.score * 100),
    accessibility: Math.round(categories.accessibility.score * 100),
    fcp: ms(audits, 'first-contentful-paint'),
    lcp: ms(audits, 'largest-contentful-paint'),
    tbt: ms(audits, 'total-blocking-time'),
    cls: ms(audits, 'cumulative-layout-shift'),
    si: ms(audits, 'speed-index'),
    mainThread: ms(audits, 'mainthread-work-breakdown'),
    styleLayout: work.styleLayout ?? 0,
    script: (work.scriptEvaluation ?? 0) + (work.scriptParseCompile ?? 0),
    unusedJs: (audits['unused-javascript']?.details?.overallSavingsBytes ?? 0) / 1024,
    transfer: (audits['total-byte-weight']?.numericValue ?? 0) / 1024,
    failing: Object.values(audits)
      .filter((a) => a.score !== null && a.score < 1 && lhr.categories.accessibility.auditRefs.some((r) => r.id === a.id && r.weight > 0))
      .map((a) => a.id),
    shifts: (audits['layout-shifts']?.details?.items ?? []).map((item) => ({
      score: item.score, node: item.node?.snippet?.slice(0, 80) ?? item.node?.selector ?? '?',
    })),
  };
}

/**
 * One Lighthouse run of one profile.
 * @param {string} url
 * @param {'mobile'|'desktop'} profile
 */
async function audit(url, profile) {
  const result = await lighthouse(url, {
    port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility'],
  }, profile === 'desktop' ? desktopConfig : undefined);
  if (!result || result.lhr.runtimeError) throw new Error(`Lighthouse on ${url}: ${result?.lhr.runtimeError?.message ?? 'no result'}`);
  return result.lhr;
}

/** @type {Record<string, {mobile: ReturnType<typeof figures>[], desktop: ReturnType<typeof figures>[]}>} */
const results = Object.fromEntries(PAGES.map((page) => [page.key, { mobile: [], desktop: [] }]));
try {
  for (const profile of /** @type {const} */ (['mobile', 'desktop'])) {
    // One run first that counts for nothing: a fresh browser's first audit of a profile is slower than
    // any after it (its GPU process, SwiftShader and V8 caches start cold), whichever page it audits.
    await audit(PAGES[0].url, profile);
    for (let run = 0; run < RUNS; run += 1) {
      // The pages take turns going first, so a load spike or a warm disk cache favours neither.
      const turn = run % PAGES.length;
      for (const page of [...PAGES.slice(turn), ...PAGES.slice(0, turn)]) {
        const lhr = await audit(page.url, profile);
        results[page.key][profile].push(figures(lhr));
        if (KEEP) {
          mkdirSync(KEEP, { recursive: true });
          writeFileSync(path.join(KEEP, `${page.key}-${profile}-${run + 1}.json`), JSON.stringify(lhr));
        }
        process.stderr.write(`${page.label}: ${profile} run ${run + 1}/${RUNS} done\n`);
      }
    }
  }
} finally {
  await chrome.kill();
  for (const page of PAGES) page.server.close();
  if (baselineDir) rmSync(baselineDir, { recursive: true, force: true });
}

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};
const ROWS = [
  ['performance score', 'performance', (v) => v.toFixed(0), 'min'],
  ['accessibility score', 'accessibility', (v) => v.toFixed(0), 'min'],
  ['first contentful paint', 'fcp', (v) => `${(v / 1000).toFixed(2)} s`],
  ['largest contentful paint', 'lcp', (v) => `${(v / 1000).toFixed(2)} s`],
  ['speed index', 'si', (v) => `${(v / 1000).toFixed(2)} s`],
  ['total blocking time', 'tbt', (v) => `${v.toFixed(0)} ms`, 'max'],
  ['cumulative layout shift', 'cls', (v) => v.toFixed(3), 'max'],
  ['main-thread work', 'mainThread', (v) => `${(v / 1000).toFixed(2)} s`],
  ['  style and layout', 'styleLayout', (v) => `${v.toFixed(0)} ms`],
  ['  script', 'script', (v) => `${v.toFixed(0)} ms`],
  ['unused JavaScript', 'unusedJs', (v) => `${v.toFixed(0)} KiB`],
  ['bytes transferred', 'transfer', (v) => `${v.toFixed(0)} KiB`],
];
const cell = (page, profile, key, format) => {
  const values = results[page][profile].map((r) => r[key]);
  return `${format(median(values))} (${values.map(format).join(', ')})`;
};
const verdict = (page, profile, key, kind) => {
  const target = TARGETS[profile][key];
  if (target === undefined || !kind) return '';
  const value = median(results[page][profile].map((r) => r[key]));
  const met = kind === 'min' ? value >= target : value <= target;
  return ` ${met ? '✓' : '✗'} ${kind === 'min' ? '≥' : '≤'} ${target}`;
};
const columns = /** @type {const} */ (['mobile', 'desktop']).flatMap((profile) => PAGES.map((page) => ({ profile, page })));
const lines = [
  `Lighthouse ${JSON.parse(readFileSync(path.join(ROOT, 'node_modules/lighthouse/package.json'), 'utf8')).version}, ` +
  `${RUNS} run${RUNS > 1 ? 's' : ''} per profile and page: median (each run); ✓/✗ against the targets. ` +
  PAGES.map((page) => `${page.label}: ${page.url}${page.key === 'baseline' && baseline ? ` (${baseline.commit}, "${baseline.subject}")` : ''}`).join('; '),
  'Total blocking time and main-thread work are the main thread\'s: a worker\'s time is in neither (npm run bench:interaction reports it).',
  '',
  `| | ${columns.map(({ profile, page }) => (PAGES.length > 1 ? `${profile}, ${page.label}` : profile)).join(' | ')} |`,
  `| --- | ${columns.map(() => '---').join(' | ')} |`,
  ...ROWS.map(([label, key, format, kind]) => `| ${label} | ${columns.map(({ profile, page }) =>
    `${cell(page.key, profile, key, format)}${verdict(page.key, profile, key, kind)}`).join(' | ')} |`),
  '',
];
for (const page of PAGES) {
  const all = Object.values(results[page.key]).flat();
  const failing = [...new Set(all.flatMap((r) => r.failing))];
  lines.push(`${page.label}: accessibility audits failing: ${failing.length ? failing.join(', ') : 'none'}`);
  const shifts = all.flatMap((r) => r.shifts);
  if (shifts.length) lines.push(`${page.label}: layout shifts seen: ${shifts.map((s) => `${s.score.toFixed(3)} ${s.node}`).join('; ')}`);
}
console.log(lines.join('\n'));
if (JSON_OUT) writeFileSync(JSON_OUT, JSON.stringify(results, null, 2));
