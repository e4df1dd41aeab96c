// The figure kit: labelled axes, arrows, the unit sphere, a grid, the asymmetric "F", polylines and labels.
// Every placement matrix comes from src/math (frames, translations, scales) and goes through the adapter.
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  type Material,
  type Object3D,
} from 'three';
import { frameMatrix, length, multiply, orthonormalFrame, scale, translation, unitize, type Mat4, type Vec3 } from '../math/index.ts';
import { rgbBytes, type Palette } from '../embed/palette.ts';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { applyMatrix, toVector3 } from './adapter.ts';
import { measureLabel } from './draw/label-paint.ts';
import type { LabelPlacement, LabelRun, LabelStyle } from './draw/protocol.ts';

type ColorName = keyof Palette;

export interface ArrowOptions {
  color: ColorName;
  /** Text of the label at the tip (e.g. 't'); bold = vector notation. */
  label?: string;
  /** Hover key: hovering the arrow calls ctx.highlight(key); highlight(key) lights it. */
  key?: string;
  /** Shaft radius (scene units, default 0.022). */
  radius?: number;
  /** Render as a dashed/faint guide. */
  faint?: boolean;
}

/** An arrow from `from` along `vec`; its transforms come from math (orthonormalFrame → frameMatrix). */
export class Arrow {
  readonly object = new Group();
  readonly key: string | null;
  readonly label: Label | null;
  readonly from = new Vector3();
  readonly tip = new Vector3();
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  private readonly material: MeshLambertMaterial;
  private readonly baseEmissive = new Color(0, 0, 0);
  private readonly litEmissive: Color;
  shown = true;

  constructor(kit: Kit, o: ArrowOptions) {
    this.key = o.key ?? null;
    this.material = kit.track(new MeshLambertMaterial({ color: kit.color(o.color), transparent: !!o.faint, opacity: o.faint ? 0.45 : 1 }));
    this.litEmissive = kit.color('highlight').multiplyScalar(0.55);
    const r = o.radius ?? 0.022;
    this.shaft = new Mesh(kit.shaftGeometry(r), this.material);
    this.head = new Mesh(kit.headGeometry(r), this.material);
    for (const m of [this.object, this.shaft, this.head]) m.matrixAutoUpdate = false;
    this.object.add(this.shaft, this.head);
    this.label = o.label ? kit.label(o.label, o.color) : null;
  }

  /** Places the arrow: tail at `from`, pointing along `vec` (its length is the arrow's length). */
  set(from: Vec3, vec: Vec3): void {
    toVector3(from, this.from);
    this.tip.set(from[0] + vec[0], from[1] + vec[1], from[2] + vec[2]);
    this.place();
  }

  /** Hides or shows the arrow; shown again, it is where the last `set` put it (a `set` while hidden counts). */
  setShown(shown: boolean): void {
    this.shown = shown;
    this.place();
  }

  private place(): void {
    const from: Vec3 = [this.from.x, this.from.y, this.from.z];
    const vec: Vec3 = [this.tip.x - from[0], this.tip.y - from[1], this.tip.z - from[2]];
    const len = length(vec);
    const visible = len > 1e-9 && this.shown;
    this.object.visible = visible;
    if (this.label) this.label.visible = visible;
    if (!visible) return;
    const f = orthonormalFrame(vec);
    // R maps z to the arrow's direction (6.61); the shaft and head are built along +z.
    const place: Mat4 = multiply(translation(from[0], from[1], from[2]), frameMatrix(f.t, f.u, f.v));
    applyMatrix(this.object, place);
    const headLen = Math.min(0.12, len * 0.4);
    applyMatrix(this.shaft, scale(1, 1, len - headLen));
    applyMatrix(this.head, multiply(translation(0, 0, len - headLen), scale(1, 1, headLen)));
    if (this.label) {
      const u = unitize(vec);
      this.label.world.set(this.tip.x + u[0] * 0.2, this.tip.y + u[1] * 0.2, this.tip.z + u[2] * 0.2);
    }
  }

  setLit(lit: boolean): void {
    this.material.emissive.copy(lit ? this.litEmissive : this.baseEmissive);
    this.label?.setLit(lit);
  }
}

