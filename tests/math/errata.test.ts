// The source's errors, each shown failing as printed and holding as corrected (listed in tests/math/ERRATA.md),
// plus the source's claims that were checked and hold.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { scanTitles } from '../tools/equations.ts';
import './matchers.ts';
import {
  angleArb, axisArb, det3Sarrus, glInverse3, identityN, matmulN, matmulShaped, maxDiffOf, threeRotationAxis, transposeN, unitRef, upperLeft,
} from './reference.ts';
import {
  alignToZAlgebraic, alignToZGeometric, cayley, cayleyAngle, crossMatrix, frameMatrix, geometricSteps, inverseCayley, orthonormalFrame,
  rotationAboutAxis, rotationAboutAxisGeometric, rotationZ, toXZPlane, transform, translation, upperLeft3, xzToZ,
} from '../../src/math/index.ts';
import type { Mat4, Vec3 } from '../../src/math/index.ts';

// Plain formulas, independent of src/math.
const cross = (a: readonly number[], b: readonly number[]): Vec3 => [
  (a[1] as number) * (b[2] as number) - (a[2] as number) * (b[1] as number),
  (a[2] as number) * (b[0] as number) - (a[0] as number) * (b[2] as number),
  (a[0] as number) * (b[1] as number) - (a[1] as number) * (b[0] as number),
];
const neg = (a: Vec3): Vec3 => [-a[0], -a[1], -a[2]];
const X: Vec3 = [1, 0, 0], Y: Vec3 = [0, 1, 0], Z: Vec3 = [0, 0, 1];
/** R with t, u, v as COLUMNS, exactly as (6.60) prints it, with no checks (so a bad frame can be shown failing). */
const columnsMatrix = (t: Vec3, u: Vec3, v: Vec3): number[] => [t[0], u[0], v[0], 0, t[1], u[1], v[1], 0, t[2], u[2], v[2], 0, 0, 0, 0, 1];
/** (6.64) R R(θ, z) Rᵀ as plain products. */
const byFrame = (t: Vec3, u: Vec3, v: Vec3, theta: number) => {
  const R = columnsMatrix(t, u, v);
  return matmulN(matmulN(R, rotationZ(theta), 4), transposeN(R, 4), 4);
};
const apply4 = (M: readonly number[], x: readonly number[]) => matmulShaped({ rows: 4, cols: 4, data: M }, { rows: 4, cols: 1, data: x }).data;

describe('erratum (6.4) the printed translation matrix puts a and b in column 3', () => {
  it('erratum (6.4): as printed (a in row 1 column 3, b in row 2 column 3) it shears; with a, b, c in column 4 it translates', () => {
    const [a, b, c] = [2, -3, 5];
    const [x, y, z] = [1, 4, 7];
    const printed = [1, 0, a, 0, 0, 1, b, 0, 0, 0, 1, c, 0, 0, 0, 1]; // "1 & & a \\ & 1 & b \\ & & 1 & c \\ & & & 1"
    expect(apply4(printed, [x, y, z, 1])).toBeCloseArray([x + a * z, y + b * z, z + c, 1], 0);
    expect(apply4(printed, [x, y, z, 1])).not.toBeCloseArray([x + a, y + b, z + c, 1], 0.5);
    expect(transform(translation(a, b, c), [x, y, z, 1])).toBeCloseArray([x + a, y + b, z + c, 1], 0);
  });
});

describe('erratum (6.9) B needs a transpose', () => {
  it('erratum (6.9): with B = [b_x, b_y, b_z, 0] (a row), AᵀB is 1×4 times 1×4 — undefined; with B a column it is a · b', () => {
    const A = [1, 2, 3, 0], B = [4, -5, 6, 0];
    expect(() => matmulShaped({ rows: 1, cols: 4, data: A }, { rows: 1, cols: 4, data: B })).toThrow(/shape mismatch/);
    expect(matmulShaped({ rows: 1, cols: 4, data: A }, { rows: 4, cols: 1, data: B }).data).toEqual([1 * 4 + 2 * -5 + 3 * 6]);
  });
});

