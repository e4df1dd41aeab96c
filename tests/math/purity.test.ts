// Purity: no public function modifies its arguments (deep-frozen inputs, compared with copies) and results are new arrays.
import { describe, expect, it } from 'vitest';
import * as math from '../../src/math/index.ts';
import { deepFreeze } from './reference.ts';

const R = math.rotationAboutAxis(0.7, [1, 2, 3]);
const Q = math.upperLeft3(R);
const f = math.orthonormalFrame([1, -2, 0.5]);

/** [name, arguments] for every exported function that takes arguments (frozen before the call). */
const CALLS: readonly (readonly [keyof typeof math, readonly unknown[]])[] = [
  ['transform', [R, [1, 2, 3, 1]]], ['multiply', [R, math.translation(1, 2, 3)]], ['transpose4', [R]], ['determinant4', [R]],
  ['multiply3', [Q, Q]], ['transform3', [Q, [1, 2, 3]]], ['transpose3', [Q]], ['determinant3', [Q]], ['homogeneous3', [Q]],
  ['scale', [2]], ['translation', [1, 2, 3]], ['handedness', [R]], ['point', [1, 2, 3]], ['vector', [1, 2, 3]],
  ['add', [[1, 2, 3], [4, 5, 6]]], ['sub', [[1, 2, 3], [4, 5, 6]]], ['scaleVector', [[1, 2, 3], 2]], ['negate', [[1, 2, 3]]],
  ['length', [[1, 2, 3]]], ['unitize', [[1, 2, 3]]], ['maxAbsDiff', [R, R]],
  ['dot', [[1, 2, 3], [4, 5, 6]]], ['dotHomogeneous', [[1, 2, 3, 0], [4, 5, 6, 0]]], ['angleBetween', [[1, 2, 3], [4, 5, 6]]],
  ['componentAlong', [[1, 2, 3], [4, 5, 6]]], ['cross', [[1, 2, 3], [4, 5, 6]]], ['crossMatrix', [[1, 2, 3]]], ['crossMatrix4', [[1, 2, 3]]],
  ['orthonormalFrame', [[1, 2, 3]]], ['rotationX', [1]], ['rotationY', [1]], ['rotationZ', [1]],
  ['upperLeft3', [R]], ['rows3', [Q]], ['columns3', [R]], ['rotationError', [Q]], ['isSpecialOrthogonal', [R]],
  ['cayley', [[1, 2, 3]]], ['cayleyAngle', [[1, 2, 3]]], ['inverseCayley', [Q]],
  ['geometricAngles', [[1, 2, 3]]], ['toXZPlane', [[1, 2, 3]]], ['xzToZ', [[1, 2, 3]]], ['alignToZGeometric', [[1, 2, 3]]],
  ['geometricSteps', [0.5, [1, 2, 3]]], ['rotationAboutAxisGeometric', [0.5, [1, 2, 3]]],
  ['frameMatrix', [f.t, f.u, f.v]], ['alignToZAlgebraic', [[1, 2, 3]]], ['rotationAboutAxisByFrames', [0.5, [1, 2, 3]]],
  ['rotationAboutAxis', [0.5, [1, 2, 3]]],
];

describe('inputs are never mutated', () => {
  it.each(CALLS)('%s leaves deep-frozen arguments unchanged', (name, args) => {
    const copy = structuredClone(args);
    const frozen = deepFreeze(structuredClone(args) as unknown[]);
    const fn = math[name] as (...a: unknown[]) => unknown;
    const result = fn(...frozen); // a write to a frozen array throws in strict-mode module code
    expect(frozen).toEqual(copy);
    // results are fresh values, never one of the inputs
    for (const a of frozen) expect(result).not.toBe(a);
  });

  it('covers every exported function that takes arguments', () => {
    const exported = Object.entries(math).filter(([, v]) => typeof v === 'function').map(([k]) => k);
    const covered = new Set<string>(CALLS.map(([n]) => n));
    expect(exported.filter((k) => !covered.has(k) && !['identity4', 'identity3', 'mirrorZ', 'transformPoints'].includes(k))).toEqual([]);
  });

  it('transformPoints leaves src unchanged when writing to a separate out, and returns out', () => {
    const src = new Float64Array([1, 2, 3, -4, 5, 6]);
    const copy = Float64Array.from(src);
    const out = new Float64Array(6);
    expect(math.transformPoints(R, src, out)).toBe(out);
    expect(src).toEqual(copy);
    expect(math.transformPoints(R, src)).not.toBe(src);
  });

  it('results are new arrays each call: changing one does not change the next', () => {
    const a = math.identity4() as unknown as number[];
    a[0] = 42;
    expect(math.identity4()[0]).toBe(1);
    expect(math.rotationX(0)).not.toBe(math.rotationX(0));
    expect(math.transpose4(math.transpose4(R))).not.toBe(R);
  });
});
