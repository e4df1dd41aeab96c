// Camera framing for a figure whose content reaches beyond the default view (the runtime's orbit always sits 6.2
// from (0, 0.15, 0), which fits the unit sphere and the axes only). Camera placement only: no figure transform is
// computed here, and the runtime keeps its orbit direction, its drags and its projection of handles.
//
// FitCamera keeps the direction the runtime gives it (through lookAt) but moves its own target and distance;
// ViewFit picks them from a few fixed zoom levels, with hysteresis, so the view steps back only when the content no
// longer fits (and steps in when it has become much smaller), never while a handle is being dragged.
import { PerspectiveCamera, Vector3, type LineBasicMaterial, type LineSegments, type Scene } from 'three';
import { translation } from '../math/index.ts';
import type { Kit } from './kit.ts';

const TAN_HALF_FOV = Math.tan((15 * Math.PI) / 180); // the runtime's 30° vertical field of view (boxes at least as wide as tall)
const ASPECT = 4 / 3; // the figures' 3-D view boxes (schema.layout.aspect)
/** Half-heights (scene units) of the view in the plane of the target; 1.66 is the runtime's default (distance 6.2). */
export const LEVEL_RADII: readonly number[] = [1.66, 2.2, 3, 4.1, 5.6, 7.6, 10.2, 13.6];
const DEFAULT_TARGET: readonly [number, number, number] = [0, 0.15, 0];

export class FitCamera extends PerspectiveCamera {
  readonly target = new Vector3(...DEFAULT_TARGET);
  radius = LEVEL_RADII[0];
  /** Unit vector from the target toward the camera, and the camera's right and up (for fitting). */
  readonly dir = new Vector3(0, 0, 1);
  readonly right = new Vector3(1, 0, 0);
  readonly up2 = new Vector3(0, 1, 0);
  private own = false;

  constructor() {
    super(30, 4 / 3, 0.1, 400);
  }

  override lookAt(vector: Vector3): void;
  override lookAt(x: number, y: number, z: number): void;
  override lookAt(x: Vector3 | number, y?: number, z?: number): void {
    if (this.own) {
      if (typeof x === 'number') super.lookAt(x, y as number, z as number);
      else super.lookAt(x);
      return;
    }
    // The runtime placed the camera on its orbit about its own target: keep that direction only.
    const tx = typeof x === 'number' ? x : x.x;
    const ty = typeof x === 'number' ? (y as number) : x.y;
    const tz = typeof x === 'number' ? (z as number) : x.z;
    this.dir.set(this.position.x - tx, this.position.y - ty, this.position.z - tz);
    if (this.dir.lengthSq() < 1e-12) this.dir.set(0, 0, 1);
    this.dir.normalize();
    this.right.set(this.dir.z, 0, -this.dir.x); // (0, 1, 0) × dir
    if (this.right.lengthSq() < 1e-12) this.right.set(1, 0, 0);
    this.right.normalize();
    this.up2.crossVectors(this.dir, this.right);
    this.place();
  }

  private place(): void {
    this.own = true;
    this.position.copy(this.target).addScaledVector(this.dir, this.radius / TAN_HALF_FOV);
    this.lookAt(this.target);
    this.own = false;
  }

  /** Moves the target and the view radius; true when anything changed. */
  frame(tx: number, ty: number, tz: number, radius: number): boolean {
    if (this.target.x === tx && this.target.y === ty && this.target.z === tz && this.radius === radius) return false;
    this.target.set(tx, ty, tz);
    this.radius = radius;
    this.place();
    this.updateMatrixWorld();
    return true;
  }
}

/**
 * Items to keep in view, as spheres (x, y, z, r) written into a fixed Float64Array; `fit` decides whether the camera
 * must move. Allocation-free.
 */
export class ViewFit {
  readonly items: Float64Array;
  count = 0;
  private frozen = false;
  private pending = false;

  constructor(readonly camera: FitCamera, capacity: number) {
    this.items = new Float64Array(capacity * 4);
  }

  clear(): void {
    this.count = 0;
  }

  add(x: number, y: number, z: number, r: number): void {
    const i = 4 * this.count++;
    this.items[i] = x;
    this.items[i + 1] = y;
    this.items[i + 2] = z;
    this.items[i + 3] = r;
  }

  /** While a handle is dragged the view holds still (a moving camera under the pointer would feed back). */
  freeze(on: boolean): boolean {
    this.frozen = on;
    if (!on && this.pending) {
      this.pending = false;
      return this.fit();
    }
    return false;
  }

