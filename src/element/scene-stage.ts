import { vec3 } from 'gl-matrix';
import type { GLTFModel } from '../gltf/gltf-model.js';
import { DEFAULT_FOV_DEGREES } from '../render/orbit-camera.js';
import type { Scene } from '../scene/scene.js';
import { BobbingTeapot, PresetFloor } from '../scene/teapot-preset.js';
import { parseChoice } from '../text/attribute-parsers.js';
import type { AttributeBinding } from './attribute-element.js';
import type { CameraRig } from './camera-rig.js';
import { applyMirrorAttribute } from './mirror-attributes.js';
import type { MirrorList } from './mirror-list.js';
import { ModelSource } from './model-source.js';
import { stageModel } from './model-stage.js';

/** Scene presets: the built-in teapot scene, or an empty stage for the page to fill. */
export type ScenePreset = 'teapot' | 'none';
const PRESETS: readonly ScenePreset[] = ['teapot', 'none'];

/** What the stage needs of its element. */
export interface StageHost extends HTMLElement {
  readonly scene: Scene;
  requestRender(): void;
  /** A new model is on its way to the screen: `load` waits for its first frame. */
  modelShown(): void;
}

/**
 * What stands on the stage: the preset (the teapot, or nothing) or the `src` model in its
 * place, and, while the element has no mirror of its own (plane="none"), the preset's opaque
 * floor. A model stands on the floor mirror, centred, and unless the page set them, the camera
 * and the mirror's size frame it.
 */
export class SceneStage {
  preset: ScenePreset = 'teapot';
  /** The `src` model in the scene, or null. */
  model: GLTFModel | null = null;
  readonly source: ModelSource;
  readonly bindings: ReadonlyMap<string, AttributeBinding>;
  private readonly presetObjects = [new BobbingTeapot()];
  private readonly presetFloor = new PresetFloor();

  constructor(
    private readonly host: StageHost,
    private readonly mirrors: MirrorList,
    private readonly rig: CameraRig,
    /** The element's aspect, for framing a model. */
    private readonly aspect: () => number,
    mayLoad: () => boolean,
  ) {
    this.source = new ModelSource(host, {
      loaded: (model) => this.show(model),
      removed: () => this.show(null),
      failed: () => {
        this.apply();
        host.requestRender();
      },
    }, mayLoad);
    this.bindings = new Map<string, AttributeBinding>([
      ['preset', {
        read: () => this.preset,
        apply: (text) => {
          this.preset = text === null ? 'teapot' : parseChoice(text, 'preset', PRESETS);
          this.apply();
        },
      }],
      ['src', {
        read: () => host.getAttribute('src'),
        apply: (text) => {
          this.source.set(text);
          // While the first model loads, the stage shows no preset.
          this.apply();
        },
      }],
    ]);
    this.apply();
  }

  /** Puts the preset (or the model) and the floor into the scene as the settings say. */
  apply(): void {
    const scene = this.host.scene;
    for (const object of this.presetObjects) scene.remove(object);
    scene.remove(this.presetFloor);
    // A `src` model replaces the preset; while the first one loads, the stage stays empty.
    const showsModel = this.model !== null;
    if (!showsModel && (this.preset !== 'teapot' || this.source.pending)) return;
    if (!showsModel) for (const object of this.presetObjects) scene.add(object);
    // Without its floor mirror the teapot (or the model) stands on an opaque floor, drawn before it.
    if (!this.mirrors.hasOwnMirror) scene.add(this.presetFloor);
  }

  /** Shows a loaded model in place of the preset (or of the model before), or takes it away (null). */
  private show(model: GLTFModel | null): void {
    const host = this.host;
    // Staged first: a model the stage refuses (no extent) changes nothing.
    const stage = model && stageModel(model.localBounds, this.mirrors.floorHeight(), (DEFAULT_FOV_DEGREES * Math.PI) / 180, this.aspect());
    if (this.model) host.scene.remove(this.model);
    this.model = model;
    let mirrorSize: string | null = null;
    if (model && stage) {
      vec3.set(model.scale, stage.scale, stage.scale, stage.scale);
      vec3.copy(model.position, stage.position);
      this.rig.frame(stage.distance, stage.target, host.hasAttribute('camera-orbit'), host.hasAttribute('camera-target'));
      mirrorSize = `${stage.mirrorSize} ${stage.mirrorSize}`;
      host.scene.add(model);
      host.modelShown();
    } else {
      this.rig.frame(null, null, host.hasAttribute('camera-orbit'), host.hasAttribute('camera-target'));
    }
    if (!host.hasAttribute('size')) applyMirrorAttribute(this.mirrors.first, 'size', mirrorSize);
    this.apply();
    host.requestRender();
  }
}
