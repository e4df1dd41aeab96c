// Independent references for the math tests: three.js and gl-matrix adapters (row-major ⇄ their column-major),
// exact (BigInt) measures of orthogonality and determinant, deep freezing, seeded randomness and axis generators.
import * as THREE from 'three';
import { mat3 as glMat3 } from 'gl-matrix';
import fc from 'fast-check';

export type Arr = readonly number[];

// ---- three.js, column-major `.elements` ----

/** Row-major 16 numbers from a three.js Matrix4 (its `.elements` are column-major: entry (r, c) at e[4c + r]). */
export function fromThree(m: THREE.Matrix4): number[] {
  const e = m.elements;
  const out: number[] = [];
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) out.push(e[4 * c + r] as number);
  return out;
}

/** three.js's R(θ, v): makeRotationAxis needs a unit axis, so normalize with three's own Vector3 first. */
export function threeRotationAxis(theta: number, v: Arr): number[] {
  const axis = new THREE.Vector3(v[0], v[1], v[2]).normalize();
  return fromThree(new THREE.Matrix4().makeRotationAxis(axis, theta));
}

/** The product A B computed by three.js from row-major inputs (Matrix4.set takes row-major arguments). */
export function threeMultiply(A: Arr, B: Arr): number[] {
  const a = new THREE.Matrix4().set(...(A as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number]));
  const b = new THREE.Matrix4().set(...(B as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number]));
  return fromThree(new THREE.Matrix4().multiplyMatrices(a, b));
}

export function threeSet(M: Arr): THREE.Matrix4 {
  return new THREE.Matrix4().fromArray(transposeN(M, 4));
}

/** v̂ = v/‖v‖ by three.js, after an exact power-of-two rescale so three's length() neither overflows nor underflows. */
export function unitRef(v: readonly number[]): [number, number, number] {
  const m = Math.max(...v.map(Math.abs));
  const k = Math.round(Math.log2(m));
  const w = v.map((x) => {
    let y = x, kk = k;
    while (kk > 1000) { y *= 2 ** -1000; kk -= 1000; }
    while (kk < -1000) { y *= 2 ** 1000; kk += 1000; }
    return y * 2 ** -kk;
  });
  return new THREE.Vector3(w[0], w[1], w[2]).normalize().toArray() as [number, number, number];
}

// ---- plain matrix helpers written here, not imported from src/math ----

/** max_i |a_i − b_i|. */
export function maxDiffOf(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs((a[i] as number) - (b[i] as number)));
  return m;
}

export function transposeN(M: Arr, n: number): number[] {
  const out: number[] = [];
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) out.push(M[n * c + r] as number);
  return out;
}

/** A general m×k by k×n product of row-major matrices with explicit shapes; throws when the shapes do not match. */
export function matmulShaped(A: { rows: number; cols: number; data: Arr }, B: { rows: number; cols: number; data: Arr }): { rows: number; cols: number; data: number[] } {
  if (A.cols !== B.rows) throw new Error(`shape mismatch: ${A.rows}×${A.cols} times ${B.rows}×${B.cols}`);
  const data: number[] = [];
  for (let r = 0; r < A.rows; r++) {
    for (let c = 0; c < B.cols; c++) {
      let s = 0;
      for (let k = 0; k < A.cols; k++) s += (A.data[A.cols * r + k] as number) * (B.data[B.cols * k + c] as number);
      data.push(s);
    }
  }
  return { rows: A.rows, cols: B.cols, data };
}

export function matmulN(A: Arr, B: Arr, n: number): number[] {
  return matmulShaped({ rows: n, cols: n, data: A }, { rows: n, cols: n, data: B }).data;
}

export function identityN(n: number): number[] {
  return Array.from({ length: n * n }, (_, i) => (i % (n + 1) === 0 ? 1 : 0));
}

export function upperLeft(M: Arr): number[] {
  return [M[0], M[1], M[2], M[4], M[5], M[6], M[8], M[9], M[10]] as number[];
}

