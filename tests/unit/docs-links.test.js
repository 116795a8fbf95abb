// Every relative link in the README, CONTRIBUTING.md and docs/ must lead somewhere: a file that exists and,
// for `file.md#anchor` or `#anchor`, a heading GitHub gives that anchor. A manual whose links rot sends its
// reader nowhere, and a moved section is easy to miss. Links to the web (http, https, mailto) are not
// fetched: the tests run offline.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const DOCS = ['README.md', 'CONTRIBUTING.md',
  ...readdirSync(path.join(ROOT, 'docs')).filter((f) => f.endsWith('.md')).sort().map((f) => `docs/${f}`)];

/**
 * The lines of a markdown file that are prose, with code blocks (fenced, or indented after a blank line)
 * blanked out, so neither a link nor a heading is read from them.
 * @param {string} text
 * @returns {string[]}
 */
function proseLines(text) {
  const lines = text.split('\n');
  let fence = null;
  let indented = false;
  let previousBlank = true;
  return lines.map((line) => {
    const open = /^\s{0,3}(`{3,}|~{3,})/.exec(line);
    if (fence) {
      if (open && open[1][0] === fence[0] && open[1].length >= fence.length) fence = null;
      previousBlank = false;
      return '';
    }
    if (open) {
      fence = open[1];
      previousBlank = false;
      return '';
    }
    const blank = line.trim() === '';
    if (!blank && /^( {4}|\t)/.test(line) && (indented || previousBlank)) {
      indented = true;
      previousBlank = false;
      return '';
    }
    if (!blank) indented = false;
    previousBlank = blank;
    return line;
  });
}

/** A line without its code spans (a link written in a code span is an example, not a link). */
const withoutCode = (line) => line.replace(/(`+)[\s\S]*?\1/g, 'code');

/**
 * The anchor GitHub gives a heading: its text as shown (no markup), lowercased, with every character that
 * is not a letter, a digit, a space, '-' or '_' dropped and each space turned into '-'. A repeated heading
 * gets -1, -2, ….
 * @param {string[]} headings the headings' markdown text, in order
 * @returns {Set<string>}
 */
function githubAnchors(headings) {
  const anchors = new Set();
  const seen = new Map();
  for (const heading of headings) {
    const shown = heading
      .replace(/!?\[([^\]]*)\]\([^)]*\)/g, '$1')
      .replace(/<[^>]+>/g, '')
      .replace(/[`*]/g, '');
    const base = shown.trim().toLowerCase().replace(/[^\p{L}\p{M}\p{N}\s_-]/gu, '').replace(/\s/g, '-');
    const count = seen.get(base) ?? 0;
    seen.set(base, count + 1);
    anchors.add(count === 0 ? base : `${base}-${count}`);
  }
  return anchors;
}

/** @param {string} text @returns {Set<string>} */
const anchorsOf = (text) => githubAnchors(proseLines(text)
  .map((line) => /^\s{0,3}#{1,6}\s+(.*?)(?:\s+#+)?\s*$/.exec(line)?.[1])
  .filter((h) => h !== undefined));

/**
 * The markdown links and images of a file: `[text](target)` and `![alt](target)`, outside code.
 * @param {string} text
 * @returns {{line: number, target: string}[]}
 */
function linksOf(text) {
  const found = [];
  proseLines(text).forEach((line, i) => {
    for (const m of withoutCode(line).matchAll(/!?\[[^\]]*\]\(\s*<?([^)\s>]*)>?(?:\s+["'(][^)]*)?\)/g)) {
      found.push({ line: i + 1, target: m[1] });
    }
  });
  return found;
}

/**
 * Why a link of `file` does not resolve, or null when it does.
 * @param {string} file the linking file, relative to the repository root
 * @param {string} target
 * @returns {string|null}
 */
function problem(file, target) {
  if (target === '') return 'an empty link';
  const hash = target.indexOf('#');
  const filePart = decodeURIComponent(hash < 0 ? target : target.slice(0, hash));
  const anchor = hash < 0 ? null : decodeURIComponent(target.slice(hash + 1));
  const resolved = filePart === '' ? path.join(ROOT, file) : path.resolve(ROOT, path.dirname(file), filePart);
  if (!resolved.startsWith(ROOT + path.sep)) return `${filePart} is outside the repository`;
  if (!existsSync(resolved)) return `${path.relative(ROOT, resolved)} does not exist`;
  if (anchor === null) return null;
  if (!resolved.endsWith('.md') || statSync(resolved).isDirectory()) return `#${anchor} on ${filePart}, which has no headings`;
  const anchors = anchorsOf(readFileSync(resolved, 'utf8'));
  return anchors.has(anchor) ? null : `${path.relative(ROOT, resolved)} has no heading with the anchor #${anchor}`;
}

test('a heading\'s anchor is GitHub\'s: lowercase, punctuation dropped but - and _, spaces to -', () => {
  assert.deepEqual([...githubAnchors([
    'Links that last', 'The `window.demo` hook', 'The presets, in the tour\'s order',
    'Driving the scene from the host page: the message protocol', 'How to add …', 'snake_case and a-b',
    'Links that last', '[A link](x.md) and **bold**',
  ])], [
    'links-that-last', 'the-windowdemo-hook', 'the-presets-in-the-tours-order',
    'driving-the-scene-from-the-host-page-the-message-protocol', 'how-to-add-', 'snake_case-and-a-b',
    'links-that-last-1', 'a-link-and-bold',
  ]);
});

test('links are read from prose only: not from code blocks or code spans; web links are kept for the caller to skip', () => {
  const text = [
    'See [one](a.md) and ![two](img/b.png "a title"), `[not](c.md)`.',
    '',
    '```md',
    '[not](d.md)',
    '```',
    '',
    '    [not](e.md) in an indented block',
    '',
    '- a list item',
    '  [three](f.md#part) continues it',
    '[web](https://example.com/) and [mail](mailto:a@b.c)',
  ].join('\n');
  assert.deepEqual(linksOf(text).map((l) => l.target),
    ['a.md', 'img/b.png', 'f.md#part', 'https://example.com/', 'mailto:a@b.c']);
});

test('every relative link in README.md, CONTRIBUTING.md and docs/*.md resolves to a file and a heading', () => {
  const broken = [];
  let checked = 0;
  for (const file of DOCS) {
    for (const { line, target } of linksOf(readFileSync(path.join(ROOT, file), 'utf8'))) {
      if (/^(https?:|mailto:)/i.test(target)) continue;
      checked += 1;
      const why = problem(file, target);
      if (why) broken.push(`${file}:${line}: (${target}) ${why}`);
    }
  }
  assert.deepEqual(broken, []);
  // The README alone maps every manual: far fewer would mean the links were not read at all.
  assert.ok(checked >= 40, `only ${checked} relative links found`);
});
