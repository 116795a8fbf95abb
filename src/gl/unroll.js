// Loops expanded in the source before it is compiled (as three.js' unrollLoops does), so a shader can
// say "once per light" with a loop while every copy of the body indexes with a compile-time constant.
// The bound is usually a macro the renderer prepends (NUM_LIGHTS), so the count lives only in JS.
//
//   #pragma unroll_loop_start
//   for (int i = 0; i < NUM_LIGHTS; i++) {
//     addLight(i, positionEye, n, v, t);
//   }
//   #pragma unroll_loop_end
//
// becomes the body once for each i = 0, 1, …, NUM_LIGHTS − 1, with i replaced by the number.

const PRAGMA = /^[ \t]*#[ \t]*pragma[ \t]+(unroll\w*)[ \t]*$/;
const LOOP = /^([ \t]*)for[ \t]*\([ \t]*int[ \t]+([A-Za-z_]\w*)[ \t]*=[ \t]*0[ \t]*;[ \t]*\2[ \t]*<[ \t]*(\w+)[ \t]*;[ \t]*(?:\2[ \t]*\+\+|\+\+[ \t]*\2)[ \t]*\)[ \t]*\{[ \t]*$/;
const CLOSE = /^[ \t]*\}[ \t]*$/;
const DEFINE = /^[ \t]*#[ \t]*define[ \t]+([A-Za-z_]\w*)(?:[ \t]+(.*?))?[ \t]*$/;
const INTEGER = /^\d+$/;

/**
 * Expands every `#pragma unroll_loop_start` … `#pragma unroll_loop_end` block: the loop
 * `for (int i = 0; i < BOUND; i++) { … }` between them becomes its body once for each
 * i = 0 … BOUND − 1, with the loop variable (as a whole word, not after a `.`) replaced by the
 * number. BOUND is an integer literal or a macro: its value from `defines`, else from a
 * `#define NAME value` line in the source. Anything it cannot read throws an Error naming the line.
 *
 * @param {string} source GLSL
 * @param {string[]} defines macros as buildSource takes them: `'NAME'` or `'NAME value'`
 * @returns {string} the source with every such block expanded
 */
export function unrollLoops(source, defines = []) {
  const lines = source.split('\n');
  const out = [];
  for (let i = 0; i < lines.length; i++) {
    const pragma = lines[i].match(PRAGMA);
    if (!pragma) {
      out.push(lines[i]);
      continue;
    }
    const where = `line ${i + 1}`;
    if (pragma[1] === 'unroll_loop_end') throw new Error(`${where}: #pragma unroll_loop_end without a #pragma unroll_loop_start`);
    if (pragma[1] !== 'unroll_loop_start') throw new Error(`${where}: unknown #pragma ${pragma[1]}`);
    const end = lines.findIndex((line, k) => k > i && PRAGMA.test(line));
    if (end < 0) throw new Error(`${where}: #pragma unroll_loop_start without a #pragma unroll_loop_end`);
    const endPragma = /** @type {RegExpMatchArray} */ (lines[end].match(PRAGMA)); // findIndex tested it
    if (endPragma[1] !== 'unroll_loop_end') {
      throw new Error(`line ${end + 1}: #pragma ${endPragma[1]} inside the loop started at ${where}`);
    }
    out.push(...expand(lines, i, end, source, defines));
    i = end;
  }
  return out.join('\n');
}

/**
 * The length of a line's leading spaces and tabs.
 * @param {string} line
 * @returns {number}
 */
const indentOf = (line) => /** @type {RegExpMatchArray} */ (line.match(/^[ \t]*/))[0].length; // matches every string

/**
 * The lines of the block from the start pragma at `start` to the end pragma at `end`, expanded.
 * @param {string[]} lines the whole source's
 * @param {number} start
 * @param {number} end
 * @param {string} source
 * @param {string[]} defines
 * @returns {string[]}
 */
function expand(lines, start, end, source, defines) {
  /** @param {number} k */
  const notBlank = (k) => lines[k].trim() !== '';
  let open = start + 1;
  while (open < end && !notBlank(open)) open++;
  let close = end - 1;
  while (close > open && !notBlank(close)) close--;
  const loop = open < end ? lines[open].match(LOOP) : null;
  if (!loop) {
    throw new Error(`line ${open + 1}: #pragma unroll_loop_start must be followed by a loop "for (int i = 0; i < N; i++) {", not ${JSON.stringify(lines[open]?.trim() ?? '')}`);
  }
  if (close === open || !CLOSE.test(lines[close])) {
    throw new Error(`line ${end + 1}: #pragma unroll_loop_end must follow a line holding only the loop's closing "}"`);
  }
  const body = lines.slice(open + 1, close);
  const depth = body.reduce((d, line) => {
    const code = line.replace(/\/\/.*/, '');
    return d + (code.match(/\{/g) ?? []).length - (code.match(/\}/g) ?? []).length;
  }, 0);
  if (depth !== 0) throw new Error(`lines ${open + 2}-${close}: the loop's body has unbalanced braces`);
  const [, indent, variable, bound] = loop;
  const count = boundValue(bound, source, defines, open + 1);
  // One indentation level less: the body stands where the loop stood (preprocessor lines stay put).
  const indented = body.filter((line) => line.trim() !== '' && !line.trim().startsWith('#'));
  const strip = Math.max(0, Math.min(...indented.map(indentOf)) - indent.length);
  const dedented = body.map((line) => line.slice(Math.min(strip, indentOf(line))));
  const word = new RegExp(`(?<![\\w.])${variable}(?!\\w)`, 'g');
  return Array.from({ length: count }, (_, k) => dedented.map((line) => line.replace(word, String(k)))).flat();
}

/**
 * The loop bound as a number: an integer literal, or a macro from `defines` or a `#define` in the source.
 * @param {string} bound the loop's bound as written
 * @param {string} source
 * @param {string[]} defines
 * @param {number} lineNumber the loop's line, for messages
 * @returns {number}
 */
function boundValue(bound, source, defines, lineNumber) {
  /** @type {(m: RegExpMatchArray|null) => m is RegExpMatchArray} */
  const namesBound = (m) => m !== null && m[1] === bound;
  let value = bound;
  if (!INTEGER.test(bound)) {
    const fromDefines = defines.map((d) => d.trim().match(/^(\w+)(?:\s+(.*))?$/)).filter(namesBound);
    if (fromDefines.length > 0) {
      value = (fromDefines[fromDefines.length - 1][2] ?? '').trim();
    } else {
      const fromSource = [...new Set(source.split('\n').map((line) => line.match(DEFINE))
        .filter(namesBound).map((m) => m[2] ?? ''))];
      if (fromSource.length === 0) throw new Error(`line ${lineNumber}: the loop bound ${bound} is not defined`);
      if (fromSource.length > 1) {
        throw new Error(`line ${lineNumber}: the loop bound ${bound} is #defined with several values (${fromSource.join(', ')}); pass it in the defines`);
      }
      value = fromSource[0];
    }
  }
  if (!INTEGER.test(value)) throw new Error(`line ${lineNumber}: the loop bound ${bound} is ${JSON.stringify(value)}, not a non-negative integer`);
  return Number(value);
}
