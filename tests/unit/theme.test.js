// The theme's URL field and its order of precedence (src/ui/theme.js); the page's inline script in
// index.html follows the same order, which tests/browser/theme.test.js checks in the browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readThemeQuery, resolveTheme } from '../../src/ui/theme.js';

test('?theme=light and ?theme=dark name a theme; no ?theme says nothing', () => {
  assert.deepEqual(readThemeQuery('?theme=light', 'dark'), { theme: 'light', messages: [] });
  assert.deepEqual(readThemeQuery('?embed&theme=dark', 'light'), { theme: 'dark', messages: [] });
  assert.deepEqual(readThemeQuery('', 'dark'), { theme: null, messages: [] });
  assert.deepEqual(readThemeQuery('?present&size=256', 'light'), { theme: null, messages: [] });
});

test('any other ?theme is named in a message that says which theme shows instead', () => {
  for (const [value, text] of [['x', 'x'], ['Light', 'Light'], ['', ''], ['%3Cb%3E', '<b>'], ['a'.repeat(50), 'a'.repeat(20)]]) {
    assert.deepEqual(readThemeQuery(`?theme=${value}`, 'dark'),
      { theme: null, messages: [`URL: theme: "${text}" is not light or dark; showing the dark theme`] }, value);
  }
  assert.deepEqual(readThemeQuery('?theme', 'light').messages, ['URL: theme: "" is not light or dark; showing the light theme']);
});

test('the URL wins over the stored choice, which wins over the system; dark is the fallback', () => {
  assert.equal(resolveTheme({ query: 'dark', stored: 'light', systemLight: true }), 'dark');
  assert.equal(resolveTheme({ query: null, stored: 'light', systemLight: false }), 'light');
  assert.equal(resolveTheme({ query: null, stored: 'dark', systemLight: true }), 'dark');
  assert.equal(resolveTheme({ query: null, stored: null, systemLight: true }), 'light');
  assert.equal(resolveTheme({ query: null, stored: 'sepia', systemLight: false }), 'dark', 'a stored value that is not a theme is ignored');
});
