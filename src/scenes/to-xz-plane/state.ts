// State schema of the `to-xz-plane` figure (Fig 6.7, (6.53)–(6.55)): the axis v. No three.
import { defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('to-xz-plane', 'Rotating v into the xz-plane', {
  axis: vec3([-0.48, 0.6, 0.64], { nonZero: true, label: 'axis v' }),
}, { aspect: '4 / 3', reserve: '13em', reserveNarrow: '21em' });
