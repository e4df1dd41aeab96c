// separateLabels (src/scenes/label-layout.ts): labels that would cover one another move apart, the shortest way,
// and the earlier label keeps its place; keepInside: a label partly off the stage moves in whole. Expected places are
// worked out by hand from the rules in their comments.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { keepInside, separateLabels, type Bounds, type LabelBox } from '../../src/scenes/label-layout.ts';

const box = (x: number, y: number, w = 12, h = 17): LabelBox => ({ x, y, w, h });
const overlap = (a: LabelBox, b: LabelBox, gap: number) =>
  a.w > 0 && b.w > 0 && Math.abs(a.x - b.x) < (a.w + b.w) / 2 + gap - 1e-9 && Math.abs(a.y - b.y) < (a.h + b.h) / 2 + gap - 1e-9;

describe('separateLabels', () => {
  it('a label on top of an earlier one moves out along the shorter way, to the gap; the earlier one stays', () => {
    // 'u' at (240, 70), 'θ' at (246, 80), both 12 × 17, gap 2: x needs 12 + 2 − 6 = 8, y needs 17 + 2 − 10 = 9 → x, +8
    const b = [box(240, 70), box(246, 80)];
    separateLabels(b, 2);
    expect(b[0]).toEqual(box(240, 70));
    expect(b[1]).toEqual(box(254, 80));
  });

  it('moves up or left when it lies above or to the left, and along y when that is shorter', () => {
    // x needs 12 + 2 − 1 = 13, y needs 17 + 2 − 15 = 4 → y, upwards (it lies above): 100 − 15 − 4 = 81
    const b = [box(100, 100), box(99, 85)];
    separateLabels(b, 2);
    expect(b[1]).toEqual(box(99, 81));
  });

  it('leaves labels apart as they are, and ignores boxes of width 0 (hidden, or not measured yet)', () => {
    const apart = [box(0, 0), box(20, 0), box(0, 30)];
    separateLabels(apart, 3);
    expect(apart).toEqual([box(0, 0), box(20, 0), box(0, 30)]);
    const hidden = [box(0, 0, 0, 17), box(1, 1)];
    separateLabels(hidden, 2);
    expect(hidden[1]).toEqual(box(1, 1));
  });

  it('only the first n boxes take part', () => {
    const b = [box(0, 0), box(1, 1)];
    separateLabels(b, 1);
    expect(b[1]).toEqual(box(1, 1));
  });

  it('a label that would be pushed into another takes the nearest free place instead', () => {
    // #2 at (8, 0) between #0 at (0, 0) and #1 at (26, 0), all 12 × 17, gap 2 (14 px apart in x, 19 in y at least).
    // Touching #0: right (14, 0) overlaps #1; left (−14, 0) is free, 22 away; below (8, 19) free, 19 away; above (8, −19)
    // free, 19 (not nearer). Touching #1: right (40, 0) 32 away; left (12, 0) overlaps #0; below and above as before.
    const b = [box(0, 0), box(26, 0), box(8, 0)];
    separateLabels(b, 3);
    expect(b[2]).toEqual(box(8, 19));
  });

  it('when every side of the label it overlaps is taken, it goes beside another: the nearest free place', () => {
    // #5 at (1, 1) on #0 at (0, 0), whose four sides hold #1–#4. Touching #0: (14, 1), (−14, 1), (1, 19), (1, −19), all
    // taken. Free: right of #1 (28, 1), 27 away; left of #2 (−28, 1), 29; below #3 (1, 38), 37; above #4 (1, −38), 39.
    const b = [box(0, 0), box(14, 0), box(-14, 0), box(0, 19), box(0, -19), box(1, 1)];
    separateLabels(b, 6);
    expect(b.slice(0, 5)).toEqual([box(0, 0), box(14, 0), box(-14, 0), box(0, 19), box(0, -19)]);
    expect(b[5]).toEqual(box(28, 1));
  });

  const num = fc.integer({ min: -4000, max: 4000 }).map((k) => k / 16);
  const size = fc.integer({ min: 64, max: 640 }).map((k) => k / 16);
  const label = fc.record({ x: num, y: num, w: size, h: size });

  it('two labels never overlap afterwards, and the first never moves (property)', () => {
    fc.assert(fc.property(label, label, fc.constantFrom(0, 2, 4), (a, b, gap) => {
      const list = [{ ...a }, { ...b }];
      separateLabels(list, 2, gap);
      expect(list[0]).toEqual(a);
      expect(overlap(list[1]!, list[0]!, gap)).toBe(false);
      // it moved along one axis only, by no more than the two half sizes and the gap
      const dx = Math.abs(list[1]!.x - b.x), dy = Math.abs(list[1]!.y - b.y);
      expect(Math.min(dx, dy)).toBe(0);
      expect(Math.max(dx, dy)).toBeLessThanOrEqual(Math.max(a.w + b.w, a.h + b.h) / 2 + gap + 1e-9);
    }));
  });

  it('each label ends where it keeps clear of every earlier one, or where it started (property)', () => {
    fc.assert(fc.property(fc.array(label, { maxLength: 8 }), (list) => {
      const out = list.map((l) => ({ ...l }));
      separateLabels(out, out.length);
      for (let i = 0; i < out.length; i++) {
        const clear = out.slice(0, i).every((p) => !overlap(out[i]!, p, 2));
        const unmoved = out[i]!.x === list[i]!.x && out[i]!.y === list[i]!.y;
        expect(clear || unmoved, `label ${i}`).toBe(true);
        if (i === 0) expect(unmoved).toBe(true);
      }
    }));
  });
});