describe('erratum (6.35) ⟨−z, −x, −y⟩ is left-handed', () => {
  it('erratum (6.35): (−z) × (−x) = +y ≠ v = −y, det = −1, and R R(θ, z) Rᵀ then turns the wrong way (by −θ)', () => {
    const [t, u, v] = [neg(Z), neg(X), neg(Y)];
    expect(cross(t, u)).toBeCloseArray([0, 1, 0], 0);
    expect(cross(t, u)).not.toBeCloseArray(v, 0.5);
    expect(det3Sarrus(upperLeft(columnsMatrix(t, u, v)))).toBe(-1);
    expect(() => frameMatrix(t, u, v)).toThrow(/must be right-handed/);
    const theta = 0.6;
    expect(byFrame(t, u, v, theta)).toBeCloseArray(threeRotationAxis(-theta, v), 1e-15); // the opposite rotation
    expect(maxDiffOf(byFrame(t, u, v, theta), threeRotationAxis(theta, v))).toBeGreaterThan(0.5);
  });

  it('erratum (6.35) corrected: the card\'s v = −y → t = x, u = z is right-handed and gives R(θ, −y)', () => {
    const f = orthonormalFrame([0, -1, 0]);
    expect([...f.t, ...f.u, ...f.v]).toBeCloseArray([...X, ...Z, ...neg(Y)], 0);
    expect(cross(f.t, f.u)).toBeCloseArray(f.v, 0);
    expect(byFrame(f.t, f.u, f.v, 0.6)).toBeCloseArray(threeRotationAxis(0.6, [0, -1, 0]), 1e-16);
  });

  it('check (6.34): ⟨z, x, y⟩ for v = +y is right-handed as printed, and so is the card\'s ⟨x, −z, y⟩ (the one used)', () => {
    expect(cross(Z, X)).toBeCloseArray(Y, 0);
    expect(cross(X, neg(Z))).toBeCloseArray(Y, 0);
    expect(byFrame(Z, X, Y, 0.6)).toBeCloseArray(threeRotationAxis(0.6, Y), 1e-16);
    const f = orthonormalFrame(Y);
    expect([...f.t, ...f.u, ...f.v]).toBeCloseArray([...X, ...neg(Z), ...Y], 0);
  });
});

describe('erratum (6.59) the special case ⟨±x, ±y, z⟩ puts v on z', () => {
  it('erratum (6.59): for v = ±y the printed ⟨±x, ±y, z⟩ has third vector z ≠ v, so (6.64) rotates about z, not about ±y', () => {
    for (const s of [1, -1]) {
      const v: Vec3 = [0, s, 0];
      const [pt, pu, pv]: Vec3[] = [[s, 0, 0], [0, s, 0], Z];
      expect(pv).not.toEqual(v);
      expect(byFrame(pt, pu, pv, 0.6)).toBeCloseArray(rotationZ(0.6), 1e-16);
      expect(maxDiffOf(byFrame(pt, pu, pv, 0.6), threeRotationAxis(0.6, v))).toBeGreaterThan(0.1);
    }
  });

  it('erratum (6.59) corrected: v = +y → ⟨x, −z, y⟩, v = −y → ⟨x, z, −y⟩, the same frames as (6.34)/(6.35) corrected', () => {
    for (const s of [1, -1]) {
      const f = orthonormalFrame([0, s, 0]);
      expect(f.v).toEqual([0, s, 0]);
      expect(rotationAboutAxis(0.6, [0, s, 0])).toBeCloseArray(threeRotationAxis(0.6, [0, s, 0]), 1e-16);
      expect(transform(alignToZAlgebraic([0, s, 0]), [0, s, 0, 0])).toBeCloseArray([0, 0, 1, 0], 0);
    }
  });
});

