// 3×3 matrices, ROW-MAJOR (entry (r, c) at m[3*r + c]): the rotation part Q of a homogeneous R (6.42).
import { checkMat3, checkResultFinite, checkVec3 } from './errors.ts';
import type { Mat3, Mat4, Vec3 } from './types.ts';

/** The 3×3 identity I. */
export function identity3(): Mat3 {
  return [1, 0, 0, 0, 1, 0, 0, 0, 1];
}

/** The product A B of two 3×3 matrices. */
export function multiply3(A: Mat3, B: Mat3): Mat3 {
  checkMat3('multiply3', 'A', A);
  checkMat3('multiply3', 'B', B);
  const out: Mat3 = [
    A[0] * B[0] + A[1] * B[3] + A[2] * B[6],
    A[0] * B[1] + A[1] * B[4] + A[2] * B[7],
    A[0] * B[2] + A[1] * B[5] + A[2] * B[8],
    A[3] * B[0] + A[4] * B[3] + A[5] * B[6],
    A[3] * B[1] + A[4] * B[4] + A[5] * B[7],
    A[3] * B[2] + A[4] * B[5] + A[5] * B[8],
    A[6] * B[0] + A[7] * B[3] + A[8] * B[6],
    A[6] * B[1] + A[7] * B[4] + A[8] * B[7],
    A[6] * B[2] + A[7] * B[5] + A[8] * B[8],
  ];
  checkResultFinite('multiply3', out);
  return out;
}

/** The product Q v of a 3×3 matrix and an ordinary column vector. */
export function transform3(Q: Mat3, v: Vec3): Vec3 {
  checkMat3('transform3', 'Q', Q);
  checkVec3('transform3', 'v', v);
  const out: Vec3 = [
    Q[0] * v[0] + Q[1] * v[1] + Q[2] * v[2],
    Q[3] * v[0] + Q[4] * v[1] + Q[5] * v[2],
    Q[6] * v[0] + Q[7] * v[1] + Q[8] * v[2],
  ];
  checkResultFinite('transform3', out);
  return out;
}

/**
 * The transpose Qᵀ; for a special orthogonal Q it is Q⁻¹ (6.47).
 * @equation 6.47
 */
export function transpose3(Q: Mat3): Mat3 {
  checkMat3('transpose3', 'Q', Q);
  return [Q[0], Q[3], Q[6], Q[1], Q[4], Q[7], Q[2], Q[5], Q[8]];
}

/**
 * det Q = q00(q11 q22 − q12 q21) − q01(q10 q22 − q12 q20) + q02(q10 q21 − q11 q20); +1 for a rotation (6.42).
 * @equation 6.42
 */
export function determinant3(Q: Mat3): number {
  checkMat3('determinant3', 'Q', Q);
  return (
    Q[0] * (Q[4] * Q[8] - Q[5] * Q[7]) -
    Q[1] * (Q[3] * Q[8] - Q[5] * Q[6]) +
    Q[2] * (Q[3] * Q[7] - Q[4] * Q[6])
  );
}

/**
 * Embeds a 3×3 Q as the homogeneous [[Q, 0], [0, 1]] of (6.42) (the inverse of `upperLeft3`).
 * @equation 6.42
 */
export function homogeneous3(Q: Mat3): Mat4 {
  checkMat3('homogeneous3', 'Q', Q);
  return [Q[0], Q[1], Q[2], 0, Q[3], Q[4], Q[5], 0, Q[6], Q[7], Q[8], 0, 0, 0, 0, 1];
}
