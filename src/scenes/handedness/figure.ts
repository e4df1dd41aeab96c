// Fig 6.2, (6.5): right- v. left-handed axes. A mirror M = S(±1, ±1, ±1) is applied to the axes and to the hand
// rule (the fingers' curl from x toward y, the thumb along z); det M = ±1 and handedness(M) come from src/math, and
// x × y is checked against the drawn z: the cross-product formula always makes x × y the right-handed z.
import { cross, determinant4, handedness, maxAbsDiff, multiply, rotationZ, scale, transform, translation, vector, type Mat4, type Vec3 } from '../../math/index.ts';
import {
  BufferAttribute,
  BufferGeometry,
  CatmullRomCurve3,
  ConeGeometry,
  DoubleSide,
  Group,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PlaneGeometry,
  SphereGeometry,
  TubeGeometry,
  Vector3,
} from 'three';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark, liveText, segmented } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';

type Mirror = 'none' | 'x' | 'y' | 'z' | 'xyz';

interface State {
  readonly mirror: Mirror;
  readonly [k: string]: unknown;
}

interface Derived {
  signs: Vec3;
  /** (6.5) and its x, y, xyz cousins: S(sx, sy, sz). */
  M: Mat4;
  det: number;
  hand: 'right' | 'left';
  /** The drawn axes: M applied to the vectors x, y, z (its columns). */
  x: Vec3;
  y: Vec3;
  z: Vec3;
  /** x × y by (6.15) for the drawn x and y, and whether it is the drawn z. */
  xy: Vec3;
  xyIsZ: boolean;
}

const SIGNS: Record<Mirror, Vec3> = { none: [1, 1, 1], x: [-1, 1, 1], y: [1, -1, 1], z: [1, 1, -1], xyz: [-1, -1, -1] };
const AXIS = 1.35;
const CURL_R = 0.62;
const CURL_FROM = (6 * Math.PI) / 180;
const CURL_TO = (74 * Math.PI) / 180; // the head carries the curl on to about 90°, the +y axis
const THUMB = 0.85;

const sgn = (x: number) => (x < 0 ? '−1' : '1');
const fmtInt = (v: Vec3) => `(${v.map((c) => fmt(c, 0)).join(', ')})`;

function words(d: Derived): { x: string; y: string; z: string } {
  return {
    x: d.x[0] > 0 ? 'right' : 'left',
    y: d.y[1] > 0 ? 'up' : 'down',
    z: d.z[2] > 0 ? 'toward you' : 'into the screen',
  };
}

