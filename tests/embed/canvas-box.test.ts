// canvasBox (src/scenes/renderer.ts): where the page's one WebGL canvas goes. Expected boxes are worked out by hand
// from the rule in its comment; the properties are what the renderer relies on: the box holds every visible stage,
// its corner is on the device-pixel grid, and its size does not change while the page scrolls.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { canvasBox } from '../../src/scenes/renderer.ts';

const rect = (left: number, top: number, width: number, height: number) => ({ left, top, right: left + width, bottom: top + height });

describe('canvasBox', () => {
  it('one stage at 1 device pixel per px: its box floored at the corner, one pixel over its size rounded up', () => {
    // 1034.84375 → 1034; 380.140625 → ceil 381, + 1 = 382; 285.09375 → 286 + 1 = 287
    expect(canvasBox([rect(1034.84375, 121.796875, 380.140625, 285.09375)], 1, 1425, 900, 1)).toEqual({ left: 1034, top: 121, width: 382, height: 287 });
  });

  it('at 2 device pixels per px the corner and the size are on the half-pixel grid', () => {
    // left 2069.6875 → 2069 / 2; top 243.59375 → 243 / 2; width 760.28125 → 761 + 1 = 762 / 2; height 570.1875 → 571 + 1 = 572 / 2
    expect(canvasBox([rect(1034.84375, 121.796875, 380.140625, 285.09375)], 1, 1425, 900, 2)).toEqual({ left: 1034.5, top: 121.5, width: 381, height: 286 });
  });

  it('a stage partly above the viewport keeps its whole box (negative top)', () => {
    expect(canvasBox([rect(17, -33.265625, 286, 214.5)], 1, 320, 640, 2)).toEqual({ left: 17, top: -33.5, width: 286.5, height: 215 });
  });

  it('two stages: the union of their boxes', () => {
    // union: left 10, top 20, right 410, bottom 720 → width 400 + 1, height 700 + 1
    expect(canvasBox([rect(10, 20, 300, 200), rect(110, 520, 300, 200)], 2, 1000, 900, 1)).toEqual({ left: 10, top: 20, width: 401, height: 701 });
  });

  it('only the first n rectangles count', () => {
    expect(canvasBox([rect(10, 20, 300, 200), rect(5000, 5000, 10, 10)], 1, 1000, 900, 1)).toEqual({ left: 10, top: 20, width: 301, height: 201 });
  });

  it('a union wider or taller than the viewport, or none at all: the viewport', () => {
    expect(canvasBox([rect(0, -400, 300, 200), rect(0, 600, 300, 200)], 2, 1000, 900, 1)).toEqual({ left: 0, top: 0, width: 1000, height: 900 });
    expect(canvasBox([rect(-10, 0, 1000, 200)], 1, 1000, 900, 1)).toEqual({ left: 0, top: 0, width: 1000, height: 900 });
    expect(canvasBox([], 0, 800, 600, 2)).toEqual({ left: 0, top: 0, width: 800, height: 600 });
  });

  const coord = fc.integer({ min: -64_000, max: 64_000 }).map((k) => k / 64); // exact in binary: sums and products are too
  const size = fc.integer({ min: 64, max: 32_000 }).map((k) => k / 64);
  const stage = fc.record({ left: coord, top: coord, width: size, height: size }).map((s) => rect(s.left, s.top, s.width, s.height));
  const pr = fc.constantFrom(1, 1.5, 2);

  it('holds every stage, its corner on the device-pixel grid, less than two device pixels over the union (property)', () => {
    fc.assert(fc.property(fc.array(stage, { minLength: 1, maxLength: 3 }), pr, (stages, pr) => {
      const b = canvasBox(stages, stages.length, 1e6, 1e6, pr);
      const l = Math.min(...stages.map((s) => s.left)), t = Math.min(...stages.map((s) => s.top));
      const r = Math.max(...stages.map((s) => s.right)), bo = Math.max(...stages.map((s) => s.bottom));
      expect(b.left).toBeLessThanOrEqual(l);
      expect(b.top).toBeLessThanOrEqual(t);
      expect(b.left + b.width).toBeGreaterThanOrEqual(r);
      expect(b.top + b.height).toBeGreaterThanOrEqual(bo);
      expect(b.width - (r - l)).toBeLessThan(2 / pr + 1e-9);
      expect(b.height - (bo - t)).toBeLessThan(2 / pr + 1e-9);
      for (const v of [b.left, b.top, b.width, b.height]) expect(Math.abs(v * pr - Math.round(v * pr))).toBeLessThan(1e-9);
    }));
  });

  it('keeps its size when every stage moves by the same amount, fractions of a pixel included (the page scrolling; property)', () => {
    // Blink's boxes are in 1/64 px (LayoutUnit), so a scrolled stage's edges move by a multiple of 1/64 px
    fc.assert(fc.property(fc.array(stage, { minLength: 1, maxLength: 3 }), pr, coord, (stages, pr, dy) => {
      const a = canvasBox(stages, stages.length, 1e6, 1e6, pr);
      const moved = stages.map((s) => ({ left: s.left, right: s.right, top: s.top + dy, bottom: s.bottom + dy }));
      const b = canvasBox(moved, moved.length, 1e6, 1e6, pr);
      expect(b.width).toBe(a.width);
      expect(b.height).toBe(a.height);
    }));
  });
});
