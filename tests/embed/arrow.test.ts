// kit.Arrow (the arrows of every figure): where its head ends up, checked against the vectors it was given, and a
// `set` made while the arrow is hidden is where it shows up again (it used to keep its old place).
import { Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { Arrow, Kit } from '../../src/scenes/kit.ts';
import { PALETTES } from '../../src/embed/palette.ts';

const kit = () => new Kit(PALETTES.light, {} as HTMLElement); // no labels: the overlay is never touched

/** World position of the head's far end (the head mesh's local (0, 0, 1)) and of the shaft's far end. */
function ends(a: Arrow): { head: Vector3; shaft: Vector3 } {
  a.object.updateMatrixWorld(true);
  const [shaft, head] = a.object.children as [typeof a.object, typeof a.object];
  return { head: new Vector3(0, 0, 1).applyMatrix4(head.matrixWorld), shaft: new Vector3(0, 0, 1).applyMatrix4(shaft.matrixWorld) };
}

describe('kit.Arrow', () => {
  it('its head ends at from + vec, its shaft where the head begins', () => {
    const a = new Arrow(kit(), { color: 'x' });
    a.set([1, -2, 0.5], [0.3, 2, -1]);
    const { head, shaft } = ends(a);
    expect(head.distanceTo(new Vector3(1.3, 0, -0.5))).toBeLessThan(1e-12);
    const len = Math.hypot(0.3, 2, -1);
    const k = (len - Math.min(0.12, len * 0.4)) / len;
    expect(shaft.distanceTo(new Vector3(1 + 0.3 * k, -2 + 2 * k, 0.5 - 1 * k))).toBeLessThan(1e-12);
    expect(a.object.visible).toBe(true);
  });

  it('set while hidden: shown again, it is at the new place, not the old one', () => {
    const a = new Arrow(kit(), { color: 'y' });
    a.set([0, 0, 0], [1, 0, 0]);
    a.setShown(false);
    expect(a.object.visible).toBe(false);
    a.set([0, 1, 0], [0, 0, -2]);
    expect(a.object.visible).toBe(false);
    a.setShown(true);
    expect(a.object.visible).toBe(true);
    expect(ends(a).head.distanceTo(new Vector3(0, 1, -2))).toBeLessThan(1e-12);
  });

  it('a zero vector hides it; a non-zero one shows it again', () => {
    const a = new Arrow(kit(), { color: 'z' });
    a.set([0, 0, 0], [0, 0, 0]);
    expect(a.object.visible).toBe(false);
    a.set([0, 0, 0], [0, 3, 0]);
    expect(a.object.visible).toBe(true);
    expect(ends(a).head.distanceTo(new Vector3(0, 3, 0))).toBeLessThan(1e-12);
  });
});
