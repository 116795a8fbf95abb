// Wavefront OBJ text to a mesh: the door for a file a person opens, so everything in it is untrusted.
// Reads positions (v), normals (vn) and faces (f: triangles and polygons, fan-triangulated, with the
// v, v/vt, v//vn and v/vt/vn forms and negative, relative indices); ignores texture coordinates,
// groups, materials and the rest. Normals come from the file when every face corner names one, else
// they are computed (area-weighted vertex normals). The mesh is centred on its box and scaled so
// every vertex is within 1 of the origin. Problems are thrown as ObjError with a message for the page.
//
// Parsing goes line by line in chunks (ObjParser.feed), so the page can yield between them and draw.

import { t } from '../i18n/i18n.js';

/** The most triangles a file may have after triangulation (the GPU side copes; the inspector's grid is the limit). */
export const MAX_TRIANGLES = 500_000;
/** Coordinates beyond this are taken as a broken file: float32 keeps only ~7 digits, and scaling would flatten the rest. */
export const MAX_COORDINATE = 1e7;

export class ObjError extends Error {}

/**
 * The text of a file's bytes, or an ObjError for one that is not text (a NUL byte or invalid UTF-8).
 * @param {Uint8Array} bytes
 * @returns {string}
 */
export function decodeObjBytes(bytes) {
  if (bytes.length === 0) throw new ObjError(t('app-obj-empty'));
  if (bytes.includes(0)) throw new ObjError(t('app-obj-binary'));
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new ObjError(t('app-obj-not-utf8'));
  }
}

const KNOWN = new Set(['v', 'vn', 'vt', 'vp', 'f', 'l', 'p', 'o', 'g', 's', 'mtllib', 'usemtl', 'cstype', 'deg', 'curv', 'surf', 'parm', 'end']);

/** Reads OBJ lines, a chunk at a time; finish() makes the mesh. */
export class ObjParser {
  constructor() {
    /** @type {number[]} */ this.positions = [];
    /** @type {number[]} */ this.fileNormals = [];
    /** @type {number[]} position index per triangle corner */ this.corners = [];
    /** @type {number[]} normal index per triangle corner, -1 where the file gives none */ this.cornerNormals = [];
    this.line = 0;
    this.unknown = 0; // lines that are not OBJ statements
    this.known = 0;
    this.rest = ''; // a line cut at a chunk's end
  }

  /**
   * Reads a piece of the text (any cut: a line split between two pieces is joined).
   * @param {string} text
   */
  feed(text) {
    const lines = (this.rest + text).split('\n');
    this.rest = /** @type {string} */ (lines.pop()); // split() gives at least one piece
    for (const line of lines) this.readLine(line);
  }

  /** @param {string} raw one line, without its newline */
  readLine(raw) {
    this.line++;
    const line = raw.trim();
    if (line === '' || line[0] === '#') return;
    const parts = line.split(/\s+/);
    const keyword = parts[0];
    if (!KNOWN.has(keyword)) {
      if (++this.unknown > 10 && this.unknown > this.known) throw new ObjError(t('app-obj-not-obj-line', { line: String(this.line), keyword: keyword.slice(0, 20) }));
      return;
    }
    this.known++;
    if (keyword === 'v') this.readNumbers(parts, this.positions, 'v');
    else if (keyword === 'vn') this.readNumbers(parts, this.fileNormals, 'vn');
    else if (keyword === 'f') this.readFace(parts);
  }

  /**
   * @param {string[]} parts the line's words, the keyword first
   * @param {number[]} out where the three numbers go
   * @param {string} keyword for messages
   */
  readNumbers(parts, out, keyword) {
    if (parts.length < 4) throw new ObjError(t('app-obj-three-numbers', { line: String(this.line), keyword }));
    for (let i = 1; i <= 3; i++) {
      const value = Number(parts[i]);
      if (!Number.isFinite(value)) throw new ObjError(t('app-obj-not-number', { line: String(this.line), text: parts[i].slice(0, 20) }));
      if (Math.abs(value) > MAX_COORDINATE) throw new ObjError(t('app-obj-too-far', { line: String(this.line), text: parts[i].slice(0, 20), max: String(MAX_COORDINATE) }));
      out.push(value);
    }
  }

  /**
   * One face corner "v", "v/vt", "v//vn" or "v/vt/vn": 0-based indices, normal -1 if none.
   * @param {string} text
   * @returns {[number, number]}
   */
  corner(text) {
    const [v, , vn] = text.split('/');
    const position = this.index(v, this.positions.length / 3, 'vertex');
    const normal = vn === undefined || vn === '' ? -1 : this.index(vn, this.fileNormals.length / 3, 'normal');
    return [position, normal];
  }

  /**
   * An OBJ index (1-based, or negative counting back from the latest) as 0-based, checked against `count`.
   * @param {string} text
   * @param {number} count how many there are so far
   * @param {string} what 'vertex' or 'normal', for messages
   * @returns {number}
   */
  index(text, count, what) {
    const n = Number(text);
    if (!Number.isInteger(n) || n === 0) throw new ObjError(t('app-obj-not-index', { line: String(this.line), text: text.slice(0, 20), what }));
    const i = n > 0 ? n - 1 : count + n;
    if (i < 0 || i >= count) throw new ObjError(t('app-obj-index-range', { line: String(this.line), what, index: String(n), count: String(count) }));
    return i;
  }

