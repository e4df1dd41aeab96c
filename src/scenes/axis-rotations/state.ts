// State schema of the `axis-rotations` figure ((6.36)–(6.39)): the axis, the angle and the probe vector. No three.
import { angle, deg, defineSchema, oneOf } from '../../embed/schema.ts';

export const schema = defineSchema('axis-rotations', 'Rotation about a coordinate axis', {
  about: oneOf('z', ['x', 'y', 'z'] as const, 'rotation axis'),
  angle: angle(deg(30), { label: 'angle θ' }),
  probe: oneOf('x', ['x', 'y', 'z'] as const, 'probe vector'),
}, { aspect: '4 / 3', reserve: '19em', reserveNarrow: '27.5em' });
