// State schema of the `to-xz-plane` figure (Fig 6.7, (6.53)–(6.55)): the axis v, and how far R(φx, x) has turned it
// (a scrub 0 … 1 of φx, animated while `playing`). No three.
import { boolean, defineSchema, number, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('to-xz-plane', 'Rotating v into the xz-plane', {
  axis: vec3([-0.48, 0.6, 0.64], { nonZero: true, label: 'axis v' }),
  /** The fraction of φx turned so far: 0 = v as it is, 1 = R(φx, x) v = v_xz. */
  turn: number(1, 0, 1, 'fraction of the turn φx'),
  playing: boolean(false, 'playing'),
}, { aspect: '4 / 3', reserve: '21.5em', reserveNarrow: '29.4em' });
