// What the page says to the draw thread (a worker holding the page's one WebGL context) and what it answers.
// The page keeps the three.js scenes, the cameras, the picking and the label layout; each frame it flattens a view
// into draw items (src/scenes/draw/flatten.ts), packs them into one array (pack.ts) and sends them here. The draw
// thread renders them with its own small WebGL2 renderer (gl.ts), draws the labels and the drag ring over them
// (sprites.ts), and hands the picture to the figure's own canvas (transferred to it). So nothing in the page changes
// while a handle is dragged.
// The same code runs in the page when no worker can (src/scenes/draw/port.ts): the messages are then calls.

/** What the reader is told when there is no WebGL at all. */
export const NO_WEBGL = 'this browser could not start WebGL (it may be turned off, or the graphics driver is blocked).';

/** What the reader is told when the draw code itself would not start (its worker did not load, a shader failed). */
export function startFailure(error: unknown): string {
  return `the 3-D renderer failed to start (${String((error as Error)?.message ?? error).slice(0, 100)}).`;
}

/** Draw modes (WebGL's own numbers). */
export const TRIANGLES = 4;
export const LINES = 1;
export const LINE_LOOP = 2;
export const LINE_STRIP = 3;
export type DrawMode = typeof TRIANGLES | typeof LINES | typeof LINE_LOOP | typeof LINE_STRIP;

/** Faces drawn: three's FrontSide, BackSide, DoubleSide. */
export type Side = 0 | 1 | 2;

/** A geometry's vertices, sent once (and again when its arrays change). */
export interface GeometryData {
  id: number;
  position: Float32Array;
  /** Per-vertex normals (lit meshes only). */
  normal?: Float32Array;
  index?: Uint16Array | Uint32Array;
}

export interface MaterialState {
  /** 0 unlit (three's MeshBasicMaterial, LineBasicMaterial), 1 Lambert (MeshLambertMaterial). */
  lit: 0 | 1;
  /** Linear-light RGB (three's Color after ColorManagement), 0–1. */
  color: [number, number, number];
  /** Linear-light RGB added after lighting (lit materials; [0, 0, 0] otherwise). */
  emissive: [number, number, number];
  opacity: number;
  transparent: boolean;
  depthTest: boolean;
  depthWrite: boolean;
  side: Side;
}

/** One draw call, in the order three.js would make it (opaque front to back, then transparent back to front). */
export interface DrawItem {
  geometry: number;
  mode: DrawMode;
  /** First vertex (or index) and how many: the geometry's draw range. */
  start: number;
  count: number;
  /** Offset of its model (world) matrix, column-major, in ViewFrame.matrices (in floats, a multiple of 16). */
  matrix: number;
  material: MaterialState;
}

/** A run of a label's text in one style. */
export interface LabelRun {
  text: string;
  /** Upright bold (a vector's name) rather than the label's own style. */
  bold?: boolean;
  /** A subscript: smaller, lowered. */
  sub?: boolean;
  /** Its own CSS font (used as given) and colour, instead of the label's. */
  font?: string;
  color?: string;
  /** Space before it, px. */
  gap?: number;
  /** It begins a new line (lines are centred, `LabelDraw.lineHeight` apart). */
  newline?: boolean;
}

/** How a label looks: its text and the rest of its style, everything but where it is. The page sends each style
 *  once and then names it by a number (label-styles.ts). */
export interface LabelStyle {
  runs: LabelRun[];
  /** The CSS font of the label (the figure's `.label` font unless the figure set its own). */
  font: string;
  /** CSS colours: text, backdrop, and the outline drawn when the label is lit (null: not lit). */
  color: string;
  backdrop: string | null;
  lit: string | null;
  /** Multi-line labels: px from one baseline to the next (default: the font size). */
  lineHeight?: number;
  /** Padding, px (default 3 across, 1 down: the `.label` rule). */
  padX?: number;
  padY?: number;
}

/** A label drawn over the picture: a rounded backdrop and its text, centred at (x, y) in CSS px. */
export interface LabelDraw extends LabelStyle {
  x: number;
  y: number;
  /** Its style as a string, made once per style by the draw thread (label-styles.ts styleKey): its texture's name. */
  key: string;
}

