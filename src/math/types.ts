// The math layer's value types: row-major matrices and tuple vectors, exactly as the chapter prints them.

/** An ordinary 3-D vector (6.6), `[x, y, z]`. */
export type Vec3 = readonly [number, number, number];

/** A homogeneous column vector (6.7), `[x, y, z, w]`: w = 1 for a point, w = 0 for a vector. */
export type Vec4 = readonly [number, number, number, number];

/** A 3×3 matrix, 9 numbers, ROW-MAJOR: the entry at row r, column c (0-based) is `m[3*r + c]`. */
export type Mat3 = readonly [
  number, number, number,
  number, number, number,
  number, number, number,
];

/** A 4×4 homogeneous matrix, 16 numbers, ROW-MAJOR: the entry at row r, column c (0-based) is `m[4*r + c]`. */
export type Mat4 = readonly [
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
];

/** An orthonormal right-handed coordinate system ⟨t, u, v⟩ (6.27)–(6.31). */
export interface Frame {
  readonly t: Vec3;
  readonly u: Vec3;
  readonly v: Vec3;
}
