// (6.52)–(6.58): the geometric way — rotate v about x into the xz-plane, about y onto z, rotate, and back.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { DEGENERATE_AXES, angleArb, axisArb, fromThree, identityN, matmulN, unitRef } from './reference.ts';
import {
  alignToZAlgebraic, alignToZGeometric, geometricAngles, geometricSteps, multiply, rotationAboutAxis, rotationAboutAxisGeometric,
  rotationX, rotationZ, toXZPlane, transform, transpose4, xzToZ,
} from '../../src/math/index.ts';
import type { Mat4, Vec3 } from '../../src/math/index.ts';

const vec4 = (v: Vec3, w = 0) => [v[0], v[1], v[2], w] as const;
const dot = (a: readonly number[], b: readonly number[]) => (a[0] as number) * (b[0] as number) + (a[1] as number) * (b[1] as number) + (a[2] as number) * (b[2] as number);
const cross = (a: readonly number[], b: readonly number[]): Vec3 => [
  (a[1] as number) * (b[2] as number) - (a[2] as number) * (b[1] as number),
  (a[2] as number) * (b[0] as number) - (a[0] as number) * (b[2] as number),
  (a[0] as number) * (b[1] as number) - (a[1] as number) * (b[0] as number),
];

describe('(6.52) R(θ, v) = R⁻¹(φ) R(θ, z) R(φ)', () => {
  it('(6.52) the geometric R(θ, v) fixes v and turns counter-clockwise seen from +v (property)', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, v) => {
      const R = rotationAboutAxisGeometric(theta, v);
      const vh = unitRef(v);
      expect(transform(R, vec4(vh))).toBeCloseArray(vec4(vh), 1e-15);
      // w ⟂ v: (w × Rw) · v̂ = sin θ for a counter-clockwise turn by θ
      const w = Math.abs(vh[0]) < 0.9 ? cross(vh, [1, 0, 0]) : cross(vh, [0, 1, 0]);
      const wn = Math.hypot(...w);
      const wu: Vec3 = [w[0] / wn, w[1] / wn, w[2] / wn];
      expect(dot(cross(wu, transform(R, vec4(wu))), vh)).toBeCloseTo(Math.sin(theta), 14);
    }), { numRuns: 1000 });
  });

  it('(6.52) any R(φ) that takes v to z gives the same R(θ, v): the geometric and the algebraic R(φ) differ, their R(θ, v) do not (property)', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, v) => {
      const G = alignToZGeometric(v), A = alignToZAlgebraic(v);
      const conj = (P: Mat4) => multiply(transpose4(P), multiply(rotationZ(theta), P));
      expect(conj(G)).toBeCloseArray(conj(A), 2e-15);
    }), { numRuns: 1000 });
    expect(Math.max(...alignToZGeometric([1, 2, 3]).map((g, i) => Math.abs(g - (alignToZAlgebraic([1, 2, 3])[i] as number))))).toBeGreaterThan(0.1);
  });

  it('(6.52) for v = z it is R(θ, z) itself', () => {
    expect(rotationAboutAxisGeometric(0.3, [0, 0, 5])).toBeCloseArray(rotationZ(0.3), 1e-16);
  });
});

describe('(6.53) (6.54) cos φx = z/d, sin φx = y/d, d = √(y² + z²)', () => {
  it('(6.53) (6.54) geometricAngles gives φx from the yz-projection of the unit axis (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const [x, y, z] = unitRef(v);
      const d = Math.sqrt(y * y + z * z);
      fc.pre(d > 1e-6);
      const { phiX, d: dd } = geometricAngles(v);
      expect(Math.abs(Math.cos(phiX) - z / d)).toBeLessThanOrEqual(1e-15 / d);
      expect(Math.abs(Math.sin(phiX) - y / d)).toBeLessThanOrEqual(1e-15 / d);
      expect(Math.abs(dd - d)).toBeLessThanOrEqual(1e-15);
      expect(Math.abs(Math.hypot(x, d) - 1)).toBeLessThanOrEqual(4.5e-16);
    }), { numRuns: 1000 });
  });
});

describe('(6.55) R(φx, x) = [[1, 0, 0, 0], [0, z/d, −y/d, 0], [0, y/d, z/d, 0], [0, 0, 0, 1]]', () => {
  it('(6.55) is the printed matrix, equals three.js makeRotationX(atan2(y, z)), and takes v to v_xz = (x, 0, d) (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const [x, y, z] = unitRef(v);
      const d = Math.sqrt(y * y + z * z);
      fc.pre(d > 1e-6);
      const S1 = toXZPlane(v);
      expect(S1).toBeCloseArray([1, 0, 0, 0, 0, z / d, -y / d, 0, 0, y / d, z / d, 0, 0, 0, 0, 1], 1e-15 / d);
      expect(S1).toBeCloseArray(fromThree(new THREE.Matrix4().makeRotationX(Math.atan2(y, z))), 1e-15 / d);
      expect(transform(S1, [x, y, z, 0])).toBeCloseArray([x, 0, d, 0], 1e-15);
    }), { numRuns: 1000 });
  });

  it('(6.55) Fig. 6.7: it takes the yz-projection (0, y, z) onto the z-axis, at (0, 0, d)', () => {
    const [, y, z] = unitRef([1, 2, 3]);
    const d = Math.hypot(y, z);
    expect(transform(toXZPlane([1, 2, 3]), [0, y, z, 0])).toBeCloseArray([0, 0, d, 0], 2.3e-16);
  });

  it('(6.55) v = ±x (d = 0, where (6.53) divides by zero): R(φx, x) = I, and v is already in the xz-plane', () => {
    expect(toXZPlane([1, 0, 0])).toBeCloseArray(identityN(4), 0);
    expect(toXZPlane([-3, 0, 0])).toBeCloseArray(identityN(4), 0);
    expect(geometricAngles([1, 0, 0])).toEqual({ d: 0, phiX: 0, phiY: Math.PI / 2 });
  });
});

