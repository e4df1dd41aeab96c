// State schema of the `dot-shadow` figure (Fig 6.5, (6.14)): a and b, and the component of a along b. No three.
import { defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('dot-shadow', 'The component of a along b', {
  a: vec3([0.8, 0.9, 0], { maxAbs: 4, label: 'vector a' }),
  b: vec3([1, 0, 0], { maxAbs: 4, nonZero: true, label: 'vector b' }),
}, { aspect: '4 / 3', reserve: '11em', reserveNarrow: '18em' });
