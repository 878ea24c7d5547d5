import { TOUR_STAGES, type Attributes } from '../site/tour-stages';

// The playground's stage picker walks the technique tour's stages (site/tour-stages.ts), each
// with its fix on. `null` removes an attribute (its default).

export interface Stage {
  title: string;
  explanation: string;
  attributes: Attributes;
}

/** The stages that need only the element's own attributes (the corridor of walls is the tour's). */
export const STAGES: readonly Stage[] = Object.freeze(
  TOUR_STAGES.filter((stage) => stage.extra !== 'facing-walls').map((stage) =>
    // The tour's stages are told with the teapot (it bobs through the floor): the model, if any, gives way to it.
    Object.freeze({ title: stage.title, explanation: stage.explanation, attributes: Object.freeze({ src: null, ...stage.attributes, ...stage.on }) }),
  ),
);

export const FREE_EXPLANATION = 'Your own settings: pick a stage to walk through the technique one step at a time.';