describe('erratum (6.58) R(φy, y) as printed turns v_xz away from z', () => {
  it('erratum (6.58): [[d, 0, x], [0, 1, 0], [−x, 0, d]] takes v_xz = (x, 0, d) to (2xd, 0, d² − x²); R(−φy, y) takes it to z (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const [x, y, z] = unitRef(v);
      const d = Math.sqrt(y * y + z * z);
      const printed = [d, 0, x, 0, 0, 1, 0, 0, -x, 0, d, 0, 0, 0, 0, 1];
      const corrected = [d, 0, -x, 0, 0, 1, 0, 0, x, 0, d, 0, 0, 0, 0, 1];
      expect(apply4(printed, [x, 0, d, 0])).toBeCloseArray([2 * x * d, 0, d * d - x * x, 0], 1e-15);
      expect(apply4(corrected, [x, 0, d, 0])).toBeCloseArray([0, 0, 1, 0], 1e-15);
      expect(xzToZ(v)).toBeCloseArray(corrected, 1e-15);
      if (Math.abs(x) > 1e-3) expect(maxDiffOf(apply4(printed, [x, 0, d, 0]), [0, 0, 1, 0])).toBeGreaterThan(1e-6);
    }), { numRuns: 1000 });
  });

  it('erratum (6.58): with the printed matrix the five steps do not give R(θ, v); with the corrected one they do', () => {
    const v: Vec3 = [1, 2, 3];
    const [x, y, z] = unitRef(v);
    const d = Math.hypot(y, z);
    const S1 = toXZPlane(v), S3 = rotationZ(0.9);
    const printed = [d, 0, x, 0, 0, 1, 0, 0, -x, 0, d, 0, 0, 0, 0, 1];
    const five = (S2: readonly number[]) => [transposeN(S2, 4), S3, S2, S1].reduce((acc, S) => matmulN(acc, S, 4), transposeN(S1, 4));
    expect(maxDiffOf(five(printed), threeRotationAxis(0.9, v))).toBeGreaterThan(0.1);
    expect(five(xzToZ(v))).toBeCloseArray(threeRotationAxis(0.9, v), 1e-15);
  });
});

describe('erratum (6.53) (6.55) v = ±x: d = 0, and the source is silent', () => {
  it('erratum (6.53): for v = ±x the printed z/d, y/d are 0/0 = NaN; for d = 1e-300 the naive d = √(y² + z²) underflows to 0', () => {
    for (const v of [[1, 0, 0], [-1, 0, 0], [1, 1e-300, 1e-300]] as const) {
      const d = Math.sqrt(v[1] * v[1] + v[2] * v[2]);
      expect(Number.isNaN(v[2] / d) || Number.isNaN(v[1] / d) || !Number.isFinite(v[2] / d)).toBe(true);
    }
  });

  it('erratum (6.53) handled: v = ±x skips the x-rotation (R(φx, x) = I); d = 1e-300 keeps the direction of (0, y, z)', () => {
    expect(toXZPlane([1, 0, 0])).toBeCloseArray(identityN(4), 0);
    expect(toXZPlane([-1, 0, 0])).toBeCloseArray(identityN(4), 0);
    for (const v of [[1, 0, 0], [-1, 0, 0], [1, 1e-300, 1e-300], [-2, 0, -3e-300]] as const) {
      expect(transform(alignToZGeometric(v), [...unitRef(v), 0])).toBeCloseArray([0, 0, 1, 0], 2.3e-16);
      expect(rotationAboutAxisGeometric(0.8, v)).toBeCloseArray(threeRotationAxis(0.8, unitRef(v)), 1e-15);
    }
    const s = Math.SQRT1_2;
    expect(toXZPlane([1, 1e-300, 1e-300])).toBeCloseArray([1, 0, 0, 0, 0, s, -s, 0, 0, s, s, 0, 0, 0, 0, 1], 2.3e-16);
  });
});