  /** @param {string[]} parts the line's words, 'f' first */
  readFace(parts) {
    if (parts.length < 4) throw new ObjError(t('app-obj-face-corners', { line: String(this.line) }));
    const corners = parts.slice(1).map((c) => this.corner(c));
    // A fan from the first corner: right for convex polygons, which is what OBJ exporters write.
    for (let k = 1; k + 1 < corners.length; k++) {
      for (const [p, n] of [corners[0], corners[k], corners[k + 1]]) { this.corners.push(p); this.cornerNormals.push(n); }
    }
    if (this.corners.length / 3 > MAX_TRIANGLES) throw new ObjError(t('app-obj-too-many', { max: MAX_TRIANGLES }));
  }

  /**
   * The mesh: one vertex per distinct (position, normal) pair, centred and scaled to fit within 1.
   * @returns {{mesh: import('./meshes.js').Mesh, extent: [number, number, number], triangles: number, computedNormals: boolean}}
   */
  finish() {
    if (this.rest) { this.readLine(this.rest); this.rest = ''; }
    if (this.known === 0) throw new ObjError(t('app-obj-not-obj'));
    const triangles = this.corners.length / 3;
    if (triangles === 0) throw new ObjError(t('app-obj-no-faces'));
    const fromFile = this.cornerNormals.every((n) => n >= 0);
    const { positions, normals, indices } = fromFile ? this.withFileNormals() : this.withComputedNormals();
    const extent = fitToUnit(positions);
    return {
      mesh: { kind: 'file', segments: 0, positions, normals, indices: positions.length / 3 <= 65536 ? new Uint16Array(indices) : new Uint32Array(indices) },
      extent,
      triangles,
      computedNormals: !fromFile,
    };
  }

  withFileNormals() {
    const map = new Map();
    const positions = [], normals = [], indices = [];
    for (let c = 0; c < this.corners.length; c++) {
      const p = this.corners[c], n = this.cornerNormals[c];
      const key = p * 4294967296 + n;
      let i = map.get(key);
      if (i === undefined) {
        i = positions.length / 3;
        map.set(key, i);
        positions.push(this.positions[3 * p], this.positions[3 * p + 1], this.positions[3 * p + 2]);
        const [x, y, z] = [0, 1, 2].map((a) => this.fileNormals[3 * n + a]);
        const len = Math.hypot(x, y, z);
        // A zero normal in the file gets some unit vector: it must never become NaN in the shader.
        normals.push(...(len > 0 ? [x / len, y / len, z / len] : [0, 0, 1]));
      }
      indices.push(i);
    }
    return { positions: new Float32Array(positions), normals: new Float32Array(normals), indices };
  }

  /** Area-weighted vertex normals: each triangle adds its (b − a) × (c − a), twice its area along its normal. */
  withComputedNormals() {
    const count = this.positions.length / 3;
    const sum = new Float64Array(count * 3);
    const P = this.positions, C = this.corners;
    for (let t = 0; t < C.length; t += 3) {
      const a = 3 * C[t], b = 3 * C[t + 1], c = 3 * C[t + 2];
      const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
      const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      for (const k of [a, b, c]) { sum[k] += nx; sum[k + 1] += ny; sum[k + 2] += nz; }
    }
    const normals = new Float32Array(count * 3);
    for (let i = 0; i < count; i++) {
      const len = Math.hypot(sum[3 * i], sum[3 * i + 1], sum[3 * i + 2]);
      if (len > 0) for (let a = 0; a < 3; a++) normals[3 * i + a] = sum[3 * i + a] / len;
      else normals[3 * i + 2] = 1; // a vertex of no face, or of only degenerate ones
    }
    return { positions: new Float32Array(P), normals, indices: C.slice() };
  }
}

/**
 * Centres the positions on their box and scales them so the farthest is at distance 1; returns the box's half-size.
 * @param {Float32Array|number[]} positions xyz per vertex, changed in place
 * @returns {[number, number, number]}
 */
function fitToUnit(positions) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    const a = i % 3;
    lo[a] = Math.min(lo[a], positions[i]);
    hi[a] = Math.max(hi[a], positions[i]);
  }
  const centre = lo.map((l, a) => (l + hi[a]) / 2);
  let radius = 0;
  for (let i = 0; i < positions.length; i += 3) {
    radius = Math.max(radius, Math.hypot(positions[i] - centre[0], positions[i + 1] - centre[1], positions[i + 2] - centre[2]));
  }
  if (!(radius > 0)) throw new ObjError(t('app-obj-no-size'));
  // A hair under 1, so float32 rounding keeps every vertex within 1.
  const scale = (1 - 1e-6) / radius;
  for (let i = 0; i < positions.length; i++) positions[i] = (positions[i] - centre[i % 3]) * scale;
  return /** @type {[number, number, number]} */ (hi.map((h, a) => ((h - lo[a]) / 2) * scale));
}

/**
 * Parses a whole OBJ text at once (the tests; the page feeds chunks).
 * @param {string} text
 */
export function parseObj(text) {
  const parser = new ObjParser();
  parser.feed(text);
  return parser.finish();
}
