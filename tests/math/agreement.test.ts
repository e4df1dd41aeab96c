// (6.52) (6.64): the geometric way, the algebraic way (literal and closed form) and three.js agree over 10,000+ axes and
// angles, and every R(θ, v) is special orthogonal to rounding — measured EXACTLY (BigInt), free of measuring error.
import { describe, expect, it } from 'vitest';
import './matchers.ts';
import {
  DEGENERATE_AXES, exactDeterminantError, exactOrthogonalityError, floatOrthogonalityError, maxDiffOf, randomAxis, seededRandom,
  threeRotationAxis, unitRef, upperLeft,
} from './reference.ts';
import { cayley, rotationAboutAxis, rotationAboutAxisByFrames, rotationAboutAxisGeometric } from '../../src/math/index.ts';

interface Case { readonly theta: number; readonly v: readonly [number, number, number] }

function cases(): Case[] {
  const rand = seededRandom(20240613);
  const out: Case[] = [];
  for (const [, v] of DEGENERATE_AXES) {
    for (const theta of [0, 1e-9, 0.3, Math.PI / 2, 2, Math.PI - 1e-9, Math.PI, -Math.PI / 3, 5]) out.push({ theta, v });
  }
  for (let i = 0; i < 10_000; i++) out.push({ theta: (4 * rand() - 2) * Math.PI, v: randomAxis(rand, i % 2 === 0) });
  return out;
}

describe('(6.52) (6.64) geometric = algebraic = three.js over 10,000+ random axes and angles', () => {
  const all = cases();
  const worst = { geomVsClosed: 0, framesVsClosed: 0, closedVsThree: 0, geomVsThree: 0, orthExact: 0, detExact: 0, orthFloat: 0, cayleyOrth: 0, cayleyDet: 0 };

  it(`(6.52) (6.64) all four agree within 1e-13 (observed ≤ 4e-15) on ${all.length} cases`, () => {
    expect(all.length).toBeGreaterThanOrEqual(10_000);
    for (const { theta, v } of all) {
      const A = rotationAboutAxis(theta, v);
      const F = rotationAboutAxisByFrames(theta, v);
      const G = rotationAboutAxisGeometric(theta, v);
      const T = threeRotationAxis(theta, unitRef(v)); // three's normalize() cannot take |v| = 1e-200; the direction is the same
      worst.geomVsClosed = Math.max(worst.geomVsClosed, maxDiffOf(G, A));
      worst.framesVsClosed = Math.max(worst.framesVsClosed, maxDiffOf(F, A));
      worst.closedVsThree = Math.max(worst.closedVsThree, maxDiffOf(A, T));
      worst.geomVsThree = Math.max(worst.geomVsThree, maxDiffOf(G, T));
    }
    for (const w of [worst.geomVsClosed, worst.framesVsClosed, worst.closedVsThree, worst.geomVsThree]) {
      expect(w).toBeLessThanOrEqual(1e-13);
      expect(w).toBeLessThanOrEqual(4e-15);
    }
  });

  it('(6.47) (6.52) (6.64) every R(θ, v) built three ways has max|QᵀQ − I| ≤ 1e-15 and |det Q − 1| ≤ 1e-15 (exact), ≤ 2e-15 measured in floating point', () => {
    for (const { theta, v } of all) {
      for (const build of [rotationAboutAxis, rotationAboutAxisByFrames, rotationAboutAxisGeometric]) {
        const Q = upperLeft(build(theta, v));
        worst.orthExact = Math.max(worst.orthExact, exactOrthogonalityError(Q));
        worst.detExact = Math.max(worst.detExact, exactDeterminantError(Q));
        worst.orthFloat = Math.max(worst.orthFloat, floatOrthogonalityError(Q));
      }
    }
    expect(worst.orthExact).toBeLessThanOrEqual(1e-15);
    expect(worst.detExact).toBeLessThanOrEqual(1e-15);
    expect(worst.orthFloat).toBeLessThanOrEqual(2e-15);
  });

  it('(6.49) every Cayley rotation, |v| from 1e-200 to 1e200, has max|QᵀQ − I| and |det Q − 1| ≤ 1e-15 (exact)', () => {
    for (const { theta, v } of all) {
      const scale = Math.tan(Math.abs(theta) / 4); // spread ‖v‖ over (0, ∞)
      const Q = cayley([v[0] * scale, v[1] * scale, v[2] * scale]);
      worst.cayleyOrth = Math.max(worst.cayleyOrth, exactOrthogonalityError(Q));
      worst.cayleyDet = Math.max(worst.cayleyDet, exactDeterminantError(Q));
    }
    expect(worst.cayleyOrth).toBeLessThanOrEqual(1e-15);
    expect(worst.cayleyDet).toBeLessThanOrEqual(1e-15);
    console.log(`precision over ${all.length} cases: ${JSON.stringify(worst)}`);
  });
});
