// A three.js scene, flattened into the draw thread's items (src/scenes/draw/protocol.ts) the way WebGLRenderer would
// list them: the same visibility rules, the same lights, the same matrices (scene.updateMatrixWorld), and the same
// order (three's painterSortStable for opaque items, reversePainterSortStable for transparent ones, by the clip-space
// depth of each geometry's bounding-sphere centre). Geometries are sent once, and again when an array's version
// changes (a polyline rewritten in place); a disposed geometry is dropped on the draw thread at the next frame.
import {
  Matrix4,
  Vector3,
  Vector4,
  type BufferAttribute,
  type BufferGeometry,
  type Camera,
  type Material,
  type Object3D,
  type Scene,
} from 'three';
import { LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, type DrawItem, type DrawMode, type GeometryData, type MaterialState, type Side } from './protocol.ts';

interface Sent {
  id: number;
  position: number;
  normal: number;
  index: number;
}

interface Entry {
  object: Object3D;
  geometry: BufferGeometry;
  material: Material;
  groupOrder: number;
  z: number;
}

const _proj = new Matrix4();
const _v4 = new Vector4();
const _a = new Vector3();
const _b = new Vector3();

/** The items of one view, and the geometries the draw thread does not have yet. */
export interface Flattened {
  items: DrawItem[];
  matrices: Float32Array;
  ambient: [number, number, number];
  lightDirection: [number, number, number];
  lightColor: [number, number, number];
}

/** Knows which geometries the draw thread holds; one per renderer (ids are unique across views). */
export class Flattener {
  private readonly sent = new WeakMap<BufferGeometry, Sent>();
  private nextId = 1;
  /** Geometry data to send with the next frame, and ids to drop. */
  readonly pendingGeometries: GeometryData[] = [];
  readonly pendingDrops: number[] = [];
  private readonly opaque: Entry[] = [];
  private readonly transparent: Entry[] = [];

  /** Flattens `scene` seen by `camera` (after the caller's camera set-up for this frame). */
  flatten(scene: Scene, camera: Camera): Flattened {
    // What WebGLRenderer.render does first.
    if (scene.matrixWorldAutoUpdate) scene.updateMatrixWorld();
    if (camera.parent === null && camera.matrixWorldAutoUpdate) camera.updateMatrixWorld();
    _proj.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const out: Flattened = { items: [], matrices: new Float32Array(0), ambient: [0, 0, 0], lightDirection: [0, 0, 1], lightColor: [0, 0, 0] };
    this.opaque.length = this.transparent.length = 0;
    this.collect(scene, 0, out);
    this.opaque.sort(painterSort);
    this.transparent.sort(reversePainterSort);
    const all = this.opaque.concat(this.transparent);
    const matrices = new Float32Array(32 + 16 * all.length);
    matrices.set(camera.matrixWorldInverse.elements, 0);
    matrices.set(camera.projectionMatrix.elements, 16);
    let k = 0;
    for (const e of all) {
      const g = e.geometry;
      const position = g.getAttribute('position') as BufferAttribute | undefined;
      if (!position) continue;
      const dataCount = g.index ? g.index.count : position.count;
      const start = Math.max(0, g.drawRange.start);
      const count = Math.min(dataCount, start + g.drawRange.count) - start;
      if (!(count > 0)) continue;
      const id = this.geometryId(g);
      const offset = 32 + 16 * k++;
      matrices.set(e.object.matrixWorld.elements, offset);
      out.items.push({ geometry: id, mode: modeOf(e.object), start, count, matrix: offset, material: materialState(e.material) });
    }
    out.matrices = k === all.length ? matrices : matrices.slice(0, 32 + 16 * k);
    return out;
  }

