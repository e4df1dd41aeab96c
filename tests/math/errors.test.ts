// Bad input: every public function throws a RangeError whose message names the function, the argument and the reason.
import { describe, expect, it } from 'vitest';
import * as math from '../../src/math/index.ts';

const Z3 = [0, 0, 0] as const;
type Call = readonly [string, () => unknown, RegExp];
const bad = (x: unknown) => x as never;

const CALLS: readonly Call[] = [
  // (6.1)
  ['transform: short M', () => math.transform(bad([1, 2, 3]), [0, 0, 0, 1]), /^transform: M must be a Mat4 \(16 finite numbers\), got an array of length 3$/],
  ['transform: NaN in M', () => math.transform(bad([...math.identity4().slice(0, 15), NaN]), [0, 0, 0, 1]), /^transform: M must be a Mat4 of finite numbers, got \[.*NaN\]$/],
  ['transform: Vec3 for X', () => math.transform(math.identity4(), bad([1, 2, 3])), /^transform: X must be a Vec4/],
  ['transform: overflow', () => math.transform(math.scale(1e300), [1e300, 0, 0, 1]), /^transform: result overflowed/],
  ['multiply: A', () => math.multiply(bad(null), math.identity4()), /^multiply: A must be a Mat4 \(16 finite numbers\), got null$/],
  ['multiply: B Infinity', () => math.multiply(math.identity4(), bad([Infinity, ...math.identity4().slice(1)])), /^multiply: B must be a Mat4 of finite numbers/],
  ['multiply: overflow', () => math.multiply(math.scale(1e200), math.scale(1e200)), /^multiply: result overflowed/],
  ['transpose4: M', () => math.transpose4(bad([])), /^transpose4: M must be a Mat4/],
  ['determinant4: M', () => math.determinant4(bad('abc')), /^determinant4: M must be a Mat4 \(16 finite numbers\), got "abc"$/],
  ['transformPoints: src length', () => math.transformPoints(math.identity4(), new Float64Array(4)), /^transformPoints: src must be a Float64Array of x, y, z triples/],
  ['transformPoints: src type', () => math.transformPoints(math.identity4(), bad([1, 2, 3])), /^transformPoints: src must be a Float64Array/],
  ['transformPoints: projective M', () => math.transformPoints(bad([...math.identity4().slice(0, 12), 0, 0, 1, 1]), new Float64Array(3)), /^transformPoints: M must be affine/],
  ['transformPoints: out length', () => math.transformPoints(math.identity4(), new Float64Array(3), new Float64Array(6)), /^transformPoints: out must be a Float64Array of length 3/],
  ['transformPoints: NaN point', () => math.transformPoints(math.identity4(), new Float64Array([0, 0, 0, 1, NaN, 2])), /^transformPoints: src point 1 must be finite, got \[1, NaN, 2\]$/],
  ['transformPoints: overflow', () => math.transformPoints(math.scale(1e300), new Float64Array([1e300, 0, 0])), /^transformPoints: point 0 overflowed/],
  // 3×3
  ['multiply3: A', () => math.multiply3(bad([1]), math.identity3()), /^multiply3: A must be a Mat3/],
  ['transform3: v', () => math.transform3(math.identity3(), bad([1, NaN, 0])), /^transform3: v must be a Vec3 of finite numbers/],
  ['transpose3: Q', () => math.transpose3(bad(math.identity4())), /^transpose3: Q must be a Mat3 \(9 finite numbers\), got an array of length 16$/],
  ['determinant3: Q', () => math.determinant3(bad(undefined)), /^determinant3: Q must be a Mat3 \(9 finite numbers\), got undefined$/],
  ['homogeneous3: Q', () => math.homogeneous3(bad([1, 2])), /^homogeneous3: Q must be a Mat3/],
  // (6.2)–(6.5)
  ['scale: s NaN', () => math.scale(NaN), /^scale: s must be a finite number, got NaN$/],
  ['scale: two arguments', () => (math.scale as unknown as (...a: number[]) => unknown)(1, 2), /^scale: takes 1 argument S\(s\) or 3 arguments S\(h, v, d\), got 2 arguments$/],
  ['scale: v', () => math.scale(1, Infinity, 1), /^scale: v must be a finite number, got Infinity$/],
  ['scale: d', () => math.scale(1, 1, bad('2')), /^scale: d must be a finite number, got "2"$/],
  ['translation: b', () => math.translation(0, NaN, 0), /^translation: b must be a finite number, got NaN$/],
  ['handedness: singular', () => math.handedness(math.scale(1, 0, 1)), /^handedness: M must have a non-zero finite determinant/],
  ['handedness: length', () => math.handedness(bad([1, 2, 3])), /^handedness: M must be a Mat4/],
  // (6.6), (6.7) and vector helpers
  ['point: x', () => math.point(NaN, 0, 0), /^point: x must be a finite number, got NaN$/],
  ['vector: z', () => math.vector(0, 0, -Infinity), /^vector: z must be a finite number, got -Infinity$/],
  ['add: b', () => math.add([1, 2, 3], bad([1, 2])), /^add: b must be a Vec3 \(3 finite numbers\), got an array of length 2$/],
  ['sub: a', () => math.sub(bad([NaN, 0, 0]), [1, 2, 3]), /^sub: a must be a Vec3 of finite numbers/],
  ['scaleVector: alpha', () => math.scaleVector([1, 2, 3], NaN), /^scaleVector: alpha must be a finite number, got NaN$/],
  ['negate: v', () => math.negate(bad(5)), /^negate: v must be a Vec3 \(3 finite numbers\), got 5$/],
  ['length: v', () => math.length(bad([1, 2, 3, 4])), /^length: v must be a Vec3/],
  ['unitize: zero', () => math.unitize(Z3), /^unitize: v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['unitize: Infinity', () => math.unitize([Infinity, 0, 0]), /^unitize: v must be a finite non-zero vector, got \[Infinity, 0, 0\]$/],
  ['maxAbsDiff: lengths', () => math.maxAbsDiff([1, 2], [1, 2, 3]), /^maxAbsDiff: a and b must be arrays of the same length, got lengths 2 and 3$/],
  // (6.8)–(6.14)
  ['dot: a', () => math.dot(bad([1, 2]), [1, 2, 3]), /^dot: a must be a Vec3/],
  ['dotHomogeneous: A is a point', () => math.dotHomogeneous(math.point(1, 2, 3), math.vector(1, 2, 3)), /^dotHomogeneous: A must be a homogeneous vector \(w = 0\), got \[1, 2, 3, 1\]$/],
  ['dotHomogeneous: B length', () => math.dotHomogeneous(math.vector(1, 2, 3), bad([1, 2, 3])), /^dotHomogeneous: B must be a Vec4/],
  ['angleBetween: a zero', () => math.angleBetween(Z3, [1, 0, 0]), /^angleBetween: a must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['angleBetween: b NaN', () => math.angleBetween([1, 0, 0], [NaN, 0, 0]), /^angleBetween: b must be a finite non-zero vector, got \[NaN, 0, 0\]$/],
  ['componentAlong: b zero', () => math.componentAlong([1, 2, 3], Z3), /^componentAlong: b must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['componentAlong: a', () => math.componentAlong(bad([1, 2, Infinity]), [1, 0, 0]), /^componentAlong: a must be a Vec3 of finite numbers/],
  // (6.15)–(6.18)
  ['cross: a', () => math.cross(bad([1, 2, NaN]), [1, 0, 0]), /^cross: a must be a Vec3 of finite numbers, got \[1, 2, NaN\]$/],
  ['cross: overflow', () => math.cross([1e200, 0, 0], [0, 1e200, 0]), /^cross: result overflowed/],
  ['crossMatrix: a', () => math.crossMatrix(bad([1])), /^crossMatrix: a must be a Vec3/],
  ['crossMatrix4: a', () => math.crossMatrix4(bad({})), /^crossMatrix4: a must be a Vec3 \(3 finite numbers\), got object$/],
  // (6.32)–(6.35)
  ['orthonormalFrame: zero', () => math.orthonormalFrame(Z3), /^orthonormalFrame: v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['orthonormalFrame: NaN', () => math.orthonormalFrame([NaN, 1, 0]), /^orthonormalFrame: v must be a finite non-zero vector, got \[NaN, 1, 0\]$/],
  // (6.36)–(6.39)
  ['rotationX: NaN', () => math.rotationX(NaN), /^rotationX: angle θ must be a finite number, got NaN$/],
  ['rotationY: Infinity', () => math.rotationY(Infinity), /^rotationY: angle θ must be a finite number, got Infinity$/],
  ['rotationZ: string', () => math.rotationZ(bad('90deg')), /^rotationZ: angle θ must be a finite number, got "90deg"$/],
  // (6.42)–(6.47)
  ['upperLeft3: R', () => math.upperLeft3(bad(math.identity3())), /^upperLeft3: R must be a Mat4/],
  ['rows3: Q', () => math.rows3(bad([1, 2, 3])), /^rows3: Q must be a Mat3 \(9 numbers\) or a Mat4 \(16 numbers\)/],
  ['columns3: Q', () => math.columns3(bad([1, 2, 3, 4])), /^columns3: Q must be a Mat3/],
  ['rotationError: Q', () => math.rotationError(bad([])), /^rotationError: Q must be a Mat3/],
  ['isSpecialOrthogonal: Q', () => math.isSpecialOrthogonal(bad([1, 0, 0, 1])), /^isSpecialOrthogonal: Q must be a Mat3/],
  ['isSpecialOrthogonal: tol', () => math.isSpecialOrthogonal(math.identity3(), -1), /^isSpecialOrthogonal: tol must be ≥ 0, got -1$/],
  // (6.48)–(6.51)
  ['cayley: v', () => math.cayley(bad([NaN, 0, 0])), /^cayley: v must be a Vec3 of finite numbers, got \[NaN, 0, 0\]$/],
  ['cayleyAngle: v', () => math.cayleyAngle(bad([1, 2])), /^cayleyAngle: v must be a Vec3/],
  ['inverseCayley: not a rotation', () => math.inverseCayley(math.upperLeft3(math.scale(2))), /^inverseCayley: Q must be a rotation \(max \|QᵀQ − I\| = 3/],
  ['inverseCayley: mirror', () => math.inverseCayley(math.upperLeft3(math.mirrorZ())), /^inverseCayley: Q must be a rotation .*\|det Q − 1\| = 2/],
  ['inverseCayley: 180°', () => math.inverseCayley(math.upperLeft3(math.rotationX(Math.PI))), /^inverseCayley: Q must not be a 180° rotation \(Q \+ I is singular there: 1 \+ tr Q = /],
  ['inverseCayley: length', () => math.inverseCayley(bad(math.identity4())), /^inverseCayley: Q must be a Mat3 \(9 finite numbers\), got an array of length 16$/],
  ['inverseCayley: tol', () => math.inverseCayley(math.identity3(), 0), /^inverseCayley: tol must be > 0, got 0$/],
  // (6.52)–(6.58)
  ['geometricAngles: zero', () => math.geometricAngles(Z3), /^geometricAngles: axis v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['toXZPlane: NaN', () => math.toXZPlane([0, NaN, 1]), /^toXZPlane: axis v must be a finite non-zero vector, got \[0, NaN, 1\]$/],
  ['xzToZ: length', () => math.xzToZ(bad([1, 0])), /^xzToZ: axis v must be a finite non-zero vector \(a Vec3\), got \[1, 0\]$/],
  ['alignToZGeometric: zero', () => math.alignToZGeometric(Z3), /^alignToZGeometric: axis v must be a finite non-zero vector/],
  ['geometricSteps: angle', () => math.geometricSteps(NaN, [1, 0, 0]), /^geometricSteps: angle θ must be a finite number, got NaN$/],
  ['geometricSteps: axis', () => math.geometricSteps(1, Z3), /^geometricSteps: axis v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['rotationAboutAxisGeometric: angle', () => math.rotationAboutAxisGeometric(NaN, [1, 0, 0]), /^rotationAboutAxisGeometric: angle θ must be a finite number, got NaN$/],
  ['rotationAboutAxisGeometric: axis', () => math.rotationAboutAxisGeometric(1, [Infinity, 0, 0]), /^rotationAboutAxisGeometric: axis v must be a finite non-zero vector, got \[Infinity, 0, 0\]$/],
  // (6.59)–(6.64)
  ['frameMatrix: t', () => math.frameMatrix(bad([1, 0]), [0, 1, 0], [0, 0, 1]), /^frameMatrix: t must be a Vec3/],
  ['frameMatrix: not orthonormal', () => math.frameMatrix([1, 0, 0], [1, 0, 0], [0, 0, 1]), /^frameMatrix: ⟨t, u, v⟩ must be orthonormal \(t · u = 1\)/],
  ['frameMatrix: left-handed (6.35)', () => math.frameMatrix([0, 0, -1], [-1, 0, 0], [0, -1, 0]), /^frameMatrix: ⟨t, u, v⟩ must be right-handed \(t × u = \[0, 1, 0\] ≠ v\), got \[0, -1, 0\]$/],
  ['alignToZAlgebraic: zero', () => math.alignToZAlgebraic(Z3), /^alignToZAlgebraic: axis v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['rotationAboutAxisByFrames: angle', () => math.rotationAboutAxisByFrames(NaN, [1, 0, 0]), /^rotationAboutAxisByFrames: angle θ must be a finite number, got NaN$/],
  ['rotationAboutAxisByFrames: axis', () => math.rotationAboutAxisByFrames(1, Z3), /^rotationAboutAxisByFrames: axis v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['rotationAboutAxis: zero axis', () => math.rotationAboutAxis(1, Z3), /^rotationAboutAxis: axis v must be a finite non-zero vector, got \[0, 0, 0\]$/],
  ['rotationAboutAxis: NaN axis', () => math.rotationAboutAxis(1, [NaN, 1, 1]), /^rotationAboutAxis: axis v must be a finite non-zero vector, got \[NaN, 1, 1\]$/],
  ['rotationAboutAxis: Infinity axis', () => math.rotationAboutAxis(1, [0, -Infinity, 1]), /^rotationAboutAxis: axis v must be a finite non-zero vector, got \[0, -Infinity, 1\]$/],
  ['rotationAboutAxis: short axis', () => math.rotationAboutAxis(1, bad([1, 1])), /^rotationAboutAxis: axis v must be a finite non-zero vector \(a Vec3\), got \[1, 1\]$/],
  ['rotationAboutAxis: NaN angle', () => math.rotationAboutAxis(NaN, [0, 0, 1]), /^rotationAboutAxis: angle θ must be a finite number, got NaN$/],
  ['rotationAboutAxis: missing angle', () => (math.rotationAboutAxis as unknown as (...a: unknown[]) => unknown)(undefined, [0, 0, 1]), /^rotationAboutAxis: angle θ must be a finite number, got undefined$/],
];

describe('bad input throws a RangeError that names the argument', () => {
  it.each(CALLS)('%s', (_name, call, message) => {
    let error: unknown;
    try {
      call();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(RangeError);
    expect((error as Error).message).toMatch(message);
  });

  it('covers every exported function', () => {
    const exported = Object.entries(math).filter(([, f]) => typeof f === 'function').map(([k]) => k);
    const tested = new Set(CALLS.map(([name]) => name.split(':')[0]));
    const noArguments = new Set(['identity4', 'identity3', 'mirrorZ']); // nothing to get wrong
    expect(exported.filter((k) => !tested.has(k) && !noArguments.has(k))).toEqual([]);
  });

  it('nothing returns NaN silently: valid extreme inputs give finite results', () => {
    for (const v of [[1e-300, 0, 0], [0, 1e300, -1e300], [5e-324, 5e-324, 0]] as const) {
      for (const M of [math.rotationAboutAxis(2, v), math.rotationAboutAxisGeometric(2, v), math.rotationAboutAxisByFrames(2, v)]) {
        expect(M.every(Number.isFinite)).toBe(true);
      }
      expect(math.cayley(v).every(Number.isFinite)).toBe(true);
    }
  });
});
