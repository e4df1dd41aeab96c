// State schema of the `scale` figure (Fig 6.1, (6.2)–(6.4)): scale factors, an offset and their order. No three.
import { defineSchema, oneOf, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('scale', 'Scaling and translation', {
  scale: vec3([1.5, 1, 0.75], { maxAbs: 3, label: 'scale factors (h, v, d)' }),
  offset: vec3([0, 0, 0], { maxAbs: 3, label: 'translation (a, b, c)' }),
  order: oneOf('scale-then-translate', ['scale-then-translate', 'translate-then-scale'] as const, 'order of S and T'),
}, { aspect: '4 / 3', reserve: '25.2em', reserveNarrow: '32.8em' });