describe('keepInside, and separateLabels within the stage', () => {
  const stage: Bounds = { w: 100, h: 80, margin: 2 };
  const within = (a: LabelBox, b: Bounds) =>
    a.x - a.w / 2 >= b.margin - 1e-9 && a.x + a.w / 2 <= b.w - b.margin + 1e-9 && a.y - a.h / 2 >= b.margin - 1e-9 && a.y + a.h / 2 <= b.h - b.margin + 1e-9;

  it('moves a label cut by an edge in, to the margin; leaves one inside, one wholly off the stage, and hidden ones', () => {
    // 14 × 17 at (3, 40): its left edge at −4 → x = 2 + 7 = 9. At (96, 79): right edge 103 → 100 − 2 − 7 = 91; bottom
    // 87.5 → 80 − 2 − 8.5 = 69.5. At (50, 40): inside. At (−20, 40): wholly off (its right edge at −13). Width 0: hidden.
    const b = [box(3, 40, 14), box(96, 79, 14), box(50, 40, 14), box(-20, 40, 14), box(1, 1, 0)];
    keepInside(b, 0, b.length, stage);
    expect(b).toEqual([box(9, 40, 14), box(91, 69.5, 14), box(50, 40, 14), box(-20, 40, 14), box(1, 1, 0)]);
  });

  it('takes only boxes from … to, and centres a label wider than the stage', () => {
    const b = [box(3, 40, 14), box(3, 40, 140)];
    keepInside(b, 1, 2, stage);
    expect(b).toEqual([box(3, 40, 14), box(50, 40, 140)]);
  });

  it('a label moved apart near the edge takes the nearest place inside the stage, not one past the edge', () => {
    // Both 12 × 17, gap 2, the stage's x range for them [8, 92]. Right of the first: x = 104 (out); left: x = 76,
    // 16 away; below: y = 69, 17 away; above: y = 31, 21 away → (76, 52). Without the stage: the right, 12 away.
    const b = [box(90, 50), box(92, 52)];
    separateLabels(b, 2, 2, stage);
    expect(b[1]).toEqual(box(76, 52));
    const free = [box(90, 50), box(92, 52)];
    separateLabels(free, 2, 2);
    expect(free[1]).toEqual(box(104, 52));
  });

  const at = fc.integer({ min: -1600, max: 3200 }).map((k) => k / 16);
  const size = fc.integer({ min: 32, max: 480 }).map((k) => k / 16);
  const label = fc.record({ x: at, y: at, w: size, h: size });

  it('afterwards every label partly on the stage is wholly on it, and stays so when labels move apart (property)', () => {
    const big: Bounds = { w: 160, h: 120, margin: 2 };
    fc.assert(fc.property(fc.array(label, { maxLength: 6 }), (list) => {
      const out = list.map((l) => ({ ...l }));
      const seen = out.map((a) => a.x + a.w / 2 > 0 && a.x - a.w / 2 < big.w && a.y + a.h / 2 > 0 && a.y - a.h / 2 < big.h);
      keepInside(out, 0, out.length, big);
      out.forEach((a, i) => expect(seen[i] ? within(a, big) : a.x === list[i]!.x && a.y === list[i]!.y, `label ${i}`).toBe(true));
      separateLabels(out, out.length, 2, big);
      out.forEach((a, i) => expect(!seen[i] || within(a, big), `label ${i} after moving apart`).toBe(true));
    }));
  });
});