  /** The half-height the view needs about (tx, ty, tz), seen from the camera's current direction. */
  private need(tx: number, ty: number, tz: number): number {
    const { right, up2, dir } = this.camera;
    let need = 0;
    for (let i = 0; i < this.count; i++) {
      const k = 4 * i;
      const ox = this.items[k] - tx, oy = this.items[k + 1] - ty, oz = this.items[k + 2] - tz, r = this.items[k + 3];
      const across = (Math.abs(ox * right.x + oy * right.y + oz * right.z) + r) / ASPECT;
      const upDown = Math.abs(ox * up2.x + oy * up2.y + oz * up2.z) + r;
      const toward = Math.max(0, ox * dir.x + oy * dir.y + oz * dir.z) * TAN_HALF_FOV; // nearer things look larger
      const n = (Math.max(across, upDown) + toward) * 1.05;
      if (n > need) need = n;
    }
    return need;
  }

  /** Refits when the content spills out of the view or fills well under half of it; true when the camera moved. */
  fit(): boolean {
    if (this.frozen) {
      this.pending = true;
      return false;
    }
    const cam = this.camera;
    if (this.count === 0) return false;
    // The middle of the content as the camera sees it (across, up and along the view), on a quarter-unit grid.
    const { right, up2, dir } = cam;
    let lr = Infinity, hr = -Infinity, lu = Infinity, hu = -Infinity, ld = Infinity, hd = -Infinity;
    for (let i = 0; i < this.count; i++) {
      const k = 4 * i, x = this.items[k], y = this.items[k + 1], z = this.items[k + 2], r = this.items[k + 3];
      const pr = x * right.x + y * right.y + z * right.z;
      const pu = x * up2.x + y * up2.y + z * up2.z;
      const pd = x * dir.x + y * dir.y + z * dir.z;
      lr = Math.min(lr, pr - r);
      hr = Math.max(hr, pr + r);
      lu = Math.min(lu, pu - r);
      hu = Math.max(hu, pu + r);
      ld = Math.min(ld, pd - r);
      hd = Math.max(hd, pd + r);
    }
    const mr = (lr + hr) / 2, mu = (lu + hu) / 2, md = (ld + hd) / 2;
    const q = (x: number) => Math.round(x * 4) / 4;
    const tx = q(right.x * mr + up2.x * mu + dir.x * md);
    const ty = q(right.y * mr + up2.y * mu + dir.y * md);
    const tz = q(right.z * mr + up2.z * mu + dir.z * md);
    const needNew = this.need(tx, ty, tz);
    const needNow = this.need(cam.target.x, cam.target.y, cam.target.z);
    if (needNow <= cam.radius && needNew > 0.58 * cam.radius) return false;
    let level = LEVEL_RADII[LEVEL_RADII.length - 1];
    for (const l of LEVEL_RADII) {
      if (l >= needNew) {
        level = l;
        break;
      }
    }
    // The default framing exactly when the default view is enough (the runtime's own look at the axes).
    if (level === LEVEL_RADII[0] && this.need(DEFAULT_TARGET[0], DEFAULT_TARGET[1], DEFAULT_TARGET[2]) <= level) {
      return cam.frame(DEFAULT_TARGET[0], DEFAULT_TARGET[1], DEFAULT_TARGET[2], level);
    }
    return cam.frame(tx, ty, tz, level);
  }
}

/** Freezes `fit` while a handle in `overlay` is dragged; returns the listener remover. */
export function freezeWhileDragging(overlay: HTMLElement, fit: ViewFit, moved: () => void): () => void {
  const down = (e: PointerEvent) => {
    const t = e.composedPath()[0] as HTMLElement | undefined;
    if (t?.dataset?.handle) fit.freeze(true);
  };
  const up = () => {
    if (fit.freeze(false)) moved();
  };
  overlay.addEventListener('pointerdown', down, true);
  overlay.addEventListener('pointerup', up);
  overlay.addEventListener('pointercancel', up);
  overlay.addEventListener('lostpointercapture', up);
  return () => {
    overlay.removeEventListener('pointerdown', down, true);
    overlay.removeEventListener('pointerup', up);
    overlay.removeEventListener('pointercancel', up);
    overlay.removeEventListener('lostpointercapture', up);
  };
}

/**
 * Unit-cell grids on the xz-plane, one per zoom level (LEVEL_RADII), added to `scene` hidden. `follow(camera)` shows
 * the one for the camera's radius, centred under the view with its unit lines on whole numbers.
 */
export class LevelGrids {
  private readonly grids: LineSegments[];

  constructor(private readonly kit: Kit, scene: Scene, opacity = 0.38) {
    this.grids = LEVEL_RADII.map((r) => {
      const n = 2 * Math.ceil(r + 0.5);
      const g = kit.grid(n, n);
      g.visible = false;
      (g.material as LineBasicMaterial).opacity = opacity;
      scene.add(g);
      return g;
    });
  }

  follow(camera: FitCamera): void {
    const level = LEVEL_RADII.indexOf(camera.radius);
    this.grids.forEach((g, i) => (g.visible = i === level));
    if (level >= 0) this.kit.place(this.grids[level]!, translation(Math.round(camera.target.x), 0, Math.round(camera.target.z)));
  }
}
