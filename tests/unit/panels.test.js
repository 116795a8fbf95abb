// The matrices panel's numbers in the reader's locale: the same rules (3 decimals, scientific notation
// for tiny and huge numbers, no −0) with the locale's decimal separator.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SOURCE, setLanguage } from '../../src/i18n/i18n.js';
import { formatNumber, listSeparator } from '../../src/ui/panels.js';

test('formatNumber: 3 decimals, or scientific notation, with a point in English', () => {
  assert.deepEqual([0.25, -1.5, -0, 1e-4, 123456, 0, Infinity].map(formatNumber), ['0.250', '-1.500', '0.000', '1.00e-4', '1.23e+5', '0.000', 'Infinity']);
  assert.equal(listSeparator(), ', ');
});

test('formatNumber gives a decimal comma in German and Spanish, and lists then part numbers with "; "', (t) => {
  t.after(() => setLanguage(SOURCE));
  for (const language of ['de', 'es']) {
    setLanguage(language);
    assert.deepEqual([0.25, -1.5, -0, 1e-4, 123456].map(formatNumber), ['0,250', '-1,500', '0,000', '1,00e-4', '1,23e+5'], language);
    assert.equal(listSeparator(), '; ', language);
  }
});
