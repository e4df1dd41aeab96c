// State schema of the `noncommuting` figure ((6.40), (6.41)): a pair of rotations and their two angles. No three.
import { angle, deg, defineSchema, oneOf } from '../../embed/schema.ts';

export const schema = defineSchema('noncommuting', 'Rotations do not commute', {
  pair: oneOf('y-x', ['y-x', 'z-z'] as const, 'pair of rotations'),
  theta: angle(deg(90), { label: 'angle θ' }),
  phi: angle(deg(90), { label: 'angle φ' }),
}, { aspect: '4 / 3', reserve: '21em', reserveNarrow: '32em' });
