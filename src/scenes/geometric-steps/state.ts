// State schema of the `geometric-steps` figure (Fig 6.8, the geometric card, (6.52)–(6.58)). No three.
import { angle, deg, defineSchema, int, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('geometric-steps', 'Rotation about an arbitrary axis, the geometric way', {
  axis: vec3([-0.48, 0.6, 0.64], { nonZero: true, label: 'axis v' }),
  angle: angle(deg(60), { label: 'angle θ' }),
  /** 0 = all five; 1 = R(φx, x); 2 = R(φy, y); 3 = R(θ, z); 4 = R(−φy, y); 5 = R(−φx, x). */
  step: int(0, 0, 5, 'step of the card'),
}, { aspect: '4 / 3', reserve: '27.3em', reserveNarrow: '35em' });
