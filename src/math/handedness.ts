// Handedness of a linear map (6.5): 'right' when det of its 3×3 part is positive, 'left' when negative.
import { checkMat3, checkMat4, fail } from './errors.ts';
import type { Mat3, Mat4 } from './types.ts';

/**
 * Whether M maps the right-handed ⟨x, y, z⟩ to a right-handed frame (det > 0) or a left-handed one
 * (det < 0), from the 3×3 part Q of M: handedness(S(1, 1, −1)) = 'left' (6.5). Accepts a Mat4 or a Mat3.
 * Throws a RangeError for a singular M (det = 0: no handedness).
 * @equation 6.5
 */
export function handedness(M: Mat4 | Mat3): 'right' | 'left' {
  let q: ArrayLike<number>;
  if ((Array.isArray(M) || ArrayBuffer.isView(M)) && (M as ArrayLike<number>).length === 9) {
    q = checkMat3('handedness', 'M', M);
  } else {
    const m = checkMat4('handedness', 'M', M);
    q = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  }
  const q0 = q[0] as number, q1 = q[1] as number, q2 = q[2] as number;
  const q3 = q[3] as number, q4 = q[4] as number, q5 = q[5] as number;
  const q6 = q[6] as number, q7 = q[7] as number, q8 = q[8] as number;
  const det = q0 * (q4 * q8 - q5 * q7) - q1 * (q3 * q8 - q5 * q6) + q2 * (q3 * q7 - q4 * q6);
  if (!(det !== 0 && Number.isFinite(det))) fail('handedness', 'M', 'must have a non-zero finite determinant (a singular map has no handedness)', det);
  return det > 0 ? 'right' : 'left';
}
