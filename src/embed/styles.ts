// The figure's shadow-root styles: the host page's CSS does not reach in, and nothing here reaches out.
import { PALETTES, type Palette } from './palette.ts';

const vars = (p: Palette) =>
  Object.entries(p)
    .map(([k, v]) => `--${k}: ${v};`)
    .join(' ');

/** A handle's hit area, and the inset of the ring drawn round it when it is focused or dragged: the ring is
 *  HANDLE_PX − 2 × RING_INSET_PX across (src/scenes/runtime.ts keeps the labels off it). */
export const HANDLE_PX = 44;
export const RING_INSET_PX = 6;

export const STYLES = `
:host { display: block; margin: 1.5rem 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; text-align: start; }
:host([hidden]) { display: none; }
* { box-sizing: border-box; }
/* all: initial cuts every inherited property the host page sets on <tg-figure> (font-size, letter-spacing, white-space,
   text-transform, …) so a course theme's "* { … }" cannot reach the figure; the figure's own type is set again here. */
.fig { all: initial; display: block; box-sizing: border-box; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
  text-align: start; ${vars(PALETTES.light)} color-scheme: light; background: var(--bg); color: var(--fg);
  border: 1px solid var(--border); border-radius: 8px; overflow: hidden; container: fig / inline-size; --cell-w: 3.3em; }
.fig[data-theme="dark"] { ${vars(PALETTES.dark)} color-scheme: dark; }
.stage { position: relative; width: 100%; aspect-ratio: var(--aspect, 4 / 3); background: var(--stage);
  touch-action: pan-x pan-y pinch-zoom; user-select: none; -webkit-user-select: none; cursor: default; outline: none; }
/* The focus ring is drawn over the still and the view (both opaque pictures covering the stage). */
.stage:focus-visible::after { content: ""; position: absolute; inset: 0; border: 3px solid var(--accent); pointer-events: none; z-index: 4; }
.stage.orbit-on { touch-action: none; cursor: move; }
.still { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; }
.still ::slotted(*) { display: none; }
.still ::slotted(img), .still .own-still { display: block; width: 100%; height: 100%; object-fit: contain; }
/* The view goes over the still: empty (transparent) until its first picture, which is opaque; the still is hidden only
   a while after that picture was drawn (element.ts, COVER_MS), so the stage is never left empty between them. */
.stage.live.covered .still { visibility: hidden; }
.view { position: absolute; inset: 0; width: 100%; height: 100%; display: block; pointer-events: none; }
.stage:not(.live) .view { visibility: hidden; }
.overlay { position: absolute; inset: 0; pointer-events: none; z-index: 2; overflow: hidden; }
.handle { position: absolute; left: 0; top: 0; width: ${HANDLE_PX}px; height: ${HANDLE_PX}px; margin: ${-HANDLE_PX / 2}px 0 0 ${-HANDLE_PX / 2}px; border-radius: 50%;
  pointer-events: auto; touch-action: none; cursor: grab; outline: none; will-change: transform; }
.handle::after { content: ""; position: absolute; inset: 10px; border-radius: 50%; border: 2px dashed transparent; }
.handle:hover::after { border-color: var(--muted); }
.handle:focus-visible::after { border: 3px solid var(--accent); inset: ${RING_INSET_PX}px; }
/* While a handle is dragged its element stays where the drag began; the draw thread draws the ring at the knob. */
.handle.dragging::after { border-color: transparent; }
.handle.dragging { cursor: grabbing; }
.handle[hidden] { display: none; }
.tools { position: absolute; top: 6px; right: 6px; z-index: 3; display: flex; gap: 4px; }
.tools button { font: 12px/1 system-ui, sans-serif; padding: 5px 8px; }
.strip { min-height: 2.9em; max-height: 2.9em; overflow: hidden; padding: 0.3em 12px; font-size: 0.85em; line-height: 1.15;
  color: var(--muted); border-top: 1px solid var(--border); display: flex; align-items: center; gap: 0.5em; }
.strip .msg { display: -webkit-box; -webkit-line-clamp: 2; -webkit-box-orient: vertical; overflow: hidden; }
.strip.alert { color: var(--warn); font-weight: 600; }
.strip.alert::before { content: "⚠"; font-size: 1.2em; }
.strip.notice { color: var(--fg); }
/* A message longer than the strip's two lines: a "more" button at its end opens it (src/embed/strip.ts). */
.strip-box { position: relative; }
.strip-box.overflows .strip { padding-right: 5em; }
.strip-box .more { position: absolute; right: 8px; bottom: 5px; min-width: 44px; min-height: 24px; font-size: 0.8em; padding: 2px 8px; } /* a 24 px target at least */
.strip-box .more[hidden] { display: none; }
.strip-box.open .strip { max-height: none; }
.strip-box.open .msg { display: block; -webkit-line-clamp: none; }
.below { min-height: var(--reserve, 12em); border-top: 1px solid var(--border); }
.controls { display: flex; flex-wrap: wrap; gap: 0.4em 0.9em; align-items: center; padding: 0.45em 0.75em; min-height: 2.9em; }
.panel { padding: 0.5em 0.75em 0.75em; border-top: 1px solid var(--border); font-variant-numeric: tabular-nums; overflow-x: auto; }
.panel:empty, .controls:empty { display: none; }
button { font: inherit; font-size: 0.9em; white-space: nowrap; color: var(--fg); background: var(--stage); border: 1px solid var(--border);
  border-radius: 5px; padding: 0.3em 0.7em; cursor: pointer; min-height: 2em; }
button:hover { border-color: var(--accent); }
button:focus-visible, input:focus-visible { outline: 3px solid var(--accent); outline-offset: 1px; }
button[aria-pressed="true"], button[aria-checked="true"] { background: var(--accent); color: var(--bg); border-color: var(--accent); }
.toggle { min-width: 5.5em; }
.segmented { display: inline-flex; flex-wrap: wrap; gap: 0; row-gap: 3px; }
.segmented button { border-radius: 0; margin-left: -1px; }
.segmented button:first-child { border-radius: 5px 0 0 5px; margin-left: 0; }
.segmented button:last-child { border-radius: 0 5px 5px 0; }
.slider { display: inline-flex; align-items: center; gap: 0.5em; }
/* A 24 px target (WCAG 2.2's minimum, for fingers) round the 16 px control, in the same 16 px of the row. */
.slider input { width: 10em; height: 24px; margin-block: -4px; accent-color: var(--accent); }
.readout { display: inline-block; min-width: 3.2em; text-align: end; font-variant-numeric: tabular-nums; }
.m { font-family: Georgia, "Times New Roman", serif; font-style: italic; }
.m b { font-style: normal; }
.row { display: flex; flex-wrap: wrap; align-items: center; gap: 5.6px 9.6px; margin: 4px 0; } /* px, not rem: rem is the HOST page's root size */
.op { font-family: Georgia, serif; font-size: 1.1em; }
.matrix-wrap { display: inline-flex; align-items: center; gap: 0.3em; }
.matrix-caption { font-family: Georgia, "Times New Roman", serif; font-style: italic; white-space: nowrap; }
.matrix-caption b { font-style: normal; }
.matrix-stack { display: inline-flex; flex-direction: column; align-items: stretch; }
.bracket { position: relative; display: inline-block; padding: 1px 5px; }
.bracket::before, .bracket::after { content: ""; position: absolute; top: 0; bottom: 0; width: 5px; border: 1.5px solid var(--fg); }
.bracket::before { left: 0; border-right: 0; }
.bracket::after { right: 0; border-left: 0; }
/* A cell is --cell-w wide (the figure's look), or wider when the font needs it: --cell-ch is the widest number the
   matrix shows counted in widths of "0" (ch), the minus sign as 1.35 (DejaVu Sans, Linux's usual sans, draws "−" 1.32
   times as wide as "0"), plus the padding either side, so no number runs into its neighbour whatever the font. */
.matrix, .matrix-heads { --cell: max(var(--cell-w, 3.3em), calc(var(--cell-ch, 4.85) * 1ch + 2 * var(--cell-pad, 0.25em))); }
.matrix { display: block; font-size: 0.82em; line-height: 1.3; font-variant-numeric: tabular-nums; width: calc(var(--cols) * var(--cell)); height: calc(var(--rows) * 1.3em);
  contain: strict; }
.matrix > table { width: 100%; border-collapse: collapse; table-layout: fixed; } /* equal columns of --cell each */
.matrix td { padding: 0; border-radius: 2px; }
.matrix .num { display: block; height: 1.3em; padding: 0 var(--cell-pad, 0.25em); text-align: end; white-space: nowrap; overflow: hidden; }
.fixed { display: inline-block; height: 1.35em; line-height: 1.35; white-space: nowrap; contain: strict; overflow: hidden; vertical-align: bottom; }
/* While the figure's numbers stream, a fixed box's texts are painted into a canvas over it (painted-text.ts); the DOM
   text under it is kept for assistive technology, and not drawn. A strictly contained box is the canvas's containing block. */
.paint-canvas { display: none; position: absolute; left: 0; top: 0; width: 100%; height: 100%; pointer-events: none; }
.painted > .paint-canvas { display: block; }
.painted .num, .fixed.painted { -webkit-text-fill-color: transparent; }
.baseline { display: inline-block; width: 0; height: 0; vertical-align: baseline; } /* where the line's baseline is */
.matrix td.lit, .matrix-heads .lit { background: color-mix(in srgb, var(--highlight) 40%, transparent); }
.fig[data-theme="dark"] .matrix td.lit, .fig[data-theme="dark"] .matrix-heads .lit { background: color-mix(in srgb, var(--highlight) 20%, transparent); } /* AA for text on it */
.matrix-heads { display: grid; grid-template-columns: repeat(var(--cols), var(--cell)); padding: 0 5px; font-size: 0.82em; }
.matrix-heads .head { text-align: end; padding: 0 var(--cell-pad, 0.25em); font: italic 700 1em/1.2 Georgia, serif; }
.matrix-heads b { font-style: normal; }
.matrix-wrap.dim { color: var(--muted); } /* not opacity: faded numbers fell below AA contrast */
.matrix-wrap.current .bracket::before, .matrix-wrap.current .bracket::after { border-color: var(--accent); border-width: 2.5px; }
.matrix-wrap.current .matrix-caption { color: var(--accent); font-weight: 700; }
.key-t, .key-yxv { color: var(--t); } .key-u { color: var(--u); } .key-v { color: var(--v); }
.key-x { color: var(--x); } .key-y { color: var(--y); } .key-z { color: var(--z); }
.check { display: inline-block; white-space: nowrap; }
.check > .fixed, .check > .yes, .check > .no, .check > .cell { margin-left: 0.3em; }
.check .yes { color: var(--ok); font-weight: 700; }
.check .no { color: var(--warn); font-weight: 700; }
.cell { display: inline-block; text-align: start; font-variant-numeric: tabular-nums; }
.badge { display: inline-block; padding: 0.05em 0.5em; border-radius: 1em; border: 1px solid var(--border); font-size: 0.85em; white-space: nowrap; }
.badge.on { border-color: var(--warn); color: var(--warn); font-weight: 600; }
.sr-only { position: absolute !important; width: 1px; height: 1px; padding: 0; margin: -1px; overflow: hidden; clip: rect(0 0 0 0); white-space: nowrap; border: 0; }
@container fig (min-width: 560px) {
  .eq > :first-child { flex-basis: 100%; }
}
@container fig (max-width: 559px) {
  .below { min-height: var(--reserve-narrow, 18em); }
  .matrix, .matrix-heads { --cell-w: 3em; --cell-pad: 0.15em; } /* not on .fig: a container query cannot style its container */
  .row { gap: 0.3em 0.5em; }
  .matrix-wrap { flex-direction: column; align-items: flex-start; gap: 0; }
  .matrix, .matrix-heads { font-size: 0.74em; }
  .slider input { width: 7em; }
  .strip { font-size: 0.8em; }
}
@media (prefers-reduced-motion: reduce) { * { transition: none !important; animation: none !important; } }
`;
