// Colour contrast of the figure palette (src/embed/palette.ts) and the shadow-root styles (src/embed/styles.ts), in
// both themes, computed with the WCAG 2.1 relative-luminance formula. axe checks what is on screen in the states the
// page tests reach; this checks every colour pair the styles can produce, including hover-only ones (lit cells).
import { describe, expect, it } from 'vitest';
import { PALETTES, type Palette, type ThemeName } from '../../src/embed/palette.ts';
import { STYLES } from '../../src/embed/styles.ts';

type RGB = readonly [number, number, number];
const rgb = (hex: string): RGB => {
  const m = /^#([0-9a-f]{6})$/i.exec(hex);
  if (!m) throw new Error(`not a #rrggbb colour: ${hex}`);
  const n = parseInt(m[1]!, 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
};
const luminance = ([r, g, b]: RGB) => {
  const f = (v: number) => ((v /= 255) <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
  return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
};
export const contrast = (a: RGB, b: RGB) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (hi + 0.05) / (lo + 0.05);
};
/** color-mix(in srgb, a p%, b) — and a p% over an opaque b for `color-mix(…, transparent)` on a background. */
const mix = (a: RGB, b: RGB, p: number): RGB => [a[0] * p + b[0] * (1 - p), a[1] * p + b[1] * (1 - p), a[2] * p + b[2] * (1 - p)];

const THEMES = Object.keys(PALETTES) as ThemeName[];
/** Colours used for text: body text, messages, checks, key letters (x y z t u v a b c) and the 3-D labels (which sit
 * on a backing of the view colour, .label in styles.ts). */
const TEXT: (keyof Palette)[] = ['fg', 'muted', 'accent', 'warn', 'ok', 'x', 'y', 'z', 't', 'u', 'v', 'a', 'b', 'c'];
/** Colours that draw the arrows, the handle knob and the focus ring: graphical objects and states (1.4.11). */
const GRAPHIC: (keyof Palette)[] = ['accent', 'x', 'y', 'z', 't', 'u', 'v', 'a', 'b', 'c'];

describe.each(THEMES)('%s palette', (theme) => {
  const p = PALETTES[theme];

  it('text colours meet AA (4.5:1) on the panel and on the 3-D view background', () => {
    const low: string[] = [];
    for (const k of TEXT) for (const bg of ['bg', 'stage'] as const) {
      const c = contrast(rgb(p[k]), rgb(p[bg]));
      if (c < 4.5) low.push(`${k} ${p[k]} on ${bg} ${p[bg]}: ${c.toFixed(2)}`);
    }
    expect(low).toEqual([]);
  });

  it('arrows, the handle and the focus ring meet 3:1 against the 3-D view', () => {
    for (const k of GRAPHIC) expect(contrast(rgb(p[k]), rgb(p.stage)), k).toBeGreaterThanOrEqual(3);
  });

  it('a pressed button (background accent, text bg) meets AA', () => {
    expect(contrast(rgb(p.bg), rgb(p.accent))).toBeGreaterThanOrEqual(4.5);
  });

  it('lit matrix cells (hovering a column or an arrow): the numbers and the column letters meet AA', () => {
    // The mix in effect for this theme: a rule under .fig[data-theme="dark"] wins over the plain one.
    const plain = /(?:^|\n)\.matrix td\.lit[^{]*\{ background: color-mix\(in srgb, var\(--highlight\) (\d+)%, transparent\)/.exec(STYLES);
    const themed = new RegExp(`\\.fig\\[data-theme="${theme}"\\] \\.matrix td\\.lit[^{]*\\{ background: color-mix\\(in srgb, var\\(--highlight\\) (\\d+)%, transparent\\)`).exec(STYLES);
    const pct = Number((themed ?? plain)?.[1] ?? NaN);
    expect(pct, 'found the lit-cell rule in styles.ts').toBeGreaterThan(0);
    const lit = mix(rgb(p.highlight), rgb(p.bg), pct / 100);
    for (const k of ['fg', 't', 'u', 'v'] as const) expect(contrast(rgb(p[k]), lit), `${k} on a lit cell (${pct}%)`).toBeGreaterThanOrEqual(4.5);
  });

  it('a dimmed matrix (a step not reached yet) keeps its numbers at AA', () => {
    const rule = /\.matrix-wrap\.dim \{([^}]*)\}/.exec(STYLES)?.[1] ?? '';
    const opacity = Number(/opacity:\s*([\d.]+)/.exec(rule)?.[1] ?? 1);
    const colour = /color:\s*var\(--(\w+)\)/.exec(rule)?.[1] as keyof Palette | undefined;
    const text = rgb(p[colour ?? 'fg']);
    expect(contrast(mix(text, rgb(p.bg), opacity), rgb(p.bg))).toBeGreaterThanOrEqual(4.5);
  });
});
