// GPU resources made from a mesh ({kind, segments}), with one policy for every pass: a resource is
// built on its first use and freed by the first sweep() after a frame that did not use it. The
// renderer keeps its vertex buffers here, the line overlays their normal lines.
import { meshKey } from '../scene/meshes.js';

/** @template T */
export class MeshCache {
  /**
   * @param {(mesh: import('../scene/meshes.js').MeshRef) => T} build makes the resource for a mesh
   * @param {(resource: T) => void} dispose frees one
   */
  constructor(build, dispose) {
    this.build = build;
    this.dispose = dispose;
    /** @type {Map<string, T>} meshKey -> resource */
    this.entries = new Map();
    /** @type {Set<string>} the keys used since the last sweep */
    this.used = new Set();
  }

  /**
   * The resource of a mesh, built only when the mesh kind or segment count is new.
   * @param {import('../scene/meshes.js').MeshRef} mesh
   * @returns {T}
   */
  get(mesh) {
    const key = meshKey(mesh);
    let resource = this.entries.get(key);
    if (!resource) {
      resource = this.build(mesh);
      this.entries.set(key, resource);
    }
    this.used.add(key);
    return resource;
  }

  /** Ends a frame: frees the resources that no get() asked for since the last sweep. */
  sweep() {
    for (const [key, resource] of this.entries) {
      if (!this.used.has(key)) {
        this.dispose(resource);
        this.entries.delete(key);
      }
    }
    this.used.clear();
  }

  /** Frees every resource. */
  clear() {
    for (const resource of this.entries.values()) this.dispose(resource);
    this.entries.clear();
    this.used.clear();
  }
}
