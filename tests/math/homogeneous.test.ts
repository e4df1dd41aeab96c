// (6.1)–(6.7): the homogeneous transform, scale, translation, the z-mirror and handedness, points and vectors.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { fromThree, intVecArb, threeMultiply } from './reference.ts';
import {
  handedness, identity4, mirrorZ, multiply, point, scale, transform, transformPoints, translation, vector,
} from '../../src/math/index.ts';
import type { Mat4, Vec4 } from '../../src/math/index.ts';

const smallInt = fc.integer({ min: -1000, max: 1000 });

describe('(6.1) the 4×4 affine transform of a homogeneous point', () => {
  it('(6.1) M [x y z 1]ᵀ = [ax+by+cz+d, ex+fy+gz+h, ix+jy+kz+l, 1]ᵀ (exact on integers)', () => {
    fc.assert(
      fc.property(fc.array(smallInt, { minLength: 12, maxLength: 12 }), intVecArb, (m, [x, y, z]) => {
        const [a, b, c, d, e, f, g, h, i, j, k, l] = m as [number, number, number, number, number, number, number, number, number, number, number, number];
        const M: Mat4 = [a, b, c, d, e, f, g, h, i, j, k, l, 0, 0, 0, 1];
        expect(transform(M, [x, y, z, 1])).toBeCloseArray([a * x + b * y + c * z + d, e * x + f * y + g * z + h, i * x + j * y + k * z + l, 1], 0);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.1) multiply composes: (A B) X = A (B X), and A B agrees with three.js multiplyMatrices', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 32, maxLength: 32 }), fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 4, maxLength: 4 }), (ab, x) => {
        const A = ab.slice(0, 16) as unknown as Mat4, B = ab.slice(16) as unknown as Mat4, X = x as unknown as Vec4;
        expect(multiply(A, B)).toBeCloseArray(threeMultiply(A, B), 1e-12);
        expect(transform(multiply(A, B), X)).toBeCloseArray(transform(A, transform(B, X)), 1e-11);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.1) transformPoints applies M to x, y, z triples as points (w = 1): equal to three.js applyMatrix4, also in place (property)', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 12, maxLength: 12 }), fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 3, maxLength: 30 }), (m, pts) => {
        const M = [...m, 0, 0, 0, 1] as unknown as Mat4;
        const n = pts.length - (pts.length % 3);
        const src = Float64Array.from(pts.slice(0, n));
        const expected: number[] = [];
        const tm = new THREE.Matrix4().set(...(M as unknown as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number]));
        for (let i = 0; i < n; i += 3) expected.push(...new THREE.Vector3(src[i], src[i + 1], src[i + 2]).applyMatrix4(tm).toArray());
        expect(Array.from(transformPoints(M, src))).toBeCloseArray(expected, 1e-11);
        const inPlace = Float64Array.from(src);
        expect(transformPoints(M, inPlace, inPlace)).toBe(inPlace);
        expect(Array.from(inPlace)).toBeCloseArray(expected, 1e-11);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.1) identity4 leaves every homogeneous vector alone', () => {
    expect(transform(identity4(), [1.5, -2, 3, 1])).toBeCloseArray([1.5, -2, 3, 1], 0);
    expect(multiply(identity4(), translation(1, 2, 3))).toBeCloseArray(translation(1, 2, 3), 0);
  });
});

