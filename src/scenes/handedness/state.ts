// State schema of the `handedness` figure (Fig 6.2, (6.5)): which axes a mirror flips. No three.
import { defineSchema, oneOf } from '../../embed/schema.ts';

export const schema = defineSchema('handedness', 'Right- and left-handed axes', {
  mirror: oneOf('none', ['none', 'x', 'y', 'z', 'xyz'] as const, 'mirrored axes'),
}, { aspect: '4 / 3', reserve: '14.5em', reserveNarrow: '18.2em' });
