// (6.15)–(6.26): the cross product, its determinant and matrix forms, and its algebraic and geometric properties.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { det3Sarrus, matmulN, transposeN, vecArb } from './reference.ts';
import { add, cross, crossMatrix, crossMatrix4, dot, scaleVector, transform, vector } from '../../src/math/index.ts';
import type { Vec3 } from '../../src/math/index.ts';

const v3 = (a: readonly number[]) => new THREE.Vector3(a[0], a[1], a[2]);
const norm = (a: readonly number[]) => v3(a).length();
const int = (bits: number) => fc.integer({ min: -(2 ** bits), max: 2 ** bits });
const ints = (bits: number) => fc.tuple(int(bits), int(bits), int(bits));
const X: Vec3 = [1, 0, 0], Y: Vec3 = [0, 1, 0], Z: Vec3 = [0, 0, 1];

describe('(6.15) a × b = (a_y b_z − a_z b_y, a_z b_x − a_x b_z, a_x b_y − a_y b_x)', () => {
  it('(6.15) matches the formula exactly on integers and three.js Vector3.cross', () => {
    fc.assert(
      fc.property(ints(20), ints(20), (a, b) => {
        const expected = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        expect(cross(a, b)).toBeCloseArray(expected, 0);
        expect(cross(a, b)).toBeCloseArray(v3(a).cross(v3(b)).toArray(), 0);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.16) a × b as the determinant |x y z; a; b|', () => {
  it('(6.16) each component is the determinant with that basis vector in the first row', () => {
    fc.assert(
      fc.property(ints(15), ints(15), (a, b) => {
        const c = cross(a, b);
        [X, Y, Z].forEach((e, i) => expect([c[i] as number]).toBeCloseArray([det3Sarrus([...e, ...a, ...b])], 0));
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.17) the skew-symmetric χ_a', () => {
  it('(6.17) χ_a b = a × b and χ_aᵀ = −χ_a', () => {
    fc.assert(
      fc.property(ints(20), ints(20), (a, b) => {
        const chi = crossMatrix(a);
        expect(matmulN(chi, [b[0], 0, 0, b[1], 0, 0, b[2], 0, 0], 3).filter((_, i) => i % 3 === 0)).toBeCloseArray(cross(a, b), 0);
        expect(transposeN(chi, 3)).toBeCloseArray(chi.map((e) => -e), 0);
        expect(chi).toBeCloseArray([0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0], 0);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.18) the homogeneous cross-product matrix', () => {
  it('(6.18) [[χ_a, 0], [0, 1]] [b 0]ᵀ = [a × b 0]ᵀ', () => {
    fc.assert(
      fc.property(ints(20), ints(20), (a, b) => {
        expect(transform(crossMatrix4(a), vector(...b))).toBeCloseArray([...cross(a, b), 0], 0);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.19) a × (b + c) = a × b + a × c', () => {
  it('(6.19) holds exactly on integers (property)', () => {
    fc.assert(fc.property(ints(20), ints(20), ints(20), (a, b, c) => {
      expect(cross(a, add(b, c))).toBeCloseArray(add(cross(a, b), cross(a, c)), 0);
    }), { numRuns: 1000 });
  });
  it('(6.19) holds to rounding on reals (property)', () => {
    fc.assert(fc.property(vecArb, vecArb, vecArb, (a, b, c) => {
      expect(cross(a, add(b, c))).toBeCloseArray(add(cross(a, b), cross(a, c)), 8 * Number.EPSILON * norm(a) * (norm(b) + norm(c)));
    }), { numRuns: 1000 });
  });
});

describe('(6.20) α(a × b) = (αa) × b = a × (αb)', () => {
  it('(6.20) holds exactly on integers (property)', () => {
    fc.assert(fc.property(int(10), ints(15), ints(15), (alpha, a, b) => {
      expect(scaleVector(cross(a, b), alpha)).toBeCloseArray(cross(scaleVector(a, alpha), b), 0);
      expect(scaleVector(cross(a, b), alpha)).toBeCloseArray(cross(a, scaleVector(b, alpha)), 0);
    }), { numRuns: 1000 });
  });
});

describe('(6.21) a × b = −b × a', () => {
  it('(6.21) anticommutes exactly (property)', () => {
    fc.assert(fc.property(vecArb, vecArb, (a, b) => {
      expect(cross(a, b)).toBeCloseArray(scaleVector(cross(b, a), -1), 0);
    }), { numRuns: 1000 });
  });
});

describe('(6.22) (a × b) · a = (a × b) · b = 0', () => {
  it('(6.22) holds exactly on integers (property)', () => {
    fc.assert(fc.property(ints(10), ints(10), (a, b) => {
      // exactly zero, of either sign: for a = [−1, 0, −1], b = [−1, 0, −2], a × b = [0, −1, 0] and the dot product
      // adds (−1)·0 + 0·(−1) + (−1)·0 = −0 + −0 + −0, which is −0
      expect(Math.abs(dot(cross(a, b), a))).toBe(0);
      expect(Math.abs(dot(cross(a, b), b))).toBe(0);
    }), { numRuns: 1000 });
  });
  it('(6.22) holds to rounding on reals (property)', () => {
    fc.assert(fc.property(vecArb, vecArb, (a, b) => {
      const bound = 8 * Number.EPSILON * norm(a) * norm(a) * norm(b);
      expect(Math.abs(dot(cross(a, b), a))).toBeLessThanOrEqual(bound * 3);
    }), { numRuns: 1000 });
  });
});

describe('(6.23) (6.24) (6.25) the right-hand rule', () => {
  it('(6.23) x × y = z, (6.24) y × z = x, (6.25) z × x = y', () => {
    expect(cross(X, Y)).toBeCloseArray(Z, 0);
    expect(cross(Y, Z)).toBeCloseArray(X, 0);
    expect(cross(Z, X)).toBeCloseArray(Y, 0);
  });
  it('(6.23)–(6.25) ⟨a, b, a × b⟩ is right-handed: det[a; b; a × b] = ‖a × b‖² ≥ 0 (property)', () => {
    fc.assert(fc.property(ints(10), ints(10), (a, b) => {
      const c = cross(a, b);
      const det = det3Sarrus([...a, ...b, ...c]);
      expect(det).toBe(dot(c, c));
      expect(det).toBeGreaterThanOrEqual(0);
    }), { numRuns: 1000 });
  });
});

describe('(6.26) ‖a × b‖ = ‖a‖ ‖b‖ sin θ', () => {
  it('(6.26) holds with θ from three.js angleTo (property)', () => {
    fc.assert(fc.property(vecArb, vecArb, (a, b) => {
      fc.pre(norm(a) > 1e-3 && norm(b) > 1e-3);
      fc.pre(Math.abs(v3(a).dot(v3(b))) < 0.99 * norm(a) * norm(b)); // three's angleTo uses arccos: ill-conditioned near 0 and π
      const rhs = norm(a) * norm(b) * Math.sin(v3(a).angleTo(v3(b)));
      expect(Math.abs(norm(cross(a, b)) - rhs)).toBeLessThanOrEqual(1e-9 * norm(a) * norm(b));
    }), { numRuns: 1000 });
  });
  it('(6.26) near-parallel: ‖a × b‖ = ‖a‖‖b‖ sin θ for θ = 1e-9 and π − 1e-9', () => {
    for (const theta of [1e-9, Math.PI - 1e-9]) {
      const b: Vec3 = [2 * Math.cos(theta), 2 * Math.sin(theta), 0];
      expect(norm(cross([3, 0, 0], b)) / (3 * 2 * Math.sin(theta))).toBeCloseTo(1, 7);
    }
  });
  it('(6.26) parallel and antiparallel give the zero vector; unit perpendicular give a unit vector', () => {
    expect(cross([1, 2, 3], [2, 4, 6])).toBeCloseArray([0, 0, 0], 0);
    expect(cross([1, 2, 3], [-3, -6, -9])).toBeCloseArray([0, 0, 0], 0);
    const s = Math.SQRT1_2;
    expect(norm(cross([s, s, 0], [-s, s, 0]))).toBeCloseTo(1, 15);
  });
});