/** det of a row-major 3×3 by the rule of Sarrus (a different grouping from src/math's cofactor form). */
export function det3Sarrus(Q: Arr): number {
  const [a, b, c, d, e, f, g, h, i] = Q as number[] as [number, number, number, number, number, number, number, number, number];
  return a * e * i + b * f * g + c * d * h - c * e * g - b * d * i - a * f * h;
}

/** (Q)⁻¹ for a row-major 3×3 via gl-matrix (column-major: pass Qᵀ, read back transposed); null when singular. */
export function glInverse3(Q: Arr): number[] | null {
  const out = new Float64Array(9);
  const r = glMat3.invert(out as unknown as glMat3, new Float64Array(transposeN(Q, 3)) as unknown as glMat3);
  return r ? transposeN(Array.from(out), 3) : null;
}

// ---- exact arithmetic: every double is m·2^e; scale all to 2^-1074 and compute in BigInt ----

const dv = new DataView(new ArrayBuffer(8));

/** The double x exactly as the integer x · 2^1074. */
export function exactBig(x: number): bigint {
  if (!Number.isFinite(x)) throw new Error(`exactBig: not finite: ${x}`);
  dv.setFloat64(0, x);
  const hi = dv.getUint32(0), lo = dv.getUint32(4);
  const sign = hi >>> 31, ex = (hi >>> 20) & 0x7ff;
  let mant = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let e: number;
  if (ex === 0) e = -1074;
  else {
    mant |= 1n << 52n;
    e = ex - 1075;
  }
  const n = mant << BigInt(e + 1074);
  return sign ? -n : n;
}

/** N / 2^scale rounded to the nearest double (|value| well inside 2^-1000 … 2^20). */
export function bigToNumber(N: bigint, scale: number): number {
  if (N === 0n) return 0;
  const neg = N < 0n;
  const a = neg ? -N : N;
  const shifted = a >> BigInt(scale - 1000);
  const v = (Number(shifted) / 2 ** 500) / 2 ** 500;
  return neg ? -v : v;
}

/** The EXACT max |(QᵀQ − I)ᵢⱼ| of a square row-major n×n Q (rounded once at the end), free of measuring error. */
export function exactOrthogonalityError(Q: Arr, n = 3): number {
  const B = Q.map(exactBig);
  const one = 1n << 2148n;
  let worst = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      let s = 0n;
      for (let k = 0; k < n; k++) s += (B[n * k + i] as bigint) * (B[n * k + j] as bigint);
      if (i === j) s -= one;
      const e = Math.abs(bigToNumber(s, 2148));
      if (e > worst) worst = e;
    }
  }
  return worst;
}

/** The EXACT |det Q − 1| of a row-major 3×3 Q (rounded once at the end). */
export function exactDeterminantError(Q: Arr): number {
  const [a, b, c, d, e, f, g, h, i] = Q.map(exactBig) as [bigint, bigint, bigint, bigint, bigint, bigint, bigint, bigint, bigint];
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  return Math.abs(bigToNumber(det - (1n << 3222n), 3222));
}

/** max |(QᵀQ − I)ᵢⱼ| in plain floating point (what a user measuring it would see; includes ~2e-16 measuring error). */
export function floatOrthogonalityError(Q: Arr, n = 3): number {
  const P = matmulN(transposeN(Q, n), Q, n);
  let worst = 0;
  for (let i = 0; i < n * n; i++) worst = Math.max(worst, Math.abs((P[i] as number) - (i % (n + 1) === 0 ? 1 : 0)));
  return worst;
}

// ---- purity ----

/** Freezes arrays and objects recursively (typed arrays cannot be frozen and are returned as they are). */
export function deepFreeze<T>(x: T): T {
  if (x && typeof x === 'object' && !ArrayBuffer.isView(x) && !Object.isFrozen(x)) {
    for (const k of Object.keys(x)) deepFreeze((x as Record<string, unknown>)[k]);
    Object.freeze(x);
  }
  return x;
}

// ---- randomness ----

