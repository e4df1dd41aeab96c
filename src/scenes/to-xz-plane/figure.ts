// Fig 6.7, (6.53)–(6.55): v and its shadow v_yz on the yz-plane turn together about x by φx; the shadow lands on the
// z-axis exactly when v lands in the xz-plane, at v_xz = (x, 0, d). cos φx = z/d, sin φx = y/d come from v itself.
import { geometricAngles, maxAbsDiff, rotationX, rotationY, toXZPlane, transform, unitize, type Mat4, type Vec3 } from '../../math/index.ts';
import { CircleGeometry, DoubleSide, Mesh, MeshBasicMaterial } from 'three';
import { defineFigure } from '../contract.ts';
import { check, fmt, fmtDeg, h, liveMark, liveText, slider, toggle } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { tube } from '../axis-rotations/tube.ts';
import { schema } from './state.ts';

interface State {
  readonly axis: Vec3;
  readonly turn: number;
  readonly playing: boolean;
  readonly [k: string]: unknown;
}

interface Derived {
  /** The unit v̂ = (x, y, z), its shadow v_yz = (0, y, z) and d = ‖v_yz‖ = √(y² + z²). */
  v: Vec3;
  shadow: Vec3;
  d: number;
  /** φx (0 when d = 0) and R(φx, x) (6.55), with cos φx = z/d (6.53) and sin φx = y/d (6.54) read off it. */
  phiX: number;
  M: Mat4;
  cos: number;
  sin: number;
  /** [v 0]ᵀ and R(φx, x)[v 0]ᵀ = [x 0 d 0]ᵀ = v_xz; R(φx, x) v_yz = (0, 0, d). */
  v4: readonly number[];
  vxz4: readonly number[];
  shadowEnd: Vec3;
  /** max |v_xz − (x, 0, d)| and max |R v_yz − (0, 0, d)|. */
  planeErr: number;
  zErr: number;
  /** Where the scrub is: R(turn·φx, x) applied to v and to v_yz. */
  vNow: Vec3;
  shadowNow: Vec3;
  special: 'plus-x' | 'minus-x' | null;
  /** The shadow's tip from 0 to turn·φx (radius d, the φx arc), v's tip over the same turn, the full φx arc. */
  shadowPath: Float64Array;
  vPath: Float64Array;
  phiArc: Float64Array;
  phiAt: Vec3;
}

const DEG = Math.PI / 180;
/** The planes' names: smaller and lighter than the vectors' labels. */
const PLANE_FONT = 'italic 500 12px/1 Georgia, "Times New Roman", serif';
const PATH_POINTS = 49;
const SECONDS = 2.4; // a full turn φx while playing
const DISC_R = 1.15;

const fmtVec = (v: ArrayLike<number>) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;

function math(...parts: (string | [string] | Node)[]): HTMLElement {
  const el = h('span', { class: 'm' });
  for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
  return el;
}
/** A bold vector name with a subscript: v_yz. */
const sub = (name: string, s: string) => h('span', {}, h('b', {}, name), h('sub', {}, s));
const phiX = () => h('span', {}, 'φ', h('sub', {}, 'x'));

function path(out: Float64Array, from: Vec3, angle: number): void {
  const n = out.length / 3;
  for (let i = 0; i < n; i++) {
    const p = transform(rotationX((angle * i) / (n - 1)), [from[0], from[1], from[2], 0]);
    out[3 * i] = p[0];
    out[3 * i + 1] = p[1];
    out[3 * i + 2] = p[2];
  }
}

