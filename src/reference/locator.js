// The pixel inspector's lookup: the fragment that renderReference keeps at one pixel, without running
// the pipeline over the whole scene for every pixel asked about.
//
// A PixelLocator keeps the scene's geometry: every vertex's clip and window position (the position
// half of the vertex shader, the viewport, the snapping) and, from the second lookup on, every triangle
// assembled as the pipeline assembles it (near clipping, culling by the object's front face) in a grid
// of square cells over the viewport that lists, for each cell, the triangles whose pixel box meets it.
// A lookup runs the fragment rules (set-up, fill rule, depth test) on the triangles of the pixel's cell
// only (the first lookup of a new geometry, before there is a grid, on every triangle whose box may hold
// the pixel), in draw order: object by object, triangle by triangle, the pieces of a clipped one in fan
// order, so depth ties resolve as in renderReference. Only then are the winner's three corners put
// through the varyings half of the vertex shader, interpolated and shaded, from the scene passed in.
// So a change of the lighting (material, lights, terms, specular model, output, shading) or of the
// normal-matrix mode keeps the geometry and its grid, and a change of a mesh, an MV, a front face, the
// projection, the viewport or the snapping makes a new one.
import {
  CORRECT_NORMAL, NORMAL, POSITION, VARYINGS,
  Triangle, clipNear, covers, depthAt, drawCalls, fragmentShader, frameOf, inFront, interpolate, lerp, nearer, setUp,
  to8bit, toWindow, vertexShader,
} from './pipeline.js';
import { meshKey } from '../scene/meshes.js';

/**
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('../scene/meshes.js').Mesh} Mesh
 * @typedef {import('./pipeline.js').Draw} Draw
 * @typedef {import('./pipeline.js').Frame} Frame
 *
 * Called for a triangle to test at the pixel: its draw's index, its three vertices (a cut corner's
 * number is past the mesh's vertices) and its global triangle id.
 * @typedef {(d: number, v0: number, v1: number, v2: number, id: number) => void} TriangleTest
 *
 * One draw of a Geometry: what transform() makes of it, with what matches() compares.
 * @typedef {{meshRef: Mesh|string, modelView: number[], firstTriangle: number} & ReturnType<typeof transform>} GeometryDraw
 */

/**
 * What the inspector shows about one pixel: the fragment that won the depth test there.
 * @typedef {object} PixelInspection
 * @property {number} object its index in scene.objects
 * @property {string} name that object's name
 * @property {number} triangle its global triangle id, as in ReferenceImage.triangle
 * @property {number[]} positionEye interpolated p_eye
 * @property {number[]} normalEye the interpolated normal the lighting uses (normalMatrix · n), not normalized
 * @property {number[]} correctNormalEye the interpolated correctNormalMatrix · n, not normalized
 * @property {number[]} normalObject the interpolated object-space normal n (the mesh's), not normalized
 * @property {number[]} color RGB in [0, 1]: what the reference computes there (the lighting, the
 *   interpolated Gouraud colour, or the normal-error colour)
 * @property {number[]} rgba8 [r, g, b, 255], the pixel as renderReference draws it
 */

/**
 * Options of a lookup, as renderReference's.
 * @typedef {object} LocateOptions
 * @property {number} [subpixelBits] snap window positions to 2^-bits of a pixel (gl.SUBPIXEL_BITS)
 * @property {Mesh} [mesh] replaces the mesh of scene.objects[0]; it is taken to be the same mesh as long
 *   as it is the same object (meshes are never modified)
 * @property {number[]} [sampleOffset] [dx, dy] moves the sample point off the pixel centre (window y up)
 */

/** Per assembled triangle, in draw order: its draw, its three vertices, its global id and its pixel box. */
const STRIDE = 9;
const DRAW = 0, CORNERS = 1, ID = 4, MIN_X = 5, MAX_X = 6, MIN_Y = 7, MAX_Y = 8;

/**
 * Cells are 2^shift pixels square: about the size of the mean triangle box (so that a box meets a few
 * cells and a cell a few boxes), from 4 to 64 pixels, and never more than MAX_CELLS of them.
 */
