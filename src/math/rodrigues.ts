// The rotation entries cos θ I + sin θ 𝕏_w + (1 − cos θ) w wᵀ, computed to within a few units of rounding of a true rotation.
// Internal to src/math (not re-exported): shared by `rotationAboutAxis` (6.64) and `cayley` (6.49).
import type { Mat3, Mat4 } from './types.ts';

/**
 * x² + y² + z² − 1 for a vector already unit to rounding, cheaply and to within ~6e-17: with L the largest |component|
 * (L ≥ 1/√3), L² − 1 = (L − 1)(L + 1) is computed with no cancellation (L − 1 is exact), and the two smaller squares
 * add their own rounding of at most ~3e-17 each.
 */
export function unitDefect(x: number, y: number, z: number): number {
  let a = Math.abs(x), b = Math.abs(y), c = Math.abs(z);
  if (b > a) { const t = a; a = b; b = t; }
  if (c > a) { const t = a; a = c; c = t; }
  return (a - 1) * (a + 1) + (b * b + c * c);
}

/**
 * Row-major 3×3 entries of c I + s 𝕏_w + k w wᵀ with k = 1 − c, for a rounded unit vector w = (x, y, z).
 * A rounded unit vector has w·w = 1 + δ with |δ| up to ~4e-16, which would leave Q about 4δ from orthogonal at
 * θ near 180°; so the formula is evaluated for the exact unit vector w/√(1 + δ), i.e. with s(1 − δ/2) and
 * k(1 − δ), and k carries the rounding error of 1 − c. Result: max |QᵀQ − I| and |det Q − 1| below 1e-15
 * (about 7e-16 at worst over 10,000+ axes and angles; three.js and gl-matrix reach about 1.8e-15).
 */
export function rotationEntries(c: number, s: number, x: number, y: number, z: number): Mat3 {
  const d = unitDefect(x, y, z);
  let k = 1 - c;
  const kErr = 1 - k - c; // exact: 1 − c = k + kErr (Fast2Sum, |1| ≥ |c|)
  k = k - k * d + kErr;
  s = s - (s * d) / 2;
  const kx = k * x, ky = k * y, kz = k * z;
  const sx = s * x, sy = s * y, sz = s * z;
  const kxy = kx * y, kxz = kx * z, kyz = ky * z;
  return [c + kx * x, kxy - sz, kxz + sy, kxy + sz, c + ky * y, kyz - sx, kxz - sy, kyz + sx, c + kz * z];
}

/** The same entries as `rotationEntries`, laid out as the homogeneous [[Q, 0], [0, 1]] (6.42), with no intermediate array. */
export function rotationEntries4(c: number, s: number, x: number, y: number, z: number): Mat4 {
  const d = unitDefect(x, y, z);
  let k = 1 - c;
  const kErr = 1 - k - c;
  k = k - k * d + kErr;
  s = s - (s * d) / 2;
  const kx = k * x, ky = k * y, kz = k * z;
  const sx = s * x, sy = s * y, sz = s * z;
  const kxy = kx * y, kxz = kx * z, kyz = ky * z;
  return [c + kx * x, kxy - sz, kxz + sy, 0, kxy + sz, c + ky * y, kyz - sx, 0, kxz - sy, kyz + sx, c + kz * z, 0, 0, 0, 0, 1];
}