describe('erratum (6.51) I − Q is singular for every rotation', () => {
  it('erratum (6.51): (I − Q) v̂ = 0 for the axis v̂, so (I − Q)⁻¹ never exists — for R(θ, z) gl-matrix\'s inverse is null (property)', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, v) => {
      const Q = upperLeft(rotationAboutAxis(theta, v));
      const ImQ = identityN(3).map((e, i) => e - (Q[i] as number));
      const vh = unitRef(v);
      expect(matmulShaped({ rows: 3, cols: 3, data: ImQ }, { rows: 3, cols: 1, data: vh }).data).toBeCloseArray([0, 0, 0], 1e-15);
      expect(Math.abs(det3Sarrus(ImQ))).toBeLessThanOrEqual(1e-14);
    }), { numRuns: 1000 });
    const Qz = upperLeft(rotationZ(0.7));
    expect(glInverse3(identityN(3).map((e, i) => e - (Qz[i] as number)))).toBeNull();
  });

  it('erratum (6.51) corrected: 𝕏_v = (Q − I)(Q + I)⁻¹ exists except at 180° and inverts Cayley: cayley(v) = Q', () => {
    const Q = upperLeft3(rotationAboutAxis(2, [1, -2, 2]));
    const QmI = Q.map((q, i) => q - (identityN(3)[i] as number));
    const QpI = Q.map((q, i) => q + (identityN(3)[i] as number));
    const Xv = matmulN(QmI, glInverse3(QpI) as number[], 3);
    const v = inverseCayley(Q);
    expect(Xv).toBeCloseArray(crossMatrix(v), 1e-14);
    expect(cayley(v)).toBeCloseArray(Q, 1e-15);
    expect(v).toBeCloseArray(unitRef([1, -2, 2]).map((a) => a * Math.tan(1)), 1e-14); // v = tan(θ/2) v̂
    expect(glInverse3([-1, 0, 0, 0, -1, 0, 0, 0, 1].map((q, i) => q + (identityN(3)[i] as number)))).toBeNull(); // 180° about z: Q + I singular
  });
});

describe('check (6.49) (6.50) the claims about Cayley\'s formula', () => {
  it('check (6.49): it turns counter-clockwise about +v (no sign erratum): Q(v) = R(2·atan‖v‖, v̂) (property)', () => {
    fc.assert(fc.property(fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })), (v) => {
      const n = Math.hypot(...v);
      fc.pre(n > 1e-6);
      expect(cayley(v)).toBeCloseArray(upperLeft(threeRotationAxis(2 * Math.atan(n), v)), 1e-15);
      expect(maxDiffOf(cayley(v), upperLeft(threeRotationAxis(-2 * Math.atan(n), v)))).toBeGreaterThan(n > 1e-3 ? 1e-4 : 0);
    }), { numRuns: 1000 });
  });

  it('check (6.49): a unit vector gives 90°, zero gives I, and 180° needs ‖v‖ → ∞', () => {
    expect(cayleyAngle([0, 0.6, 0.8])).toBeCloseTo(Math.PI / 2, 15);
    expect(cayley([0, 0, 0])).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Math.PI - cayleyAngle([1e8, 0, 0])).toBeGreaterThan(0);
    expect(Math.PI - cayleyAngle([1e8, 0, 0])).toBeLessThan(1e-7);
  });

  it('check (6.50): arccos((1 − v·v)/(1 + v·v)) = 2·atan‖v‖ — but the arccos form loses small angles in floating point', () => {
    for (const n of [0.1, 0.5, 1, 2, 10]) {
      expect(Math.acos((1 - n * n) / (1 + n * n))).toBeCloseTo(2 * Math.atan(n), 14);
    }
    const n = 1e-9;
    expect(Math.acos((1 - n * n) / (1 + n * n))).toBe(0); // the printed form rounds to 0
    expect(cayleyAngle([n, 0, 0])).toBeCloseTo(2e-9, 22);
  });

  it('check (6.49): the name Q(θ, v) hides that θ is set by ‖v‖ — to rotate by θ about unit n, use v = tan(θ/2) n', () => {
    const n = unitRef([2, -1, 2]);
    const theta = 1.2;
    expect(cayley(n.map((a) => a * Math.tan(theta / 2)) as unknown as Vec3)).toBeCloseArray(upperLeft(threeRotationAxis(theta, n)), 1e-15);
  });
});