const MIN_SHIFT = 2, MAX_SHIFT = 6;
const MAX_CELLS = 1 << 16;
const IDENTITY3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

export class PixelLocator {
  constructor() {
    /**
     * builds: geometries made (the vertex positions of a new scene geometry); grids: geometries binned
     * into a grid; lookups: calls of locate(); visited: the triangles those lookups examined.
     */
    this.stats = { builds: 0, grids: 0, lookups: 0, visited: 0 };
    /** @type {Geometry|null} */
    this.geometry = null;
    this.pool = new Pool();
    this.tri = new Triangle();
    this.w = new Float64Array(3);
    // The lookup in progress: the sample, the nearest depth so far, and the winner's triangle and weights.
    this.px = 0; this.py = 0; this.cx = 0; this.cy = 0;
    this.nearest = 1;
    this.winner = { draw: -1, v0: 0, v1: 0, v2: 0, id: 0 };
    this.best = new Float64Array(3);
    this.corners = new Float64Array(3 * VARYINGS);
    this.ends = new Float64Array(2 * VARYINGS);
    this.objectCorners = new Float64Array(3 * VARYINGS);
  }

  /**
   * The fragment that renderReference(scene, options) keeps at one pixel: exactly its triangle, depth
   * test, varyings and colour.
   * @param {Scene} scene
   * @param {number} x column, from the left
   * @param {number} y row, from the top (as in a screenshot or a click on the canvas)
   * @param {LocateOptions} [options]
   * @returns {PixelInspection|null} null where the background shows
   */
  locate(scene, x, y, { subpixelBits, mesh, sampleOffset = [0, 0] } = {}) {
    const [width, height] = scene.viewport;
    if (!Number.isInteger(x) || !Number.isInteger(y) || x < 0 || y < 0 || x >= width || y >= height) {
      throw new RangeError(`inspectPixel(): (${x}, ${y}) is not a pixel of the ${width}×${height} canvas`);
    }
    this.stats.lookups++;
    this.px = x; this.py = height - 1 - y; // window rows go up
    this.cx = this.px + 0.5 + sampleOffset[0]; this.cy = this.py + 0.5 + sampleOffset[1];
    this.nearest = 1; // the cleared depth
    this.winner.draw = -1;
    let g = this.geometry;
    if (!g || !g.matches(scene, subpixelBits, mesh)) {
      this.geometry = null; // its arrays are about to be overwritten
      g = this.geometry = new Geometry(scene, subpixelBits, mesh, this.pool);
      this.stats.builds++;
      this.stats.visited += g.scan(this.px, this.py, (d, v0, v1, v2, id) => this.test(d, v0, v1, v2, id));
    } else {
      if (!g.grid) {
        g.bin(this.pool);
        this.stats.grids++;
      }
      this.stats.visited += g.cell(this.px, this.py, (d, v0, v1, v2, id) => this.test(d, v0, v1, v2, id));
    }
    return this.winner.draw < 0 ? null : this.shade(scene);
  }

  /**
   * The fragment rules for one triangle of draw d at the sample: it becomes the winner if it is not
   * culled, its pixel box holds the pixel, it covers the sample point and it is nearer than the winner.
   * @type {TriangleTest}
   */
  test(d, v0, v1, v2, id) {
    const { tri, w } = this;
    const g = /** @type {Geometry} */ (this.geometry);
    const draw = g.draws[d];
    if (!setUp(tri, draw.vertices, v0, v1, v2, draw.frontFace, g.frame)) return;
    if (this.px < tri.minX || this.px > tri.maxX || this.py < tri.minY || this.py > tri.maxY) return;
    if (!covers(tri, this.cx, this.cy, w)) return;
    const z = depthAt(tri, w);
    if (!nearer(z, this.nearest)) return;
    this.nearest = z;
    Object.assign(this.winner, { draw: d, v0, v1, v2, id });
    this.best.set(w);
  }

