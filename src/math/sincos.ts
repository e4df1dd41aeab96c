// sin θ and cos θ from ONE argument reduction (fdlibm/musl kernels): the hot path of R(θ, v) needs both, and
// Math.sin + Math.cos reduce θ twice. Internal to src/math (not re-exported); results land in the private-ish
// scratch object `SC` (no allocation). Accuracy: within 1 ulp of the true values, like Math.sin and Math.cos
// (tests check it against them); |θ| ≥ 2^20·π/2 falls back to Math.sin / Math.cos.

/** Where `sinCos` leaves its results (read them right after the call). */
export const SC = { sin: 0, cos: 1 };

const INV_PIO2 = 6.36619772367581382433e-1; // 2/π
const PIO2_1 = 1.57079632673412561417; // first 33 bits of π/2
const PIO2_1T = 6.07710050650619224932e-11; // π/2 − PIO2_1
const PIO2_2 = 6.07710050630396597660e-11; // second 33 bits
const PIO2_2T = 2.02226624879595063154e-21; // π/2 − (PIO2_1 + PIO2_2)
const PIO2_3 = 2.02226624871116645580e-21; // third 33 bits
const PIO2_3T = 8.47842766036889956997e-32; // π/2 − (PIO2_1 + PIO2_2 + PIO2_3)
const TO_INT = 1.5 / Number.EPSILON; // adding and subtracting it rounds to the nearest integer
const MEDIUM = 2 ** 20 * PIO2_1; // beyond this, three 33-bit pieces of π/2 no longer reduce exactly
const PIO4 = 0.785398163397448279;

const S1 = -1.66666666666666324348e-1, S2 = 8.33333333332248946124e-3, S3 = -1.98412698298579493134e-4;
const S4 = 2.75573137070700676789e-6, S5 = -2.50507602534068634195e-8, S6 = 1.58969099521155010221e-10;
const C1 = 4.16666666666666019037e-2, C2 = -1.38888888888741095749e-3, C3 = 2.48015872894767294178e-5;
const C4 = -2.75573143513906633035e-7, C5 = 2.08757232129817482790e-9, C6 = -1.13596475577881948265e-11;

/** sin(x + y) for |x + y| ≤ π/4, y the tail of the reduced argument (musl __sin with iy = 1). */
function kernelSin(x: number, y: number): number {
  const z = x * x, w = z * z;
  const r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const v = z * x;
  return x - (z * (0.5 * y - v * r) - y - v * S1);
}

/** cos(x + y) for |x + y| ≤ π/4 (musl __cos). */
function kernelCos(x: number, y: number): number {
  const z = x * x, w = z * z;
  const r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const hz = 0.5 * z;
  const u = 1 - hz;
  return u + (1 - u - hz + (z * r - x * y));
}

/** Sets SC.sin = sin θ and SC.cos = cos θ for a finite θ. */
export function sinCos(theta: number): void {
  const ax = Math.abs(theta);
  if (ax <= PIO4) {
    SC.sin = kernelSin(theta, 0);
    SC.cos = kernelCos(theta, 0);
    return;
  }
  if (!(ax < MEDIUM)) {
    SC.sin = Math.sin(theta);
    SC.cos = Math.cos(theta);
    return;
  }
  // θ = n·π/2 + (y0 + y1), |y0 + y1| ≤ π/4, with up to three rounds of Cody–Waite reduction (musl __rem_pio2).
  const fn = theta * INV_PIO2 + TO_INT - TO_INT;
  const n = fn & 3; // fn is an integer below 2^21, so the bit pattern gives n mod 4 (also for negative fn)
  let r = theta - fn * PIO2_1;
  let w = fn * PIO2_1T;
  let y0 = r - w;
  if (Math.abs(y0) < ax * 2 ** -15) {
    // cancellation: a second round (good to ~118 bits)
    let t = r;
    w = fn * PIO2_2;
    r = t - w;
    w = fn * PIO2_2T - (t - r - w);
    y0 = r - w;
    if (Math.abs(y0) < ax * 2 ** -48) {
      // a third round (good to ~151 bits: every double below 2^20·π/2)
      t = r;
      w = fn * PIO2_3;
      r = t - w;
      w = fn * PIO2_3T - (t - r - w);
      y0 = r - w;
    }
  }
  const y1 = r - y0 - w;
  const s = kernelSin(y0, y1), c = kernelCos(y0, y1);
  switch (n) {
    case 0: SC.sin = s; SC.cos = c; break;
    case 1: SC.sin = c; SC.cos = -s; break;
    case 2: SC.sin = -s; SC.cos = -c; break;
    default: SC.sin = -c; SC.cos = s; break;
  }
}
