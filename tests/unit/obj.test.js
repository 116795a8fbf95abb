import { test } from 'node:test';
import assert from 'node:assert/strict';
import { decodeObjBytes, MAX_TRIANGLES, ObjError, ObjParser, parseObj } from '../../src/scene/obj.js';
import { createMesh, FILE_KIND, meshExtent, meshKey, openFileMesh } from '../../src/scene/meshes.js';
import { validate } from '../../src/scene/state.js';
import { decodeHash, encodeHash } from '../../src/scene/url.js';
import { CUBE_OBJ, CUBE_OBJ_WITH_NORMALS } from '../support/obj-files.js';

const vertex = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];

test('a cube of quads is fan-triangulated, centred, scaled within 1, with area-weighted normals', () => {
  const { mesh, extent, triangles, computedNormals } = parseObj(CUBE_OBJ);
  assert.equal(triangles, 12);
  assert.equal(computedNormals, true);
  assert.equal(mesh.positions.length / 3, 8, 'one vertex per position');
  // The cube 0..2 becomes ±1/√3 about the origin.
  const h = 1 / Math.sqrt(3);
  for (let i = 0; i < 8; i++) assert.ok(vertex(mesh.positions, i).every((v) => Math.abs(Math.abs(v) - h) < 1e-6));
  assert.ok(extent.every((e) => Math.abs(e - h) < 1e-6));
  for (let i = 0; i < 8; i++) {
    const p = vertex(mesh.positions, i);
    const n = vertex(mesh.normals, i);
    assert.ok(Math.abs(Math.hypot(...n) - 1) < 1e-6 && n[0] * p[0] + n[1] * p[1] + n[2] * p[2] > 0, `corner ${p}: normal ${n}`);
  }
});

test('a computed normal weights each triangle by its area', () => {
  // Vertex 1 is shared by a triangle of area 2 facing +z and one of area 1/2 facing +x.
  const { mesh } = parseObj('v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 -1\nv 0 1 0\nf 1 2 3\nf 1 4 5\n');
  const n = vertex(mesh.normals, 0);
  const expected = [0.5, 0, 2].map((v) => v / Math.hypot(0.5, 2));
  assert.ok(n.every((v, i) => Math.abs(v - expected[i]) < 1e-6), `normal ${n}`);
});

test('normals from the file, with v//vn corners and negative (relative) indices', () => {
  const { mesh, triangles, computedNormals } = parseObj(CUBE_OBJ_WITH_NORMALS);
  assert.equal(triangles, 12);
  assert.equal(computedNormals, false);
  assert.equal(mesh.positions.length / 3, 24, 'a vertex per (position, normal) pair: 4 per face');
  // Each triangle winds counter-clockwise seen along its corners' file normal.
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => vertex(mesh.positions, mesh.indices[t + k]));
    const u = b.map((v, i) => v - a[i]), w = c.map((v, i) => v - a[i]);
    const f = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const n = vertex(mesh.normals, mesh.indices[t]);
    assert.ok(f[0] * n[0] + f[1] * n[1] + f[2] * n[2] > 0);
  }
});

test('v/vt/vn corners, a pentagon, comments, groups and a last line without a newline', () => {
  const text = '# a pentagon\no thing\nv 0 0 0\nv 1 0 0\nv 1.3 1 0\nv 0.5 1.6 0\nv -0.3 1 0\nvt 0 0\nvn 0 0 1\ng one\nusemtl x\ns off\nf 1/1/1 2/1/1 3/1/1 4/1/1 5/1/1';
  const { mesh, triangles } = parseObj(text);
  assert.equal(triangles, 3);
  assert.deepEqual(Array.from(mesh.indices), [0, 1, 2, 0, 2, 3, 0, 3, 4]);
  assert.ok(Array.from(mesh.normals).every((v, i) => v === (i % 3 === 2 ? 1 : 0)));
  // A chunked read cut anywhere gives the same mesh.
  const parser = new ObjParser();
  for (let at = 0; at < text.length; at += 7) parser.feed(text.slice(at, at + 7));
  assert.deepEqual(parser.finish().mesh, mesh);
});