  /**
   * The winner's fragment: its corners' varyings from the scene (as the pipeline computes them, a cut
   * corner interpolated along its edge), interpolated at the sample, and the fragment shader.
   * @param {Scene} scene
   * @returns {PixelInspection}
   */
  shade(scene) {
    const g = /** @type {Geometry} */ (this.geometry);
    const { tri, corners, ends, winner } = this;
    const draw = g.draws[winner.draw];
    const object = scene.objects[winner.draw];
    setUp(tri, draw.vertices, winner.v0, winner.v1, winner.v2, draw.frontFace, g.frame);
    /**
     * The winner's three corners' varyings by `shader` into `out`.
     * @type {(shader: ReturnType<typeof vertexShader>, out: Float64Array) => void}
     */
    const cornersBy = (shader, out) => [winner.v0, winner.v1, winner.v2].forEach((v, c) => {
      if (v < draw.vertexCount) {
        shader.varyings(out, c * VARYINGS, v);
        return;
      }
      const cut = v - draw.vertexCount;
      ends.fill(0);
      shader.varyings(ends, 0, draw.cutFrom[cut]);
      shader.varyings(ends, VARYINGS, draw.cutTo[cut]);
      lerp(out, c * VARYINGS, ends, 0, VARYINGS, draw.cutAlong[cut], VARYINGS);
    });
    corners.fill(0); // the Gouraud slots stay 0 unless the output is per-vertex, as in the pipeline
    cornersBy(vertexShader(scene, object, draw.mesh), corners);
    tri.varyings = corners;
    tri.a0 = 0; tri.a1 = VARYINGS; tri.a2 = 2 * VARYINGS;
    const attr = new Float64Array(VARYINGS);
    interpolate(attr, tri, this.best);
    const color = fragmentShader(scene, attr)([0, 0, 0]);
    /** @type {(from: number, a?: Float64Array) => number[]} */
    const slot = (from, a = attr) => Array.from(a.subarray(from, from + 3));
    // The mesh's own normal at the sample (the vertex shader's input n, interpolated as the normals
    // are): the identity as the normal matrix, and no per-vertex lighting to compute.
    const objectCorners = this.objectCorners;
    objectCorners.fill(0);
    const passThrough = { modelView: object.modelView, normalMatrix: IDENTITY3, correctNormalMatrix: IDENTITY3 };
    cornersBy(vertexShader({ ...scene, shading: 'fragment' }, passThrough, draw.mesh), objectCorners);
    tri.varyings = objectCorners;
    const objectAttr = new Float64Array(VARYINGS);
    interpolate(objectAttr, tri, this.best);
    return {
      object: winner.draw,
      name: object.name,
      triangle: winner.id,
      positionEye: slot(POSITION),
      normalEye: slot(NORMAL),
      correctNormalEye: slot(CORRECT_NORMAL),
      normalObject: slot(NORMAL, objectAttr),
      color,
      rgba8: [to8bit(color[0]), to8bit(color[1]), to8bit(color[2]), 255],
    };
  }
}

/**
 * Typed arrays kept from one build to the next, by name: a 256-segment sphere needs a few MB, and
 * allocating them anew for every geometry costs more than the work that fills them.
 */
class Pool {
  constructor() {
    /** @type {Map<string, Float64Array|Int32Array|Uint32Array>} */
    this.arrays = new Map();
  }

  /**
   * `length` elements of a Type array, left as the last build wrote them: a view of the buffer last
   * taken under this name when it is long enough (and not more than 4 times too long), else a new one.
   * @template {Float64ArrayConstructor|Int32ArrayConstructor|Uint32ArrayConstructor} C
   * @param {string} name always taken with the same Type
   * @param {C} Type
   * @param {number} length
   * @returns {InstanceType<C>}
   */
  take(name, Type, length) {
    let array = this.arrays.get(name);
    if (!array || array.length < length || array.length > 4 * length + 4096) {
      array = new Type(Math.ceil(1.25 * length));
      this.arrays.set(name, array);
    }
    // A name's array is of the Type it is taken with, so its view is too.
    return /** @type {InstanceType<C>} */ (array.subarray(0, length));
  }
}

/**
 * The geometry of a scene at one viewport and snapping: its vertices in window space, and once bin()
 * has run its assembled triangles in a grid.
 */
