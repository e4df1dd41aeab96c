// A stage shared by the three vector figures (dot-signs, dot-shadow, cross). Their try-links use vectors of length 3, 5
// and 6 (and a × b of length 10), far beyond the unit sphere the framework's camera frames, and the handles sit at the
// vectors' true tips, so the world cannot be shrunk. Instead the CAMERA backs away: it rides a rig scaled by s about the
// look-at point, s just large enough that every tip projects inside the frame, and arrows, knobs and markers are
// thickened by s so they look the same at any zoom.
// The zoom never changes during a drag (the point under the pointer would run away); it eases to fit on release.
// Built from selective three imports; every placement matrix comes from src/math.
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DoubleSide,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  type PerspectiveCamera,
} from 'three';
import { frameMatrix, length, multiply, orthonormalFrame, rotationY, scale, translation, unitize, type Vec3 } from '../../math/index.ts';
import type { Palette } from '../../embed/palette.ts';
import type { Arrow, Kit, Label } from '../kit.ts';

type ColorName = keyof Palette;

/** The runtime looks at (0, TARGET_Y, 0) (runtime.ts); the rig scales about that point so the view stays centred. */
const TARGET_Y = 0.15;
const DEG = Math.PI / 180;
/** The runtime's starting azimuth (runtime.ts) and ours: from the front left, where the chapter's running example
 *  a = (1, 2, 2), b = (3, 0, 4) and the try-links' planes face the reader (from 35° they are seen edge-on). */
const RUNTIME_AZIMUTH = 35;
export const VIEW_AZIMUTH = -30;
/** A unit vector from the origin toward the starting camera (azimuth VIEW_AZIMUTH, elevation 20°). */
export const TOWARD_VIEWER: Vec3 = [Math.cos(20 * DEG) * Math.sin(VIEW_AZIMUTH * DEG), Math.sin(20 * DEG), Math.cos(20 * DEG) * Math.cos(VIEW_AZIMUTH * DEG)];
/** The frame a tip must stay inside (NDC; the rest is room for its label), and the zoom range. */
const MX = 0.86;
const MY = 0.82;
const MIN_S = 0.85;
const MAX_S = 200;
/** The camera's near and far planes at s = 1 (both scale with s; see apply). */
const NEAR = 0.1;
const FAR = 400;

const reducedMotion = () => typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;

/** Places a kit arrow from `from` along `vec` with its shaft, head and label offset thickened by k. */
export function placeArrow(kit: Kit, a: Arrow, from: Vec3, vec: Vec3, k: number): void {
  a.set(from, vec); // visibility, from/tip (hover picking), the label
  if (!a.object.visible) return;
  const len = length(vec);
  const f = orthonormalFrame(vec);
  kit.place(a.object, multiply(translation(from[0], from[1], from[2]), multiply(frameMatrix(f.t, f.u, f.v), scale(k, k, k))));
  const head = Math.min(0.12 * k, len * 0.4);
  const [shaft, cone] = a.object.children;
  kit.place(shaft, scale(1, 1, (len - head) / k));
  kit.place(cone, multiply(translation(0, 0, (len - head) / k), scale(1, 1, head / k)));
  if (a.label) {
    const u = unitize(vec);
    a.label.world.set(a.tip.x + u[0] * 0.2 * k, a.tip.y + u[1] * 0.2 * k, a.tip.z + u[2] * 0.2 * k);
  }
}

/** Line segments (pairs of points) in a fixed-capacity buffer: markers, dashed lines. */
export class Segments {
  readonly object: LineSegments;
  private readonly pos: Float32Array;
  private readonly attr: BufferAttribute;
  private n = 0;
  readonly material: LineBasicMaterial;

  constructor(kit: Kit, capacity: number, color: ColorName, opacity = 1) {
    this.pos = new Float32Array(capacity * 6);
    const g = kit.track(new BufferGeometry());
    this.attr = new BufferAttribute(this.pos, 3);
    g.setAttribute('position', this.attr);
    g.setDrawRange(0, 0);
    this.material = kit.track(new LineBasicMaterial({ color: kit.color(color), transparent: opacity < 1, opacity }));
    this.object = new LineSegments(g, this.material);
    this.object.frustumCulled = false;
    this.object.matrixAutoUpdate = false;
  }

  clear(): void {
    this.n = 0;
  }

