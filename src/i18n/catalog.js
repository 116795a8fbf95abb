// The message files, src/locales/<language>/<area>.ftl (Project Fluent syntax), as text by language.
// The page's build takes every file in (Vite's import.meta.glob, eager): the multi-file site, the single
// file and embed mode all carry every language, and switching language fetches nothing. Node (the unit
// tests, the tools) has no import.meta.glob: there the files are read from disk, in the same order.

/** @typedef {Record<string, string>} Files path → the file's text */

/**
 * Every file's text by language, in the order of their paths.
 * @param {Files} files path → text, a path ending in <language>/<area>.ftl
 * @returns {Record<string, string>} language → its files' text, joined
 */
export function byLanguage(files) {
  /** @type {Record<string, string[]>} */
  const texts = {};
  for (const path of Object.keys(files).sort()) {
    const match = /([^/]+)\/([^/]+)\.ftl$/.exec(path);
    if (!match) continue;
    (texts[match[1]] ??= []).push(files[path]);
  }
  return Object.fromEntries(Object.entries(texts).map(([language, parts]) => [language, parts.join('\n')]));
}

/** @returns {Promise<Files>} the files read from disk (node) */
async function readFromDisk() {
  const fs = await import(/* @vite-ignore */ ['node', 'fs'].join(':'));
  const url = new URL('../locales/', import.meta.url);
  /** @type {Files} */
  const files = {};
  for (const language of fs.readdirSync(url)) {
    for (const name of fs.readdirSync(new URL(`${language}/`, url))) {
      if (name.endsWith('.ftl')) files[`../locales/${language}/${name}`] = fs.readFileSync(new URL(`${language}/${name}`, url), 'utf8');
    }
  }
  return files;
}

/** language → the text of all its message files */
export const SOURCES = byLanguage(import.meta.env
  ? /** @type {Files} */ (import.meta.glob('../locales/*/*.ftl', { query: '?raw', import: 'default', eager: true }))
  : await readFromDisk());