class Geometry {
  /**
   * @param {Scene} scene
   * @param {number|undefined} subpixelBits
   * @param {Mesh|undefined} meshOverride
   * @param {Pool} pool where its arrays live; the previous geometry made there is overwritten
   */
  constructor(scene, subpixelBits, meshOverride, pool) {
    this.subpixelBits = subpixelBits;
    this.frame = frameOf(scene, subpixelBits, [0, 0]);
    this.projection = Array.from(scene.projection);
    /** @type {GeometryDraw[]} */
    this.draws = drawCalls(scene, meshOverride).map((draw, d) => ({
      meshRef: d === 0 && meshOverride ? meshOverride : meshKey(draw.mesh),
      modelView: Array.from(draw.modelView),
      firstTriangle: draw.firstTriangle,
      ...transform(scene, draw, d, this.frame, pool),
    }));
    /** @type {{entries: Int32Array, shift: number, columns: number, start: Uint32Array, items: Uint32Array}|null} */
    this.grid = null;
  }

  /**
   * Whether this geometry is the scene's: the same viewport, snapping, projection, and for every object
   * the same mesh, MV and front face (numbers compared exactly: -0 is not 0, NaN is NaN).
   * @param {Scene} scene
   * @param {number|undefined} subpixelBits
   * @param {Mesh|undefined} meshOverride
   */
  matches(scene, subpixelBits, meshOverride) {
    const { objects, viewport } = scene;
    if (subpixelBits !== this.subpixelBits || viewport[0] !== this.frame.width || viewport[1] !== this.frame.height) return false;
    if (!sameNumbers(scene.projection, this.projection) || objects.length !== this.draws.length) return false;
    return objects.every((object, d) => {
      const draw = this.draws[d];
      const meshRef = d === 0 && meshOverride ? meshOverride : meshKey(object.mesh);
      return meshRef === draw.meshRef && object.frontFace === draw.frontFace && sameNumbers(object.modelView, draw.modelView);
    });
  }

  /**
   * Without a grid: calls test(d, v0, v1, v2, id) in draw order for every assembled triangle whose
   * pixel box may hold pixel (px, py) (window y up). Returns how many triangles it looked at.
   * @param {number} px
   * @param {number} py
   * @param {TriangleTest} test
   * @returns {number}
   */
  scan(px, py, test) {
    let looked = 0;
    this.draws.forEach((draw, d) => {
      looked += draw.mesh.indices.length / 3;
      assemble(draw, this.frame, (v0, v1, v2, id) => test(d, v0, v1, v2, id), px, py);
    });
    return looked;
  }

  /**
   * With the grid: calls test(d, v0, v1, v2, id) in draw order for the triangles of the cell of pixel
   * (px, py) whose box holds it. Returns how many triangles the cell lists.
   * @param {number} px
   * @param {number} py
   * @param {TriangleTest} test
   * @returns {number}
   */
  cell(px, py, test) {
    const { entries, shift, columns, start, items } = /** @type {NonNullable<Geometry['grid']>} */ (this.grid);
    const cell = (py >> shift) * columns + (px >> shift);
    for (let k = start[cell]; k < start[cell + 1]; k++) {
      const at = STRIDE * items[k];
      if (px < entries[at + MIN_X] || px > entries[at + MAX_X] || py < entries[at + MIN_Y] || py > entries[at + MAX_Y]) continue;
      test(entries[at + DRAW], entries[at + CORNERS], entries[at + CORNERS + 1], entries[at + CORNERS + 2], entries[at + ID]);
    }
    return start[cell + 1] - start[cell];
  }

