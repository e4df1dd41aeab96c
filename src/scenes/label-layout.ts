// Labels that would cover one another are moved apart on the screen. In a small stage (a phone, the chapter's side
// column) two arrow tips, or a tip and the θ beside its arc, come within a label's size of each other, and a label's
// backdrop then hides the other one's letter. Each label, in the order the figure made it, keeps its place unless it
// overlaps one placed before it. Then it takes the nearest free place among those that touch a side of an earlier
// label (moving along x or along y only); if none is free, it stays. Pure and allocation-free: it runs on every frame
// of a drag, for a handful of labels.
//
// A label near the stage's edge is moved in so that none of it is cut off (keepInside), and a label moved apart
// takes only places inside the stage when it is given the stage's size.

/** A label's box on the screen: its centre and its size, in CSS px. A box of width 0 is not shown (or not measured). */
export interface LabelBox {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Whether box i centred at (x, y) keeps `gap` px from every shown box before it. */
function isFree(boxes: readonly LabelBox[], i: number, x: number, y: number, gap: number): boolean {
  const a = boxes[i]!;
  for (let j = 0; j < i; j++) {
    const b = boxes[j]!;
    if (b.w > 0 && Math.abs(x - b.x) < (a.w + b.w) / 2 + gap - 1e-9 && Math.abs(y - b.y) < (a.h + b.h) / 2 + gap - 1e-9) return false;
  }
  return true;
}

/** The stage's size (CSS px), and how far inside its edges a label keeps. */
export interface Bounds {
  w: number;
  h: number;
  margin: number;
}

/** Whether a box of size (bw, bh) centred at (x, y) lies inside the bounds. */
function inside(b: Bounds | undefined, x: number, y: number, bw: number, bh: number): boolean {
  return !b || (x - bw / 2 >= b.margin - 1e-9 && x + bw / 2 <= b.w - b.margin + 1e-9 && y - bh / 2 >= b.margin - 1e-9 && y + bh / 2 <= b.h - b.margin + 1e-9);
}

/** Where a coordinate goes so that a box of half-size `half` lies within [lo, hi] (centred when it cannot fit). */
function clampCentre(c: number, half: number, lo: number, hi: number): number {
  if (hi - lo < 2 * half) return (lo + hi) / 2;
  return Math.min(hi - half, Math.max(lo + half, c));
}

/**
 * Moves each shown box of boxes[from … to) that is at least partly on the stage until all of it is, `margin` px
 * inside the edges: a label by a point near the edge is read whole, beside its point. A box wholly off the stage
 * (its point is far outside) stays where it is, unseen.
 */
export function keepInside(boxes: LabelBox[], from: number, to: number, b: Bounds): void {
  for (let i = from; i < to; i++) {
    const a = boxes[i]!;
    if (!(a.w > 0)) continue;
    const seen = a.x + a.w / 2 > 0 && a.x - a.w / 2 < b.w && a.y + a.h / 2 > 0 && a.y - a.h / 2 < b.h;
    if (!seen) continue;
    a.x = clampCentre(a.x, a.w / 2, b.margin, b.w - b.margin);
    a.y = clampCentre(a.y, a.h / 2, b.margin, b.h - b.margin);
  }
}

/**
 * Moves the first `n` boxes (their x and y) so that each keeps at least `gap` px from every earlier one, where a
 * free place touching an earlier box exists. The first box never moves; nor does a box that is free where it is.
 * Given `bounds`, a box that moves takes only places inside them.
 */
export function separateLabels(boxes: LabelBox[], n: number, gap = 2, bounds?: Bounds): void {
  for (let i = 1; i < n; i++) {
    const a = boxes[i]!;
    if (!(a.w > 0)) continue;
    const x0 = a.x, y0 = a.y;
    if (isFree(boxes, i, x0, y0, gap)) continue;
    let best = Infinity, bx = x0, by = y0;
    for (let j = 0; j < i; j++) {
      const b = boxes[j]!;
      if (!(b.w > 0)) continue;
      const sx = (a.w + b.w) / 2 + gap, sy = (a.h + b.h) / 2 + gap;
      for (let k = 0; k < 4; k++) { // the places touching b on its right, left, lower and upper side
        const x = k === 0 ? b.x + sx : k === 1 ? b.x - sx : x0;
        const y = k === 2 ? b.y + sy : k === 3 ? b.y - sy : y0;
        const d = Math.abs(x - x0) + Math.abs(y - y0); // one of the two is 0
        if (d < best && inside(bounds, x, y, a.w, a.h) && isFree(boxes, i, x, y, gap)) {
          best = d;
          bx = x;
          by = y;
        }
      }
    }
    a.x = bx;
    a.y = by;
  }
}
