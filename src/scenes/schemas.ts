// Every figure's state schema, by name: three-free, so the element, the iframe page, the hash parser and Node can use it.
import type { FigureName } from '../embed/figure-names.ts';
import type { Schema } from '../embed/schema.ts';
import { schema as scale } from './scale/state.ts';
import { schema as handedness } from './handedness/state.ts';
import { schema as pointsVectors } from './points-vectors/state.ts';
import { schema as dotSigns } from './dot-signs/state.ts';
import { schema as dotShadow } from './dot-shadow/state.ts';
import { schema as cross } from './cross/state.ts';
import { schema as frame } from './frame/state.ts';
import { schema as axisRotations } from './axis-rotations/state.ts';
import { schema as noncommuting } from './noncommuting/state.ts';
import { schema as cayley } from './cayley/state.ts';
import { schema as toXzPlane } from './to-xz-plane/state.ts';
import { schema as geometricSteps } from './geometric-steps/state.ts';
import { schema as arbitraryAxis } from './arbitrary-axis/state.ts';

export const SCHEMAS: Readonly<Record<FigureName, Schema>> = Object.freeze({
  scale,
  handedness,
  'points-vectors': pointsVectors,
  'dot-signs': dotSigns,
  'dot-shadow': dotShadow,
  cross,
  frame,
  'axis-rotations': axisRotations,
  noncommuting,
  cayley,
  'to-xz-plane': toXzPlane,
  'geometric-steps': geometricSteps,
  'arbitrary-axis': arbitraryAxis,
});

/** Every field name of every figure: the element's observed attributes. */
export const ALL_FIELD_NAMES: readonly string[] = [...new Set(Object.values(SCHEMAS).flatMap((s) => Object.keys(s.fields)))];
