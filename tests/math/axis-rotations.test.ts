// (6.36)–(6.41): rotations about x, y and z — the chapter's matrices, its "you can verify" examples, and (non)commuting.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { angleArb, fromThree, maxDiffOf, transposeN } from './reference.ts';
import { multiply, point, rotationX, rotationY, rotationZ, transform } from '../../src/math/index.ts';

const deg = (d: number) => (d * Math.PI) / 180;
const ROUND = 2.3e-16; // |cos(π/2)| = 6.1e-17 and friends: entries exact to rounding

describe('(6.36) R(θ, z)', () => {
  it('(6.36) is [[cos θ, −sin θ, 0, 0], [sin θ, cos θ, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] — equal to three.js makeRotationZ', () => {
    fc.assert(fc.property(angleArb, (t) => {
      const c = Math.cos(t), s = Math.sin(t);
      expect(rotationZ(t)).toBeCloseArray([c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 0);
      expect(rotationZ(t)).toBeCloseArray(fromThree(new THREE.Matrix4().makeRotationZ(t)), 0);
    }), { numRuns: 1000 });
  });

  it('(6.36) −sin θ in row 1, column 2 is counter-clockwise; moved to row 2, column 1 it is clockwise', () => {
    expect(transform(rotationZ(deg(90)), point(1, 0, 0))).toBeCloseArray([0, 1, 0, 1], ROUND);
    expect(transform(transposeN(rotationZ(deg(90)), 4) as never, point(1, 0, 0))).toBeCloseArray([0, -1, 0, 1], ROUND);
  });
});

describe('(6.37) R(90°, z) [1 0 0 1]ᵀ = [0 1 0 1]ᵀ', () => {
  it('(6.37) a point on x goes to y', () => {
    expect(transform(rotationZ(deg(90)), [1, 0, 0, 1])).toBeCloseArray([0, 1, 0, 1], ROUND);
  });
});

describe('(6.38) R(θ, x)', () => {
  it('(6.38) is [[1, 0, 0, 0], [0, cos θ, −sin θ, 0], [0, sin θ, cos θ, 0], [0, 0, 0, 1]] — equal to three.js makeRotationX', () => {
    fc.assert(fc.property(angleArb, (t) => {
      const c = Math.cos(t), s = Math.sin(t);
      expect(rotationX(t)).toBeCloseArray([1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1], 0);
      expect(rotationX(t)).toBeCloseArray(fromThree(new THREE.Matrix4().makeRotationX(t)), 0);
    }), { numRuns: 1000 });
  });
  it('(6.38) "you can verify" R(90°, x) [0 1 0 1]ᵀ = [0 0 1 1]ᵀ: y goes to z', () => {
    expect(transform(rotationX(deg(90)), [0, 1, 0, 1])).toBeCloseArray([0, 0, 1, 1], ROUND);
  });
});

describe('(6.39) R(θ, y)', () => {
  it('(6.39) is [[cos θ, 0, sin θ, 0], [0, 1, 0, 0], [−sin θ, 0, cos θ, 0], [0, 0, 0, 1]] — equal to three.js makeRotationY', () => {
    fc.assert(fc.property(angleArb, (t) => {
      const c = Math.cos(t), s = Math.sin(t);
      expect(rotationY(t)).toBeCloseArray([c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1], 0);
      expect(rotationY(t)).toBeCloseArray(fromThree(new THREE.Matrix4().makeRotationY(t)), 0);
    }), { numRuns: 1000 });
  });
  it('(6.39) "you can verify" R(90°, y) [0 0 1 1]ᵀ = [1 0 0 1]ᵀ: z goes back to x (alphabetical order x → y → z → x)', () => {
    expect(transform(rotationY(deg(90)), [0, 0, 1, 1])).toBeCloseArray([1, 0, 0, 1], ROUND);
    expect(transform(rotationZ(deg(90)), [1, 0, 0, 1])).toBeCloseArray([0, 1, 0, 1], ROUND);
    expect(transform(rotationX(deg(90)), [0, 1, 0, 1])).toBeCloseArray([0, 0, 1, 1], ROUND);
  });
});

describe('(6.40) R(φ, z) R(θ, z) = R(θ, z) R(φ, z) = R(θ + φ, z)', () => {
  it('(6.40) rotations about the same axis commute and add angles — about z, and likewise x and y (property)', () => {
    fc.assert(fc.property(angleArb, angleArb, (theta, phi) => {
      const tol = 8e-16 + 2.3e-16 * (Math.abs(theta) + Math.abs(phi));
      for (const R of [rotationZ, rotationX, rotationY]) {
        expect(multiply(R(phi), R(theta))).toBeCloseArray(multiply(R(theta), R(phi)), 8e-16);
        expect(multiply(R(phi), R(theta))).toBeCloseArray(R(theta + phi), tol);
      }
    }), { numRuns: 1000 });
  });
});

describe('(6.41) R(φ, y) R(θ, x) ≠ R(θ, x) R(φ, y)', () => {
  it('(6.41) about different axes they do not commute: entry (1, 2) differs by exactly sin φ sin θ (property)', () => {
    fc.assert(fc.property(angleArb, angleArb, (theta, phi) => {
      const A = multiply(rotationY(phi), rotationX(theta)), B = multiply(rotationX(theta), rotationY(phi));
      expect(Math.abs(A[1] - B[1] - Math.sin(phi) * Math.sin(theta))).toBeLessThanOrEqual(2.3e-16);
      if (Math.abs(Math.sin(phi) * Math.sin(theta)) > 1e-12) expect(maxDiffOf(A, B)).toBeGreaterThan(1e-13);
    }), { numRuns: 1000 });
  });

  it('(6.41) example: 90° about x then 90° about y sends y to x; the other order sends y to z', () => {
    expect(transform(multiply(rotationY(deg(90)), rotationX(deg(90))), [0, 1, 0, 0])).toBeCloseArray([1, 0, 0, 0], 1e-15);
    expect(transform(multiply(rotationX(deg(90)), rotationY(deg(90))), [0, 1, 0, 0])).toBeCloseArray([0, 0, 1, 0], 1e-15);
  });
});
