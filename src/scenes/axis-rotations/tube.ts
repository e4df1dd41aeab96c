// A thick polyline (WebGL lines are 1 px): a fixed pool of thin cylinders, one per segment, placed by math matrices.
// Not in the kit yet; the rotation figures (axis-rotations, noncommuting, cayley, to-xz-plane) share it from here.
import { Group, Mesh, MeshBasicMaterial, MeshLambertMaterial, SphereGeometry } from 'three';
import { orthonormalFrame, type Mat4 } from '../../math/index.ts';
import type { Kit } from '../kit.ts';
import { applyMatrix } from '../adapter.ts';
import type { Palette } from '../../embed/palette.ts';

export class Tube {
  readonly object = new Group();
  private readonly segments: Mesh[] = [];
  private readonly joints: Mesh[] = [];
  readonly capacity: number;
  /** One placement matrix, rewritten for each segment and joint (row-major, as the math writes it). */
  private readonly m: number[] = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

  /** `capacity` points (capacity − 1 segments) of radius `r`; `opacity` < 1 draws it translucent. */
  constructor(kit: Kit, capacity: number, color: keyof Palette, r = 0.012, opacity = 1) {
    this.capacity = capacity;
    this.object.matrixAutoUpdate = false;
    const material = kit.track(
      opacity < 1
        ? new MeshBasicMaterial({ color: kit.color(color), transparent: true, opacity, depthWrite: false })
        : new MeshLambertMaterial({ color: kit.color(color) }),
    );
    const shaft = kit.shaftGeometry(r);
    // Round joints so a bend shows no gaps (opaque tubes only: translucent joints would double the opacity).
    const ball = kit.track(new SphereGeometry(r, 8, 6));
    for (let i = 0; i < capacity - 1; i++) {
      const m = new Mesh(shaft, material);
      m.matrixAutoUpdate = false;
      m.visible = false;
      this.segments.push(m);
      this.object.add(m);
    }
    for (let i = 0; i < (opacity < 1 ? 0 : capacity); i++) {
      const m = new Mesh(ball, material);
      m.matrixAutoUpdate = false;
      m.visible = false;
      this.joints.push(m);
      this.object.add(m);
    }
  }

  /** Points x0, y0, z0, x1, … (the first `count` points, default all that fit). */
  set(flat: ArrayLike<number>, count = Math.floor(flat.length / 3)): void {
    const n = Math.min(count, this.capacity);
    for (let i = 0; i < this.capacity - 1; i++) {
      const seg = this.segments[i];
      if (i >= n - 1) {
        seg.visible = false;
        continue;
      }
      const x = flat[3 * i], y = flat[3 * i + 1], z = flat[3 * i + 2];
      const dx = flat[3 * i + 3] - x, dy = flat[3 * i + 4] - y, dz = flat[3 * i + 5] - z;
      const len = Math.hypot(dx, dy, dz);
      if (!(len > 1e-9)) {
        seg.visible = false;
        continue;
      }
      // translation(x, y, z) · frameMatrix(t, u, v) · scale(1, 1, len) = the columns t, u, len·v and the tail (6.60):
      // the shaft is built along +z, and the frame's v is the segment's direction.
      const f = orthonormalFrame([dx, dy, dz]);
      const m = this.m;
      m[0] = f.t[0]; m[1] = f.u[0]; m[2] = f.v[0] * len; m[3] = x;
      m[4] = f.t[1]; m[5] = f.u[1]; m[6] = f.v[1] * len; m[7] = y;
      m[8] = f.t[2]; m[9] = f.u[2]; m[10] = f.v[2] * len; m[11] = z;
      applyMatrix(seg, m as unknown as Mat4);
      seg.visible = true;
    }
    for (let i = 0; i < this.joints.length; i++) {
      const j = this.joints[i];
      j.visible = i < n;
      if (!j.visible) continue;
      const m = this.m;
      m[0] = m[5] = m[10] = 1;
      m[1] = m[2] = m[4] = m[6] = m[8] = m[9] = 0;
      m[3] = flat[3 * i];
      m[7] = flat[3 * i + 1];
      m[11] = flat[3 * i + 2];
      applyMatrix(j, m as unknown as Mat4);
    }
  }

  hide(): void {
    for (const m of this.segments) m.visible = false;
    for (const m of this.joints) m.visible = false;
  }
}

/** Makes a Tube (hidden until its first set). */
export function tube(kit: Kit, capacity: number, color: keyof Palette, r = 0.012, opacity = 1): Tube {
  return new Tube(kit, capacity, color, r, opacity);
}