/** The labels' font: what their `.label` rule set when they were elements (src/scenes/draw/label-paint.ts keeps its look). */
export const LABEL_FONT = 'italic 700 15px/1 Georgia, "Times New Roman", serif';

/**
 * A label at the projection of `world`, drawn by the draw thread over the picture (src/scenes/draw/label-paint.ts):
 * a letter in the theme colour `color` on a translucent backdrop. Nothing in the page moves when it does.
 * Vector names are bold upright (the chapter's notation): 'v', "v′", 'v_yz' (subscript), 'y×v'; other text is as given.
 */
export class Label {
  readonly world = new Vector3();
  visible = true;
  /** Its size in CSS px, measured when its text or font changes. */
  width = 0;
  height = 0;
  private runs: LabelRun[] = [];
  private fontValue: string | ((stageWidth: number) => string) = LABEL_FONT;
  private resolvedFont = LABEL_FONT;
  private measured = false;
  /** No backdrop (a big sign standing on its own); padding and line pitch for multi-line labels. */
  backdrop = true;
  padX: number | undefined;
  padY: number | undefined;
  lineHeight: number | undefined;
  private colorName: ColorName;
  private lit = false;
  /** Where the framework placed it this frame (CSS px, its centre), and whether it is shown there. */
  private x = 0;
  private y = 0;
  private shown = false;
  private readonly palette: Palette;
  /** How it looked in the last frame drawn: the same object while nothing about its look changes. */
  private style: LabelStyle | null = null;
  /** Its backdrop's colour (the palette's stage colour at 78 %), made once rather than each frame. */
  private readonly backdropColor: string;

  constructor(palette: Palette, text: string, color: ColorName) {
    this.palette = palette;
    this.backdropColor = withAlpha(palette.stage, 0.78);
    this.colorName = color;
    this.setText(text);
  }

  /** The label's text, in the notation above. */
  setText(text: string): void {
    this.setRuns(parseLabel(text));
  }

  /** The label's text as runs (e.g. an italic R then a bold x). */
  setRuns(runs: LabelRun[]): void {
    if (sameRuns(runs, this.runs)) return;
    this.runs = runs.map((r) => ({ ...r })); // its own copy: a style sent to the draw thread must not change later
    this.measured = false;
  }

  get text(): string {
    return this.runs.map((r) => r.text).join('');
  }

  /** A CSS font for this label instead of the labels' own, or one chosen by the stage's width (CSS px). */
  set font(font: string | ((stageWidth: number) => string)) {
    if (font === this.fontValue) return;
    this.fontValue = font;
    this.measured = false;
  }

  get font(): string {
    return this.resolvedFont;
  }

  setColor(color: ColorName): void {
    this.colorName = color;
  }

  /** A palette colour as CSS (for a run of its own colour). */
  css(color: ColorName): string {
    return this.palette[color];
  }

  setLit(lit: boolean): void {
    this.lit = lit;
  }

  /** Measures its size when its text or font changed (the framework calls it before the frame's layout). */
  measure(stageWidth: number): void {
    const font = typeof this.fontValue === 'function' ? this.fontValue(stageWidth) : this.fontValue;
    if (this.measured && font === this.resolvedFont) return;
    this.resolvedFont = font;
    this.measured = true;
    const size = this.text.trim() ? measureLabel(measuringContext(), this.runs, font, this.shape()) : { width: 0, height: 0 };
    this.width = size.width;
    this.height = size.height;
  }

  /** Called by the framework each frame. */
  place(x: number, y: number, inFront: boolean): void {
    this.x = x;
    this.y = y;
    this.shown = this.visible && inFront && this.text.trim() !== '';
  }

  /** Where and how it is drawn this frame; null when it is not shown. Its style is the object of the last frame
   *  when nothing about its look has changed (the renderer sends the draw thread each style object once). */
  draw(): LabelPlacement | null {
    if (!this.shown) return null;
    const color = this.palette[this.colorName];
    const backdrop = this.backdrop ? this.backdropColor : null;
    const lit = this.lit ? this.palette.highlight : null;
    const s = this.style;
    if (!s || s.runs !== this.runs || s.font !== this.resolvedFont || s.color !== color || s.backdrop !== backdrop || s.lit !== lit ||
      s.padX !== this.padX || s.padY !== this.padY || s.lineHeight !== this.lineHeight) {
      this.style = { runs: this.runs, font: this.resolvedFont, color, backdrop, lit, ...this.shape() };
    }
    return { x: this.x, y: this.y, style: this.style! };
  }

