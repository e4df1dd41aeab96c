// State schema of the `frame` figure (the Gram–Schmidt card, (6.27)–(6.35)): the axis v and the card's step. No three.
import { defineSchema, int, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('frame', 'Building an orthonormal frame', {
  axis: vec3([-0.48, 0.6, 0.64], { nonZero: true, label: 'axis v' }),
  /** 0 = everything; 1 = y × v; 2 = unitize → t; 3 = u = v × t; 4 = done. */
  step: int(0, 0, 4, 'step of the card'),
}, { aspect: '4 / 3', reserve: '15em', reserveNarrow: '22em' });
