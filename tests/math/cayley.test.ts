// (6.48)–(6.51): Cayley's formula — a rotation from any vector, its angle 2·atan‖v‖, and the corrected inverse.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './matchers.ts';
import {
  angleArb, axisArb, exactDeterminantError, exactOrthogonalityError, glInverse3, identityN, matmulN, threeRotationAxis, upperLeft,
} from './reference.ts';
import { cayley, cayleyAngle, crossMatrix, inverseCayley, rotationAboutAxis, upperLeft3 } from '../../src/math/index.ts';
import type { Mat3, Vec3 } from '../../src/math/index.ts';

const I3 = identityN(3);
const add3 = (A: readonly number[], B: readonly number[], s = 1) => A.map((a, i) => a + s * (B[i] as number));
const norm = (v: readonly number[]) => Math.hypot(...v);
/** The literal (6.49): (I + 𝕏_v)(I − 𝕏_v)⁻¹ with gl-matrix's inverse. */
const literalCayley = (v: Vec3) => matmulN(add3(I3, crossMatrix(v)), glInverse3(add3(I3, crossMatrix(v), -1)) as number[], 3);
const moderateVec = fc.tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }));

describe('(6.48) 𝕏_v, the cross-product matrix of v', () => {
  it('(6.48) 𝕏_v w = v × w, the same matrix as χ of (6.17)', () => {
    const v: Vec3 = [1, -2, 3];
    expect(crossMatrix(v)).toBeCloseArray([0, -3, -2, 3, 0, -1, 2, 1, 0], 0);
  });
});

describe('(6.49) Q = (I + 𝕏_v)(I − 𝕏_v)⁻¹', () => {
  it('(6.49) cayley(v) equals the literal product with gl-matrix\'s inverse (property)', () => {
    fc.assert(fc.property(moderateVec, (v) => {
      expect(cayley(v)).toBeCloseArray(literalCayley(v), 1e-14 * (1 + v[0] ** 2 + v[1] ** 2 + v[2] ** 2));
    }), { numRuns: 1000 });
  });

  it('(6.49) is the rotation about v̂ by 2·atan‖v‖, counter-clockwise seen from +v (three.js makeRotationAxis) (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const scaled = norm(v) > 1e-150 && norm(v) < 1e150; // three's normalize() over/underflows outside; the angle does not need it
      const n = scaled ? norm(v) : NaN;
      fc.pre(scaled);
      expect(cayley(v)).toBeCloseArray(upperLeft(threeRotationAxis(2 * Math.atan(n), v)), 1e-15);
    }), { numRuns: 1000 });
  });

  it('(6.49) is special orthogonal to rounding for every v, |v| from 1e-200 to 1e200 (exact measure ≤ 1e-15)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const Q = cayley(v);
      expect(exactOrthogonalityError(Q)).toBeLessThanOrEqual(1e-15);
      expect(exactDeterminantError(Q)).toBeLessThanOrEqual(1e-15);
    }), { numRuns: 1000 });
  });

  it('(6.49) claims: a unit vector gives 90°, the zero vector gives I, 180° needs an infinite vector', () => {
    expect(cayley([0, 0, 1])).toBeCloseArray([0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-16); // R(90°, z)
    expect(cayley([1, 0, 0])).toBeCloseArray(upperLeft(threeRotationAxis(Math.PI / 2, [1, 0, 0])), 1e-16);
    expect(cayley([0, 0, 0])).toBeCloseArray(I3, 0);
    let previous = 0;
    for (const n of [1, 10, 1e3, 1e6, 1e12]) {
      const angle = cayleyAngle([n, 0, 0]);
      expect(angle).toBeGreaterThan(previous);
      expect(angle).toBeLessThan(Math.PI);
      previous = angle;
    }
    expect(cayley([0, 1e300, 0])).toBeCloseArray([-1, 0, 0, 0, 1, 0, 0, 0, -1], 1e-15); // the limit: R(180°, y)
  });
});

describe('(6.50) θ = arccos((1 − v·v)/(1 + v·v))', () => {
  it('(6.50) cayleyAngle equals arccos((1 − v·v)/(1 + v·v)) and 2·atan‖v‖ and the angle of cayley(v) (property)', () => {
    fc.assert(fc.property(moderateVec, (v) => {
      const vv = v[0] ** 2 + v[1] ** 2 + v[2] ** 2;
      const Q = cayley(v);
      const fromTrace = Math.acos(Math.max(-1, Math.min(1, (Q[0] + Q[4] + Q[8] - 1) / 2)));
      fc.pre(vv > 1e-6 && Math.abs(1 - vv) / (1 + vv) < 0.999); // arccos is ill-conditioned near ±1
      expect(Math.abs(cayleyAngle(v) - Math.acos((1 - vv) / (1 + vv)))).toBeLessThanOrEqual(1e-13);
      expect(Math.abs(cayleyAngle(v) - 2 * Math.atan(Math.sqrt(vv)))).toBeLessThanOrEqual(1e-15);
      expect(Math.abs(cayleyAngle(v) - fromTrace)).toBeLessThanOrEqual(1e-13);
    }), { numRuns: 1000 });
  });
});

describe('(6.51) corrected: 𝕏_v = (Q − I)(Q + I)⁻¹', () => {
  it('(6.51) inverseCayley(cayley(v)) = v (property)', () => {
    fc.assert(fc.property(moderateVec, (v) => {
      expect(inverseCayley(cayley(v))).toBeCloseArray(v, 1e-14 * (1 + norm(v) ** 2));
    }), { numRuns: 1000 });
  });

  it('(6.51) cayley(inverseCayley(Q)) = Q for rotations up to 179°, and v equals the literal (Q − I)(Q + I)⁻¹ (property)', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, axis) => {
      const R = rotationAboutAxis(theta, axis);
      const Q = upperLeft3(R);
      fc.pre(1 + Q[0] + Q[4] + Q[8] > 1e-4); // stay ≥ ~0.6° away from 180°
      const v = inverseCayley(Q);
      expect(cayley(v)).toBeCloseArray(Q, 1e-12);
      const X = matmulN(add3(Q, I3, -1), glInverse3(add3(Q, I3)) as number[], 3);
      expect(X).toBeCloseArray(crossMatrix(v), 1e-9 * (1 + norm(v) ** 2));
      expect(norm(v)).toBeCloseTo(Math.tan(Math.acos(Math.max(-1, Math.min(1, (Q[0] + Q[4] + Q[8] - 1) / 2))) / 2), 6);
    }), { numRuns: 1000 });
  });

  it('(6.51) a 180° rotation and a non-rotation are refused with a RangeError naming Q', () => {
    const half: Mat3 = [-1, 0, 0, 0, 1, 0, 0, 0, -1];
    expect(() => inverseCayley(half)).toThrow(RangeError);
    expect(() => inverseCayley(half)).toThrow(/inverseCayley: Q must not be a 180° rotation/);
    expect(() => inverseCayley(upperLeft3(rotationAboutAxis(Math.PI, [1, 2, 3])))).toThrow(/180°/);
    expect(() => inverseCayley([2, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(/inverseCayley: Q must be a rotation/);
    expect(() => inverseCayley([1, 0, 0, 0, 1, 0, 0, 0, -1])).toThrow(/inverseCayley: Q must be a rotation/);
  });
});