describe('(6.2) uniform scale S(s)', () => {
  it('(6.2) S(s) [x y z 1]ᵀ = [sx sy sz 1]ᵀ and equals three.js makeScale(s, s, s)', () => {
    fc.assert(
      fc.property(smallInt, intVecArb, (s, [x, y, z]) => {
        expect(transform(scale(s), [x, y, z, 1])).toBeCloseArray([s * x, s * y, s * z, 1], 0);
        expect(scale(s)).toBeCloseArray(fromThree(new THREE.Matrix4().makeScale(s, s, s)), 0);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('(6.3) stretch and squash S(h, v, d)', () => {
  it('(6.3) S(h, v, d) [x y z 1]ᵀ = [hx vy dz 1]ᵀ; S(s) = S(s, s, s)', () => {
    fc.assert(
      fc.property(smallInt, smallInt, smallInt, intVecArb, (h, v, d, [x, y, z]) => {
        expect(transform(scale(h, v, d), [x, y, z, 1])).toBeCloseArray([h * x, v * y, d * z, 1], 0);
        expect(scale(h, h, h)).toBeCloseArray(scale(h), 0);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.3) factors above one stretch and below one squash a sphere of radius 1', () => {
    const p = transform(scale(2, 0.5, 1), [1, 1, 1, 1]);
    expect(p).toBeCloseArray([2, 0.5, 1, 1], 0);
  });
});

describe('(6.4) translation T(a, b, c)', () => {
  it('(6.4) T(a, b, c) [x y z 1]ᵀ = [x+a y+b z+c 1]ᵀ and equals three.js makeTranslation', () => {
    fc.assert(
      fc.property(intVecArb, intVecArb, ([a, b, c], [x, y, z]) => {
        expect(transform(translation(a, b, c), [x, y, z, 1])).toBeCloseArray([x + a, y + b, z + c, 1], 0);
        expect(translation(a, b, c)).toBeCloseArray(fromThree(new THREE.Matrix4().makeTranslation(a, b, c)), 0);
      }),
      { numRuns: 1000 },
    );
  });

  it('(6.4) scales and translations compose into one matrix, and their order matters: T S ≠ S T', () => {
    const TS = multiply(translation(1, 0, 0), scale(2));
    const ST = multiply(scale(2), translation(1, 0, 0));
    expect(transform(TS, [1, 0, 0, 1])).toBeCloseArray([2 * 1 + 1, 0, 0, 1], 0);
    expect(transform(ST, [1, 0, 0, 1])).toBeCloseArray([2 * (1 + 1), 0, 0, 1], 0);
  });
});

describe('(6.5) S(1, 1, −1) and handedness', () => {
  it('(6.5) mirrorZ() = S(1, 1, −1) negates only z', () => {
    expect(mirrorZ()).toBeCloseArray(scale(1, 1, -1), 0);
    expect(transform(mirrorZ(), [1, 2, 3, 1])).toBeCloseArray([1, 2, -3, 1], 0);
  });

  it('(6.5) S(1, 1, −1), S(−1, 1, 1), S(1, −1, 1) and S(−1, −1, −1) all switch handedness (det < 0, as three.js computes)', () => {
    for (const [h, v, d] of [[1, 1, -1], [-1, 1, 1], [1, -1, 1], [-1, -1, -1]] as const) {
      expect(handedness(scale(h, v, d))).toBe('left');
      expect(new THREE.Matrix4().makeScale(h, v, d).determinant()).toBeLessThan(0);
    }
    expect(handedness(identity4())).toBe('right');
    expect(handedness(multiply(mirrorZ(), scale(-1, 1, 1)))).toBe('right');
    expect(handedness([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe('left');
  });

  it('(6.5) applying S(1, 1, −1) twice gives back the identity (it converts both ways)', () => {
    expect(multiply(mirrorZ(), mirrorZ())).toBeCloseArray(identity4(), 0);
  });
});

describe('(6.6) (6.7) points and vectors', () => {
  it('(6.6) (6.7) point(x, y, z) has w = 1 and vector(x, y, z) has w = 0; v = p − o', () => {
    expect(point(1, 2, 3)).toBeCloseArray([1, 2, 3, 1], 0);
    expect(vector(1, 2, 3)).toBeCloseArray([1, 2, 3, 0], 0);
    const p = point(1, 2, 3), o = point(0, 0, 0);
    expect(p.map((pi, i) => pi - (o[i] as number))).toBeCloseArray(vector(1, 2, 3), 0);
  });

  it('(6.7) translation moves a point but not a vector', () => {
    fc.assert(
      fc.property(intVecArb, intVecArb, ([a, b, c], [x, y, z]) => {
        expect(transform(translation(a, b, c), point(x, y, z))).toBeCloseArray([x + a, y + b, z + c, 1], 0);
        expect(transform(translation(a, b, c), vector(x, y, z))).toBeCloseArray([x, y, z, 0], 0);
      }),
      { numRuns: 1000 },
    );
  });
});
