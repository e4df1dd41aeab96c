// Cayley's formula (6.49), its angle (6.50) and its inverse, corrected from (6.51): rotations from skew-symmetric matrices.
import { checkMat3, checkNumber, checkVec3, fail } from './errors.ts';
import type { Mat3, Vec3 } from './types.ts';
import { rotationError } from './rotation-properties.ts';
import { rotationEntries } from './rodrigues.ts';
import { safeNorm, unitAxis } from './vec3.ts';

/**
 * Q(θ, v) = (I + 𝕏_v)(I − 𝕏_v)⁻¹ (6.49), 𝕏_v the cross-product matrix of (6.48): the rotation about v̂ = v/‖v‖,
 * counter-clockwise seen from +v (the right-hand rule, like (6.36)), by θ = 2·atan‖v‖ (6.50).
 * Any finite v, including 0 (→ I). The inverse (I − 𝕏_v)⁻¹ always exists (det(I − 𝕏_v) = 1 + v·v).
 *
 * Evaluated in the equivalent closed form Q = I + 2(𝕏_v + 𝕏_v²)/(1 + v·v) = cos θ I + sin θ 𝕏_v̂ + (1 − cos θ) v̂v̂ᵀ
 * with sin θ = 2‖v‖/(1 + ‖v‖²) and cos θ = (1 − ‖v‖²)/(1 + ‖v‖²) computed without overflow, so ‖v‖ up to 1e300
 * (θ → 180°) and down to 1e-300 stay accurate; the tests check it against the literal product and inverse.
 * @equation 6.49
 */
export function cayley(v: Vec3): Mat3 {
  checkVec3('cayley', 'v', v);
  const n = safeNorm(v[0], v[1], v[2]);
  if (n === 0) return [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const w = unitAxis('cayley', 'v', v);
  let sin: number, cos: number;
  if (n <= 1) {
    const n2 = n * n, d = 1 + n2;
    sin = (2 * n) / d;
    cos = (1 - n2) / d;
  } else {
    const r = 1 / n; // 1/n and 1/n² cannot overflow
    const r2 = r * r, d = r2 + 1;
    sin = (2 * r) / d;
    cos = (r2 - 1) / d;
  }
  return rotationEntries(cos, sin, w[0], w[1], w[2]);
}

/**
 * θ = arccos((1 − v·v)/(1 + v·v)) (6.50), evaluated as the equal and better-conditioned θ = 2·atan‖v‖:
 * ‖v‖ = 0 → 0, ‖v‖ = 1 → 90°, ‖v‖ → ∞ → 180°.
 * @equation 6.50
 */
export function cayleyAngle(v: Vec3): number {
  checkVec3('cayleyAngle', 'v', v);
  return 2 * Math.atan(safeNorm(v[0], v[1], v[2]));
}

/**
 * The v of Cayley's formula for a rotation Q: 𝕏_v = (Q − I)(Q + I)⁻¹, so cayley(inverseCayley(Q)) = Q and
 * v = tan(θ/2) × the unit axis.
 *
 * Corrects the source's (6.51) 𝕏_v = (I + Q)(I − Q)⁻¹, which never exists: every 3-D rotation fixes its axis,
 * (I − Q) v̂ = 0, so I − Q is singular. The corrected form fails only when Q + I is singular: a 180° rotation.
 *
 * Evaluated in the equivalent closed form v = (Q₃₂ − Q₂₃, Q₁₃ − Q₃₁, Q₂₁ − Q₁₂) / (1 + tr Q)
 * (1 + tr Q = 2 + 2 cos θ), which needs no inverse. Throws a RangeError when Q is not a rotation within `tol`
 * (max |QᵀQ − I| or |det Q − 1| above tol) or is within tol of a 180° rotation (1 + tr Q ≤ tol).
 * @equation 6.51
 */
export function inverseCayley(Q: Mat3, tol = 1e-9): Vec3 {
  checkMat3('inverseCayley', 'Q', Q);
  checkNumber('inverseCayley', 'tol', tol);
  if (!(tol > 0)) fail('inverseCayley', 'tol', 'must be > 0', tol);
  const e = rotationError(Q);
  if (!(e.orthogonality <= tol && e.determinant <= tol)) {
    fail('inverseCayley', 'Q', `must be a rotation (max |QᵀQ − I| = ${e.orthogonality}, |det Q − 1| = ${e.determinant}, tol ${tol})`, Q);
  }
  const p = 1 + Q[0] + Q[4] + Q[8];
  if (!(p > tol)) {
    fail('inverseCayley', 'Q', `must not be a 180° rotation (Q + I is singular there: 1 + tr Q = ${p})`, Q);
  }
  return [(Q[7] - Q[5]) / p, (Q[2] - Q[6]) / p, (Q[3] - Q[1]) / p];
}
