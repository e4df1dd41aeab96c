// A thick polyline (WebGL lines are 1 px): a fixed pool of thin cylinders, one per segment, placed by math matrices.
// Not in the kit yet; the rotation figures (axis-rotations, noncommuting, cayley, to-xz-plane) share it from here.
import { Group, Mesh, MeshBasicMaterial, MeshLambertMaterial, SphereGeometry } from 'three';
import { frameMatrix, multiply, orthonormalFrame, scale, translation } from '../../math/index.ts';
import type { Kit } from '../kit.ts';
import { applyMatrix } from '../adapter.ts';
import type { Palette } from '../../embed/palette.ts';

export class Tube {
  readonly object = new Group();
  private readonly segments: Mesh[] = [];
  private readonly joints: Mesh[] = [];
  readonly capacity: number;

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
      const f = orthonormalFrame([dx, dy, dz]);
      applyMatrix(seg, multiply(translation(x, y, z), multiply(frameMatrix(f.t, f.u, f.v), scale(1, 1, len))));
      seg.visible = true;
    }
    for (let i = 0; i < this.joints.length; i++) {
      const j = this.joints[i];
      j.visible = i < n;
      if (j.visible) applyMatrix(j, translation(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]));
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