  /** Adds the segment p–q (ignored when full). */
  seg(p: Vec3, q: Vec3): void {
    if (this.n * 6 >= this.pos.length) return;
    const o = this.n * 6;
    this.pos[o] = p[0]; this.pos[o + 1] = p[1]; this.pos[o + 2] = p[2];
    this.pos[o + 3] = q[0]; this.pos[o + 4] = q[1]; this.pos[o + 5] = q[2];
    this.n++;
  }

  /** Adds p–q as dashes of length `dash` (gaps as long). */
  dashed(p: Vec3, q: Vec3, dash: number): void {
    const d: Vec3 = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    const len = length(d);
    if (len < 1e-9) return;
    const steps = Math.max(1, Math.round(len / (2 * dash)));
    const step = len / steps;
    for (let i = 0; i < steps; i++) {
      const t0 = (i * step) / len;
      const t1 = Math.min(1, (i * step + step / 2) / len);
      this.seg([p[0] + d[0] * t0, p[1] + d[1] * t0, p[2] + d[2] * t0], [p[0] + d[0] * t1, p[1] + d[1] * t1, p[2] + d[2] * t1]);
    }
  }

  /** Writes what was added since clear(). */
  commit(): void {
    this.attr.needsUpdate = true;
    this.object.geometry.setDrawRange(0, this.n * 2);
  }
}

/** A translucent filled shape: triangles in a fixed-capacity buffer (a wedge fan, a parallelogram). */
export class Fill {
  readonly object: Mesh;
  readonly material: MeshBasicMaterial;
  private readonly pos: Float32Array;
  private readonly attr: BufferAttribute;
  private n = 0;

  constructor(kit: Kit, capacity: number, color: ColorName, opacity: number) {
    this.pos = new Float32Array(capacity * 9);
    const g = kit.track(new BufferGeometry());
    this.attr = new BufferAttribute(this.pos, 3);
    g.setAttribute('position', this.attr);
    g.setDrawRange(0, 0);
    this.material = kit.track(new MeshBasicMaterial({ color: kit.color(color), transparent: true, opacity, side: DoubleSide, depthWrite: false }));
    this.object = new Mesh(g, this.material);
    this.object.frustumCulled = false;
    this.object.matrixAutoUpdate = false;
    this.object.renderOrder = 1;
  }

  clear(): void {
    this.n = 0;
  }

  tri(p: Vec3, q: Vec3, r: Vec3): void {
    if (this.n * 9 >= this.pos.length) return;
    const o = this.n * 9;
    this.pos[o] = p[0]; this.pos[o + 1] = p[1]; this.pos[o + 2] = p[2];
    this.pos[o + 3] = q[0]; this.pos[o + 4] = q[1]; this.pos[o + 5] = q[2];
    this.pos[o + 6] = r[0]; this.pos[o + 7] = r[1]; this.pos[o + 8] = r[2];
    this.n++;
  }

  commit(): void {
    this.attr.needsUpdate = true;
    this.object.geometry.setDrawRange(0, this.n * 3);
  }
}

/** A text label whose text (and colour) change: writes the DOM only on change. */
export class LiveLabel {
  readonly label: Label;
  private text = '';
  private color = '';

  constructor(kit: Kit, color: ColorName) {
    this.label = kit.label('', color);
  }

  set(text: string, color?: ColorName): void {
    if (text !== this.text) this.label.setRuns([{ text: (this.text = text) }]);
    if (color && color !== this.color) {
      this.color = color;
      this.label.setColor(color);
    }
  }

  at(p: Vec3, shown = true): void {
    this.label.world.set(p[0], p[1], p[2]);
    this.label.visible = shown;
  }
}

/** The nice grid spacings; the grid is 8 cells across, so it reaches ~1.4 s to 2.8 s either side. */
const SPACINGS = [0.25, 0.5, 1, 2, 5, 10, 20];

/**
 * The zooming stage: a camera on a scaled rig, thickened axes, a grid with "nice" spacing, drop lines and knobs.
 * Call `fit(extent)` first in each scene update, then draw using `s`.
 */