const BAD = {
  'an empty file': [new Uint8Array(0), /the file is empty/],
  'a binary file (a NUL byte)': [Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0, 0, 0, 13), /binary/],
  'invalid UTF-8': [Uint8Array.of(0x76, 0x20, 0xff, 0xfe, 0x0a), /binary/],
};
for (const [name, [bytes, message]] of Object.entries(BAD)) {
  test(`decodeObjBytes refuses ${name}`, () => {
    assert.throws(() => decodeObjBytes(bytes), (e) => e instanceof ObjError && message.test(e.message));
  });
}

const BAD_TEXT = {
  'prose, not OBJ': ['Dear students,\nthe exam is on Monday.\nBring a pencil.\n'.repeat(5), /not OBJ text/],
  'vertices but no faces': ['v 0 0 0\nv 1 0 0\nv 0 1 0\n', /no faces/],
  'an index out of range': ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n', /line 4: vertex index 4 is out of range/],
  'a negative index out of range': ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n', /vertex index -4 is out of range/],
  'a normal index out of range': ['v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n', /normal index 2 is out of range/],
  'NaN': ['v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n', /line 2: "nan" is not a number/],
  'a huge coordinate': ['v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n', /beyond ±10000000/],
  'a face of two corners': ['v 0 0 0\nv 1 0 0\nf 1 2\n', /at least three corners/],
  'all vertices at one point': ['v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n', /no size/],
};
for (const [name, [text, message]] of Object.entries(BAD_TEXT)) {
  test(`parseObj refuses ${name} with a message`, () => {
    assert.throws(() => parseObj(text), (e) => e instanceof ObjError && message.test(e.message), name);
  });
}

test(`more than ${MAX_TRIANGLES} triangles are refused`, () => {
  const parser = new ObjParser();
  parser.feed('v 0 0 0\nv 1 0 0\nv 0 1 0\n');
  const faces = 'f 1 2 3\n'.repeat(10000);
  assert.throws(() => { for (let i = 0; i <= MAX_TRIANGLES / 10000; i++) parser.feed(faces); },
    (e) => e instanceof ObjError && /more than 500,000 triangles/.test(e.message));
});

test('the opened file is the mesh kind \'file\': valid while open, never in a link', () => {
  assert.deepEqual(validate({ mesh: { kind: FILE_KIND } }).messages.length, 1, 'no file is open yet');
  assert.equal(validate({ mesh: { kind: FILE_KIND } }).state.mesh.kind, 'sphere');
  const { mesh, extent } = parseObj(CUBE_OBJ);
  openFileMesh(mesh, extent);
  const key = meshKey({ kind: FILE_KIND, segments: 64 });
  assert.equal(createMesh(FILE_KIND, 64), mesh);
  assert.deepEqual(meshExtent(FILE_KIND), extent);
  const { state, messages } = validate({ mesh: { kind: FILE_KIND }, material: { shininess: 10 } });
  assert.deepEqual(messages, []);
  // The link holds the rest of the scene and the preset's own mesh.
  const hash = encodeHash(state, 'lecture');
  assert.equal(decodeURIComponent(hash), 'v=3&preset=lecture&state={"material":{"shininess":10}}');
  const typed = decodeHash('#preset=mirrored&state={"mesh":{"kind":"file"}}');
  assert.equal(typed.state.mesh.kind, 'letter-f');
  assert.match(typed.messages.join(), /an opened file is not in the link/);
  // A second file is a new mesh to every cache.
  openFileMesh(parseObj(CUBE_OBJ_WITH_NORMALS).mesh, extent);
  assert.notEqual(meshKey({ kind: FILE_KIND, segments: 64 }), key);
});
