// (6.59)–(6.64): the algebraic way — the frame matrix R of ⟨t, u, v⟩, its transpose, and R(θ, v) = R R(θ, z) Rᵀ.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { DEGENERATE_AXES, angleArb, axisArb, fromThree, threeRotationAxis, unitRef } from './reference.ts';
import {
  alignToZAlgebraic, frameMatrix, orthonormalFrame, rotationAboutAxis, rotationAboutAxisByFrames, rotationZ, transform, transpose4,
} from '../../src/math/index.ts';
import type { Vec3 } from '../../src/math/index.ts';

const vec4 = (v: readonly number[], w = 0) => [v[0], v[1], v[2], w] as const;
const moderateAxis = axisArb.filter((v) => { const n = Math.hypot(...v); return n > 1e-150 && n < 1e150; });

describe('(6.59) t = (y × v)/‖y × v‖, u = v × t', () => {
  it('(6.59) the algebraic R(φ) (rows t, u, v) takes v̂ to z for every axis (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      expect(transform(alignToZAlgebraic(v), vec4(unitRef(v)))).toBeCloseArray([0, 0, 1, 0], 4.5e-16);
    }), { numRuns: 1000 });
  });

  it('(6.59) t and u are three.js\'s (0, 1, 0) × v̂ normalized and v̂ × t, away from ±y (property)', () => {
    fc.assert(fc.property(moderateAxis, (v) => {
      const vh = new THREE.Vector3(...unitRef(v));
      const t = new THREE.Vector3(0, 1, 0).cross(vh);
      fc.pre(t.length() > 1e-3);
      t.normalize();
      const f = orthonormalFrame(v);
      expect(f.t).toBeCloseArray(t.toArray(), 1e-15);
      expect(f.u).toBeCloseArray(vh.clone().cross(t).toArray(), 1e-15);
    }), { numRuns: 1000 });
  });
});

describe('(6.60) R = [t u v] as columns', () => {
  it('(6.60) frameMatrix puts t, u, v in columns 1–3 and [0 0 0 1] in the last row', () => {
    const { t, u, v } = orthonormalFrame([1, 2, 3]);
    const R = frameMatrix(t, u, v);
    expect(R).toBeCloseArray([t[0], u[0], v[0], 0, t[1], u[1], v[1], 0, t[2], u[2], v[2], 0, 0, 0, 0, 1], 0);
  });

  it('(6.60) needs a right-handed orthonormal ⟨t, u, v⟩: a left-handed or non-unit one is refused', () => {
    const X: Vec3 = [1, 0, 0], Y: Vec3 = [0, 1, 0], Z: Vec3 = [0, 0, 1];
    expect(() => frameMatrix(X, Y, Z)).not.toThrow();
    expect(() => frameMatrix(Y, X, Z)).toThrow(/frameMatrix: ⟨t, u, v⟩ must be right-handed/);
    expect(() => frameMatrix([2, 0, 0], Y, Z)).toThrow(/frameMatrix: ⟨t, u, v⟩ must be orthonormal/);
    expect(() => frameMatrix(X, [0, 1, 1e-3], Z)).toThrow(/must be orthonormal/);
  });
});

describe('(6.61) R x = t, R y = u, R z = v', () => {
  it('(6.61) R takes the coordinate axes onto the frame (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const f = orthonormalFrame(v);
      const R = frameMatrix(f.t, f.u, f.v);
      expect(transform(R, [1, 0, 0, 0])).toBeCloseArray(vec4(f.t), 0);
      expect(transform(R, [0, 1, 0, 0])).toBeCloseArray(vec4(f.u), 0);
      expect(transform(R, [0, 0, 1, 0])).toBeCloseArray(vec4(f.v), 0);
    }), { numRuns: 1000 });
  });
});

describe('(6.62) Rᵀ = R⁻¹ has rows t, u, v', () => {
  it('(6.62) Rᵀ equals three.js\'s inverse of R and alignToZAlgebraic (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const f = orthonormalFrame(v);
      const R = frameMatrix(f.t, f.u, f.v);
      expect(transpose4(R)).toBeCloseArray(fromThree(new THREE.Matrix4().set(...R).invert()), 1e-15);
      expect(transpose4(R)).toBeCloseArray(alignToZAlgebraic(v), 0);
    }), { numRuns: 1000 });
  });
});

describe('(6.63) Rᵀ t = x, Rᵀ u = y, Rᵀ v = z', () => {
  it('(6.63) Rᵀ takes the frame back onto the axes: [t·t, u·t, v·t] = [1, 0, 0] (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const f = orthonormalFrame(v);
      const Rt = transpose4(frameMatrix(f.t, f.u, f.v));
      expect(transform(Rt, vec4(f.t))).toBeCloseArray([1, 0, 0, 0], 4.5e-16);
      expect(transform(Rt, vec4(f.u))).toBeCloseArray([0, 1, 0, 0], 4.5e-16);
      expect(transform(Rt, vec4(f.v))).toBeCloseArray([0, 0, 1, 0], 4.5e-16);
    }), { numRuns: 1000 });
  });
});

describe('(6.64) R(θ, v) = R R(θ, z) Rᵀ', () => {
  it('(6.64) the literal product, the closed form and three.js makeRotationAxis agree (property)', () => {
    fc.assert(fc.property(angleArb, moderateAxis, (theta, v) => {
      const byFrames = rotationAboutAxisByFrames(theta, v);
      expect(rotationAboutAxis(theta, v)).toBeCloseArray(byFrames, 2e-15);
      expect(byFrames).toBeCloseArray(threeRotationAxis(theta, v), 2e-15);
    }), { numRuns: 1000 });
  });

  it('(6.64) the closed form is the product multiplied out: cos θ I + sin θ 𝕏_v + (1 − cos θ) v vᵀ (property)', () => {
    fc.assert(fc.property(angleArb, moderateAxis, (theta, v) => {
      const [x, y, z] = unitRef(v);
      const c = Math.cos(theta), s = Math.sin(theta), k = 1 - c;
      const expected = [
        c + k * x * x, k * x * y - s * z, k * x * z + s * y, 0,
        k * x * y + s * z, c + k * y * y, k * y * z - s * x, 0,
        k * x * z - s * y, k * y * z + s * x, c + k * z * z, 0,
        0, 0, 0, 1,
      ];
      expect(rotationAboutAxis(theta, v)).toBeCloseArray(expected, 2e-15);
    }), { numRuns: 1000 });
  });

  it('(6.64) for v = z, R R(θ, z) Rᵀ = R(θ, z)', () => {
    expect(rotationAboutAxisByFrames(0.4, [0, 0, 1])).toBeCloseArray(rotationZ(0.4), 1e-16);
    expect(rotationAboutAxis(0.4, [0, 0, 1])).toBeCloseArray(rotationZ(0.4), 2.3e-16);
  });

  it.each(DEGENERATE_AXES)('(6.64) closed form = literal product for the degenerate axis %s', (_name, v) => {
    for (const theta of [0.3, Math.PI / 2, Math.PI, -2.5]) {
      expect(rotationAboutAxis(theta, v)).toBeCloseArray(rotationAboutAxisByFrames(theta, v), 2e-15);
    }
  });
});
