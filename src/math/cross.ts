// The cross product (6.15), (6.16) and its matrix forms: the skew-symmetric χ_a (6.17), (6.48) and the homogeneous 4×4 (6.18).
import { checkResultFinite, checkVec3 } from './errors.ts';
import type { Mat3, Mat4, Vec3 } from './types.ts';

/**
 * a × b = (a_y b_z − a_z b_y, a_z b_x − a_x b_z, a_x b_y − a_y b_x), the determinant of (6.16).
 * @equation 6.15
 * @equation 6.16
 */
export function cross(a: Vec3, b: Vec3): Vec3 {
  checkVec3('cross', 'a', a);
  checkVec3('cross', 'b', b);
  const out: Vec3 = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  checkResultFinite('cross', out);
  return out;
}

/**
 * χ_a = [[0, −a_z, a_y], [a_z, 0, −a_x], [−a_y, a_x, 0]], the skew-symmetric matrix with χ_a b = a × b
 * (6.17); the same matrix is 𝕏_v of (6.48) used by Cayley's formula.
 * @equation 6.17
 * @equation 6.48
 */
export function crossMatrix(a: Vec3): Mat3 {
  checkVec3('crossMatrix', 'a', a);
  const [x, y, z] = a;
  return [0, -z, y, z, 0, -x, -y, x, 0];
}

/**
 * The homogeneous [[χ_a, 0], [0, 1]] of (6.18) as printed (1 in the corner): applied to a vector
 * [b 0]ᵀ it gives [a × b  0]ᵀ.
 * @equation 6.18
 */
export function crossMatrix4(a: Vec3): Mat4 {
  checkVec3('crossMatrix4', 'a', a);
  const [x, y, z] = a;
  return [0, -z, y, 0, z, 0, -x, 0, -y, x, 0, 0, 0, 0, 0, 1];
}
