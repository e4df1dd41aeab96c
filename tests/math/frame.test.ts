// (6.27)–(6.35): Gram–Schmidt with the cross product — ⟨t, u, v⟩ orthonormal and right-handed for every axis.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import './matchers.ts';
import { DEGENERATE_AXES, axisArb, unitRef } from './reference.ts';
import { orthonormalFrame } from '../../src/math/index.ts';
import type { Frame, Vec3 } from '../../src/math/index.ts';

// Independent helpers (not src/math): plain formulas.
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const TOL = 5e-16;

function expectOrthonormalRightHanded(f: Frame): void {
  // (6.27)
  expect(Math.abs(dot(f.t, f.u))).toBeLessThanOrEqual(TOL);
  expect(Math.abs(dot(f.u, f.v))).toBeLessThanOrEqual(TOL);
  expect(Math.abs(dot(f.v, f.t))).toBeLessThanOrEqual(TOL);
  // (6.28)
  for (const w of [f.t, f.u, f.v]) expect(Math.abs(dot(w, w) - 1)).toBeLessThanOrEqual(TOL);
  // (6.29)–(6.31)
  expect(cross(f.t, f.u)).toBeCloseArray(f.v, TOL);
  expect(cross(f.u, f.v)).toBeCloseArray(f.t, TOL);
  expect(cross(f.v, f.t)).toBeCloseArray(f.u, TOL);
}

describe('(6.27) (6.28) orthonormal: t · u = u · v = v · t = 0 and ‖t‖ = ‖u‖ = ‖v‖ = 1', () => {
  it('(6.27) (6.28) hold to ≤ 5e-16 for 1,000+ random and degenerate axes (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const f = orthonormalFrame(v);
      for (const [a, b] of [[f.t, f.u], [f.u, f.v], [f.v, f.t]] as const) expect(Math.abs(dot(a, b))).toBeLessThanOrEqual(TOL);
      for (const w of [f.t, f.u, f.v]) expect(Math.abs(dot(w, w) - 1)).toBeLessThanOrEqual(TOL);
    }), { numRuns: 1000 });
  });
});

describe('(6.29) (6.30) (6.31) right-handed: t × u = v, u × v = t, v × t = u', () => {
  it('(6.29) (6.30) (6.31) hold to ≤ 5e-16 for 1,000+ random and degenerate axes (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const f = orthonormalFrame(v);
      expect(cross(f.t, f.u)).toBeCloseArray(f.v, TOL);
      expect(cross(f.u, f.v)).toBeCloseArray(f.t, TOL);
      expect(cross(f.v, f.t)).toBeCloseArray(f.u, TOL);
    }), { numRuns: 1000 });
  });

  it.each(DEGENERATE_AXES)('(6.27)–(6.31) hold for the degenerate axis %s', (_name, v) => {
    const f = orthonormalFrame(v);
    expectOrthonormalRightHanded(f);
    expect(f.v).toBeCloseArray(unitRef(v), 2.3e-16);
  });
});

describe('(6.32) t = (y × v) / ‖y × v‖', () => {
  it('(6.32) matches three.js (0, 1, 0).cross(v̂).normalize() and lies in the xz-plane (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const vh = new THREE.Vector3(...unitRef(v));
      const yv = new THREE.Vector3(0, 1, 0).cross(vh);
      fc.pre(yv.length() > 1e-3);
      const f = orthonormalFrame(v);
      expect(f.t).toBeCloseArray(yv.normalize().toArray(), 1e-15);
      expect(f.t[1]).toBe(0);
    }), { numRuns: 1000 });
  });

  it('(6.32) v is unitized first: the frame of 7v is the frame of v', () => {
    expect(orthonormalFrame([7, 14, -21]).t).toBeCloseArray(orthonormalFrame([1, 2, -3]).t, 2.3e-16);
  });
});

describe('(6.33) u = v × t', () => {
  it('(6.33) u is three.js v̂ × t and needs no unitizing (‖u‖ = 1) (property)', () => {
    fc.assert(fc.property(axisArb, (v) => {
      const f = orthonormalFrame(v);
      const u = new THREE.Vector3(...f.v).cross(new THREE.Vector3(...f.t));
      expect(f.u).toBeCloseArray(u.toArray(), 4.5e-16);
      expect(Math.abs(u.length() - 1)).toBeLessThanOrEqual(4.5e-16);
    }), { numRuns: 1000 });
  });
});

describe('(6.34) (6.35) the special cases v = ±y', () => {
  it('(6.34) v = +y gives the card\'s ⟨x, −z, y⟩ (right-handed), the limit as v → +y from the +z side', () => {
    const f = orthonormalFrame([0, 1, 0]);
    expect([...f.t, ...f.u, ...f.v]).toBeCloseArray([1, 0, 0, 0, 0, -1, 0, 1, 0], 0);
    expectOrthonormalRightHanded(f);
    const near = orthonormalFrame([0, 1, 1e-9]);
    expect([...near.t, ...near.u]).toBeCloseArray([...f.t, ...f.u], 1e-8);
  });

  it('(6.35) v = −y gives the card\'s ⟨x, z, −y⟩ (right-handed), the limit as v → −y from the +z side', () => {
    const f = orthonormalFrame([0, -1, 0]);
    expect([...f.t, ...f.u, ...f.v]).toBeCloseArray([1, 0, 0, 0, 0, 1, 0, -1, 0], 0);
    expectOrthonormalRightHanded(f);
    const near = orthonormalFrame([0, -1, 1e-9]);
    expect([...near.t, ...near.u]).toBeCloseArray([...f.t, ...f.u], 1e-8);
  });

  it('(6.34) (6.35) any positive multiple of ±y takes the same branch: |v| = 1e-300 … 1e300, subnormal', () => {
    for (const s of [1e-300, 4e-320, 1, 1e300]) {
      expect(orthonormalFrame([0, s, 0]).u).toBeCloseArray([0, 0, -1], 0);
      expect(orthonormalFrame([0, -s, 0]).u).toBeCloseArray([0, 0, 1], 0);
    }
  });
});