  private shape(): { padX?: number; padY?: number; lineHeight?: number } {
    const out: { padX?: number; padY?: number; lineHeight?: number } = {};
    if (this.padX !== undefined) out.padX = this.padX;
    if (this.padY !== undefined) out.padY = this.padY;
    if (this.lineHeight !== undefined) out.lineHeight = this.lineHeight;
    return out;
  }

  /** Its box on the stage this frame (CSS px), or null when it is not shown: for tests. */
  box(): { text: string; left: number; top: number; width: number; height: number; lit: boolean } | null {
    if (!this.shown) return null;
    return { text: this.text, left: this.x - this.width / 2, top: this.y - this.height / 2, width: this.width, height: this.height, lit: this.lit };
  }
}

function parseLabel(text: string): LabelRun[] {
  const m = /^([a-z])(′?)(?:_(\w+))?$/.exec(text);
  const cross = /^([a-z])×([a-z])$/.exec(text);
  if (m) {
    const runs: LabelRun[] = [{ text: m[1]!, bold: true }];
    if (m[2]) runs.push({ text: m[2] });
    if (m[3]) runs.push({ text: m[3], sub: true });
    return runs;
  }
  if (cross) return [{ text: cross[1]!, bold: true }, { text: ' × ' }, { text: cross[2]!, bold: true }];
  return [{ text }];
}

function sameRuns(a: readonly LabelRun[], b: readonly LabelRun[]): boolean {
  return a.length === b.length && a.every((r, i) => {
    const q = b[i]!;
    return r.text === q.text && !!r.bold === !!q.bold && !!r.sub === !!q.sub && r.font === q.font && r.color === q.color && r.gap === q.gap && !!r.newline === !!q.newline;
  });
}

/** `#rrggbb` with an alpha, as CSS rgba() (CSS's color-mix(in srgb, c 78%, transparent)). */
function withAlpha(hex: string, alpha: number): string {
  const [r, g, b] = rgbBytes(hex);
  return `rgba(${r}, ${g}, ${b}, ${alpha})`;
}

let measurer: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D | null = null;
function measuringContext(): CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D {
  measurer ??= typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(1, 1).getContext('2d')! : document.createElement('canvas').getContext('2d')!;
  return measurer;
}

/** A line strip with a fixed-capacity buffer, rewritten in place (no allocation per update). */
export class Polyline {
  readonly object: Line;
  private readonly positions: Float32Array;
  private readonly attr: BufferAttribute;
  readonly capacity: number;

  constructor(kit: Kit, capacity: number, color: ColorName, opacity = 1) {
    this.capacity = capacity;
    this.positions = new Float32Array(capacity * 3);
    const g = kit.track(new BufferGeometry());
    this.attr = new BufferAttribute(this.positions, 3);
    g.setAttribute('position', this.attr);
    g.setDrawRange(0, 0);
    this.object = new Line(g, kit.track(new LineBasicMaterial({ color: kit.color(color), transparent: opacity < 1, opacity })));
    this.object.frustumCulled = false;
    this.object.matrixAutoUpdate = false;
  }

  /** Writes points (x0, y0, z0, x1, …) from a flat array or a list of Vec3. */
  set(points: ArrayLike<number> | readonly Vec3[]): void {
    let n = 0;
    if (points.length && Array.isArray(points[0])) {
      const list = points as readonly Vec3[];
      n = Math.min(list.length, this.capacity);
      for (let i = 0; i < n; i++) {
        this.positions[3 * i] = list[i][0];
        this.positions[3 * i + 1] = list[i][1];
        this.positions[3 * i + 2] = list[i][2];
      }
    } else {
      const flat = points as ArrayLike<number>;
      n = Math.min(Math.floor(flat.length / 3), this.capacity);
      for (let i = 0; i < 3 * n; i++) this.positions[i] = flat[i];
    }
    this.attr.needsUpdate = true;
    this.object.geometry.setDrawRange(0, n);
  }
}

