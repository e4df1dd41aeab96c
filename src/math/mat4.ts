// 4×4 homogeneous matrices, ROW-MAJOR (entry (r, c) at m[4*r + c]): product, transform (6.1), transpose, determinant.
import { checkMat4, checkResultFinite, checkVec4, fail } from './errors.ts';
import type { Mat4, Vec4 } from './types.ts';

/** Σ entries: finite iff every entry is finite, unless the sum itself overflows (then the caller checks entry by entry). */
function sum16(m: Mat4): number {
  return m[0] + m[1] + m[2] + m[3] + m[4] + m[5] + m[6] + m[7] + m[8] + m[9] + m[10] + m[11] + m[12] + m[13] + m[14] + m[15];
}

/** The 4×4 identity I. */
export function identity4(): Mat4 {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/**
 * The matrix-vector product M X of (6.1): row r of the result is Σ_c M[r][c] X[c].
 * @equation 6.1
 */
export function transform(M: Mat4, X: Vec4): Vec4 {
  if (M == null || X == null || M.length !== 16 || X.length !== 4) {
    checkMat4('transform', 'M', M);
    checkVec4('transform', 'X', X);
  }
  const x = X[0], y = X[1], z = X[2], w = X[3];
  const out: Vec4 = [
    M[0] * x + M[1] * y + M[2] * z + M[3] * w,
    M[4] * x + M[5] * y + M[6] * z + M[7] * w,
    M[8] * x + M[9] * y + M[10] * z + M[11] * w,
    M[12] * x + M[13] * y + M[14] * z + M[15] * w,
  ];
  const t = out[0] + out[1] + out[2] + out[3];
  if (!(t - t === 0)) {
    // a non-finite entry of M or X makes a result entry non-finite (NaN · anything and ∞ · 0 are NaN)
    checkMat4('transform', 'M', M);
    checkVec4('transform', 'X', X);
    checkResultFinite('transform', out);
  }
  return out;
}

/**
 * The matrix product A B: (AB)[r][c] = Σ_k A[r][k] B[k][c]. Applied to a column vector, B acts first.
 * This is how (6.1)'s "single transformation matrix that is the product" composes transformations.
 * @equation 6.1
 */
export function multiply(A: Mat4, B: Mat4): Mat4 {
  // Cheap guard here; a NaN, infinite or missing entry in A or B always makes an entry of the product non-finite,
  // and then the full checks below name the bad argument.
  if (A == null || B == null || A.length !== 16 || B.length !== 16) {
    checkMat4('multiply', 'A', A);
    checkMat4('multiply', 'B', B);
  }
  const a0 = A[0], a1 = A[1], a2 = A[2], a3 = A[3];
  const a4 = A[4], a5 = A[5], a6 = A[6], a7 = A[7];
  const a8 = A[8], a9 = A[9], a10 = A[10], a11 = A[11];
  const a12 = A[12], a13 = A[13], a14 = A[14], a15 = A[15];
  const b0 = B[0], b1 = B[1], b2 = B[2], b3 = B[3];
  const b4 = B[4], b5 = B[5], b6 = B[6], b7 = B[7];
  const b8 = B[8], b9 = B[9], b10 = B[10], b11 = B[11];
  const b12 = B[12], b13 = B[13], b14 = B[14], b15 = B[15];
  const out: Mat4 = [
    a0 * b0 + a1 * b4 + a2 * b8 + a3 * b12,
    a0 * b1 + a1 * b5 + a2 * b9 + a3 * b13,
    a0 * b2 + a1 * b6 + a2 * b10 + a3 * b14,
    a0 * b3 + a1 * b7 + a2 * b11 + a3 * b15,
    a4 * b0 + a5 * b4 + a6 * b8 + a7 * b12,
    a4 * b1 + a5 * b5 + a6 * b9 + a7 * b13,
    a4 * b2 + a5 * b6 + a6 * b10 + a7 * b14,
    a4 * b3 + a5 * b7 + a6 * b11 + a7 * b15,
    a8 * b0 + a9 * b4 + a10 * b8 + a11 * b12,
    a8 * b1 + a9 * b5 + a10 * b9 + a11 * b13,
    a8 * b2 + a9 * b6 + a10 * b10 + a11 * b14,
    a8 * b3 + a9 * b7 + a10 * b11 + a11 * b15,
    a12 * b0 + a13 * b4 + a14 * b8 + a15 * b12,
    a12 * b1 + a13 * b5 + a14 * b9 + a15 * b13,
    a12 * b2 + a13 * b6 + a14 * b10 + a15 * b14,
    a12 * b3 + a13 * b7 + a14 * b11 + a15 * b15,
  ];
  const sum = sum16(out);
  if (!(sum - sum === 0)) {
    checkMat4('multiply', 'A', A);
    checkMat4('multiply', 'B', B);
    checkResultFinite('multiply', out);
  }
  return out;
}

/**
 * The transpose Mᵀ: Mᵀ[r][c] = M[c][r]. For a rotation it is the inverse, (6.47) and (6.62).
 * To hand a row-major Mat4 to three.js: `new THREE.Matrix4().set(...M)` (set() takes row-major
 * arguments), or `.fromArray(transpose4(M))` (three stores column-major).
 * @equation 6.62
 */
export function transpose4(M: Mat4): Mat4 {
  checkMat4('transpose4', 'M', M);
  return [
    M[0], M[4], M[8], M[12],
    M[1], M[5], M[9], M[13],
    M[2], M[6], M[10], M[14],
    M[3], M[7], M[11], M[15],
  ];
}

/**
 * det M, by cofactor expansion over 2×2 minors. For a rotation it is +1 (section 6.5: "det R = 1 since det Q = 1").
 * @equation 6.42
 */
export function determinant4(M: Mat4): number {
  checkMat4('determinant4', 'M', M);
  const [a00, a01, a02, a03, a10, a11, a12, a13, a20, a21, a22, a23, a30, a31, a32, a33] = M;
  const b00 = a00 * a11 - a01 * a10;
  const b01 = a00 * a12 - a02 * a10;
  const b02 = a00 * a13 - a03 * a10;
  const b03 = a01 * a12 - a02 * a11;
  const b04 = a01 * a13 - a03 * a11;
  const b05 = a02 * a13 - a03 * a12;
  const b06 = a20 * a31 - a21 * a30;
  const b07 = a20 * a32 - a22 * a30;
  const b08 = a20 * a33 - a23 * a30;
  const b09 = a21 * a32 - a22 * a31;
  const b10 = a21 * a33 - a23 * a31;
  const b11 = a22 * a33 - a23 * a32;
  return b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
}

/**
 * The hot path of (6.1) for many points: applies an AFFINE M (last row [0 0 0 1], as in (6.1)) to the points
 * packed as x, y, z triples in `src` (w = 1 implied) and writes x', y', z' triples to `out` (a new
 * Float64Array when omitted; may be `src` itself). Returns `out`. No per-point allocation.
 * @equation 6.1
 */
export function transformPoints(M: Mat4, src: Float64Array, out?: Float64Array): Float64Array {
  checkMat4('transformPoints', 'M', M);
  if (!(src instanceof Float64Array) || src.length % 3 !== 0) {
    fail('transformPoints', 'src', 'must be a Float64Array of x, y, z triples (length a multiple of 3)', src?.length);
  }
  if (M[12] !== 0 || M[13] !== 0 || M[14] !== 0 || M[15] !== 1) {
    fail('transformPoints', 'M', 'must be affine (last row [0, 0, 0, 1], as in (6.1))', [M[12], M[13], M[14], M[15]]);
  }
  const dst = out ?? new Float64Array(src.length);
  if (!(dst instanceof Float64Array) || dst.length !== src.length) {
    fail('transformPoints', 'out', `must be a Float64Array of length ${src.length}`, dst?.length);
  }
  const m0 = M[0], m1 = M[1], m2 = M[2], m3 = M[3];
  const m4 = M[4], m5 = M[5], m6 = M[6], m7 = M[7];
  const m8 = M[8], m9 = M[9], m10 = M[10], m11 = M[11];
  const n = src.length;
  let check = 0; // stays finite iff every output is finite (a sum that merely overflows is re-checked below)
  for (let i = 0; i < n; i += 3) {
    const x = src[i] as number, y = src[i + 1] as number, z = src[i + 2] as number;
    const X = m0 * x + m1 * y + m2 * z + m3;
    const Y = m4 * x + m5 * y + m6 * z + m7;
    const Z = m8 * x + m9 * y + m10 * z + m11;
    dst[i] = X;
    dst[i + 1] = Y;
    dst[i + 2] = Z;
    check += X * 0 + Y * 0 + Z * 0;
  }
  if (check !== 0) {
    for (let i = 0; i < n; i++) {
      if (!Number.isFinite(dst[i] as number)) {
        const p = Math.floor(i / 3);
        const source = [src[3 * p], src[3 * p + 1], src[3 * p + 2]];
        if (!source.every(Number.isFinite)) fail('transformPoints', `src point ${p}`, 'must be finite', source);
        fail('transformPoints', `point ${p}`, 'overflowed to a non-finite result', [dst[3 * p], dst[3 * p + 1], dst[3 * p + 2]]);
      }
    }
  }
  return dst;
}
