// The figure-module contract: what src/scenes/<name>/figure.ts exports and what the framework gives it (types, and
// the identity helper defineFigure). No three at run time.
import type { PerspectiveCamera, Scene } from 'three';
import type { AnyState, Schema } from '../embed/schema.ts';
import type { Palette, ThemeName } from '../embed/palette.ts';
import type { Kit } from './kit.ts';

/** Where a state change came from (the framework uses it to throttle attribute reflection and announcements). */
export type Source = 'api' | 'attribute' | 'pointer' | 'keyboard' | 'control' | 'tick' | 'init';

/**
 * A draggable handle, declared statically so the keyboard works even with no WebGL.
 * - `sphere`: the tip of the unit vector `state[field]` on a sphere of `radius` (drag: ray ∩ sphere, else the
 *   nearest silhouette point; keys: ←/→ azimuth about y, ↑/↓ elevation, 5° steps, Shift 1°). The state keeps
 *   the unit vector.
 * - `free`: the tip of `state[field]` (any length); drag moves it in the camera-facing plane through the tip; keys:
 *   arrows as for `sphere` (length kept), PageUp/PageDown lengthen/shorten by 10 %.
 */
export interface HandleSpec {
  readonly id: string;
  readonly field: string;
  readonly kind: 'sphere' | 'free';
  /** Accessible name: "Tip of the axis v". */
  readonly label: string;
  /** Scene units: the sphere's radius for `sphere` (default 1); a length cap for `free` (default 4). */
  readonly radius?: number;
  /** `free` only: a longer vector (set by a slider, the URL or `setState`) has its knob at the tip shortened to
   * `radius`, where the figure draws its arrow (it says so), so the handle never leaves the stage. */
  readonly shortenBeyondRadius?: boolean;
  /** `sphere` only: directions a drag snaps to exactly when within 3° (e.g. ±y, to reach a special case). */
  readonly snapTo?: readonly (readonly [number, number, number])[];
}

export interface FigureDefinition<S extends AnyState = AnyState, D = unknown> {
  readonly schema: Schema;
  /** Every number the figure shows or applies, from src/math, for one state. Called once per state change. */
  derive(state: S): D;
  /** The state in words and numbers for the live region ("Axis v = (0.48, 0.60, 0.64), θ = 60°, …"). */
  describe(state: S, derived: D): string;
  /** The numbers panel and the controls: DOM only, no three. Built once the module loads; lives while connected. */
  panel(ctx: PanelContext<S>): FigurePanel<S, D>;
  /** The three.js scene: built when the figure nears the viewport, disposed when far or when the context is lost. */
  scene(ctx: SceneContext<S>): FigureScene<S, D>;
  /** Draggable handles (first = the one the arrow keys move when the 3-D view itself has focus). */
  readonly handles?: readonly HandleSpec[];
  /** The angle field that + and − change (5°, Shift 1°). */
  readonly angleField?: string;
  /** Animation while `state.playing` is true and the figure is visible: return the partial to apply, or null. */
  tick?(state: S, dtSeconds: number): Partial<Record<keyof S, unknown>> | null;
}

export interface PanelContext<S extends AnyState> {
  /** Empty container for matrices and checks; the controls and the panel together get
   *  schema.layout.reserve (≥ 560 px wide) / reserveNarrow as min-height. */
  readonly panel: HTMLElement;
  /** Empty container for sliders and buttons, above the panel. */
  readonly controls: HTMLElement;
  getState(): S;
  /** Same validation as el.setState; returns false (and shows the message) when refused. */
  setState(partial: Partial<Record<keyof S, unknown>>, source?: Source): boolean;
  /** Link panel → scene: light the arrow (and cells) with this key; null clears. */
  highlight(key: string | null): void;
}

export interface FigurePanel<S extends AnyState, D> {
  update(state: S, derived: D): void;
  /** Light the cells for a key (from a hover on an arrow, or on a cell). */
  highlight?(key: string | null): void;
}

export interface SceneContext<S extends AnyState> {
  readonly kit: Kit;
  readonly theme: ThemeName;
  readonly palette: Palette;
  getState(): S;
  setState(partial: Partial<Record<keyof S, unknown>>, source?: Source): boolean;
  /** Link scene → panel. Arrows made with kit.arrow(…, { key }) call this on hover by themselves. */
  highlight(key: string | null): void;
  /** Ask for one frame (coalesced). update() calls are followed by one automatically. */
  requestRender(): void;
}

export interface FigureScene<S extends AnyState, D> {
  readonly scene: Scene;
  /** Optional: the framework makes a default orbiting camera when absent. */
  readonly camera?: PerspectiveCamera;
  update(state: S, derived: D): void;
  highlight?(key: string | null): void;
  /** Free figure-specific resources; the kit frees what it made. */
  dispose?(): void;
}

/** How far a handle's vector may be dragged or lengthened: its `radius`, for `free` 4 when it has none. */
export function freeReach(spec: HandleSpec): number {
  return spec.radius ?? 4;
}

/** Whether a finger may be the pointer (the runtime then shows Turn view: until it is pressed, one finger scrolls the
 *  page, and the element's hint says to press it). */
export function coarsePointer(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(any-pointer: coarse)').matches;
}

/** A figure module's default export. */
export function defineFigure<S extends AnyState, D>(def: FigureDefinition<S, D>): FigureDefinition<S, D> {
  return def;
}