describe('erratum (6.47) the justification swaps rows and columns', () => {
  it('erratum (6.47): (QᵀQ)ᵢⱼ is column i · column j (not rows), and (QQᵀ)ᵢⱼ is row i · row j — seen on a shear where they differ', () => {
    const A = [1, 2, 0, 0, 1, 0, 0, 0, 1]; // a shear: rows and columns have different dot products
    const col = (i: number) => [A[i], A[3 + i], A[6 + i]] as number[];
    const row = (i: number) => A.slice(3 * i, 3 * i + 3);
    const dot = (a: number[], b: number[]) => a.reduce((s, ai, k) => s + ai * (b[k] as number), 0);
    const AtA = matmulN(transposeN(A, 3), A, 3), AAt = matmulN(A, transposeN(A, 3), 3);
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
      expect(AtA[3 * i + j]).toBe(dot(col(i), col(j)));
      expect(AAt[3 * i + j]).toBe(dot(row(i), row(j)));
    }
    expect(AtA).not.toEqual(AAt); // so "QᵀQ = I since its rows are perpendicular" argues from the wrong vectors
  });
});

describe('erratum (6.56) "‖v_xy‖ = ‖v‖" should be ‖v_xz‖', () => {
  it('erratum (6.56): v_xz = R(φx, x) v has length 1; v\'s xy-projection v_xy generally does not (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const [x, y, z] = unitRef(v);
      const vxz = transform(toXZPlane(v), [x, y, z, 0]);
      expect(Math.abs(Math.hypot(vxz[0], vxz[1], vxz[2]) - 1)).toBeLessThanOrEqual(4.5e-16);
      if (Math.abs(z) > 1e-3) expect(Math.abs(Math.hypot(x, y) - 1)).toBeGreaterThan(1e-7);
    }), { numRuns: 1000 });
  });
});

describe('erratum (6.32) the card\'s "v × t = (0, 0, 0)" should be y × v', () => {
  it('erratum (6.32): for v = ±y it is y × v that vanishes (t is not defined yet); v × t with the card\'s t = x is ∓z, not 0', () => {
    for (const v of [Y, neg(Y)]) {
      expect(cross(Y, v)).toBeCloseArray([0, 0, 0], 0);
      expect(cross(v, X)).not.toBeCloseArray([0, 0, 0], 0.5);
    }
  });
});

describe('check (6.52) the geometric card\'s "product of rotations in steps 1 thru 5"', () => {
  it('check (6.52): the product that works is S5 S4 S3 S2 S1 (step 1 rightmost, acting first); S1 S2 S3 S4 S5 does not', () => {
    const steps = geometricSteps(0.9, [1, 2, 3]).map((s) => s.matrix);
    const leftToRight = steps.reduce((acc, S) => matmulN(acc, S, 4), identityN(4));
    const rightToLeft = steps.reduceRight((acc, S) => matmulN(acc, S, 4), identityN(4));
    expect(rightToLeft).toBeCloseArray(threeRotationAxis(0.9, [1, 2, 3]), 1e-15);
    expect(maxDiffOf(leftToRight, threeRotationAxis(0.9, [1, 2, 3]))).toBeGreaterThan(0.1);
  });
});

