// (6.42)–(6.47): a rotation's 3×3 part Q is special orthogonal — unit, orthogonal, right-handed rows and columns; Q⁻¹ = Qᵀ.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { angleArb, axisArb, det3Sarrus, glInverse3, identityN, matmulN, transposeN, upperLeft } from './reference.ts';
import {
  columns3, homogeneous3, isSpecialOrthogonal, mirrorZ, rotationAboutAxis, rotationError, rows3, scale, translation, upperLeft3,
} from '../../src/math/index.ts';
import type { Mat3, Vec3 } from '../../src/math/index.ts';

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const rotationArb = fc.tuple(angleArb, axisArb).map(([t, v]) => rotationAboutAxis(t, v));
const TOL = 1e-15;

describe('(6.42) R = [[Q, 0], [0, 1]]', () => {
  it('(6.42) upperLeft3 takes Q out of R, homogeneous3 puts it back, and R has the zero border (property)', () => {
    fc.assert(fc.property(rotationArb, (R) => {
      const Q = upperLeft3(R);
      expect(Q).toBeCloseArray(upperLeft(R), 0);
      expect(homogeneous3(Q)).toBeCloseArray(R, 0);
      expect([R[3], R[7], R[11], R[12], R[13], R[14], R[15]]).toBeCloseArray([0, 0, 0, 0, 0, 0, 1], 0);
      expect(Math.abs(new THREE.Matrix4().set(...R).determinant() - 1)).toBeLessThanOrEqual(2e-15);
    }), { numRuns: 1000 });
  });
});

describe('(6.43) Q = [u₁; u₂; u₃] = [v₁ v₂ v₃]', () => {
  it('(6.43) rows3 gives the rows and columns3 the columns of any matrix (property)', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: -9, max: 9 }), { minLength: 9, maxLength: 9 }), (q) => {
      const Q = q as unknown as Mat3;
      expect(rows3(Q).flat()).toBeCloseArray(q, 0);
      expect(columns3(Q).flat()).toBeCloseArray(transposeN(q, 3), 0);
    }), { numRuns: 1000 });
  });
});

describe('(6.44) ‖u₁‖ = ‖u₂‖ = ‖u₃‖ = 1, and likewise the columns', () => {
  it('(6.44) rows and columns of every rotation are unit vectors (property)', () => {
    fc.assert(fc.property(rotationArb, (R) => {
      for (const w of [...rows3(R), ...columns3(R)]) expect(Math.abs(dot(w, w) - 1)).toBeLessThanOrEqual(TOL);
    }), { numRuns: 1000 });
  });
});

describe('(6.45) u₁ · u₂ = u₂ · u₃ = u₃ · u₁ = 0, and likewise the columns', () => {
  it('(6.45) rows and columns of every rotation are mutually perpendicular (property)', () => {
    fc.assert(fc.property(rotationArb, (R) => {
      for (const [a, b, c] of [rows3(R), columns3(R)]) {
        expect(Math.abs(dot(a, b))).toBeLessThanOrEqual(TOL);
        expect(Math.abs(dot(b, c))).toBeLessThanOrEqual(TOL);
        expect(Math.abs(dot(c, a))).toBeLessThanOrEqual(TOL);
      }
    }), { numRuns: 1000 });
  });
});

describe('(6.46) u₁ × u₂ = u₃, u₂ × u₃ = u₁, u₃ × u₁ = u₂, and likewise the columns', () => {
  it('(6.46) rows AND columns of every rotation are right-handed, as (6.43) claims (property)', () => {
    fc.assert(fc.property(rotationArb, (R) => {
      for (const [a, b, c] of [rows3(R), columns3(R)]) {
        expect(cross(a, b)).toBeCloseArray(c, TOL);
        expect(cross(b, c)).toBeCloseArray(a, TOL);
        expect(cross(c, a)).toBeCloseArray(b, TOL);
      }
    }), { numRuns: 1000 });
  });
});

describe('(6.47) QᵀQ = I, so Q⁻¹ = Qᵀ', () => {
  it('(6.47) QᵀQ = QQᵀ = I, Q⁻¹ (gl-matrix mat3.invert) = Qᵀ and det Q = 1 (property)', () => {
    fc.assert(fc.property(rotationArb, (R) => {
      const Q = upperLeft(R), Qt = transposeN(Q, 3);
      expect(matmulN(Qt, Q, 3)).toBeCloseArray(identityN(3), 2e-15);
      expect(matmulN(Q, Qt, 3)).toBeCloseArray(identityN(3), 2e-15);
      expect(glInverse3(Q)).toBeCloseArray(Qt, 2e-15);
      expect(Math.abs(det3Sarrus(Q) - 1)).toBeLessThanOrEqual(2e-15);
      expect(isSpecialOrthogonal(upperLeft3(R))).toBe(true);
      expect(isSpecialOrthogonal(R)).toBe(true);
    }), { numRuns: 1000 });
  });

  it('(6.47) the 4×4 R is special orthogonal too: RᵀR = I and det R = 1 (section 6.5)', () => {
    const R = rotationAboutAxis(0.8, [1, -2, 0.5]);
    expect(matmulN(transposeN(R, 4), R, 4)).toBeCloseArray(identityN(4), 2e-15);
    expect(rotationError(R).orthogonality).toBeLessThanOrEqual(2e-15);
  });

  it('(6.47) isSpecialOrthogonal refuses non-rotations: a scale, the mirror S(1, 1, −1), a shear, a translation', () => {
    expect(isSpecialOrthogonal(scale(2))).toBe(false);
    expect(isSpecialOrthogonal(mirrorZ())).toBe(false); // orthogonal, but det = −1
    expect(isSpecialOrthogonal([1, 0.1, 0, 0, 1, 0, 0, 0, 1])).toBe(false);
    expect(isSpecialOrthogonal(translation(1, 0, 0))).toBe(false);
    expect(isSpecialOrthogonal([1, 0, 0, 0, 1, 0, 0, 0, NaN])).toBe(false);
    expect(isSpecialOrthogonal([1, 0, 0, 0, 1, 0, 0, 0, 1 + 1e-13])).toBe(true);
    expect(isSpecialOrthogonal([1, 0, 0, 0, 1, 0, 0, 0, 1 + 1e-13], 1e-14)).toBe(false);
  });
});
