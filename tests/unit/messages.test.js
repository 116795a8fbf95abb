// The message files (src/locales/<language>/<area>.ftl) against the code that uses them: every file is
// Fluent without a syntax error; every language has exactly English's messages and attributes, with no
// variable English does not pass; every message the code names exists, and every message is named
// somewhere; a message a language lacks falls back to English, never to a blank.
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { parse } from '@fluent/syntax';
import { LANGUAGES, SOURCE, setLanguage, t, useSources } from '../../src/i18n/i18n.js';
import { SOURCES } from '../../src/i18n/catalog.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const LOCALES = path.join(ROOT, 'src/locales');

/** @param {string} dir @returns {string[]} every file under dir */
const walk = (dir) => readdirSync(dir).flatMap((name) => {
  const full = path.join(dir, name);
  return statSync(full).isDirectory() ? walk(full) : [full];
});

/**
 * A language's messages: id → {attributes, variables} read with @fluent/syntax (the tool translators' editors use).
 * @param {string} code
 */
function messagesOf(code) {
  /** @type {Map<string, {file: string, attributes: string[], variables: Set<string>}>} */
  const messages = new Map();
  for (const file of readdirSync(path.join(LOCALES, code)).filter((name) => name.endsWith('.ftl'))) {
    const resource = parse(readFileSync(path.join(LOCALES, code, file), 'utf8'), { withSpans: false });
    for (const entry of resource.body) {
      if (entry.type === 'Junk') assert.fail(`${code}/${file}: a syntax error: ${entry.annotations.map((a) => a.message).join('; ')}\n${entry.content}`);
      if (entry.type !== 'Message' && entry.type !== 'Term') continue;
      const id = (entry.type === 'Term' ? '-' : '') + entry.id.name;
      assert.ok(!messages.has(id), `${code}: ${id} is in ${messages.get(id)?.file} and ${file}`);
      const variables = new Set(JSON.stringify(entry).match(/"VariableReference","id":\{"type":"Identifier","name":"[^"]+"/g)?.map((m) => m.slice(m.lastIndexOf('"', m.length - 2) + 1, -1)) ?? []);
      messages.set(id, { file, attributes: entry.attributes.map((a) => a.id.name).sort(), variables });
    }
  }
  return messages;
}

const english = messagesOf(SOURCE);

test('every language has exactly English\'s messages, attributes and variables, in the same file', () => {
  assert.ok(english.size > 0);
  for (const { code } of LANGUAGES.filter((l) => l.code !== SOURCE)) {
    const theirs = messagesOf(code);
    const missing = [...english.keys()].filter((id) => !theirs.has(id));
    const extra = [...theirs.keys()].filter((id) => !english.has(id));
    assert.deepEqual(missing, [], `${code} lacks ${missing.length} messages`);
    assert.deepEqual(extra, [], `${code} has messages English does not`);
    for (const [id, message] of theirs) {
      const source = /** @type {NonNullable<ReturnType<typeof english.get>>} */ (english.get(id));
      assert.equal(message.file, source.file, `${code}: ${id} is in ${message.file}, English's in ${source.file}`);
      assert.deepEqual(message.attributes, source.attributes, `${code}: ${id}'s attributes`);
      const unknown = [...message.variables].filter((v) => !source.variables.has(v));
      assert.deepEqual(unknown, [], `${code}: ${id} uses variables English does not pass`);
    }
  }
});

/** The code's files that name messages. */
const codeFiles = [path.join(ROOT, 'index.html'), ...walk(path.join(ROOT, 'src')).filter((f) => /\.(js|json|html)$/.test(f))];
const code = codeFiles.map((file) => ({ file: path.relative(ROOT, file), text: readFileSync(file, 'utf8') }));

/**
 * The ids the code names: t('id'), tAttr('id'), tNodes('id'), data-l10n-id="id", and any quoted string that
 * is a message's id (a table of ids); an id built in a template given to a lookup (t(`tour-${id}-title`))
 * names every message its pattern matches.
 */
function namedIds() {
  const literal = new Set();
  const patterns = [];
  for (const { text } of code) {
    for (const m of text.matchAll(/\b(?:t|tAttr|tNodes)\(\s*'([a-z0-9-]+)'/g)) literal.add(m[1]);
    for (const m of text.matchAll(/data-l10n-id="([a-z0-9-]+)"/g)) literal.add(m[1]);
    for (const m of text.matchAll(/['"`]([a-z][a-z0-9]*(?:-[a-z0-9]+)+)['"`]/g)) if (english.has(m[1])) literal.add(m[1]);
    // Only a template a lookup is given: a class name built the same way (`lecture-${part}`) names no message.
    for (const m of text.matchAll(/\b(?:t|tAttr|tNodes)\(\s*`([a-z0-9-]*\$\{[^`]*)`/g)) {
      const source = m[1].split(/\$\{[^}]*\}/).map((part) => part.replace(/[-]/g, '\\-')).join('[a-z0-9-]+');
      if (/^[a-z]/.test(m[1]) && m[1].includes('-')) patterns.push(new RegExp(`^${source}$`));
    }
  }
  return { literal, patterns };
}

test('every message the code names exists in English', () => {
  const missing = [];
  for (const { file, text } of code) {
    for (const m of text.matchAll(/\b(?:t|tAttr|tNodes)\(\s*'([a-z0-9-]+)'/g)) if (!english.has(m[1])) missing.push(`${file}: ${m[1]}`);
    for (const m of text.matchAll(/data-l10n-id="([a-z0-9-]+)"/g)) if (!english.has(m[1])) missing.push(`${file}: ${m[1]}`);
  }
  assert.deepEqual(missing, []);
});

test('every message in the files is named by the code', () => {
  const { literal, patterns } = namedIds();
  const unused = [...english.keys()].filter((id) => !id.startsWith('-') && !literal.has(id) && !patterns.some((p) => p.test(id)));
  assert.deepEqual(unused, []);
});

test('a message a language lacks is English\'s; one English lacks is its id, never a blank', (t2) => {
  t2.after(() => { useSources(SOURCES); setLanguage(SOURCE); });
  useSources({ en: 'both = In both\nonly = Only in English\nwith = { $n } items', de: 'both = In beiden\nwith = { $n } Dinge\nbroken = { $n' });
  setLanguage('de');
  assert.equal(t('both'), 'In beiden');
  assert.equal(t('only'), 'Only in English');
  assert.equal(t('with', { n: 3 }), '3 Dinge');
  assert.equal(t('with', {}), '{$n} items', 'a missing argument is English\'s message with the gap named, not German with a gap');
  assert.equal(t('nowhere'), 'nowhere');
});

test('every message formats to non-blank text in every language', () => {
  for (const { code: language } of LANGUAGES) {
    setLanguage(language);
    for (const id of english.keys()) {
      if (id.startsWith('-')) continue;
      const text = t(id, new Proxy({}, { get: () => 2, has: () => true, ownKeys: () => [], getOwnPropertyDescriptor: () => undefined }));
      if (english.get(id)?.attributes.length && text === id) continue; // attributes only
      assert.notEqual(text.trim(), '', `${language}: ${id} is blank`);
    }
  }
  setLanguage(SOURCE);
});