/** mulberry32: a small seeded PRNG so the 10,000-case sweeps are reproducible. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A random direction (uniform on the sphere, by rejection), times 10^k with k uniform in [−200, 200] when `scaled`. */
export function randomAxis(rand: () => number, scaled = true): [number, number, number] {
  for (;;) {
    const x = 2 * rand() - 1, y = 2 * rand() - 1, z = 2 * rand() - 1;
    const r2 = x * x + y * y + z * z;
    if (r2 > 1e-6 && r2 <= 1) {
      const s = scaled ? 10 ** Math.round(400 * rand() - 200) : 1;
      return [x * s, y * s, z * s];
    }
  }
}

const Y_EPS = 1e-12;

/** Hand-picked degenerate axes: ±x, ±y, ±z, axes 1e-12 from ±y, |v| = 1e-200 and 1e200, subnormal components. */
export const DEGENERATE_AXES: readonly (readonly [string, readonly [number, number, number]])[] = [
  ['+x', [1, 0, 0]], ['−x', [-1, 0, 0]], ['+y', [0, 1, 0]], ['−y', [0, -1, 0]], ['+z', [0, 0, 1]], ['−z', [0, 0, -1]],
  ['1e-12 from +y along x', [Y_EPS, 1, 0]], ['1e-12 from +y along −x', [-Y_EPS, 1, 0]],
  ['1e-12 from +y along z', [0, 1, Y_EPS]], ['1e-12 from +y along −z', [0, 1, -Y_EPS]],
  ['1e-12 from −y along x', [Y_EPS, -1, 0]], ['1e-12 from −y along z', [0, -1, Y_EPS]],
  ['1e-12 from −y along x and −z', [Y_EPS, -1, -Y_EPS]],
  ['1e-300 from +x (d tiny)', [1, 1e-300, -1e-300]], ['1e-300 from −x along y', [-1, 1e-300, 0]],
  ['|v| = 1e-200', [1e-200, 2e-200, -2e-200]], ['|v| = 1e200', [1e200, -2e200, 2e200]],
  ['|v| = 1e-300', [3e-300, 0, 4e-300]], ['|v| = 1e300', [0, 3e300, 4e300]],
  ['subnormal x, z', [5e-324, 1, 5e-324]], ['all subnormal', [5e-324, -1e-323, 2.5e-323]],
  ['subnormal y only', [0, 4e-320, 0]], ['huge and tiny mixed', [1e300, 1e-300, 0]],
  ['diagonal', [1, 1, 1]], ['anti-diagonal', [-1, 1, -1]],
];

/** fast-check: an angle in radians, mostly in [−2π, 2π], sometimes large. */
export const angleArb = fc.oneof(
  { weight: 4, arbitrary: fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true }) },
  { weight: 1, arbitrary: fc.double({ min: -1e4, max: 1e4, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, Math.PI / 2, Math.PI, -Math.PI / 2, 2 * Math.PI) },
);

/** fast-check: a finite component in a moderate range (|x| < 1e-30 flushed to 0, so products of three never underflow). */
export const componentArb = fc.double({ min: -1e3, max: 1e3, noNaN: true, noDefaultInfinity: true }).map((x) => (Math.abs(x) < 1e-30 ? 0 : x));

/** fast-check: a 3-vector with moderate components. */
export const vecArb = fc.tuple(componentArb, componentArb, componentArb);

/** fast-check: a 3-vector of small integers, for which +, − and · are EXACT in floating point. */
export const intVecArb = fc.tuple(fc.integer({ min: -1 << 20, max: 1 << 20 }), fc.integer({ min: -1 << 20, max: 1 << 20 }), fc.integer({ min: -1 << 20, max: 1 << 20 }));

/** fast-check: any finite non-zero axis: random directions at scales 1e-200 … 1e200, plus the degenerate axes. */
export const axisArb = fc.oneof(
  { weight: 6, arbitrary: fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.integer({ min: -200, max: 200 }))
      .filter(([x, y, z]) => Math.max(Math.abs(x), Math.abs(y), Math.abs(z)) > 1e-3)
      .map(([x, y, z, k]) => [x * 10 ** k, y * 10 ** k, z * 10 ** k] as [number, number, number]) },
  { weight: 1, arbitrary: fc.constantFrom(...DEGENERATE_AXES.map(([, v]) => v as [number, number, number])) },
);
