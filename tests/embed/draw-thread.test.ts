// What the page sends the draw thread (src/scenes/draw/): a three.js scene flattened the way WebGLRenderer lists it
// (its own render list sorts the same objects here, as the independent reference), and a frame packed into one array
// and unpacked unchanged.
import fc from 'fast-check';
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  DirectionalLight,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector4,
  Matrix4,
  type Object3D,
} from 'three';
import { WebGLRenderList } from 'three/src/renderers/webgl/WebGLRenderLists.js';
import { describe, expect, it } from 'vitest';
import { Flattener } from '../../src/scenes/draw/flatten.ts';
import { packFrame, unpackFrame } from '../../src/scenes/draw/pack.ts';
import { LINES, LINE_STRIP, TRIANGLES, type DrawItem } from '../../src/scenes/draw/protocol.ts';

/** A scene of opaque and transparent meshes at many depths, with render orders on objects and on groups. */
function busyScene(rand: () => number): { scene: Scene; camera: PerspectiveCamera; drawn: Object3D[] } {
  const scene = new Scene();
  scene.add(new AmbientLight(0xffffff, 1.6));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, 4, 3);
  scene.add(sun);
  const box = new BoxGeometry(0.2, 0.2, 0.2), ball = new SphereGeometry(0.1, 8, 6);
  const mats = [
    new MeshLambertMaterial({ color: 0xff0000 }),
    new MeshBasicMaterial({ color: 0x00ff00 }),
    new MeshBasicMaterial({ color: 0x0000ff, transparent: true, opacity: 0.4 }),
    new MeshLambertMaterial({ color: 0xffff00, transparent: true, opacity: 0.6 }),
  ];
  const drawn: Object3D[] = [];
  const group = new Group();
  group.renderOrder = 1;
  scene.add(group);
  for (let i = 0; i < 24; i++) {
    const m = new Mesh(i % 2 ? box : ball, mats[Math.floor(rand() * mats.length)]!);
    m.position.set(rand() * 4 - 2, rand() * 4 - 2, rand() * 4 - 2);
    if (rand() < 0.2) m.renderOrder = -1;
    (rand() < 0.3 ? group : scene).add(m);
    drawn.push(m);
  }
  const camera = new PerspectiveCamera(30, 4 / 3, 0.1, 400);
  camera.position.set(3, 2, 6);
  camera.lookAt(0, 0, 0);
  return { scene, camera, drawn };
}

const seeded = (seed: number) => () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

describe('flatten (src/scenes/draw/flatten.ts)', () => {
  it('lists the items in the order three.js’s own render list sorts them', () => {
    for (const seed of [1, 2, 3, 4, 5, 6, 7, 8]) {
      const { scene, camera, drawn } = busyScene(seeded(seed));
      const flattener = new Flattener();
      const flat = flattener.flatten(scene, camera);
      // Which object each item is: its model matrix, matched against the objects' world matrices.
      const order = flat.items.map((it) => drawn.findIndex((o) => o.matrixWorld.elements.every((v, k) => Math.fround(v) === flat.matrices[it.matrix + k])));
      // three's list, fed as WebGLRenderer.projectObject feeds it.
      // (@types/three describes an older signature of this internal class: the shape three 0.187 has, loosely.)
      const list = new (WebGLRenderList as unknown as new () => { init(): void; push(...a: unknown[]): void; sort(): void; opaque: { object: Object3D }[]; transparent: { object: Object3D }[] })();
      list.init();
      const proj = new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
      const walk = (o: Object3D, groupOrder: number) => {
        if (!o.visible) return;
        if ((o as Group).isGroup) groupOrder = o.renderOrder;
        const m = o as Mesh;
        if (m.isMesh) {
          if (!m.geometry.boundingSphere) m.geometry.computeBoundingSphere();
          const c = m.geometry.boundingSphere!.center;
          const z = new Vector4(c.x, c.y, c.z, 1).applyMatrix4(m.matrixWorld).applyMatrix4(proj);
          list.push(m, m.geometry, m.material, groupOrder, z.z / z.w, null, camera);
        }
        for (const ch of o.children) walk(ch, groupOrder);
      };
      walk(scene, 0);
      list.sort();
      const expected = [...list.opaque, ...list.transparent].map((r) => drawn.indexOf(r.object));
      expect(order, `seed ${seed}`).toEqual(expected);
    }
  });

  it('leaves out what three leaves out, takes the lights, clamps the draw range, and resends or drops geometries', () => {
    const scene = new Scene();
    scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 2);
    sun.position.set(0, 0, 5);
    scene.add(sun);
    const hiddenParent = new Group();
    hiddenParent.visible = false;
    hiddenParent.add(new Mesh(new BoxGeometry(), new MeshBasicMaterial()));
    const invisibleMaterial = new Mesh(new BoxGeometry(), new MeshBasicMaterial({ visible: false }));
    const g = new BufferGeometry();
    const pos = new BufferAttribute(new Float32Array(30), 3);
    g.setAttribute('position', pos);
    g.setDrawRange(2, 100); // more than there is: 8 vertices from the third
    const strip = new Line(g, new LineBasicMaterial({ color: 0xff00ff }));
    const segs = new LineSegments(new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(12), 3)), new LineBasicMaterial());
    const empty = new Line(new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(0), 3)), new LineBasicMaterial());
    scene.add(hiddenParent, invisibleMaterial, strip, segs, empty);
    const camera = new PerspectiveCamera();
    camera.position.set(0, 0, 5);
    const f = new Flattener();
    const flat = f.flatten(scene, camera);
    expect(flat.items.map((i) => i.mode).sort()).toEqual([LINES, LINE_STRIP].sort());
    const stripItem = flat.items.find((i) => i.mode === LINE_STRIP)!;
    expect([stripItem.start, stripItem.count]).toEqual([2, 8]);
    expect(flat.ambient.map((x) => +x.toFixed(6))).toEqual([1.6, 1.6, 1.6]);
    expect(flat.lightDirection.map((x) => +x.toFixed(12))).toEqual([0, 0, 1]);
    expect(flat.lightColor).toEqual([2, 2, 2]);
    const first = f.take();
    expect(first.geometries.length).toBe(2); // the strip's and the segments' (the empty line draws nothing)
    f.flatten(scene, camera);
    expect(f.take().geometries).toEqual([]); // nothing new
    pos.needsUpdate = true;
    f.flatten(scene, camera);
    expect(f.take().geometries.map((x) => x.id)).toEqual([stripItem.geometry]);
    g.dispose();
    expect(f.take().drop).toEqual([stripItem.geometry]);
  });
});

