// The interaction benchmark's peer (tests/bench/interaction.js): the smallest three.js page that does
// what the teaching page does for one slider. A 512×512 canvas, a MeshPhongMaterial sphere of 64
// segments (as the page's: 64 around, 32 from pole to pole), one directional light and the page's
// camera; ?size=N, ?segments=N and ?lights=N match a case of the page (its canvas size, its mesh, its
// directional lights placed as the benchmark places them); the slider's input event sets the
// shininess and requests one render in the next animation frame (render on demand, at most one frame
// per animation frame). window.demo exposes what the driver reads on the page: `ready` (the first
// frame is drawn) and `stats().frames`.
import * as THREE from 'three';

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
const slider = /** @type {HTMLInputElement} */ (document.getElementById('shininess'));

// The page's context options: no antialiasing, and a drawing buffer that survives compositing, so a
// readPixels after the frame reads the picture.
const query = new URLSearchParams(location.search);
const option = (name, fallback) => Number(query.get(name) ?? fallback);
const size = option('size', 512);
const segments = option('segments', 64);
const lightCount = option('lights', 1);

const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(size, size, false);

const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 100);
camera.position.set(0, 0, 4);
camera.lookAt(0, 0, 0);

// The slider is log2 of the shininess, 1 to 2048, as on the page.
const shininess = () => 2 ** Number(slider.value);
const material = new THREE.MeshPhongMaterial({
  color: new THREE.Color(0.2, 0.35, 0.7), specular: new THREE.Color(0.8, 0.8, 0.8), shininess: shininess(),
});
const scene = new THREE.Scene();
scene.background = new THREE.Color(0.4, 0.4, 0.4); // the page's BACKGROUND
scene.add(new THREE.Mesh(new THREE.SphereGeometry(1, segments, segments / 2), material));
scene.add(new THREE.AmbientLight(0xffffff, 0.05));
for (let i = 0; i < lightCount; i++) {
  // One light where the page's default one is; several around the viewer, as interaction.js sets them.
  const a = (2 * Math.PI * i) / lightCount;
  const light = new THREE.DirectionalLight(0xffffff, lightCount === 1 ? 0.8 : 0.8 * Math.min(1, 1.2 / lightCount));
  if (lightCount === 1) light.position.set(1, 1, 1);
  else light.position.set(Math.cos(a) + 0.5, Math.sin(a) + 0.5, 1.5);
  scene.add(light);
}

const stats = { frames: 0 };
/** @type {Promise<void>|null} */
let pending = null;

/** Schedules one render in the next animation frame; resolves once it is drawn. */
function request() {
  pending ??= new Promise((resolve) => {
    requestAnimationFrame(() => {
      pending = null;
      renderer.render(scene, camera);
      stats.frames++;
      resolve();
    });
  });
  return pending;
}

slider.addEventListener('input', () => {
  material.shininess = shininess();
  request();
});

window.demo = {
  ready: request(),
  stats: () => ({ ...stats }),
};
