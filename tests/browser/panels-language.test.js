// The panels in German (?lang=de): the matrices panel and the pixel inspector print decimal commas and
// German words, and the inspector's one-sentence summary for screen readers follows the inspected pixel.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';

const SIZE = 256;
let session;
let page;
before(async () => {
  session = await startSession();
  ({ page } = await openPage(session.browser, `${session.url}?size=${SIZE}&lang=de`));
});
after(async () => { await session?.close(); });

async function clickPixel([x, y]) {
  const box = await (await page.$('#view')).boundingBox();
  await page.mouse.click(box.x + ((x + 0.5) / SIZE) * box.width, box.y + ((y + 0.5) / SIZE) * box.height);
  await page.evaluate(() => window.demo.settled());
}
/** A cell of 3 decimals with a comma, or scientific notation with one. */
const COMMA_CELL = /^-?\d+,\d{3}$|^-?\d,\d\de[-+]\d+$/;

test('?lang=de: the matrices panel shows decimal commas and German words', async () => {
  await page.evaluate(() => { document.getElementById('matrices-panel').open = true; return window.demo.settled(); });
  const panel = await page.$eval('#matrices', (root) => ({
    cells: Array.from(root.querySelectorAll('table.matrix tbody td'), (td) => td.textContent),
    labels: Array.from(root.querySelectorAll('table.matrix'), (table) => table.getAttribute('aria-label')),
    headers: Array.from(root.querySelectorAll('table.matrix .sr-only'), (el) => el.textContent).slice(0, 4),
    det: root.querySelector('#det-m').textContent,
    text: root.textContent,
  }));
  assert.ok(panel.cells.length >= 16 + 9, `${panel.cells.length} cells`);
  for (const cell of panel.cells) assert.match(cell, COMMA_CELL);
  assert.match(panel.det, COMMA_CELL);
  assert.ok(panel.labels.includes('Modelview-Matrix') && panel.labels.includes('Normalenmatrix'), panel.labels.join(' | '));
  assert.deepEqual(panel.headers, ['Spalte 1', 'Spalte 2', 'Spalte 3', 'Spalte 4']);
  assert.match(panel.text, /Konditionszahl κ/);
  assert.match(panel.text, /S = diag\(-?\d+,\d{3}; -?\d+,\d{3}; -?\d+,\d{3}\)/, 'the numbers of a list parted by "; "');
  assert.doesNotMatch(panel.text, /condition number|from the sliders/);
});

test('?lang=de: the inspector shows decimal commas and German words, and its summary follows the pixel', async () => {
  const read = () => page.$eval('#inspector', (root) => ({
    summary: root.querySelector('.inspector-summary').textContent,
    role: root.querySelector('.inspector-summary').getAttribute('role'),
    colour: root.querySelector('.inspector-colour')?.textContent ?? null,
    values: Array.from(root.querySelectorAll('.inspector-result td'), (td) => td.textContent),
    text: root.textContent,
  }));
  await clickPixel([150, 110]);
  const first = await read();
  assert.equal(first.role, 'status');
  assert.match(first.summary, /^Pixel \(150, 110\), .+: I = \d,\d\d · \d,\d\d · \d,\d\d; ambient .+, diffus .+, spekular .+; l̂·n̂ = −?\d,\d\d\.$/, first.summary);
  assert.match(first.colour, /^Pixel \(150, 110\), .+: Die GPU hat \(\d+, \d+, \d+\) geschrieben; die float64-Referenz ergibt \(\d+, \d+, \d+\) \(höchstens 1 Stufe Abweichung\)\.$/, first.colour);
  for (const value of first.values) assert.match(value, /^\(-?\d,\d{4}; -?\d,\d{4}; -?\d,\d{4}\)/, value);
  assert.match(first.text, /Pfeile im Bild/);
  assert.doesNotMatch(first.text, /the GPU wrote|Arrows on the picture|normals by/);

  await clickPixel([100, 150]);
  const second = await read();
  assert.match(second.summary, /^Pixel \(100, 150\), .+: I = /, second.summary);
  assert.notEqual(second.summary, first.summary);
  // The same pixel's numbers, changed: its summary follows once they settle.
  await page.evaluate(() => window.demo.set({ material: { shininess: 4 } }));
  await page.evaluate(() => window.demo.settled());
  await page.waitForFunction((was) => document.querySelector('.inspector-summary').textContent !== was, { timeout: 5000 }, second.summary);
  assert.match((await read()).summary, /^Pixel \(100, 150\), .+: I = /);
  await clickPixel([2, 2]);
  assert.match((await read()).summary, /^Pixel \(2, 2\): der Hintergrund\. Die GPU hat \(\d+, \d+, \d+\) geschrieben\.$/);
});

test('?lang=de: the equation\'s prose is German, its formulas typeset where the sentence puts them', async () => {
  const { text, upperLeft } = await page.$eval('#equation', (root) => ({
    text: Array.from(root.querySelectorAll('.eq-words'), (el) => el.textContent).join(' | '),
    // The message "{ $M } obere linke { $size }-Teilmatrix von { $MV }": formulas (F) where German puts them.
    upperLeft: Array.from([...root.querySelectorAll('.eq-prose')].find((el) => el.textContent.includes('obere linke'))?.children ?? [],
      (el) => (el.classList.contains('eq-math') ? `F:${el.querySelector('annotation')?.textContent}` : el.textContent.trim())),
  }));
  assert.match(text, /Pro Fragment ausgewertet \(Phong-Shading\)/);
  assert.deepEqual(upperLeft, ['F:M =', 'obere linke', 'F:3 \\times 3', '-Teilmatrix von', 'F:MV']);
  assert.doesNotMatch(text, /Evaluated per|upper-left/);
});