/**
 * One kit per built scene: it creates three.js objects in the theme's colours, remembers every geometry, material
 * and label it made, and frees them all in dispose().
 */
export class Kit {
  readonly palette: Palette;
  readonly overlay: HTMLElement;
  readonly arrows: Arrow[] = [];
  readonly labels: Label[] = [];
  private readonly disposables: { dispose(): void }[] = [];
  private shaftGeo = new Map<number, BufferGeometry>();
  private headGeo = new Map<number, BufferGeometry>();

  constructor(palette: Palette, overlay: HTMLElement) {
    this.palette = palette;
    this.overlay = overlay;
  }

  color(name: ColorName): Color {
    return new Color(this.palette[name]);
  }

  track<T extends { dispose(): void }>(thing: T): T {
    this.disposables.push(thing);
    return thing;
  }

  /** A scene with the standard soft lighting. */
  scene(): Scene {
    const scene = new Scene();
    scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 4, 3);
    scene.add(sun);
    return scene;
  }

  /** The default camera: 30° field of view, looking at the origin (the framework orbits it). Its far plane, 400,
   *  lies past the longest vector any figure draws (Cayley's v reaches 173 at the end of its slider). */
  camera(): PerspectiveCamera {
    return new PerspectiveCamera(30, 4 / 3, 0.1, 400);
  }

  /** Shaft along +z from 0 to 1 (scaled along z by the arrow length). */
  shaftGeometry(r: number): BufferGeometry {
    let g = this.shaftGeo.get(r);
    if (!g) {
      g = this.track(new CylinderGeometry(r, r, 1, 12, 1));
      g.rotateX(Math.PI / 2).translate(0, 0, 0.5); // bake: three's cylinder is along y
      this.shaftGeo.set(r, g);
    }
    return g;
  }

  /** Cone along +z from 0 to 1 (scaled along z by the head length). */
  headGeometry(r: number): BufferGeometry {
    let g = this.headGeo.get(r);
    if (!g) {
      g = this.track(new ConeGeometry(r * 3, 1, 16, 1));
      g.rotateX(Math.PI / 2).translate(0, 0, 0.5);
      this.headGeo.set(r, g);
    }
    return g;
  }

  arrow(o: ArrowOptions): Arrow {
    const a = new Arrow(this, o);
    this.arrows.push(a);
    return a;
  }

  /** x, y, z arrows of `len` with bold labels (x red, y green, z blue; the labels tell them apart too). */
  axes(len = 1.35): Group {
    const g = new Group();
    g.matrixAutoUpdate = false;
    const dirs: [ColorName, Vec3][] = [['x', [len, 0, 0]], ['y', [0, len, 0]], ['z', [0, 0, len]]];
    for (const [name, vec] of dirs) {
      const a = this.arrow({ color: name, label: name, key: name, radius: 0.012 });
      a.set([0, 0, 0], vec);
      g.add(a.object);
    }
    // The negative half-axes, as thin lines.
    const neg = new Float32Array([0, 0, 0, -len, 0, 0, 0, 0, 0, 0, -len, 0, 0, 0, 0, 0, 0, -len]);
    const geo = this.track(new BufferGeometry());
    geo.setAttribute('position', new BufferAttribute(neg, 3));
    const line = new LineSegments(geo, this.track(new LineBasicMaterial({ color: this.color('muted'), transparent: true, opacity: 0.5 })));
    line.matrixAutoUpdate = false;
    g.add(line);
    return g;
  }

  /** The unit sphere (or radius r): a faint shell with the equator and two meridians. */
  unitSphere(r = 1): Group {
    const g = new Group();
    g.matrixAutoUpdate = false;
    const shell = new Mesh(
      this.track(new SphereGeometry(r, 32, 16)),
      this.track(new MeshBasicMaterial({ color: this.color('grid'), transparent: true, opacity: 0.1, depthWrite: false })),
    );
    shell.matrixAutoUpdate = false;
    shell.renderOrder = -1;
    const n = 96;
    const pts: number[] = [];
    const circle = (f: (c: number, s: number) => [number, number, number]) => {
      for (let i = 0; i < n; i++) {
        const a0 = (2 * Math.PI * i) / n, a1 = (2 * Math.PI * (i + 1)) / n;
        pts.push(...f(Math.cos(a0) * r, Math.sin(a0) * r), ...f(Math.cos(a1) * r, Math.sin(a1) * r));
      }
    };
    circle((c, s) => [c, 0, s]); // equator (xz-plane)
    circle((c, s) => [c, s, 0]); // xy-plane
    circle((c, s) => [0, c, s]); // yz-plane
    const geo = this.track(new BufferGeometry());
    geo.setAttribute('position', new BufferAttribute(new Float32Array(pts), 3));
    const rings = new LineSegments(geo, this.track(new LineBasicMaterial({ color: this.color('grid'), transparent: true, opacity: 0.8 })));
    rings.matrixAutoUpdate = false;
    g.add(shell, rings);
    return g;
  }

  /** A square grid in the xz-plane (y = 0), `size` wide with `divisions` cells. */
  grid(size = 3, divisions = 6): LineSegments {
    const pts: number[] = [];
    const h = size / 2;
    for (let i = 0; i <= divisions; i++) {
      const p = -h + (size * i) / divisions;
      pts.push(p, 0, -h, p, 0, h, -h, 0, p, h, 0, p);
    }
    const geo = this.track(new BufferGeometry());
    geo.setAttribute('position', new BufferAttribute(new Float32Array(pts), 3));
    const lines = new LineSegments(geo, this.track(new LineBasicMaterial({ color: this.color('grid'), transparent: true, opacity: 0.6 })));
    lines.matrixAutoUpdate = false;
    return lines;
  }

  /**
   * The asymmetric object: a block letter "F" in the plane z = 0 (its stem along +y, its arms along +x), `size`
   * tall, with its lower-left corner at `at`. Its handedness shows at a glance, so any rotation is visible.
   */
  letterF(o: { color?: ColorName; size?: number; at?: Vec3; ghost?: boolean } = {}): Mesh {
    const s = o.size ?? 0.5;
    const at = o.at ?? [0, 0, 0];
    const t = s * 0.2; // stroke
    const depth = s * 0.12;
    const mat = this.track(
      o.ghost
        ? new MeshBasicMaterial({ color: this.color(o.color ?? 'ghost'), transparent: true, opacity: 0.35, depthWrite: false })
        : new MeshLambertMaterial({ color: this.color(o.color ?? 'object') }),
    );
    const box = (w: number, hgt: number, x: number, y: number) => new BoxGeometry(w, hgt, depth).translate(at[0] + x + w / 2, at[1] + y + hgt / 2, at[2]);
    const parts = [
      box(t, s, 0, 0), // stem
      box(s * 0.65, t, t, s - t), // top arm
      box(s * 0.42, t, t, s * 0.45), // middle arm
    ];
    const geo = this.track(mergeGeometries(parts)); // one mesh, one draw call
    for (const p of parts) p.dispose();
    const m = new Mesh(geo, mat);
    m.matrixAutoUpdate = false;
    return m;
  }

  /** A small sphere (a point, a handle's knob). */
  dot(color: ColorName, r = 0.045): Mesh {
    const m = new Mesh(this.track(new SphereGeometry(r, 16, 10)), this.track(new MeshLambertMaterial({ color: this.color(color) })));
    m.matrixAutoUpdate = false;
    return m;
  }

  polyline(capacity: number, color: ColorName, opacity = 1): Polyline {
    return new Polyline(this, capacity, color, opacity);
  }

  /** A label drawn at a point (text in the theme colour `color`, AA contrast on the stage background). */
  label(text: string, color: ColorName = 'fg'): Label {
    const label = new Label(this.palette, text, color);
    this.labels.push(label);
    return label;
  }

  /** Lights every arrow whose key matches (null: none). */
  highlight(key: string | null): void {
    for (const a of this.arrows) if (a.key) a.setLit(a.key === key);
  }

  /** Places an object by a math matrix (same as the adapter's applyMatrix). */
  place(object: Object3D, m: Mat4): void {
    applyMatrix(object, m);
  }

  dispose(): void {
    for (const d of this.disposables) d.dispose();
    this.disposables.length = 0;
    this.labels.length = 0;
    this.arrows.length = 0;
  }
}

export type { Material };
