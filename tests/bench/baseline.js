// An older commit of the page, built beside the current one so that a benchmark measures both in one
// run (`--baseline <rev>` or BENCH_BASELINE for `npm run bench:interaction` and `npm run audit`): the
// commit is checked out in a temporary detached git worktree with this checkout's node_modules linked
// in, built by its own vite.config.js with this checkout's Vite, and the worktree is removed again.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, realpathSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const VITE = path.join(ROOT, 'node_modules/vite/bin/vite.js');

/**
 * The baseline asked for: `--baseline <rev>` on the command line, else BENCH_BASELINE, else none.
 * @param {string[]} args the command's arguments
 * @returns {string|null}
 */
export function baselineRev(args) {
  const i = args.indexOf('--baseline');
  if (i >= 0) {
    const rev = args[i + 1];
    if (!rev || rev.startsWith('--')) throw new Error('--baseline needs a git revision, e.g. --baseline 8aa3d14');
    return rev;
  }
  return process.env.BENCH_BASELINE || null;
}

const git = (args, options = {}) => String(execFileSync('git', ['-C', ROOT, ...args], { encoding: 'utf8', ...options }) ?? '').trim();

/**
 * Builds the page of one commit (its index.html, as `vite build` makes it) into `outDir`.
 * @param {string} rev a git revision this repository knows
 * @param {string} outDir the folder that receives the build
 * @returns {{commit: string, subject: string}} the commit built, in full, and its subject line
 */
export function buildBaseline(rev, outDir) {
  let commit;
  try {
    commit = git(['rev-parse', '--verify', '--quiet', `${rev}^{commit}`], { stdio: ['ignore', 'pipe', 'ignore'] });
  } catch {
    throw new Error(`baseline: git knows no commit "${rev}" in ${ROOT} (give a hash, a tag or a branch)`);
  }
  const subject = git(['log', '-1', '--format=%s', commit]);
  const tree = path.join(mkdtempSync(path.join(tmpdir(), 'phong-baseline-')), 'tree');
  const modules = path.join(tree, 'node_modules');
  git(['worktree', 'add', '--detach', '--quiet', tree, commit], { stdio: ['ignore', 'ignore', 'inherit'] });
  try {
    // node_modules is often a link itself (a worktree sharing the main checkout's): link its target.
    symlinkSync(realpathSync(path.join(ROOT, 'node_modules')), modules, 'dir');
    execFileSync(process.execPath, [VITE, 'build', '--logLevel', 'error', '--outDir', outDir, '--emptyOutDir'],
      { cwd: tree, stdio: ['ignore', 'ignore', 'inherit'] });
  } finally {
    rmSync(modules, { force: true }); // the link alone, before git removes the tree
    git(['worktree', 'remove', '--force', tree], { stdio: ['ignore', 'ignore', 'inherit'] });
    rmSync(path.dirname(tree), { recursive: true, force: true });
  }
  return { commit, subject };
}