describe('check (6.60) (6.64) the card\'s R has rows t, u, v; (6.60)\'s R has them as columns', () => {
  it('check (6.64): the card\'s R is (6.60)\'s Rᵀ; its R_V = Rᵀ R_z R is the same matrix as (6.64) R R_z Rᵀ and as (6.52) with R(φ) = Rᵀ', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, v) => {
      const f = orthonormalFrame(v);
      const R60 = frameMatrix(f.t, f.u, f.v); // columns t, u, v: takes z to v
      const card = transposeN(R60, 4); // rows t, u, v: takes v to z (the card's "R ROTATES T, U, V INTO x, y, z")
      expect(transform(card as unknown as Mat4, [...f.v, 0])).toBeCloseArray([0, 0, 1, 0], 4.5e-16);
      expect(transform(R60, [0, 0, 1, 0])).toBeCloseArray([...f.v, 0], 0);
      const cardProduct = matmulN(matmulN(transposeN(card, 4), rotationZ(theta), 4), card, 4);
      const eq64 = matmulN(matmulN(R60, rotationZ(theta), 4), transposeN(R60, 4), 4);
      expect(cardProduct).toBeCloseArray(eq64, 1e-15);
      expect(eq64).toBeCloseArray(rotationAboutAxis(theta, v), 2e-15);
    }), { numRuns: 1000 });
  });

  it('check (6.64): mixing the two conventions (the card\'s formula with (6.60)\'s R) rotates about the wrong axis', () => {
    const f = orthonormalFrame([1, 2, 3]);
    const R60 = frameMatrix(f.t, f.u, f.v);
    const mixed = matmulN(matmulN(transposeN(R60, 4), rotationZ(0.9), 4), R60, 4);
    expect(maxDiffOf(mixed, threeRotationAxis(0.9, [1, 2, 3]))).toBeGreaterThan(0.1);
  });

  it('check (6.62) (6.63): Rᵀ has rows t, u, v and maps t, u, v to x, y, z, as printed', () => {
    const f = orthonormalFrame([-3, 1, 2]);
    const Rt = transposeN(frameMatrix(f.t, f.u, f.v), 4);
    expect(Rt.slice(0, 3)).toBeCloseArray(f.t, 0);
    expect(Rt.slice(4, 7)).toBeCloseArray(f.u, 0);
    expect(Rt.slice(8, 11)).toBeCloseArray(f.v, 0);
    expect(apply4(Rt, [...f.t, 0])).toBeCloseArray([1, 0, 0, 0], 4.5e-16);
  });

  it('check (6.43) (6.46): a rotation\'s rows, not only its columns, are right-handed, as section 6.5 says (property)', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, v) => {
      const Q = upperLeft(rotationAboutAxis(theta, v));
      const r = [Q.slice(0, 3), Q.slice(3, 6), Q.slice(6, 9)];
      expect(cross(r[0] as number[], r[1] as number[])).toBeCloseArray(r[2] as number[], 1e-15);
    }), { numRuns: 1000 });
  });
});

describe('ERRATA.md', () => {
  it('names only tests that exist (every quoted or bracketed erratum/check/(6.N) title is a describe/it title here)', () => {
    const dir = import.meta.dirname;
    const doc = readFileSync(join(dir, 'ERRATA.md'), 'utf8');
    const named = [
      ...[...doc.matchAll(/"((?:erratum|check) \(6\.\d+\)[^"]*|\(6\.\d+\)[^"]*)"/g)].map((m) => m[1] as string),
      ...[...doc.matchAll(/\[((?:erratum|check) \(6\.[^\]]*)\]/g)].map((m) => m[1] as string),
    ];
    const titles = new Set(readdirSync(dir).filter((f) => f.endsWith('.test.ts')).flatMap((f) => scanTitles(readFileSync(join(dir, f), 'utf8')).map(([t]) => t)));
    expect(named.length).toBeGreaterThan(30);
    expect(named.filter((n) => !titles.has(n))).toEqual([]);
  });
});
