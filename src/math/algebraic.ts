// The algebraic way (6.59)–(6.64): the frame matrix R of ⟨t, u, v⟩ and R(θ, v) = R R(θ, z) Rᵀ, plus its closed form.
import { checkNumber, checkVec3, fail } from './errors.ts';
import type { Mat4, Vec3 } from './types.ts';
import { rotationZ } from './axis-rotations.ts';
import { orthonormalFrame } from './frame.ts';
import { multiply, transpose4 } from './mat4.ts';
import { rotationEntries4 } from './rodrigues.ts';
import { SC, sinCos } from './sincos.ts';
import { unitAxis } from './vec3.ts';

const FRAME_TOL = 1e-9;

/**
 * R = [[t u v 0], [0 0 0 1]] with t, u, v as its COLUMNS (6.60): R maps x, y, z to t, u, v (6.61), and
 * Rᵀ (rows t, u, v, (6.62)) maps t, u, v back to x, y, z (6.63). (The algebraic card's "Step 2" matrix, with
 * t, u, v as ROWS, is this Rᵀ.) Throws a RangeError unless ⟨t, u, v⟩ is orthonormal and right-handed
 * (t × u = v) within 1e-9 — so the source's left-handed (6.35) frame is refused.
 * @equation 6.60
 * @equation 6.61
 */
export function frameMatrix(t: Vec3, u: Vec3, v: Vec3): Mat4 {
  checkVec3('frameMatrix', 't', t);
  checkVec3('frameMatrix', 'u', u);
  checkVec3('frameMatrix', 'v', v);
  const tt = t[0] * t[0] + t[1] * t[1] + t[2] * t[2] - 1, uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - 1;
  const vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - 1, tu = t[0] * u[0] + t[1] * u[1] + t[2] * u[2];
  const uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2], vt = v[0] * t[0] + v[1] * t[1] + v[2] * t[2];
  if (!(Math.max(Math.abs(tt), Math.abs(uu), Math.abs(vv), Math.abs(tu), Math.abs(uv), Math.abs(vt)) <= FRAME_TOL)) {
    const checks: [string, number][] = [['t · t − 1', tt], ['u · u − 1', uu], ['v · v − 1', vv], ['t · u', tu], ['u · v', uv], ['v · t', vt]];
    const [what, e] = checks.find(([, x]) => !(Math.abs(x) <= FRAME_TOL)) as [string, number];
    fail('frameMatrix', '⟨t, u, v⟩', `must be orthonormal (${what} = ${e})`, [t, u, v].map((w) => `[${w.join(', ')}]`).join(' '));
  }
  const c0 = t[1] * u[2] - t[2] * u[1], c1 = t[2] * u[0] - t[0] * u[2], c2 = t[0] * u[1] - t[1] * u[0];
  const h = Math.max(Math.abs(c0 - v[0]), Math.abs(c1 - v[1]), Math.abs(c2 - v[2]));
  if (!(h <= FRAME_TOL)) fail('frameMatrix', '⟨t, u, v⟩', `must be right-handed (t × u = [${c0}, ${c1}, ${c2}] ≠ v)`, v);
  return [t[0], u[0], v[0], 0, t[1], u[1], v[1], 0, t[2], u[2], v[2], 0, 0, 0, 0, 1];
}

/**
 * R(φ) of the algebraic way, the rotation that takes v̂ to z: Rᵀ of (6.62), whose ROWS are the frame
 * t, u, v of `orthonormalFrame(v)` (the card's Step 2 matrix): Rᵀ [v 0]ᵀ = [z 0]ᵀ (6.63).
 * @equation 6.59
 * @equation 6.62
 * @equation 6.63
 */
export function alignToZAlgebraic(v: Vec3): Mat4 {
  unitAxis('alignToZAlgebraic', 'axis v', v);
  const f = orthonormalFrame(v);
  const { t, u } = f;
  const w = f.v;
  return [t[0], t[1], t[2], 0, u[0], u[1], u[2], 0, w[0], w[1], w[2], 0, 0, 0, 0, 1];
}

/**
 * R(θ, v) = R R(θ, z) Rᵀ (6.64), the chapter's construction, computed literally as two matrix products:
 * R = frameMatrix(t, u, v) of (6.59)/(6.60), R(θ, z) of (6.36). The readable reference for `rotationAboutAxis`.
 * (6.64) agrees with (6.52): R(φ) = Rᵀ. The card's R_V(θ) = Rᵀ R_z(θ) R is the same product, its R being
 * the transpose of (6.60)'s.
 * @equation 6.59
 * @equation 6.64
 */
