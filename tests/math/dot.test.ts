// (6.8)–(6.14): the dot product, its homogeneous form, the angle between vectors and the component along a vector.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { intVecArb, matmulShaped, vecArb } from './reference.ts';
import { add, angleBetween, componentAlong, dot, dotHomogeneous, scaleVector, sub, vector } from '../../src/math/index.ts';
import type { Vec3 } from '../../src/math/index.ts';

const v3 = (a: readonly number[]) => new THREE.Vector3(a[0], a[1], a[2]);
const norm = (a: readonly number[]) => v3(a).length();
const nonZero = vecArb.filter((a) => norm(a) > 1e-3);
const smallAlpha = fc.integer({ min: -1000, max: 1000 });

describe('(6.8) a · b = a_x b_x + a_y b_y + a_z b_z', () => {
  it('(6.8) matches the formula exactly on integers and three.js Vector3.dot', () => {
    fc.assert(
      fc.property(intVecArb, intVecArb, (a, b) => {
        expect(dot(a, b)).toBe(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
        expect(dot(a, b)).toBe(v3(a).dot(v3(b)));
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.8) a · a = ‖a‖² and a · b = b · a', () => {
    fc.assert(
      fc.property(intVecArb, intVecArb, (a, b) => {
        expect(dot(a, a)).toBe(v3(a).lengthSq());
        expect(dot(a, b)).toBe(dot(b, a));
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.9) a · b = AᵀB for homogeneous columns A, B', () => {
  it('(6.9) dotHomogeneous equals the 1×4 by 4×1 matrix product AᵀB and the ordinary dot product', () => {
    fc.assert(
      fc.property(intVecArb, intVecArb, (a, b) => {
        const A = vector(...a), B = vector(...b);
        const AtB = matmulShaped({ rows: 1, cols: 4, data: A }, { rows: 4, cols: 1, data: B });
        expect(AtB.rows * AtB.cols).toBe(1);
        expect(dotHomogeneous(A, B)).toBe(AtB.data[0]);
        expect(dotHomogeneous(A, B)).toBe(dot(a, b));
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.10) a · (b + c) = a · b + a · c', () => {
  it('(6.10) holds exactly on integer vectors (property)', () => {
    fc.assert(
      fc.property(intVecArb, intVecArb, intVecArb, (a, b, c) => {
        expect(dot(a, add(b, c))).toBe(dot(a, b) + dot(a, c));
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.10) holds to rounding on real vectors (property)', () => {
    fc.assert(
      fc.property(vecArb, vecArb, vecArb, (a, b, c) => {
        const bound = 4 * Number.EPSILON * norm(a) * (norm(b) + norm(c));
        expect(Math.abs(dot(a, add(b, c)) - (dot(a, b) + dot(a, c)))).toBeLessThanOrEqual(bound);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.11) α(a · b) = (αa) · b = a · (αb)', () => {
  it('(6.11) holds exactly on integers (property)', () => {
    fc.assert(
      fc.property(smallAlpha, intVecArb, intVecArb, (alpha, a, b) => {
        expect([alpha * dot(a, b)]).toBeCloseArray([dot(scaleVector(a, alpha), b)], 0);
        expect([alpha * dot(a, b)]).toBeCloseArray([dot(a, scaleVector(b, alpha))], 0);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.11) holds to rounding on reals (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e3, max: 1e3, noNaN: true }).map((x) => (Math.abs(x) < 1e-30 ? 0 : x)), vecArb, vecArb, (alpha, a, b) => {
        const bound = 4 * Number.EPSILON * Math.abs(alpha) * norm(a) * norm(b);
        expect(Math.abs(alpha * dot(a, b) - dot(scaleVector(a, alpha), b))).toBeLessThanOrEqual(bound);
        expect(Math.abs(alpha * dot(a, b) - dot(a, scaleVector(b, alpha)))).toBeLessThanOrEqual(bound);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.12) a · b = ‖a‖ ‖b‖ cos θ', () => {
  it('(6.12) holds with θ = angleBetween(a, b) (property)', () => {
    fc.assert(
      fc.property(nonZero, nonZero, (a, b) => {
        const lhs = dot(a, b), rhs = norm(a) * norm(b) * Math.cos(angleBetween(a, b));
        expect(Math.abs(lhs - rhs)).toBeLessThanOrEqual(1e-12 * norm(a) * norm(b));
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.12) Fig. 6.4 signs: perpendicular → 0, same way → positive, opposite ways → negative', () => {
    expect(dot([1, 0, 0], [0, 5, 0])).toBe(0);
    expect(dot([1, 0, 0], [1, 5, 0])).toBeGreaterThan(0);
    expect(dot([1, 0, 0], [-1, 5, 0])).toBeLessThan(0);
    expect(angleBetween([1, 0, 0], [0, 5, 0])).toBeCloseTo(Math.PI / 2, 15);
  });
});

describe('(6.13) cos θ = a · b / (‖a‖ ‖b‖)', () => {
  it('(6.13) angleBetween agrees with arccos(a · b / (‖a‖‖b‖)) where it is well-conditioned, and with three.js angleTo', () => {
    fc.assert(
      fc.property(nonZero, nonZero, (a, b) => {
        const cos = dot(a, b) / (norm(a) * norm(b));
        fc.pre(Math.abs(cos) < 0.99);
        expect(Math.abs(angleBetween(a, b) - Math.acos(cos))).toBeLessThanOrEqual(1e-13);
        expect(Math.abs(angleBetween(a, b) - v3(a).angleTo(v3(b)))).toBeLessThanOrEqual(1e-13);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.13) stays accurate for tiny angles, lengths 1e-200 … 1e200 and antiparallel vectors', () => {
    expect(angleBetween([1, 0, 0], [1, 1e-10, 0])).toBeCloseTo(1e-10, 20);
    expect(angleBetween([1e-200, 0, 0], [0, 1e200, 0])).toBeCloseTo(Math.PI / 2, 15);
    expect(angleBetween([1, 2, 3], [-2, -4, -6])).toBeCloseTo(Math.PI, 15);
    expect(angleBetween([1, 2, 3], [2, 4, 6])).toBe(0);
  });
});

describe('(6.14) a_b = (a · b / b · b) b', () => {
  it('(6.14) matches the formula, leaves a − a_b perpendicular to b, and has length a·b/‖b‖ (Fig. 6.5)', () => {
    fc.assert(
      fc.property(vecArb, nonZero, (a, b) => {
        const ab = componentAlong(a, b);
        const k = dot(a, b) / dot(b, b);
        const scale = norm(a) + 1e-300;
        expect(ab).toBeCloseArray([k * b[0], k * b[1], k * b[2]], 1e-12 * scale);
        expect(Math.abs(dot(sub(a, ab), b))).toBeLessThanOrEqual(1e-12 * scale * norm(b));
        expect(Math.abs(Math.sign(dot(a, b)) * norm(ab) - dot(a, b) / norm(b))).toBeLessThanOrEqual(1e-12 * scale);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.14) with ‖b‖ = 1, a · b is the portion along b; a = (a·x, a·y, a·z)', () => {
    const a: Vec3 = [3, -4, 12];
    expect(componentAlong(a, [0, 1, 0])).toBeCloseArray([0, dot(a, [0, 1, 0]), 0], 0);
    expect([dot(a, [1, 0, 0]), dot(a, [0, 1, 0]), dot(a, [0, 0, 1])]).toBeCloseArray(a, 0);
  });

  it('(6.14) does not overflow in b · b for |b| = 1e200 or underflow for 1e-200', () => {
    expect(componentAlong([1, 2, 3], [1e200, 0, 0])).toBeCloseArray([1, 0, 0], 1e-15);
    expect(componentAlong([1, 2, 3], [0, 1e-200, 0])).toBeCloseArray([0, 2, 0], 1e-15);
  });
});
