// The ONE place a math value becomes a three.js value: row-major Mat4 → THREE.Matrix4, Vec3 → THREE.Vector3.
import { Matrix4, Vector3, type Object3D } from 'three';
import type { Mat4, Vec3 } from '../math/index.ts';

/**
 * Our Mat4 is ROW-MAJOR (entry at row r, column c is m[4r + c]), exactly as the chapter prints it.
 * THREE.Matrix4.set(n11, n12, n13, n14, n21, …) also takes its sixteen arguments ROW BY ROW (only its internal
 * `.elements` storage is column-major), so the numbers pass through in order. Never write `.elements` directly.
 */
export function toMatrix4(m: Mat4, out: Matrix4 = new Matrix4()): Matrix4 {
  return out.set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], m[12], m[13], m[14], m[15]);
}

/** Gives an object the transform `m` (its local matrix; auto-update off, so three never recomposes it). */
export function applyMatrix(object: Object3D, m: Mat4): void {
  object.matrixAutoUpdate = false;
  toMatrix4(m, object.matrix);
  object.matrixWorldNeedsUpdate = true;
}

export function toVector3(v: Vec3, out: Vector3 = new Vector3()): Vector3 {
  return out.set(v[0], v[1], v[2]);
}