export default defineFigure<State, Derived>({
  schema,

  derive(s) {
    const signs = SIGNS[s.mirror] ?? SIGNS.none;
    const M = scale(signs[0], signs[1], signs[2]);
    const col = (e: readonly [number, number, number, number]): Vec3 => {
      const c = transform(M, e);
      return [c[0], c[1], c[2]];
    };
    const x = col(vector(1, 0, 0));
    const y = col(vector(0, 1, 0));
    const z = col(vector(0, 0, 1));
    const xy = cross(x, y);
    return { signs, M, det: determinant4(M), hand: handedness(M), x, y, z, xy, xyIsZ: maxAbsDiff(xy, z) < 1e-12 };
  },

  describe(s, d) {
    const w = words(d);
    const m = s.mirror === 'none' ? 'No mirror' : s.mirror === 'xyz' ? 'Mirror x, y and z' : `Mirror ${s.mirror}`;
    const hand = d.hand === 'right' ? 'right' : 'left';
    return `${m}: M = S(${d.signs.map(sgn).join(', ')}), det M = ${fmt(d.det, 0)}, handedness(M) = ${hand}. The axes: x points ${w.x}, y ${w.y}, z ${w.z}. ${
      d.xyIsZ ? 'x × y = z: a right-handed system.' : 'x × y = −z here: a left-handed system.'
    } Curl the fingers of your ${hand} hand from x toward y and the thumb points along z${d.hand === 'left' ? '; your right thumb would point the other way' : ''}.`;
  },

  panel(ctx) {
    const mirror = segmented<Mirror>(
      'Mirror',
      [
        { value: 'none', text: 'No mirror', title: 'S(1, 1, 1) = I' },
        { value: 'x', text: 'Mirror x', title: 'S(−1, 1, 1)' },
        { value: 'y', text: 'Mirror y', title: 'S(1, −1, 1)' },
        { value: 'z', text: 'Mirror z', title: 'S(1, 1, −1), (6.5): converts between the two conventions' },
        { value: 'xyz', text: 'All three', title: 'S(−1, −1, −1): every point through the origin' },
      ],
      (v) => ctx.setState({ mirror: v }),
    );
    ctx.controls.append(mirror.el);

    const hover = (key: string | null) => ctx.highlight(key);
    const cap = liveText('');
    const mM = new MatrixView({ label: 'M, columns x, y, z', rows: 4, cols: 4, caption: h('span', {}, 'M = ', cap.el, ' ='), colKeys: ['x', 'y', 'z', null], onHover: hover, digits: 0, cellWidth: 2.2 });
    const det = liveText('cell');
    const detProduct = liveText('');
    const hand = liveText('cell');
    const handBadge = liveText('badge');
    const xy = liveText('cell', '5.7em');
    const z = liveText('cell', '5.7em');
    const xyMark = liveMark();
    const xyWords = liveText('');
    xyWords.el.style.color = 'var(--muted)';
    const rule = liveText('');
    const b = (t: string) => h('b', {}, t);
    ctx.panel.append(
      h('div', { class: 'row' },
        mM.el,
        h('div', { style: 'display: flex; flex-direction: column; gap: 2px' },
          h('span', { class: 'check', title: 'the product of the diagonal; −1 means a mirror' }, h('span', { class: 'm' }, 'det M'), ' = ', detProduct.el, ' ', det.el),
          h('span', { class: 'check' }, h('code', {}, 'handedness(M)'), ' = ', hand.el),
          h('span', { class: 'check' }, b('x'), ' × ', b('y'), ' = ', xy.el),
          h('span', { class: 'check' }, b('z'), ' = ', z.el),
        ),
      ),
      h('div', { class: 'row' }, h('span', { class: 'check' }, b('x'), ' × ', b('y'), ' = ', b('z'), ' ', xyMark.el, ' ', xyWords.el), handBadge.el),
      h('div', { class: 'row' }, rule.el),
    );

    return {
      update(s, d) {
        mirror.set(s.mirror);
        cap.set(`S(${d.signs.map(sgn).join(', ')})`);
        mM.update(d.M);
        detProduct.set(`${d.signs.map((c) => (c < 0 ? '(−1)' : '1')).join(' · ')} =`);
        det.set(fmt(d.det, 0));
        hand.set(`'${d.hand}'`);
        const w = words(d);
        handBadge.set(d.hand === 'right' ? `right-handed: z ${w.z}` : `left-handed: z ${w.z}`);
        handBadge.el.classList.toggle('on', d.hand === 'left');
        xy.set(fmtInt(d.xy));
        z.set(fmtInt(d.z));
        xyMark.set(d.xyIsZ);
        xyWords.set(d.xyIsZ ? '' : '(it gives −z)');
        rule.set(d.hand === 'right' ? 'Right hand: fingers curl from x toward y, thumb along z.' : 'Left hand: fingers curl from x toward y, thumb along z.');
      },
      highlight(key) {
        mM.highlight(key);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();

    // The screen: the xy-plane, so that "toward you" and "into the screen" can be seen.
    const screen = new Group();
    screen.matrixAutoUpdate = false;
    const pane = new Mesh(
      kit.track(new PlaneGeometry(2.5, 2.5)),
      kit.track(new MeshBasicMaterial({ color: kit.color('grid'), transparent: true, opacity: 0.16, side: DoubleSide, depthWrite: false })),
    );
    pane.matrixAutoUpdate = false;
    pane.renderOrder = -1;
    const edgeGeo = kit.track(new BufferGeometry());
    edgeGeo.setAttribute('position', new BufferAttribute(new Float32Array([-1.25, -1.25, 0, 1.25, -1.25, 0, 1.25, 1.25, 0, -1.25, 1.25, 0]), 3));
    const edge = new LineLoop(edgeGeo, kit.track(new LineBasicMaterial({ color: kit.color('grid') })));
    edge.matrixAutoUpdate = false;
    screen.add(pane, edge);
    const screenLabel = kit.label('screen (xy-plane)', 'muted');
    screenLabel.world.set(-1.2, 1.32, 0);
    scene.add(screen);

    // Whole axis lines (a mirror keeps each line and swaps its ends), the axes before the mirror as faint ghosts,
    // and the mirrored axes M x, M y, M z.
    const lineGeo = kit.track(new BufferGeometry());
    lineGeo.setAttribute('position', new BufferAttribute(new Float32Array([-AXIS, 0, 0, AXIS, 0, 0, 0, -AXIS, 0, 0, AXIS, 0, 0, 0, -AXIS, 0, 0, AXIS]), 3));
    const lines = new LineSegments(lineGeo, kit.track(new LineBasicMaterial({ color: kit.color('muted'), transparent: true, opacity: 0.5 })));
    lines.matrixAutoUpdate = false;
    scene.add(lines);
    const ghosts = (['x', 'y', 'z'] as const).map((k) => {
      const a = kit.arrow({ color: k, radius: 0.012, faint: true });
      scene.add(a.object);
      return a;
    });
    const axes = (['x', 'y', 'z'] as const).map((k) => {
      const a = kit.arrow({ color: k, label: k, key: k, radius: 0.016 });
      scene.add(a.object);
      return a;
    });

    // The hand rule, built once in the right-handed frame and placed by M: under a mirror it becomes a left hand.
    const hand = new Group();
    hand.matrixAutoUpdate = false;
    const handMat = kit.track(new MeshLambertMaterial({ color: kit.color('object') }));
    const pts: Vector3[] = [];
    for (let i = 0; i <= 24; i++) {
      const a = CURL_FROM + ((CURL_TO - CURL_FROM) * i) / 24;
      pts.push(new Vector3(CURL_R * Math.cos(a), CURL_R * Math.sin(a), 0));
    }
    const curl = new Mesh(kit.track(new TubeGeometry(new CatmullRomCurve3(pts), 48, 0.028, 10, false)), handMat);
    curl.matrixAutoUpdate = false;
    const headGeo = kit.track(new ConeGeometry(0.075, 0.2, 18));
    headGeo.translate(0, 0.1, 0); // base at 0, tip at +y
    const head = new Mesh(headGeo, handMat);
    kit.place(head, multiply(translation(CURL_R * Math.cos(CURL_TO), CURL_R * Math.sin(CURL_TO), 0), rotationZ(CURL_TO)));
    const knuckle = new Mesh(kit.track(new SphereGeometry(0.028, 12, 8)), handMat);
    kit.place(knuckle, translation(CURL_R * Math.cos(CURL_FROM), CURL_R * Math.sin(CURL_FROM), 0));
    hand.add(curl, head, knuckle);
    scene.add(hand);
    const thumb = kit.arrow({ color: 'object', radius: 0.034, key: 'z' });
    scene.add(thumb.object);
    const thumbLabel = kit.label('thumb', 'fg');
    const handLabel = kit.label('right hand', 'fg');
    let handText = 'right hand';

    // Just outside the curl's start, on the far side of x from it: clear of z whichever way it points.
    const HAND_AT = [CURL_R + 0.35, -0.36, 0, 1] as const;
    return {
      scene,
      update(s, d) {
        for (let i = 0; i < 3; i++) {
          const flipped = d.signs[i] < 0;
          const e: Vec3 = [i === 0 ? AXIS : 0, i === 1 ? AXIS : 0, i === 2 ? AXIS : 0];
          ghosts[i].setShown(flipped);
          ghosts[i].set([0, 0, 0], e);
        }
        axes[0].set([0, 0, 0], [d.x[0] * AXIS, d.x[1] * AXIS, d.x[2] * AXIS]);
        axes[1].set([0, 0, 0], [d.y[0] * AXIS, d.y[1] * AXIS, d.y[2] * AXIS]);
        axes[2].set([0, 0, 0], [d.z[0] * AXIS, d.z[1] * AXIS, d.z[2] * AXIS]);
        kit.place(hand, d.M);
        thumb.set([0, 0, 0], [d.z[0] * THUMB, d.z[1] * THUMB, d.z[2] * THUMB]);
        // Labels: the thumb's beside its middle (on the −y side), the hand's by the curl's start.
        // Beside the thumb's middle, on the side away from the curl (which lies between x and y).
        const t = THUMB * 0.45;
        thumbLabel.world.set(d.z[0] * t - 0.2 * d.y[0], d.z[1] * t - 0.2 * d.y[1], d.z[2] * t - 0.2 * d.y[2]);
        const m = transform(d.M, HAND_AT);
        handLabel.world.set(m[0], m[1], m[2]);
        const ht = d.hand === 'right' ? 'right hand' : 'left hand';
        if (ht !== handText) {
          handLabel.setRuns([{ text: (handText = ht) }]);
          handLabel.setColor(d.hand === 'right' ? 'fg' : 'warn');
        }
      },
    };
  },
});