describe('pack (src/scenes/draw/pack.ts)', () => {
  const f32 = fc.float({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 }).map(Math.fround);
  const item = fc.record({
    geometry: fc.integer({ min: 1, max: 100000 }),
    mode: fc.constantFrom(TRIANGLES, LINES, LINE_STRIP),
    start: fc.integer({ min: 0, max: 1000 }),
    count: fc.integer({ min: 1, max: 100000 }),
    lit: fc.constantFrom(0 as const, 1 as const),
    color: fc.tuple(f32, f32, f32),
    emissive: fc.tuple(f32, f32, f32),
    opacity: f32,
    transparent: fc.boolean(),
    depthTest: fc.boolean(),
    depthWrite: fc.boolean(),
    side: fc.constantFrom(0 as const, 1 as const, 2 as const),
    model: fc.array(f32, { minLength: 16, maxLength: 16 }),
  });

  it('a packed frame unpacks to the same camera, lights, items and matrices', () => {
    fc.assert(fc.property(fc.array(f32, { minLength: 32, maxLength: 32 }), fc.tuple(f32, f32, f32), fc.array(item, { maxLength: 40 }), (camera, light, raw) => {
      const matrices = new Float32Array(32 + 16 * raw.length);
      matrices.set(camera);
      const items: DrawItem[] = raw.map((r, i) => {
        matrices.set(r.model, 32 + 16 * i);
        return { geometry: r.geometry, mode: r.mode, start: r.start, count: r.count, matrix: 32 + 16 * i, material: { lit: r.lit, color: r.color, emissive: r.emissive, opacity: r.opacity, transparent: r.transparent, depthTest: r.depthTest, depthWrite: r.depthWrite, side: r.side } };
      });
      const frame = { matrices, ambient: light, lightDirection: [0, 1, 0] as [number, number, number], lightColor: [1, 2, 3] as [number, number, number], items };
      const back = unpackFrame(packFrame(frame), { id: 7, width: 10, height: 20, pixelRatio: 2, background: [0.25, 0.5, 1], labels: [], rings: [] })!;
      expect(back.items).toEqual(items);
      expect([...back.matrices]).toEqual([...matrices]);
      expect([back.ambient, back.lightDirection, back.lightColor]).toEqual([light, [0, 1, 0], [1, 2, 3]]);
      expect([back.id, back.width, back.height, back.pixelRatio]).toEqual([7, 10, 20, 2]);
    }));
  });

  it('an array that is not a whole frame is refused (null), not drawn', () => {
    for (const bad of [new Float32Array(0), new Float32Array(40), new Float32Array(41 + 31), [1, 2, 3] as unknown as Float32Array, null as unknown as Float32Array]) {
      expect(unpackFrame(bad, { id: 1, width: 1, height: 1, pixelRatio: 1, background: [0, 0, 0], labels: [], rings: [] })).toBeNull();
    }
  });
});

