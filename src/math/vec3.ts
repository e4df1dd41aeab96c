// Ordinary 3-D vector arithmetic (6.6): sums, scalings, lengths and overflow-safe unitizing.
import { checkNumber, checkVec3, fail } from './errors.ts';
import type { Vec3 } from './types.ts';

// Components whose largest magnitude lies in [2^-500, 2^500] can be squared and summed without overflow or underflow.
const SAFE_MAX = 2 ** 500;
const SAFE_MIN = 2 ** -500;

/**
 * a + b.
 * @equation 6.6
 */
export function add(a: Vec3, b: Vec3): Vec3 {
  checkVec3('add', 'a', a);
  checkVec3('add', 'b', b);
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/**
 * a − b.
 * @equation 6.6
 */
export function sub(a: Vec3, b: Vec3): Vec3 {
  checkVec3('sub', 'a', a);
  checkVec3('sub', 'b', b);
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/**
 * α v, the vector scaled by a real number (the scalar multiplication of (6.11) and (6.20)).
 * @equation 6.11
 */
export function scaleVector(v: Vec3, alpha: number): Vec3 {
  checkVec3('scaleVector', 'v', v);
  checkNumber('scaleVector', 'alpha', alpha);
  return [alpha * v[0], alpha * v[1], alpha * v[2]];
}

/** −v. */
export function negate(v: Vec3): Vec3 {
  checkVec3('negate', 'v', v);
  return [-v[0], -v[1], -v[2]];
}

/** ‖v‖ = √(x² + y² + z²) without the squares leaving the finite range, for ANY finite v (internal, unchecked). */
export function safeNorm(x: number, y: number, z: number): number {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0) return 0;
  if (m > SAFE_MAX || m < SAFE_MIN) {
    const a = x / m, b = y / m, c = z / m;
    return m * Math.sqrt(a * a + b * b + c * c);
  }
  return Math.sqrt(x * x + y * y + z * z);
}

/**
 * ‖v‖ = √(v · v), overflow- and underflow-safe (|v| from 1e-300 to 1e300 is exact to rounding).
 * @equation 6.8
 */
export function length(v: Vec3): number {
  checkVec3('length', 'v', v);
  return safeNorm(v[0], v[1], v[2]);
}

/**
 * The unit vector of a finite non-zero axis; the reusable core of every function that takes an axis.
 * Scales by max |component| first when the components are outside [2^-500, 2^500], so squares never
 * overflow or underflow. Throws `RangeError("fn: arg must be a finite non-zero vector, got …")`.
 */
export function unitAxis(fn: string, arg: string, v: unknown): Vec3 {
  if (!(Array.isArray(v) || ArrayBuffer.isView(v)) || (v as ArrayLike<number>).length !== 3) {
    fail(fn, arg, 'must be a finite non-zero vector (a Vec3)', v);
  }
  const w = v as ArrayLike<number>;
  let x = w[0] as number, y = w[1] as number, z = w[2] as number;
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  const m = ax > ay ? (ax > az ? ax : az) : ay > az ? ay : az;
  // NaN components fail every comparison; Infinity fails m < Infinity; the zero vector fails m > 0; so do non-numbers.
  if (!(m > 0 && m < Infinity && ax === ax && ay === ay && az === az) || typeof x !== 'number' || typeof y !== 'number' || typeof z !== 'number') {
    fail(fn, arg, 'must be a finite non-zero vector', v);
  }
  if (m > SAFE_MAX || m < SAFE_MIN) {
    x /= m;
    y /= m;
    z /= m;
  }
  const n = Math.sqrt(x * x + y * y + z * z);
  return [x / n, y / n, z / n];
}

/**
 * v / ‖v‖, the unit vector in v's direction ("if v is not unit length, we first unitize it", before (6.32)).
 * Overflow/underflow-safe: scales by max |component| first, so |v| from 1e-300 to 1e300 and subnormal
 * components work. Throws a RangeError for a zero, NaN or infinite v.
 * @equation 6.32
 */
export function unitize(v: Vec3): Vec3 {
  return unitAxis('unitize', 'v', v);
}

/**
 * The largest absolute difference between two equally long arrays of numbers: max_i |a_i − b_i|.
 * Works for Vec3, Vec4, Mat3 and Mat4 alike.
 */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a == null || b == null || typeof a.length !== 'number' || a.length !== b.length) {
    throw new RangeError(`maxAbsDiff: a and b must be arrays of the same length, got lengths ${a?.length} and ${b?.length}`);
  }
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs((a[i] as number) - (b[i] as number));
    if (Number.isNaN(d)) return NaN;
    if (d > m) m = d;
  }
  return m;
}