  /**
   * Assembles every triangle, keeps those that are not culled and whose pixel box is not empty, and bins
   * them: grid.items[grid.start[c] … grid.start[c + 1] − 1] are the ones whose box meets cell c, in draw
   * order (a counting sort by cell keeps the order).
   * @param {Pool} pool
   */
  bin(pool) {
    const { width, height } = this.frame;
    // A triangle gives one piece, or two if the near plane cuts off one corner.
    const room = this.draws.reduce((n, { mesh, cuts }) => n + mesh.indices.length / 3 + cuts, 0);
    const entries = pool.take('entries', Int32Array, STRIDE * room);
    const tri = new Triangle();
    let count = 0;
    this.draws.forEach((draw, d) => assemble(draw, this.frame, (v0, v1, v2, id) => {
      if (!setUp(tri, draw.vertices, v0, v1, v2, draw.frontFace, this.frame)) return;
      if (tri.minX > tri.maxX || tri.minY > tri.maxY) return; // off the viewport: no pixel to cover
      const at = STRIDE * count++;
      entries[at + DRAW] = d;
      entries[at + CORNERS] = v0; entries[at + CORNERS + 1] = v1; entries[at + CORNERS + 2] = v2;
      entries[at + ID] = id;
      entries[at + MIN_X] = tri.minX; entries[at + MAX_X] = tri.maxX;
      entries[at + MIN_Y] = tri.minY; entries[at + MAX_Y] = tri.maxY;
    }));

    const end = STRIDE * count;
    let sides = 0;
    for (let at = 0; at < end; at += STRIDE) {
      sides += entries[at + MAX_X] - entries[at + MIN_X] + entries[at + MAX_Y] - entries[at + MIN_Y] + 2;
    }
    const mean = count > 0 ? sides / (2 * count) : 1;
    let shift = MIN_SHIFT;
    while (shift < MAX_SHIFT && (1 << shift) < mean) shift++;
    while ((((width - 1) >> shift) + 1) * (((height - 1) >> shift) + 1) > MAX_CELLS) shift++;
    const columns = ((width - 1) >> shift) + 1;
    const cells = columns * (((height - 1) >> shift) + 1);
    const start = pool.take('cell start', Uint32Array, cells + 1).fill(0);
    const items = pool.take('cell items', Uint32Array, countCells(entries, count, shift, columns, start));
    const next = pool.take('cell next', Uint32Array, cells);
    next.set(start.subarray(0, cells));
    for (let e = 0; e < count; e++) {
      const at = STRIDE * e;
      const left = entries[at + MIN_X] >> shift, right = entries[at + MAX_X] >> shift;
      for (let row = entries[at + MIN_Y] >> shift, last = entries[at + MAX_Y] >> shift; row <= last; row++) {
        for (let c = row * columns + left; c <= row * columns + right; c++) items[next[c]++] = e;
      }
    }
    this.grid = { entries, shift, columns, start, items };
  }
}

/**
 * The first half of a counting sort of the entries by cell: start[c + 1] becomes how many entries' boxes
 * meet cell c, then the running sum, so that start[c] is where cell c's list begins. Returns the total.
 * @param {Int32Array} entries
 * @param {number} count
 * @param {number} shift
 * @param {number} columns
 * @param {Uint32Array} start cells + 1 zeros
 */
function countCells(entries, count, shift, columns, start) {
  for (let at = 0; at < STRIDE * count; at += STRIDE) {
    const left = entries[at + MIN_X] >> shift, right = entries[at + MAX_X] >> shift;
    for (let row = entries[at + MIN_Y] >> shift, last = entries[at + MAX_Y] >> shift; row <= last; row++) {
      for (let c = row * columns + left; c <= row * columns + right; c++) start[c + 1]++;
    }
  }
  for (let c = 1; c < start.length; c++) start[c] += start[c - 1];
  return start[start.length - 1];
}

/**
 * The position half of the vertex stage and the viewport transform for every vertex of one draw, with
 * room after them for the corners that the near plane cuts (two per cut triangle).
 * @param {Scene} scene
 * @param {Draw} draw
 * @param {number} d the draw's index
 * @param {Frame} frame
 * @param {Pool} pool
 */
