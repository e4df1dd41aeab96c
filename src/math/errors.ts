// Input validation: every bad argument becomes a RangeError that names the function, the argument and the reason.
import type { Mat3, Mat4, Vec3, Vec4 } from './types.ts';

/** Formats a value for an error message: arrays as `[a, b, c]`, numbers as JavaScript prints them. */
export function describeValue(x: unknown): string {
  if (x === null) return 'null';
  if (x === undefined) return 'undefined';
  if (typeof x === 'number') return Object.is(x, -0) ? '-0' : String(x);
  if (typeof x === 'string') return JSON.stringify(x);
  if (Array.isArray(x) || ArrayBuffer.isView(x)) {
    const items = Array.from(x as ArrayLike<unknown>);
    const shown = items.slice(0, 16).map(describeValue).join(', ');
    return `[${shown}${items.length > 16 ? `, … (${items.length} entries)` : ''}]`;
  }
  return typeof x;
}

/** Throws `RangeError("fn: arg reason, got value")`. */
export function fail(fn: string, arg: string, reason: string, got: unknown): never {
  throw new RangeError(`${fn}: ${arg} ${reason}, got ${describeValue(got)}`);
}

/** A finite number (angles, scale factors, offsets, coordinates). */
export function checkNumber(fn: string, arg: string, x: unknown): number {
  if (typeof x !== 'number' || !Number.isFinite(x)) fail(fn, arg, 'must be a finite number', x);
  return x;
}

function isArrayLikeOfLength(x: unknown, n: number): x is ArrayLike<number> {
  return (Array.isArray(x) || ArrayBuffer.isView(x)) && (x as ArrayLike<number>).length === n;
}

function allFinite(x: ArrayLike<number>): boolean {
  for (let i = 0; i < x.length; i++) {
    const e = x[i];
    if (typeof e !== 'number' || !Number.isFinite(e)) return false;
  }
  return true;
}

function checkArray(fn: string, arg: string, x: unknown, n: number, what: string): void {
  if (!isArrayLikeOfLength(x, n)) {
    const got = Array.isArray(x) || ArrayBuffer.isView(x) ? `an array of length ${(x as ArrayLike<unknown>).length}` : describeValue(x);
    throw new RangeError(`${fn}: ${arg} must be ${what} (${n} finite numbers), got ${got}`);
  }
  if (!allFinite(x)) fail(fn, arg, `must be ${what} of finite numbers`, x);
}

/** Three finite numbers. */
export function checkVec3(fn: string, arg: string, x: unknown): Vec3 {
  checkArray(fn, arg, x, 3, 'a Vec3');
  return x as Vec3;
}

/** Four finite numbers. */
export function checkVec4(fn: string, arg: string, x: unknown): Vec4 {
  checkArray(fn, arg, x, 4, 'a Vec4');
  return x as Vec4;
}

/** Nine finite numbers. */
export function checkMat3(fn: string, arg: string, x: unknown): Mat3 {
  checkArray(fn, arg, x, 9, 'a Mat3');
  return x as Mat3;
}

/** Sixteen finite numbers. */
export function checkMat4(fn: string, arg: string, x: unknown): Mat4 {
  checkArray(fn, arg, x, 16, 'a Mat4');
  return x as Mat4;
}

/** Throws when a freshly computed result overflowed (an input was finite but the product is not). */
export function checkResultFinite(fn: string, result: ArrayLike<number>): void {
  if (!allFinite(result)) throw new RangeError(`${fn}: result overflowed to a non-finite value, got ${describeValue(result)}`);
}
