// The OBJ file door: the "Open an OBJ file…" button in the controls and OBJ files dropped on the page.
// A file is read as bytes, decoded and parsed by src/scene/obj.js a chunk per animation frame (so a
// large file never holds the page for more than a frame), then opened as the mesh kind 'file'. A bad
// file gets a message and the mesh before it stays.
import { t, tAttr } from '../i18n/i18n.js';
import { h } from './dom.js';
import { decodeObjBytes, ObjError, ObjParser } from '../scene/obj.js';
import { FILE_KIND, openFileMesh } from '../scene/meshes.js';

/** Characters parsed per animation frame: a few milliseconds of work on a slow machine. */
export const CHUNK_CHARS = 96 * 1024;
/** Files over this size are refused before they are read (the triangle limit would refuse them anyway). */
export const MAX_FILE_BYTES = 64 * 1024 * 1024;

/** Why an opened file's scene shows the step's own mesh when its link is opened. */
export const notInLink = () => t('controls-file-not-in-link');

/** @returns {Promise<void>} */
const nextFrame = () => new Promise((resolve) => { requestAnimationFrame(() => resolve()); });

/**
 * @param {object} app
 * @param {(patch: object) => Promise<unknown>} app.update merges a state patch (validated)
 * @param {(messages: string[]) => void} app.notify shows messages that come with no state change
 * @returns {{nodes: () => Node[], drop: (event: DragEvent) => boolean, open: (file: File) => Promise<void>}}
 */
export function createMeshFile(app) {
  const input = /** @type {HTMLInputElement} */ (h('input', { type: 'file', id: 'mesh-file', accept: '.obj,text/plain', hidden: true, 'aria-label': tAttr('controls-file-open', 'aria-label') }));
  input.addEventListener('change', () => {
    const [file] = input.files ?? [];
    if (file) open(file);
    input.value = ''; // the same file again is a new change
  });
  const button = h('button', { type: 'button', onclick: () => input.click() }, t('controls-file-open'));
  let latest = 0;

  /** Reads, parses and opens one file; only the latest of overlapping loads is opened. @param {File} file */
  async function open(file) {
    const load = ++latest;
    const name = file.name.slice(0, 60);
    try {
      if (file.size > MAX_FILE_BYTES) throw new ObjError(t('controls-file-too-large', { size: Math.round(file.size / 1048576), limit: MAX_FILE_BYTES / 1048576 }));
      const text = decodeObjBytes(new Uint8Array(await file.arrayBuffer()));
      const parser = new ObjParser();
      for (let at = 0; at < text.length; at += CHUNK_CHARS) {
        parser.feed(text.slice(at, at + CHUNK_CHARS));
        await nextFrame();
        if (load !== latest) return;
      }
      const { mesh, extent, triangles, computedNormals } = parser.finish();
      openFileMesh(mesh, extent);
      await app.update({ mesh: { kind: FILE_KIND } });
      app.notify([t('controls-file-opened', { name, count: triangles, triangles: String(triangles), normals: computedNormals ? 'computed' : 'file', link: notInLink() })]);
    } catch (error) {
      if (!(error instanceof ObjError)) throw error;
      if (load === latest) app.notify([t('controls-file-refused', { name, reason: error.message })]);
    }
  }

  return {
    nodes: () => [button, input, h('span', { class: 'hint' }, ` ${t('controls-file-hint')}`)],
    /** Handles a drop of one file that is not a PNG (a PNG is a saved picture, for its own handler). */
    drop(event) {
      const file = event.dataTransfer?.files?.[0];
      if (!file || file.type === 'image/png' || /\.png$/i.test(file.name)) return false;
      event.preventDefault();
      open(file);
      return true;
    },
    open,
  };
}
