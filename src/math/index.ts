/**
 * The math of Chapter 6, "3-D Transformational Geometry": every numbered equation (6.1)–(6.64) as a pure function.
 *
 * Conventions (stated once, here):
 * - Angles are in radians. Positive angles rotate counter-clockwise seen from the positive axis (right-hand rule).
 * - `Vec3 = readonly [x, y, z]` is an ordinary vector (6.6); `Vec4 = readonly [x, y, z, w]` is homogeneous (6.7):
 *   w = 1 for a point (`point`), w = 0 for a vector (`vector`).
 * - `Mat4` is 16 numbers, ROW-MAJOR, exactly as the chapter prints matrices: the entry at row r, column c
 *   (0-based) is `m[4*r + c]`; `Mat3` is 9 numbers, row-major (`m[3*r + c]`). Column vectors are multiplied on
 *   the right, so in `multiply(A, B)` B acts first. three.js stores column-major: hand a Mat4 to it with
 *   `new THREE.Matrix4().set(...M)` (set() takes row-major arguments) or `.fromArray(transpose4(M))`.
 * - Functions are pure: they never modify their arguments, and return NEW plain arrays (not frozen; typed
 *   `readonly`). Typed arrays are accepted wherever an array is. The one hot-path variant with an output
 *   argument is `transformPoints` (a benchmark asked for it).
 * - Bad input — a wrong-length array, a NaN or infinite entry, a zero axis, a NaN angle, a non-rotation or a
 *   180° rotation given to `inverseCayley`, a product that overflows — throws a `RangeError` whose message
 *   names the function, the argument and the reason, e.g.
 *   "rotationAboutAxis: axis v must be a finite non-zero vector, got [0, 0, 0]". Nothing returns NaN silently.
 * - Axes need not be unit length: they are unitized first without overflow or underflow (scaled by their
 *   largest |component| when needed), so |v| from 1e-300 to 1e300 and subnormal components work.
 * - Every function carries `@equation 6.N` tags (read by `npm run equations`); where the chapter corrects the
 *   source, its doc comment says so. The errata are listed in tests/math/ERRATA.md.
 *
 * Two ways to R(θ, v) (6.52), both exported and proven equal by tests:
 * - the geometric way (6.53)–(6.58): `toXZPlane`, `xzToZ`, `alignToZGeometric`, `geometricSteps`,
 *   `rotationAboutAxisGeometric`;
 * - the algebraic way (6.59)–(6.64): `orthonormalFrame`, `frameMatrix`, `alignToZAlgebraic`,
 *   `rotationAboutAxisByFrames` (the literal R R(θ, z) Rᵀ) and `rotationAboutAxis` (the same product multiplied
 *   out, i.e. Rodrigues' formula — the fast default).
 *
 * Precision: every R(θ, v) built here has max |QᵀQ − I| and |det Q − 1| below 1e-15, measured exactly over 10,000+
 * axes and angles including the degenerate ones (three.js and gl-matrix reach about 1.8e-15), and the three ways
 * agree with three.js's makeRotationAxis to ~1e-15.
 * Storage of results: plain JavaScript arrays (a three.js adapter can `.set(...M)` directly); no scratch state
 * leaks between calls.
 */
export type { Frame, Mat3, Mat4, Vec3, Vec4 } from './types.ts';

// (6.1): matrices and the matrix-vector product
export { identity4, multiply, transform, transformPoints, transpose4, determinant4 } from './mat4.ts';
export { identity3, multiply3, transform3, transpose3, determinant3, homogeneous3 } from './mat3.ts';
// (6.2)–(6.5): scale, translation, handedness
export { scale, translation, mirrorZ } from './scale.ts';
export { handedness } from './handedness.ts';
// (6.6), (6.7): points and vectors
export { point, vector } from './homogeneous.ts';
export { add, sub, scaleVector, negate, length, unitize, maxAbsDiff } from './vec3.ts';
// (6.8)–(6.14): the dot product
export { dot, dotHomogeneous, angleBetween, componentAlong } from './dot.ts';
// (6.15)–(6.18): the cross product
export { cross, crossMatrix, crossMatrix4 } from './cross.ts';
// (6.27)–(6.35): Gram–Schmidt frames
export { orthonormalFrame } from './frame.ts';
// (6.36)–(6.39): rotations about the coordinate axes
export { rotationX, rotationY, rotationZ } from './axis-rotations.ts';
// (6.42)–(6.47): properties of rotation matrices
export { upperLeft3, rows3, columns3, rotationError, isSpecialOrthogonal } from './rotation-properties.ts';
// (6.48)–(6.51): Cayley's formula
export { cayley, cayleyAngle, inverseCayley } from './cayley.ts';
// (6.52)–(6.58): the geometric way
export type { GeometricStep } from './geometric.ts';
export { geometricAngles, toXZPlane, xzToZ, alignToZGeometric, geometricSteps, rotationAboutAxisGeometric } from './geometric.ts';
// (6.59)–(6.64): the algebraic way
export { frameMatrix, alignToZAlgebraic, rotationAboutAxisByFrames, rotationAboutAxis } from './algebraic.ts';