export default defineFigure<State, Derived>({
  schema,
  handles: [{ id: 'axis', field: 'axis', kind: 'sphere', label: 'Tip of the axis v', radius: 1, snapTo: [[1, 0, 0], [-1, 0, 0]] }],

  derive(s) {
    const v = unitize(s.axis);
    const shadow: Vec3 = [0, v[1], v[2]];
    const g = geometricAngles(s.axis);
    const M = toXZPlane(s.axis);
    const v4 = [v[0], v[1], v[2], 0] as const;
    const vxz4 = transform(M, v4);
    const se = transform(M, [0, v[1], v[2], 0]);
    const shadowEnd: Vec3 = [se[0], se[1], se[2]];
    const now = rotationX(s.turn * g.phiX);
    const vn = transform(now, v4);
    const sn = transform(now, [0, v[1], v[2], 0]);
    const special = g.d === 0 ? (v[0] > 0 ? 'plus-x' : 'minus-x') : null;
    const shadowPath = new Float64Array(PATH_POINTS * 3);
    const vPath = new Float64Array(PATH_POINTS * 3);
    const phiArc = new Float64Array(PATH_POINTS * 3);
    path(shadowPath, shadow, s.turn * g.phiX);
    path(vPath, v, s.turn * g.phiX);
    path(phiArc, shadow, g.phiX);
    // φx's label: the middle of the arc, pushed out a little (in the yz-plane).
    const mid = transform(rotationX(g.phiX / 2), [0, v[1], v[2], 0]);
    const k = g.d > 1e-9 ? (g.d + 0.16) / g.d : 0;
    return {
      v,
      shadow,
      d: g.d,
      phiX: g.phiX,
      M,
      cos: M[5],
      sin: M[9],
      v4,
      vxz4,
      shadowEnd,
      planeErr: maxAbsDiff(vxz4, [v[0], 0, g.d, 0]),
      zErr: maxAbsDiff(shadowEnd, [0, 0, g.d]),
      vNow: [vn[0], vn[1], vn[2]],
      shadowNow: [sn[0], sn[1], sn[2]],
      special,
      shadowPath,
      vPath,
      phiArc,
      phiAt: [0, mid[1] * k, mid[2] * k],
    };
  },

  describe(s, d) {
    const [x, y, z] = d.v;
    if (d.special) {
      return `v = ${fmtVec(d.v)} is ${d.special === 'plus-x' ? '+x' : '−x'}: its shadow on the yz-plane is the zero vector, so d = 0 and cos φx = z/d, sin φx = y/d would divide by zero. v already lies in the xz-plane, so take φx = 0: R(φx, x) is the identity.`;
    }
    const so = s.turn < 1 ? ` Turned so far: ${fmtDeg(s.turn * d.phiX, 1)} of φx.` : '';
    return `v = ${fmtVec(d.v)}; its shadow v_yz = (0, ${fmt(y)}, ${fmt(z)}) has length d = √(y² + z²) = ${fmt(d.d, 3)}. cos φx = z/d = ${fmt(d.cos, 3)}, sin φx = y/d = ${fmt(d.sin, 3)}, φx = ${fmtDeg(d.phiX, 1)}. R(φx, x) takes v to v_xz = (${fmt(x)}, 0, ${fmt(d.d)}) in the xz-plane and the shadow to (0, 0, ${fmt(d.d)}) on the z-axis.${so}`;
  },

  tick(s, dt) {
    const t = s.turn + dt / SECONDS;
    return t >= 1 ? { turn: 1, playing: false } : { turn: t };
  },

  panel(ctx) {
    const turn = slider({
      label: h('span', {}, 'turn by ', math(phiX())),
      min: 0,
      max: 100,
      step: 1,
      value: Math.round(ctx.getState().turn * 100),
      format: (x) => `${fmt(x, 0)}%`,
      onInput: (x) => ctx.setState({ turn: x / 100, playing: false }),
    });
    const play = toggle('Play', 'Pause', (on) => {
      const s = ctx.getState();
      ctx.setState(on && s.turn >= 1 ? { playing: true, turn: 0 } : { playing: on });
    });
    const demos = h('span', { class: 'row', role: 'group', 'aria-label': 'One-click examples' });
    const demo = (text: Node | string, title: string, axis: Vec3) => {
      const b = h('button', { type: 'button', title }, text);
      b.addEventListener('click', () => ctx.setState({ axis, turn: 1, playing: false }));
      demos.append(b);
    };
    demo(math(['v'], ' = (12, 3, 4)/13'), 'The worked example: d = 5/13, cos φx = 4/5, sin φx = 3/5', [12, 3, 4]);
    demo(math(['v'], ' = ', ['x'], ' (d = 0)'), 'The case the printed book skips: d = 0, take φx = 0', [1, 0, 0]);
    demo(math(['v'], ' = −', ['x']), 'd = 0 again: take φx = 0', [-1, 0, 0]);
    ctx.controls.append(turn.el, play.el, demos);

    const mM = new MatrixView({ label: 'R of phi x about x, 4 by 4', rows: 4, cols: 4, caption: math('R(', phiX(), ', ', ['x'], ') =') });
    const mV = new MatrixView({ label: 'v as a vector, 4 by 1', rows: 4, cols: 1 });
    const mVxz = new MatrixView({ label: 'v x z, 4 by 1', rows: 4, cols: 1 });
    const dText = liveText('cell');
    const cosText = liveText('cell');
    const sinText = liveText('cell');
    const phiText = liveText('cell');
    for (const t of [dText, phiText]) t.el.style.minWidth = '3.6em';
    const planeMark = liveMark();
    const zMark = liveMark();
    const badge = liveText('badge');
    badge.el.style.whiteSpace = 'normal';
    const sofar = liveText('');
    ctx.panel.append(
      h('div', { class: 'row' }, mM.el, h('span', { class: 'op' }, '·'), mV.el, h('span', { class: 'op' }, '='), mVxz.el, math('= ', sub('v', 'xz'))),
      h('div', { class: 'row' },
        check(math('d = √(y² + z²) ='), dText.el),
        check(math('cos ', phiX(), ' = z/d ='), cosText.el),
        check(math('sin ', phiX(), ' = y/d ='), sinText.el),
        check(math(phiX(), ' ='), phiText.el),
      ),
      h('div', { class: 'row' },
        check(math(sub('v', 'xz'), ' = (x, 0, d): in the xz-plane'), planeMark.el),
        check(math('R(', phiX(), ', ', ['x'], ') ', sub('v', 'yz'), ' = (0, 0, d): on the z-axis'), zMark.el),
      ),
      h('div', { class: 'row' }, badge.el, sofar.el),
    );

    return {
      update(s, d) {
        turn.set(Math.round(s.turn * 100));
        play.set(s.playing);
        mM.update(d.M);
        mV.update(d.v4);
        mVxz.update(d.vxz4);
        dText.set(fmt(d.d, 3));
        const [, y, z] = d.v;
        if (d.special) {
          cosText.set('0/0 → take 1');
          sinText.set('0/0 → take 0');
        } else {
          cosText.set(`${fmt(z)}/${fmt(d.d)} = ${fmt(d.cos, 3)}`);
          sinText.set(`${fmt(y)}/${fmt(d.d)} = ${fmt(d.sin, 3)}`);
        }
        phiText.set(fmtDeg(d.phiX, 1));
        planeMark.set(d.planeErr < 1e-12);
        zMark.set(d.zErr < 1e-12);
        const text = d.special
          ? `v = ${d.special === 'plus-x' ? '+' : '−'}x: d = 0, so z/d and y/d divide by zero. v is already in the xz-plane: take φx = 0, R(φx, x) = I`
          : d.d < 0.1
            ? 'v is near ±x: d is small and φx swings fast'
            : Math.abs(d.v[1]) < 1e-12
              ? 'y = 0: v is already in the xz-plane, φx = 0'
              : 'the shadow turns onto z as v turns into the xz-plane';
        badge.set(text);
        badge.el.classList.toggle('on', d.special !== null || d.d < 0.1);
        sofar.set(d.special ? '' : `turned ${fmtDeg(s.turn * d.phiX, 1)} of ${fmtDeg(d.phiX, 1)}`);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    scene.add(kit.axes(1.35));
    // The yz-plane, where the shadow lives, and the xz-plane, where v must land (faint discs).
    const disc = (color: 'u' | 'accent', opacity: number, M: Mat4) => {
      const m = new Mesh(
        kit.track(new CircleGeometry(DISC_R, 64)),
        kit.track(new MeshBasicMaterial({ color: kit.color(color), transparent: true, opacity, side: DoubleSide, depthWrite: false })),
      );
      m.renderOrder = -2;
      kit.place(m, M);
      scene.add(m);
      return m;
    };
    disc('u', 0.06, rotationY(90 * DEG)); // the circle's plane z = 0 turned to x = 0
    disc('accent', 0.07, rotationX(-90 * DEG)); // … and to y = 0
    const planeLabel = kit.label('xz-plane', 'accent');
    planeLabel.world.set(DISC_R * 0.8, 0, -DISC_R * 0.55);
    planeLabel.font = PLANE_FONT;
    const yzLabel = kit.label('yz-plane', 'u');
    yzLabel.world.set(0, DISC_R * 0.82, -DISC_R * 0.5);
    yzLabel.font = PLANE_FONT;

    const v = kit.arrow({ color: 'v', label: 'v', key: 'v', radius: 0.024 });
    const shadow = kit.arrow({ color: 'u', label: 'v_yz', key: 'shadow', radius: 0.02 });
    const vNow = kit.arrow({ color: 'v', label: 'v_xz', radius: 0.02 });
    const shadowNow = kit.arrow({ color: 'u', radius: 0.016 });
    const drop = kit.polyline(2, 'muted', 0.9); // v's tip straight down x to its shadow
    const dropNow = kit.polyline(2, 'muted', 0.9);
    const triangle = kit.polyline(3, 'muted', 0.8); // shadow → foot (0, 0, z) → origin: legs y and z
    const vPath = kit.polyline(PATH_POINTS, 'v', 0.8);
    const phiFull = kit.polyline(PATH_POINTS, 'a', 0.6);
    const shadowPath = tube(kit, PATH_POINTS, 'a', 0.012);
    const phiLabel = kit.label('φx', 'a');
    phiLabel.setRuns([{ text: 'φ' }, { text: 'x', sub: true }]);
    const dLabel = kit.label('d', 'u');
    dLabel.setRuns([{ text: 'd' }]); // a length: italic, not bold
    scene.add(v.object, shadow.object, vNow.object, shadowNow.object, drop.object, dropNow.object, triangle.object, vPath.object, phiFull.object, shadowPath.object);
    const O: Vec3 = [0, 0, 0];
    const seg = new Float64Array(6);
    const tri = new Float64Array(9);

    return {
      scene,
      update(s, d) {
        const moving = s.turn > 0 && !d.special;
        v.set(O, d.v);
        shadow.set(O, d.shadow);
        vNow.set(O, d.vNow);
        shadowNow.set(O, d.shadowNow);
        vNow.setShown(moving);
        shadowNow.setShown(moving);
        if (vNow.label) vNow.label.visible = moving && s.turn >= 1;
        seg.set(d.v, 0);
        seg.set(d.shadow, 3);
        drop.set(seg);
        seg.set(d.vNow, 0);
        seg.set(d.shadowNow, 3);
        dropNow.set(seg);
        dropNow.object.visible = moving;
        tri.set(d.shadow, 0);
        tri[3] = 0;
        tri[4] = 0;
        tri[5] = d.v[2];
        tri[6] = tri[7] = tri[8] = 0;
        triangle.set(tri);
        triangle.object.visible = !d.special && Math.abs(d.v[1]) > 1e-3;
        vPath.set(d.vPath);
        vPath.object.visible = moving;
        phiFull.set(d.phiArc);
        phiFull.object.visible = !d.special && Math.abs(d.phiX) > 0.02;
        shadowPath.set(d.shadowPath);
        shadowPath.object.visible = moving && Math.abs(d.phiX) > 0.02;
        phiLabel.visible = phiFull.object.visible;
        phiLabel.world.set(d.phiAt[0], d.phiAt[1], d.phiAt[2]);
        dLabel.visible = !d.special && d.d > 0.15;
        // d names the shadow's length: beside its midpoint, nudged off the line toward the +x side.
        dLabel.world.set(0.1, d.shadow[1] * 0.5, d.shadow[2] * 0.5);
      },
    };
  },
});