/** A label as a figure places it each frame: where, and a style object it keeps while the label looks the same. */
export interface LabelPlacement {
  x: number;
  y: number;
  style: LabelStyle;
}

/** A style the draw thread has not been told yet, with the number frames name it by. */
export interface LabelStyleDef {
  id: number;
  style: LabelStyle;
}

/** The ring round a handle being dragged (in CSS px): the ring `.handle:focus-visible::after` draws at rest. */
export interface RingDraw {
  x: number;
  y: number;
  /** Outer radius and stroke width, CSS px. */
  radius: number;
  width: number;
  color: string;
}

export interface ViewFrame {
  id: number;
  /** The figure canvas's size in CSS px and device pixels per CSS px (its buffer is round(w·pr) × round(h·pr)). */
  width: number;
  height: number;
  pixelRatio: number;
  /** The stage's colour (sRGB, 0–1): the picture is opaque, cleared to it, so that it covers the still under it the
   *  moment the browser shows it, whenever that is (the still is hidden only later: src/embed/element.ts). */
  background: [number, number, number];
  /** Camera: view matrix (world → camera) at 0, projection at 16; then the items' model matrices. */
  matrices: Float32Array;
  /** Ambient light (colour × intensity, linear), and one directional light: unit direction toward the light (world) and colour × intensity. */
  ambient: [number, number, number];
  lightDirection: [number, number, number];
  lightColor: [number, number, number];
  items: DrawItem[];
  labels: LabelDraw[];
  rings: RingDraw[];
}

/** A ViewFrame as sent: its camera, lights and items packed in one array (src/scenes/draw/pack.ts), and its labels as
 *  x, y and style number, three numbers a label (label-styles.ts). */
export type PackedView = Omit<ViewFrame, 'matrices' | 'ambient' | 'lightDirection' | 'lightColor' | 'items' | 'labels'> & { data: Float32Array; labels: Float64Array };

export type ToDraw =
  /** A figure's canvas (transferred when in a worker). Sent before its first frame. */
  | { type: 'view'; id: number; canvas: OffscreenCanvas | HTMLCanvasElement }
  /** The figure is gone: forget its canvas; or, with `keepPicture`, draw it no more but keep its canvas (and so its
   *  last picture) until a second 'drop-view' (a figure rebuilt in another theme shows it until the new view draws). */
  | { type: 'drop-view'; id: number; keepPicture?: boolean }
  /** New or changed geometries, geometries no longer used, label styles not sent before (after forgetting all those
   *  sent before, when `resetStyles`), and the views to draw now. */
  | { type: 'frame'; geometries: GeometryData[]; drop: number[]; styles: LabelStyleDef[]; resetStyles: boolean; views: PackedView[] }
  /** Tests: lose the context (WEBGL_lose_context), or restore it. */
  | { type: 'lose' }
  | { type: 'restore' }
  /** Tests and benches: answered by a 'stats' message. */
  | { type: 'stats' };

export interface DrawStats {
  /** WebGL contexts the draw thread created, and how many of them it saw lost. */
  created: number;
  lost: number;
  /** Draws that drew at least one view (frames posted close together are drawn once, the latest of each view). */
  frames: number;
  /** Milliseconds spent drawing the last frame (GL, copy and labels). */
  lastMs: number;
  /** Whether the GL is a software rasterizer, and the pixel ratio the last view was drawn with (src/scenes/draw/pace.ts:
   *  lower than the page's while a view moves on a software rasterizer). */
  software: boolean;
  lastPixelRatio: number;
}

export type FromDraw =
  /** The context is made (answer to the first message). */
  | { type: 'ready' }
  /** No context could be made: why, in words for the reader. */
  | { type: 'failed'; reason: string }
  | { type: 'lost' }
  | { type: 'restored' }
  /** These views have their first picture (on their canvases, handed over): each is told once. */
  | { type: 'drawn'; ids: number[] }
  | ({ type: 'stats' } & DrawStats);