export class VectorStage {
  readonly camera: PerspectiveCamera;
  /** The current display scale (1 = the framework's default framing). */
  s = 1;
  /** Called when s changes outside an update (the ease after a drag): re-place everything that depends on s. */
  redraw: () => void = () => {};
  readonly group = new Group();
  readonly spacing: { value: number } = { value: 1 };
  private readonly rig = new Group();
  private readonly kit: Kit;
  private readonly requestRender: () => void;
  private readonly axes: Arrow[];
  private readonly negAxes: LineSegments;
  private readonly grid: LineSegments;
  private readonly drops: Segments;
  private readonly knobs: Mesh[] = [];
  private target = 1;
  private from = 1;
  private t0 = 0;
  private raf = 0;
  private dragging = false;
  private first = true;
  private lastPoints: readonly Vec3[] = [];
  private readonly overlay: HTMLElement;

  constructor(kit: Kit, requestRender: () => void, knobCount: number) {
    this.kit = kit;
    this.requestRender = requestRender;
    this.overlay = kit.overlay;
    this.camera = kit.camera();
    this.rig.matrixAutoUpdate = false;
    this.rig.add(this.camera);
    this.group.matrixAutoUpdate = false;
    this.axes = (['x', 'y', 'z'] as const).map((n) => kit.arrow({ color: n, label: n, key: n, radius: 0.012 }));
    const neg = new Float32Array([0, 0, 0, -1, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, -1]);
    const ng = kit.track(new BufferGeometry());
    ng.setAttribute('position', new BufferAttribute(neg, 3));
    this.negAxes = new LineSegments(ng, kit.track(new LineBasicMaterial({ color: kit.color('muted'), transparent: true, opacity: 0.5 })));
    this.negAxes.matrixAutoUpdate = false;
    this.grid = kit.grid(8, 8);
    this.drops = new Segments(kit, 80, 'muted', 0.55);
    for (let i = 0; i < knobCount; i++) this.knobs.push(kit.dot('accent', 0.056));
    for (const a of this.axes) this.group.add(a.object);
    this.group.add(this.negAxes, this.grid, this.drops.object, ...this.knobs);
    this.overlay.addEventListener('pointerdown', this.onDown, true);
    this.overlay.addEventListener('pointerup', this.onUp, true);
    this.overlay.addEventListener('pointercancel', this.onUp, true);
    this.overlay.addEventListener('lostpointercapture', this.onUp, true);
    this.apply(1);
  }

  /**
   * Asks the view to show these points (the vectors' tips): instantly at first, eased later, never during a drag.
   * The scale is the smallest that projects every point inside the frame from the current viewing direction.
   */
  fit(points: readonly Vec3[]): void {
    this.lastPoints = points;
    if (this.dragging) return;
    const want = Math.min(MAX_S, Math.max(MIN_S, this.needed(points)));
    // Grow whenever something would not fit; shrink only when the picture has become small (no zoom churn).
    const next = want > this.target * 1.0001 || want < this.target * 0.8 ? want : this.target;
    if (this.first || reducedMotion()) {
      this.first = false;
      this.stopAnim();
      this.target = next;
      this.apply(next);
      return;
    }
    if (next === this.target) return;
    this.from = this.s;
    this.target = next;
    this.t0 = performance.now();
    if (!this.raf) this.raf = requestAnimationFrame(this.step);
  }

  /**
   * The smallest s that keeps each point inside the frame. With the camera s·D from the look-at point c, a point at
   * c + d has camera depth s·D − d·back, so |d·right| f / aspect ≤ MX (s D − d·back) gives s ≥ (|d·right| f / (aspect MX)
   * + d·back) / D, and likewise for up (f = 1 / tan(fov/2)). View framing only: no figure number depends on it.
   */
  private needed(points: readonly Vec3[]): number {
    const cam = this.camera;
    cam.updateMatrixWorld();
    const e = cam.matrixWorld.elements; // column-major: right, up, back are columns 0, 1, 2 (each scaled by s)
    const n0 = Math.hypot(e[0], e[1], e[2]), n1 = Math.hypot(e[4], e[5], e[6]), n2 = Math.hypot(e[8], e[9], e[10]);
    const D = Math.hypot(cam.position.x, cam.position.y - TARGET_Y, cam.position.z);
    if (!(n0 > 0 && n1 > 0 && n2 > 0 && D > 0)) return 1;
    const f = 1 / Math.tan((cam.fov * DEG) / 2);
    const fx = f / (cam.aspect * MX), fy = f / MY;
    let need = 0;
    for (const p of points) {
      const dx = p[0], dy = p[1] - TARGET_Y, dz = p[2];
      const qx = (dx * e[0] + dy * e[1] + dz * e[2]) / n0;
      const qy = (dx * e[4] + dy * e[5] + dz * e[6]) / n1;
      const qz = (dx * e[8] + dy * e[9] + dz * e[10]) / n2;
      need = Math.max(need, (Math.abs(qx) * fx + qz) / D, (Math.abs(qy) * fy + qz) / D);
    }
    return need;
  }

