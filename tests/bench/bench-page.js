// The benchmark's page: our renderer, the raster floor (the same mesh with a constant colour) and
// three.js' MeshPhongMaterial, each on its own 512×512 canvas, timed frame by frame in one browser,
// interleaved. Every frame ends with a 1-pixel readPixels, so the GPU's work is inside the time.
import * as THREE from 'three';
import { Renderer } from '../../src/render/renderer.js';
import { PHONG_SHADERS } from '../../src/render/shaders.js';
import { SceneBuilder } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { createMesh } from '../../src/scene/meshes.js';
import { buildSource, createProgram } from '../../src/gl/program.js';
import { ATTRIBUTES, meshVertexArray } from '../../src/gl/mesh-buffers.js';
import { GLState } from '../../src/gl/gl-state.js';
import { deleteVertexArray, drawVertexArray } from '../../src/gl/vertex-array.js';

const SIZE = 512;
const pixel = new Uint8Array(4);
const sync = (gl) => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);

function newCanvas() {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = SIZE;
  canvas.style.width = canvas.style.height = `${SIZE / 4}px`;
  document.body.append(canvas);
  return canvas;
}
const contextOptions = { antialias: false, alpha: false, preserveDrawingBuffer: false };

// Ours.
const oursGl = newCanvas().getContext('webgl2', contextOptions);
let renderer = null;
let builder = null;

// The raster floor: no lighting at all.
const floorGl = newCanvas().getContext('webgl2', contextOptions);
const floorProgram = createProgram(floorGl, {
  name: 'floor', vertexName: 'floor.vert', fragmentName: 'floor.frag',
  vertex: buildSource('#version 300 es\nin vec4 a_position;\nuniform mat4 u_projection;\nuniform mat4 u_modelView;\nvoid main() { gl_Position = u_projection * u_modelView * a_position; }\n'),
  fragment: buildSource('#version 300 es\nprecision highp float;\nout vec4 color;\nvoid main() { color = vec4(0.2, 0.35, 0.7, 1.0); }\n'),
}, ATTRIBUTES);
const floorState = new GLState(floorGl);
let floorMesh = null;

// three.js.
const threeCanvas = newCanvas();
const three = new THREE.WebGLRenderer({ canvas: threeCanvas, antialias: false, alpha: false, preserveDrawingBuffer: false });
three.setPixelRatio(1);
three.setSize(SIZE, SIZE, false);
const threeGl = three.getContext();
let threeScene = null;
const threeCamera = new THREE.PerspectiveCamera(45, 1, 0.1, 100);
threeCamera.position.set(0, 0, 4);
threeCamera.lookAt(0, 0, 0);

function setUp(state) {
  renderer = new Renderer(oursGl, PHONG_SHADERS);
  builder = new SceneBuilder();
  const mesh = createMesh(state.mesh.kind, state.mesh.segments);
  if (floorMesh) deleteVertexArray(floorGl, floorState, floorMesh);
  floorMesh = meshVertexArray(floorGl, floorState, mesh);
  const scene = builder.build(state, [SIZE, SIZE]);
  floorGl.useProgram(floorProgram.program);
  floorGl.uniformMatrix4fv(floorProgram.uniforms.get('u_projection').location, false, scene.projection);
  floorGl.uniformMatrix4fv(floorProgram.uniforms.get('u_modelView').location, false, scene.objects[0].modelView);
  floorGl.enable(floorGl.DEPTH_TEST);
  floorGl.enable(floorGl.CULL_FACE);

  threeScene?.traverse((o) => { o.geometry?.dispose(); o.material?.dispose(); });
  threeScene = new THREE.Scene();
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(mesh.normals, 3));
  geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
  const color = (rgb) => new THREE.Color(...rgb);
  const material = new THREE.MeshPhongMaterial({
    color: color(state.material.diffuse), specular: color(state.material.specular), shininess: state.material.shininess,
  });
  threeScene.add(new THREE.Mesh(geometry, material));
  threeScene.add(new THREE.AmbientLight(color(state.globalAmbient), 1));
  for (const l of state.lights.filter((x) => x.enabled)) {
    const light = l.type === 'point' ? new THREE.PointLight(color(l.diffuse), 1, 0, 0) : new THREE.DirectionalLight(color(l.diffuse), 1);
    light.position.set(...l.position);
    threeScene.add(light);
  }
  // Warm up: compile every program and upload every buffer before timing.
  for (let i = 0; i < 3; i++) { oursFrame(state); floorFrame(); threeFrame(); }
}

function oursFrame(state) {
  renderer.draw(builder.build(state, [SIZE, SIZE]));
  sync(oursGl);
}
function floorFrame() {
  const gl = floorGl;
  gl.viewport(0, 0, SIZE, SIZE);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  drawVertexArray(gl, floorState, floorMesh, gl.TRIANGLES);
  sync(gl);
}
function threeFrame() {
  three.render(threeScene, threeCamera);
  sync(threeGl);
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

window.bench = {
  /** Median frame time in ms of ours, three.js and the floor, interleaved frame by frame. */
  time(patch, frames = 40) {
    const { state } = validate(patch);
    setUp(state);
    const times = { ours: [], three: [], floor: [] };
    const runs = { ours: () => oursFrame(state), three: threeFrame, floor: floorFrame };
    const order = Object.keys(runs);
    for (let k = 0; k < frames; k++) {
      for (let j = 0; j < order.length; j++) {
        const name = order[(j + k) % order.length]; // rotate who goes first
        const t0 = performance.now();
        runs[name]();
        times[name].push(performance.now() - t0);
      }
    }
    return { ours: median(times.ours), three: median(times.three), floor: median(times.floor) };
  },
  /**
   * Median ms of JS per frame for a one-slider change (validate, scene, uniforms, draw call), no GPU
   * sync: timed over batches of 50 frames, since performance.now() is coarsened to 0.1 ms here.
   */
  jsTime(patch, batches = 20, batch = 50) {
    const { state } = validate(patch);
    setUp(state);
    const samples = [];
    let s = state;
    for (let b = 0; b < batches; b++) {
      const t0 = performance.now();
      for (let k = 0; k < batch; k++) {
        s = validate({ material: { shininess: 32 + (k % 2) } }, s).state;
        renderer.draw(builder.build(s, [SIZE, SIZE]));
      }
      samples.push((performance.now() - t0) / batch);
      sync(oursGl); // drain the queue between batches, outside the timed part
    }
    return median(samples);
  },
  /** Median frame time of ours alone for several states, interleaved frame by frame on one renderer. */
  timeOurs(patches, frames = 40) {
    const states = patches.map((p) => validate(p).state);
    setUp(states[0]);
    const times = states.map(() => []);
    for (let k = 0; k < frames + 3; k++) {
      states.forEach((state, i) => {
        const t0 = performance.now();
        oursFrame(state);
        if (k >= 3) times[i].push(performance.now() - t0); // the first rounds compile and upload
      });
    }
    return times.map(median);
  },
};
window.benchReady = true;
