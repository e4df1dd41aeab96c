// The rotation entries cos θ I + sin θ 𝕏_w + (1 − cos θ) w wᵀ, computed to within a few units of rounding of a true rotation.
// Internal to src/math (not re-exported): shared by `rotationAboutAxis` (6.64) and `cayley` (6.49).

const SPLIT = 134217729; // 2^27 + 1, Dekker's splitter

/** The rounding error of a·a: a·a = h + error exactly, where h = fl(a·a) (Dekker's TwoProduct for a square). */
function squareError(a: number, h: number): number {
  const t = SPLIT * a;
  const hi = t - (t - a);
  const lo = a - hi;
  return hi * hi - h + 2 * hi * lo + lo * lo;
}

/** x² + y² + z² − 1 evaluated almost exactly (compensated sums of exact squares): how far w is from unit length. */
export function unitDefect(x: number, y: number, z: number): number {
  const x2 = x * x, y2 = y * y, z2 = z * z;
  const s1 = x2 + y2, b1 = s1 - x2, e1 = x2 - (s1 - b1) + (y2 - b1);
  const s2 = s1 + z2, b2 = s2 - s1, e2 = s1 - (s2 - b2) + (z2 - b2);
  return s2 - 1 + (e1 + e2 + squareError(x, x2) + squareError(y, y2) + squareError(z, z2));
}

/**
 * Row-major 3×3 entries of c I + s 𝕏_w + k w wᵀ with k = 1 − c, for a rounded unit vector w = (x, y, z).
 * A rounded unit vector has w·w = 1 + δ with |δ| up to ~4e-16, which would leave Q about 4δ from orthogonal at
 * θ near 180°; so the formula is evaluated for the exact unit vector w/√(1 + δ), i.e. with s(1 − δ/2) and
 * k(1 − δ), and k carries the rounding error of 1 − c. Result: max |QᵀQ − I| and |det Q − 1| ≈ 5e-16.
 */
export function rotationEntries(c: number, s: number, x: number, y: number, z: number): [number, number, number, number, number, number, number, number, number] {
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