function transform(scene, draw, d, frame, pool) {
  const { mesh, frontFace } = draw;
  const { indices } = mesh;
  const vertexCount = mesh.positions.length / 3;
  const shader = vertexShader(scene, draw, mesh);
  // window is filled below, once clip has room for the cut corners; no varyings are kept here, since
  // a lookup computes only the winner's (shade()).
  /** @type {import('./pipeline.js').Vertices} */
  const vertices = { clip: pool.take(`clip ${d}`, Float64Array, 4 * vertexCount), window: new Float64Array(0), varyings: new Float64Array(0) };
  let behind = 0;
  for (let i = 0; i < vertexCount; i++) {
    shader.position(vertices.clip, 4 * i, i);
    if (!inFront(vertices, i)) behind++;
  }
  let cuts = 0;
  if (behind > 0) {
    for (let t = 0; t < indices.length; t += 3) {
      const kept = [indices[t], indices[t + 1], indices[t + 2]].filter((i) => inFront(vertices, i)).length;
      if (kept === 1 || kept === 2) cuts++;
    }
    const room = pool.take(`clip ${d}`, Float64Array, 4 * (vertexCount + 2 * cuts));
    if (room.buffer !== vertices.clip.buffer) room.set(vertices.clip);
    vertices.clip = room;
  }
  vertices.window = pool.take(`window ${d}`, Float64Array, vertices.clip.length);
  for (let i = 0; i < vertexCount; i++) toWindow(vertices, i, frame);
  return {
    mesh, frontFace, vertexCount, vertices, cuts,
    cutFrom: new Uint32Array(2 * cuts), cutTo: new Uint32Array(2 * cuts), cutAlong: new Float64Array(2 * cuts),
  };
}

/**
 * Primitive assembly for one draw, as forEachTriangle does it: calls piece(v0, v1, v2, id) for each
 * triangle in front of the near plane and for each piece of a cut one, in order. A cut triangle's new
 * corners are written after the mesh's vertices (the same numbers every time), with where each lies on
 * its edge (cutFrom, cutTo, cutAlong). Given a pixel (px, py), the uncut triangles whose pixel box
 * cannot hold it are skipped before their set-up: floor(min x) <= px <= ceil(max x) is min x < px + 1
 * and max x > px − 1 (a NaN corner fails, as its set-up would cull it), and the same for y.
 * @param {GeometryDraw} draw
 * @param {Frame} frame
 * @param {(v0: number, v1: number, v2: number, id: number) => void} piece
 * @param {number} [px] NaN or omitted: every triangle
 * @param {number} [py]
 */
function assemble(draw, frame, piece, px = NaN, py = NaN) {
  const { mesh: { indices }, vertexCount, vertices, cutFrom, cutTo, cutAlong } = draw;
  const { clip, window: win } = vertices;
  const everywhere = Number.isNaN(px);
  const polygon = [0, 0, 0, 0];
  let next = vertexCount;
  for (let t = 0; t < indices.length; t += 3) {
    const id = draw.firstTriangle + t / 3;
    const i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    if (inFront(vertices, i0) && inFront(vertices, i1) && inFront(vertices, i2)) {
      if (everywhere) {
        piece(i0, i1, i2, id);
        continue;
      }
      const x0 = win[4 * i0], x1 = win[4 * i1], x2 = win[4 * i2];
      const y0 = win[4 * i0 + 1], y1 = win[4 * i1 + 1], y2 = win[4 * i2 + 1];
      const holds = Math.min(x0, x1, x2) < px + 1 && Math.max(x0, x1, x2) > px - 1;
      if (holds && Math.min(y0, y1, y2) < py + 1 && Math.max(y0, y1, y2) > py - 1) piece(i0, i1, i2, id);
      continue;
    }
    const n = clipNear(clip, i0, i1, i2, (k, a, b, s) => {
      if (b < 0) { polygon[k] = a; return; } // a vertex kept: its window position is the vertex's
      lerp(clip, 4 * next, clip, 4 * a, 4 * b, s, 4);
      toWindow(vertices, next, frame);
      cutFrom[next - vertexCount] = a; cutTo[next - vertexCount] = b; cutAlong[next - vertexCount] = s;
      polygon[k] = next++;
    });
    for (let k = 1; k + 1 < n; k++) piece(polygon[0], polygon[k], polygon[k + 1], id);
  }
}

/**
 * Whether two arrays hold the same numbers, compared with Object.is.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {boolean}
 */
function sameNumbers(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}