export function rotationAboutAxisByFrames(theta: number, v: Vec3): Mat4 {
  checkNumber('rotationAboutAxisByFrames', 'angle θ', theta);
  unitAxis('rotationAboutAxisByFrames', 'axis v', v);
  const f = orthonormalFrame(v);
  const R = frameMatrix(f.t, f.u, f.v);
  return multiply(multiply(R, rotationZ(theta)), transpose4(R));
}

/**
 * R(θ, v), the rotation by θ about the axis v, counter-clockwise seen from further along +v (section 6.6).
 * It is (6.64) R R(θ, z) Rᵀ multiplied out: with R's columns t, u, v̂,
 *   R R(θ, z) Rᵀ = cos θ (t tᵀ + u uᵀ) + sin θ (u tᵀ − t uᵀ) + v̂ v̂ᵀ = cos θ I + sin θ 𝕏_v̂ + (1 − cos θ) v̂ v̂ᵀ
 * (Rodrigues' formula; t tᵀ + u uᵀ + v̂ v̂ᵀ = I and u tᵀ − t uᵀ = 𝕏_v̂ for a right-handed frame), so no frame is
 * needed. Tests prove it equal to `rotationAboutAxisByFrames` and to the geometric way.
 * v need not be unit: it is unitized without overflow or underflow (|v| from 1e-300 to 1e300), and the
 * formula is evaluated for the exactly unit axis (compensating the rounded unit vector's length), so
 * max |QᵀQ − I| and |det Q − 1| stay below 1e-15 (worst measured ≈ 7.5e-16; three.js and gl-matrix ≈ 1.8e-15).
 * Throws a RangeError for a zero, NaN or infinite axis or a non-finite angle.
 * @equation 6.52
 * @equation 6.64
 */
export function rotationAboutAxis(theta: number, v: Vec3): Mat4 {
  if (typeof theta !== 'number' || !(theta - theta === 0)) checkNumber('rotationAboutAxis', 'angle θ', theta);
  if (!Array.isArray(v) || v.length !== 3) unitAxis('rotationAboutAxis', 'axis v', v); // throws unless a valid typed array
  // The hot path, inlined: unitize (as `unitAxis`), then `rotationEntries4` (see rodrigues.ts for the compensation).
  let x = v[0], y = v[1], z = v[2];
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  const m = ax > ay ? (ax > az ? ax : az) : ay > az ? ay : az;
  if (!(m > 2 ** -500 && m < 2 ** 500 && ax === ax && ay === ay && az === az)) {
    // zero, NaN or infinite (throws), or extreme lengths (rescaled first)
    const w = unitAxis('rotationAboutAxis', 'axis v', v);
    sinCos(theta);
    return rotationEntries4(SC.cos, SC.sin, w[0], w[1], w[2]);
  }
  // 1/n then three products: the direction is the same as three divisions, the length is compensated below
  const r = 1 / Math.sqrt(x * x + y * y + z * z);
  x *= r;
  y *= r;
  z *= r;
  // d = w·w − 1, with the largest component L taken as (L − 1)(L + 1) so nothing cancels (see `unitDefect`)
  let d: number;
  if (m === ax) {
    const L = Math.abs(x);
    d = (L - 1) * (L + 1) + (y * y + z * z);
  } else if (m === ay) {
    const L = Math.abs(y);
    d = (L - 1) * (L + 1) + (x * x + z * z);
  } else {
    const L = Math.abs(z);
    d = (L - 1) * (L + 1) + (x * x + y * y);
  }
  sinCos(theta); // one argument reduction for both
  const c = SC.cos;
  let s = SC.sin;
  let k = 1 - c;
  const kErr = 1 - k - c;
  k = k - k * d + kErr;
  s = s - (s * d) / 2;
  const kx = k * x, ky = k * y, kz = k * z;
  const sx = s * x, sy = s * y, sz = s * z;
  const kxy = kx * y, kxz = kx * z, kyz = ky * z;
  return [c + kx * x, kxy - sz, kxz + sy, 0, kxy + sz, c + ky * y, kyz - sx, 0, kxz - sy, kyz + sx, c + kz * z, 0, 0, 0, 0, 1];
}