  private collect(object: Object3D, groupOrder: number, out: Flattened): void {
    if (!object.visible) return;
    const o = object as Object3D & { isGroup?: boolean; isLight?: boolean; isAmbientLight?: boolean; isDirectionalLight?: boolean; isMesh?: boolean; isLine?: boolean; geometry?: BufferGeometry; material?: Material | Material[]; color?: { r: number; g: number; b: number }; intensity?: number; target?: Object3D };
    if (o.isGroup) groupOrder = o.renderOrder;
    else if (o.isLight) {
      const c = o.color!, i = o.intensity ?? 1;
      if (o.isAmbientLight) {
        out.ambient[0] += c.r * i;
        out.ambient[1] += c.g * i;
        out.ambient[2] += c.b * i;
      } else if (o.isDirectionalLight) {
        _a.setFromMatrixPosition(o.matrixWorld);
        _b.setFromMatrixPosition(o.target!.matrixWorld);
        _a.sub(_b).normalize();
        out.lightDirection = [_a.x, _a.y, _a.z];
        out.lightColor = [c.r * i, c.g * i, c.b * i];
      }
    } else if ((o.isMesh || o.isLine) && o.geometry && o.material && !Array.isArray(o.material) && o.material.visible) {
      const g = o.geometry;
      if (!g.boundingSphere) g.computeBoundingSphere();
      _v4.set(g.boundingSphere!.center.x, g.boundingSphere!.center.y, g.boundingSphere!.center.z, 1).applyMatrix4(o.matrixWorld).applyMatrix4(_proj);
      const z = _v4.z / _v4.w;
      (o.material.transparent ? this.transparent : this.opaque).push({ object: o, geometry: g, material: o.material, groupOrder, z });
    }
    for (const child of object.children) this.collect(child, groupOrder, out);
  }

  /** The geometry's id on the draw thread, queueing its arrays when they are new or have changed. */
  private geometryId(g: BufferGeometry): number {
    const position = g.getAttribute('position') as BufferAttribute;
    const normal = g.getAttribute('normal') as BufferAttribute | undefined;
    const index = g.index;
    let s = this.sent.get(g);
    if (!s) {
      s = { id: this.nextId++, position: -1, normal: -1, index: -1 };
      this.sent.set(g, s);
      const id = s.id;
      g.addEventListener('dispose', () => {
        this.pendingDrops.push(id);
        this.sent.delete(g); // drawn again after a dispose (three allows it), it is sent again, under a new id
      });
    }
    const nv = normal?.version ?? -1, iv = index?.version ?? -1;
    if (s.position !== position.version || s.normal !== nv || s.index !== iv) {
      s.position = position.version;
      s.normal = nv;
      s.index = iv;
      const data: GeometryData = { id: s.id, position: toFloat32(position.array) };
      if (normal) data.normal = toFloat32(normal.array);
      if (index) data.index = index.array instanceof Uint32Array ? index.array.slice() : Uint16Array.from(index.array as ArrayLike<number>);
      this.pendingGeometries.push(data);
    }
    return s.id;
  }

  /** Takes what is queued for the next message. */
  take(): { geometries: GeometryData[]; drop: number[] } {
    const out = { geometries: this.pendingGeometries.splice(0), drop: this.pendingDrops.splice(0) };
    return out;
  }
}

function toFloat32(a: ArrayLike<number>): Float32Array {
  return a instanceof Float32Array ? a.slice() : Float32Array.from(a);
}

function modeOf(o: Object3D): DrawMode {
  const x = o as Object3D & { isMesh?: boolean; isLineSegments?: boolean; isLineLoop?: boolean };
  return x.isMesh ? TRIANGLES : x.isLineSegments ? LINES : x.isLineLoop ? LINE_LOOP : LINE_STRIP;
}

function materialState(m: Material): MaterialState {
  const x = m as Material & { isMeshLambertMaterial?: boolean; color?: { r: number; g: number; b: number }; emissive?: { r: number; g: number; b: number }; emissiveIntensity?: number };
  const c = x.color ?? { r: 1, g: 1, b: 1 };
  const e = x.isMeshLambertMaterial && x.emissive ? x.emissive : { r: 0, g: 0, b: 0 };
  const ei = x.emissiveIntensity ?? 1;
  return {
    lit: x.isMeshLambertMaterial ? 1 : 0,
    color: [c.r, c.g, c.b],
    emissive: [e.r * ei, e.g * ei, e.b * ei],
    opacity: m.opacity,
    transparent: m.transparent,
    depthTest: m.depthTest,
    depthWrite: m.depthWrite,
    side: m.side as Side,
  };
}

function painterSort(a: Entry, b: Entry): number {
  return a.groupOrder - b.groupOrder || a.object.renderOrder - b.object.renderOrder || a.material.id - b.material.id || a.z - b.z || a.object.id - b.object.id;
}

function reversePainterSort(a: Entry, b: Entry): number {
  return a.groupOrder - b.groupOrder || a.object.renderOrder - b.object.renderOrder || b.z - a.z || a.object.id - b.object.id;
}