describe('(6.56) (6.57) cos φy = d, sin φy = x', () => {
  it('(6.56) (6.57) geometricAngles gives φy = atan2(x, d) (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const [x, y, z] = unitRef(v);
      const { phiY } = geometricAngles(v);
      expect(Math.abs(Math.cos(phiY) - Math.sqrt(y * y + z * z))).toBeLessThanOrEqual(1e-15);
      expect(Math.abs(Math.sin(phiY) - x)).toBeLessThanOrEqual(1e-15);
    }), { numRuns: 1000 });
  });
});

describe('(6.58) R(φy, y), corrected to R(−φy, y)', () => {
  it('(6.58) xzToZ = [[d, 0, −x, 0], [0, 1, 0, 0], [x, 0, d, 0], [0, 0, 0, 1]] = three.js makeRotationY(−φy), and takes v_xz onto z (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const [x, y, z] = unitRef(v);
      const d = Math.sqrt(y * y + z * z);
      const S2 = xzToZ(v);
      expect(S2).toBeCloseArray([d, 0, -x, 0, 0, 1, 0, 0, x, 0, d, 0, 0, 0, 0, 1], 1e-15);
      expect(S2).toBeCloseArray(fromThree(new THREE.Matrix4().makeRotationY(-Math.atan2(x, d))), 1e-15);
      expect(transform(S2, [x, 0, d, 0])).toBeCloseArray([0, 0, 1, 0], 1e-15);
      expect(transform(alignToZGeometric(v), [x, y, z, 0])).toBeCloseArray([0, 0, 1, 0], 1e-15);
    }), { numRuns: 1000 });
  });

  it('(6.58) v = ±x: the y-step alone takes v onto z', () => {
    for (const s of [1, -1]) {
      expect(transform(xzToZ([s, 0, 0]), [s, 0, 0, 0])).toBeCloseArray([0, 0, 1, 0], 0);
      expect(transform(alignToZGeometric([s * 7, 0, 0]), [s, 0, 0, 0])).toBeCloseArray([0, 0, 1, 0], 0);
      expect(rotationAboutAxisGeometric(0.7, [s, 0, 0])).toBeCloseArray(rotationX(s * 0.7), 2.3e-16);
    }
  });

  it('(6.58) d tiny (v 1e-300 from x) stays accurate: R(θ, v) = R(θ, x) to rounding and v still goes to z', () => {
    const v: Vec3 = [1, 1e-300, -1e-300];
    expect(transform(alignToZGeometric(v), [1, 1e-300, -1e-300, 0])).toBeCloseArray([0, 0, 1, 0], 2.3e-16);
    expect(rotationAboutAxisGeometric(1.1, v)).toBeCloseArray(rotationX(1.1), 2.3e-16);
    expect(toXZPlane(v)).toBeCloseArray(rotationX(Math.atan2(1, -1)), 2.3e-16); // φx from the direction of (0, y, z)
  });

  it.each(DEGENERATE_AXES)('(6.52)–(6.58) the geometric R(φ) takes the degenerate axis %s to z', (_name, v) => {
    expect(transform(alignToZGeometric(v), vec4(unitRef(v)))).toBeCloseArray([0, 0, 1, 0], 4.5e-16);
  });
});

describe('(6.52) the five steps of the geometric card', () => {
  it('(6.52) geometricSteps: S1 into the xz-plane, S2 onto z, S3 = R(θ, z), S4 = S2⁻¹, S5 = S1⁻¹; S5 S4 S3 S2 S1 = R(θ, v) (property)', () => {
    fc.assert(fc.property(angleArb, axisArb, (theta, v) => {
      const steps = geometricSteps(theta, v);
      expect(steps.map((s) => s.step)).toEqual([1, 2, 3, 4, 5]);
      const [S1, S2, S3, S4, S5] = steps.map((s) => s.matrix) as [Mat4, Mat4, Mat4, Mat4, Mat4];
      const vh = unitRef(v);
      const afterStep1 = transform(S1, vec4(vh));
      expect(Math.abs(afterStep1[1])).toBeLessThanOrEqual(4.5e-16); // in the xz-plane
      expect(transform(S2, afterStep1)).toBeCloseArray([0, 0, 1, 0], 4.5e-16);
      expect(S3).toBeCloseArray(rotationZ(theta), 0);
      expect(matmulN(S4, S2, 4)).toBeCloseArray(identityN(4), 4.5e-16);
      expect(matmulN(S5, S1, 4)).toBeCloseArray(identityN(4), 4.5e-16);
      const product = [S4, S3, S2, S1].reduce((acc, S) => matmulN(acc, S, 4), S5 as readonly number[]);
      expect(product).toBeCloseArray(rotationAboutAxisGeometric(theta, v), 2e-15);
      expect(product).toBeCloseArray(rotationAboutAxis(theta, v), 2e-15);
    }), { numRuns: 1000 });
  });

  it('(6.52) every step has a label and the equation it comes from', () => {
    const steps = geometricSteps(0.5, [1, 2, 3]);
    expect(steps.map((s) => s.equation)).toEqual(['6.55', '6.58', '6.36', '6.58', '6.55']);
    for (const s of steps) expect(s.label.length).toBeGreaterThan(10);
  });
});
