// separateLabels (src/scenes/label-layout.ts): labels that would cover one another move apart, the shortest way,
// and the earlier label keeps its place. Expected places are worked out by hand from the rule in its comment.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { separateLabels, type LabelBox } from '../../src/scenes/label-layout.ts';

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
