import type { AnimationPlayer } from './animation-player.js';
import type { CameraControlsController } from './camera-controls-controller.js';
import type { CameraRig } from './camera-rig.js';
import type { ElementDescription } from './element-description.js';
import type { EnvironmentSource } from './environment-source.js';
import type { FrameLoop } from './frame-loop.js';
import type { InteractionPrompt } from './interaction-prompt.js';
import type { LoadingGate } from './loading-gate.js';
import type { MirrorList } from './mirror-list.js';
import type { ModelVariants } from './model-variants.js';
import type { RenderOptions } from './render-options.js';
import type { SceneLook } from './scene-look.js';
import type { SceneStage } from './scene-stage.js';

/**
 * The parts of `<planar-mirror>` that its attributes reach (attribute-table.ts): each row's
 * `set` gives its typed value to one of them. Controllers (lit's ReactiveController: the frame
 * loop, the loading gate, the controls, the mirror list, the stage's model source, the
 * environment) and plain data (the look, the render options, the camera rig, the animation
 * player).
 */
export interface ElementParts {
  readonly host: HTMLElement;
  readonly mirrors: MirrorList;
  readonly options: RenderOptions;
  readonly look: SceneLook;
  readonly stage: SceneStage;
  readonly environment: EnvironmentSource;
  readonly skybox: EnvironmentSource;
  readonly loop: FrameLoop;
  readonly animation: AnimationPlayer;
  readonly rig: CameraRig;
  readonly controls: CameraControlsController;
  readonly prompt: InteractionPrompt;
  readonly gate: LoadingGate;
  readonly description: ElementDescription;
  readonly variants: ModelVariants;
}
