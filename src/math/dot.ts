// The dot product (6.8), its homogeneous form AᵀB (6.9), the angle between vectors (6.12), (6.13) and the component of a along b (6.14).
import { checkVec3, checkVec4, fail } from './errors.ts';
import type { Vec3, Vec4 } from './types.ts';
import { unitAxis } from './vec3.ts';

/**
 * a · b = a_x b_x + a_y b_y + a_z b_z.
 * @equation 6.8
 */
export function dot(a: Vec3, b: Vec3): number {
  checkVec3('dot', 'a', a);
  checkVec3('dot', 'b', b);
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/**
 * a · b = AᵀB for the homogeneous column vectors A = [a_x a_y a_z 0]ᵀ and B = [b_x b_y b_z 0]ᵀ.
 * Corrects the source, which writes B = [b_x, b_y, b_z, 0] without the transpose (a row, so AᵀB would not
 * be defined). Both arguments must be vectors (w = 0): for points the sum would include w_A w_B.
 * @equation 6.9
 */
export function dotHomogeneous(A: Vec4, B: Vec4): number {
  checkVec4('dotHomogeneous', 'A', A);
  checkVec4('dotHomogeneous', 'B', B);
  if (A[3] !== 0) fail('dotHomogeneous', 'A', 'must be a homogeneous vector (w = 0)', A);
  if (B[3] !== 0) fail('dotHomogeneous', 'B', 'must be a homogeneous vector (w = 0)', B);
  return A[0] * B[0] + A[1] * B[1] + A[2] * B[2] + A[3] * B[3];
}

/**
 * θ = arccos(a·b / (‖a‖ ‖b‖)) (6.13), the angle in [0, π] of (6.12) a·b = ‖a‖‖b‖ cos θ.
 * Computed as atan2(‖â × b̂‖, â · b̂) on the unit vectors: the same angle, but accurate near 0 and π where
 * arccos is ill-conditioned, and safe for any finite non-zero lengths ((6.26) gives the sine).
 * @equation 6.12
 * @equation 6.13
 * @equation 6.26
 */
export function angleBetween(a: Vec3, b: Vec3): number {
  const [ax, ay, az] = unitAxis('angleBetween', 'a', a);
  const [bx, by, bz] = unitAxis('angleBetween', 'b', b);
  const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
}

/**
 * a_b = (a·b / b·b) b, the component ("shadow") of a in b's direction (6.14).
 * Computed as (a · b̂) b̂ with b̂ = b/‖b‖, which is the same vector but cannot overflow in b · b.
 * Throws a RangeError for a zero b.
 * @equation 6.14
 */
export function componentAlong(a: Vec3, b: Vec3): Vec3 {
  checkVec3('componentAlong', 'a', a);
  const [bx, by, bz] = unitAxis('componentAlong', 'b', b);
  const k = a[0] * bx + a[1] * by + a[2] * bz;
  const out: Vec3 = [k * bx, k * by, k * bz];
  if (!out.every(Number.isFinite)) fail('componentAlong', 'a', 'is so large that a · b̂ overflowed', a);
  return out;
}
