// GPU resources made from a mesh ({kind, segments}): built on its first use and freed once no object of
// a frame uses that mesh any more. The renderer keeps its vertex buffers here, the line overlays their
// normal lines.

/** @param {{kind: string, segments: number}} mesh */
export const meshKey = ({ kind, segments }) => `${kind}:${segments}`;

export class MeshCache {
  /**
   * @param {(mesh: {kind: string, segments: number}) => object} build makes the resource for a mesh
   * @param {(resource: object) => void} dispose frees one
   */
  constructor(build, dispose) {
    this.build = build;
    this.dispose = dispose;
    this.entries = new Map(); // meshKey -> resource
  }

  /** The resource of a mesh, built only when the mesh kind or segment count is new. */
  get(mesh) {
    const key = meshKey(mesh);
    let resource = this.entries.get(key);
    if (!resource) {
      resource = this.build(mesh);
      this.entries.set(key, resource);
    }
    return resource;
  }

  /** Frees the resources of meshes that none of `objects` draws. */
  keepOnly(objects) {
    const kept = new Set(objects.map((object) => meshKey(object.mesh)));
    for (const [key, resource] of this.entries) {
      if (!kept.has(key)) {
        this.dispose(resource);
        this.entries.delete(key);
      }
    }
  }

  /** Frees every resource. */
  clear() {
    for (const resource of this.entries.values()) this.dispose(resource);
    this.entries.clear();
  }
}