  /** Axes, grid and the drop lines from the given tips to the xz-plane, plus the knobs at the handle tips. */
  drawFrame(tips: readonly Vec3[], knobs: readonly Vec3[]): void {
    const k = this.s;
    const L = 1.35 * k;
    placeArrow(this.kit, this.axes[0], [0, 0, 0], [L, 0, 0], k);
    placeArrow(this.kit, this.axes[1], [0, 0, 0], [0, L, 0], k);
    placeArrow(this.kit, this.axes[2], [0, 0, 0], [0, 0, L], k);
    this.kit.place(this.negAxes, scale(L, L, L));
    // Grid spacing: the nice value nearest s/2 (log scale).
    let g = SPACINGS[0];
    for (const c of SPACINGS) if (Math.abs(Math.log(c / (k / 2))) < Math.abs(Math.log(g / (k / 2)))) g = c;
    this.spacing.value = g;
    this.kit.place(this.grid, scale(g, g, g));
    this.drops.clear();
    for (const p of tips) {
      if (Math.abs(p[1]) > 1e-6) this.drops.dashed(p, [p[0], 0, p[2]], 0.04 * k);
    }
    this.drops.commit();
    this.knobs.forEach((m, i) => {
      const p = knobs[i];
      m.visible = !!p;
      if (p) this.kit.place(m, multiply(translation(p[0], p[1], p[2]), scale(k, k, k)));
    });
  }

  dispose(): void {
    this.stopAnim();
    this.overlay.removeEventListener('pointerdown', this.onDown, true);
    this.overlay.removeEventListener('pointerup', this.onUp, true);
    this.overlay.removeEventListener('pointercancel', this.onUp, true);
    this.overlay.removeEventListener('lostpointercapture', this.onUp, true);
  }

  private apply(s: number): void {
    this.s = s;
    // Turn about the vertical through the look-at point (the starting azimuth) and scale about it: the camera backs
    // away along its line of sight, its aim unchanged. The framework's orbit still turns the camera inside the rig.
    const turn = rotationY((VIEW_AZIMUTH - RUNTIME_AZIMUTH) * DEG);
    this.kit.place(this.rig, multiply(translation(0, TARGET_Y, 0), multiply(turn, multiply(scale(s, s, s), translation(0, -TARGET_Y, 0)))));
    // three.js leaves the rig's scale out of the camera's view matrix (Camera.updateMatrixWorld), so the camera stands
    // s times as far from what it looks at, in world units: the near and far planes go with it. Fixed at 0.1 and 400,
    // from s ≈ 60 on (a × b of length 100) the far plane cut off the origin and everything past it.
    this.camera.near = NEAR * s;
    this.camera.far = FAR * s;
    this.camera.updateProjectionMatrix();
    this.rig.updateMatrixWorld(true);
  }

  private stopAnim(): void {
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
  }

  private readonly step = (now: number): void => {
    this.raf = 0;
    const p = Math.min(1, (now - this.t0) / 320);
    const e = 1 - (1 - p) ** 3;
    this.apply(this.from * (this.target / this.from) ** e);
    this.redraw();
    this.requestRender();
    if (p < 1) this.raf = requestAnimationFrame(this.step);
  };

  private readonly onDown = (e: PointerEvent): void => {
    const t = e.target as HTMLElement | null;
    if (!t?.dataset?.handle) return;
    this.dragging = true;
    if (this.raf) {
      // Freeze where the ease had got to.
      this.stopAnim();
      this.target = this.s;
    }
  };

  private readonly onUp = (): void => {
    if (!this.dragging) return;
    this.dragging = false;
    this.fit(this.lastPoints);
  };
}

/** A Color per palette name, made once (for switching a material's colour without allocating). */
export function colors<N extends ColorName>(kit: Kit, names: readonly N[]): Record<N, Color> {
  const out = {} as Record<N, Color>;
  for (const n of names) out[n] = kit.color(n);
  return out;
}
