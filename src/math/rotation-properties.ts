// Properties of rotation matrices (6.42)–(6.47): the 3×3 part Q, its rows and columns, and the special orthogonal test.
import { checkMat3, checkMat4, checkNumber, fail } from './errors.ts';
import type { Mat3, Mat4, Vec3 } from './types.ts';

/**
 * Q, the upper-left 3×3 block of a homogeneous R = [[Q, 0], [0, 1]] (6.42): the part that rotates.
 * @equation 6.42
 */
export function upperLeft3(R: Mat4): Mat3 {
  checkMat4('upperLeft3', 'R', R);
  return [R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10]];
}

function asMat3(fn: string, Q: unknown): Mat3 {
  if ((Array.isArray(Q) || ArrayBuffer.isView(Q)) && (Q as ArrayLike<number>).length === 16) return upperLeft3(Q as unknown as Mat4);
  if ((Array.isArray(Q) || ArrayBuffer.isView(Q)) && (Q as ArrayLike<number>).length === 9) return checkMat3(fn, "Q", Q);
  return fail(fn, 'Q', 'must be a Mat3 (9 numbers) or a Mat4 (16 numbers)', Q);
}

/**
 * The rows u₁, u₂, u₃ of Q (6.43, left): Q = [u₁; u₂; u₃]. Accepts a Mat3, or a Mat4 (its upper-left 3×3).
 * @equation 6.43
 */
export function rows3(Q: Mat3 | Mat4): readonly [Vec3, Vec3, Vec3] {
  const q = asMat3('rows3', Q);
  return [[q[0], q[1], q[2]], [q[3], q[4], q[5]], [q[6], q[7], q[8]]];
}

/**
 * The columns v₁, v₂, v₃ of Q (6.43, right): Q = [v₁ v₂ v₃]. Accepts a Mat3, or a Mat4 (its upper-left 3×3).
 * @equation 6.43
 */
export function columns3(Q: Mat3 | Mat4): readonly [Vec3, Vec3, Vec3] {
  const q = asMat3('columns3', Q);
  return [[q[0], q[3], q[6]], [q[1], q[4], q[7]], [q[2], q[5], q[8]]];
}

/**
 * How far Q is from special orthogonal: `orthogonality` = max |(QᵀQ − I)ᵢⱼ| (6.47) and `determinant` = |det Q − 1|,
 * for a Mat3 or a full Mat4 (4×4 QᵀQ and det, as section 6.5 says R "like Q, is special orthogonal").
 * Measured in floating point, so a perfect rotation reads a few 1e-16.
 * @equation 6.47
 */
export function rotationError(Q: Mat3 | Mat4): { readonly orthogonality: number; readonly determinant: number } {
  if (!(Array.isArray(Q) || ArrayBuffer.isView(Q)) || (Q.length !== 9 && Q.length !== 16)) {
    fail('rotationError', 'Q', 'must be a Mat3 (9 numbers) or a Mat4 (16 numbers)', Q);
  }
  const n = Q.length === 9 ? 3 : 4;
  let orth = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += (Q[n * k + i] as number) * (Q[n * k + j] as number);
      const e = Math.abs(s - (i === j ? 1 : 0));
      if (Number.isNaN(e)) return { orthogonality: NaN, determinant: NaN };
      if (e > orth) orth = e;
    }
  }
  return { orthogonality: orth, determinant: Math.abs(det(Q, n) - 1) };
}

function det(Q: ArrayLike<number>, n: 3 | 4): number {
  const q = (r: number, c: number) => Q[n * r + c] as number;
  const d3 = (r0: number, r1: number, r2: number, c0: number, c1: number, c2: number) =>
    q(r0, c0) * (q(r1, c1) * q(r2, c2) - q(r1, c2) * q(r2, c1)) -
    q(r0, c1) * (q(r1, c0) * q(r2, c2) - q(r1, c2) * q(r2, c0)) +
    q(r0, c2) * (q(r1, c0) * q(r2, c1) - q(r1, c1) * q(r2, c0));
  if (n === 3) return d3(0, 1, 2, 0, 1, 2);
  // Laplace expansion along the last row.
  return (
    -q(3, 0) * d3(0, 1, 2, 1, 2, 3) + q(3, 1) * d3(0, 1, 2, 0, 2, 3) - q(3, 2) * d3(0, 1, 2, 0, 1, 3) + q(3, 3) * d3(0, 1, 2, 0, 1, 2)
  );
}

/**
 * True when Q is special orthogonal within `tol`: QᵀQ = I (6.47) — its columns are orthonormal, so
 * also QQᵀ = I and its rows are orthonormal (6.44), (6.45) — and det Q = +1, so both rows and columns are
 * right-handed (6.46). Accepts a Mat3 or a Mat4 (checked as a 4×4, as section 6.5 says R is special orthogonal too).
 * Returns false for non-finite entries; throws a RangeError for a wrong-length Q or a bad tol.
 * @equation 6.42
 * @equation 6.44
 * @equation 6.45
 * @equation 6.46
 * @equation 6.47
 */
export function isSpecialOrthogonal(Q: Mat3 | Mat4, tol = 1e-12): boolean {
  checkNumber('isSpecialOrthogonal', 'tol', tol);
  if (tol < 0) fail('isSpecialOrthogonal', 'tol', 'must be ≥ 0', tol);
  if (!(Array.isArray(Q) || ArrayBuffer.isView(Q)) || (Q.length !== 9 && Q.length !== 16)) {
    fail('isSpecialOrthogonal', 'Q', 'must be a Mat3 (9 numbers) or a Mat4 (16 numbers)', Q);
  }
  const e = rotationError(Q);
  return e.orthogonality <= tol && e.determinant <= tol;
}
