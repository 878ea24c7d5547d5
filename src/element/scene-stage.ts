import { vec3 } from 'gl-matrix';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import { applyMirrorOptions } from '../render/mirror.js';
import { MIRROR_DEFAULTS, resolveMirrorOptions } from '../render/mirror-options.js';
import type { Scene } from '../scene/scene.js';
import { BobbingTeapot, PresetFloor } from '../scene/teapot-preset.js';
import type { CameraRig } from './camera-rig.js';
import type { MirrorList } from './mirror-list.js';
import { ModelSource, type ModelSourceHost } from './model-source.js';
import { stageModel } from './model-stage.js';

/** `floor`: `auto`, an opaque floor where the element has no mirror of its own; `none`, no floor at all. */
export type FloorMode = 'auto' | 'none';
export const FLOOR_MODES: readonly FloorMode[] = ['auto', 'none'];

/** Scene presets: the built-in teapot scene, or an empty stage for the page to fill. */
export type ScenePreset = 'teapot' | 'none';
export const PRESETS: readonly ScenePreset[] = ['teapot', 'none'];

/** What the stage needs of its element. */
export interface StageHost extends ModelSourceHost {
  readonly scene: Scene;
  requestRender(): void;
}

/**
 * What stands on the stage: the preset (the teapot, or nothing) or the `src` model in its
 * place, and, while the element has no mirror of its own (plane="none"), the preset's opaque
 * floor unless `floor="none"`. A model stands on the floor mirror, centred, and unless the page
 * set them, the camera and the mirror's size frame it (with its reflection on the element's own
 * mirror, without one where there is none).
 */
export class SceneStage {
  preset: ScenePreset = 'teapot';
  floor: FloorMode = 'auto';
  /** The `src` model in the scene, or null. */
  model: GLTFModel | null = null;
  readonly source: ModelSource;
  /**
   * The preset's objects, made when first shown: the teapot's tessellation and welding took
   * 0.6 s of the element's upgrade on this project's machine under load (issue #30), wasted on
   * a page that sets `src`.
   */
  private presetObjects: readonly BobbingTeapot[] = [];
  /** `src` was applied with a URL at least once (not merely its default, none). */
  private sourceSet = false;
  private readonly presetFloor = new PresetFloor();
  /** The mirror size the page set (null: the default, or a model's framing). */
  private givenSize: readonly number[] | null = null;
  /** A model's framing of the mirror, as width and height (null: none shown). */
  private framedSize: number | null = null;

  /**
   * @param shown told when a new model is in the scene (`load` waits for its first frame), or none (null)
   */
  constructor(
    private readonly host: StageHost,
    private readonly mirrors: MirrorList,
    private readonly rig: CameraRig,
    /** The element's aspect, for framing a model. */
    private readonly aspect: () => number,
    mayLoad: () => boolean,
    private readonly shown: (model: GLTFModel | null) => void,
  ) {
    this.source = new ModelSource(host, this, mayLoad);
    this.apply();
  }

  setPreset(preset: ScenePreset): void {
    this.preset = preset;
    this.apply();
  }

  /** `floor`: whether an opaque floor stands where the element has no mirror of its own. */
  setFloor(floor: FloorMode): void {
    this.floor = floor;
    this.apply();
  }

  /** Whether anything under the model shows its reflection (a floor mirror of the element's own). */
  private reflected(): boolean {
    return this.mirrors.hasOwnMirror;
  }

  /** `src`: a URL to load, or null for none. */
  setSource(url: string | null): void {
    if (url !== null) this.sourceSet = true;
    this.source.set(url);
    // While the first model loads, the stage shows no preset.
    this.apply();
  }

  /** The element's own mirror's `size` (null: the default, or the model's framing); checked before anything changes. */
  setMirrorSize(size: readonly number[] | null): void {
    const framed = this.framedSize;
    const options = resolveMirrorOptions({ size: size ?? (framed === null ? MIRROR_DEFAULTS.size : [framed, framed]) });
    this.givenSize = size;
    applyMirrorOptions(this.mirrors.first, options);
  }

  /** Puts the preset (or the model) and the floor into the scene as the settings say. */
  apply(): void {
    const scene = this.host.scene;
    for (const object of this.presetObjects) scene.remove(object);
    scene.remove(this.presetFloor);
    // A `src` model replaces the preset; while the first one loads, the stage stays empty.
    const showsModel = this.model !== null;
    if (!showsModel && (this.preset !== 'teapot' || this.source.pending || this.srcInMarkup())) return;
    if (!showsModel) {
      if (this.presetObjects.length === 0) this.presetObjects = [new BobbingTeapot()];
      for (const object of this.presetObjects) scene.add(object);
    }
    // Without its floor mirror the teapot (or the model) stands on an opaque floor, drawn before
    // it, unless floor="none": then nothing is under it (model-viewer's bare model).
    if (!this.mirrors.hasOwnMirror && this.floor !== 'none') scene.add(this.presetFloor);
  }

  /**
   * Whether the element's markup has a `src` its attribute callback has not applied yet (the
   * element is being upgraded): the model will take the preset's place, so the teapot is not
   * built for the frames before. Only until `src` is first applied.
   */
  private srcInMarkup(): boolean {
    return this.presetObjects.length === 0 && (this.host.getAttribute('src') ?? '').trim() !== '' && !this.sourceSet;
  }

  /**
   * Shows a loaded model in place of the preset (or of the model before), or takes it away
   * (null). Staged first: a model the stage refuses (no extent) throws and changes nothing.
   */
  show(model: GLTFModel | null): void {
    const host = this.host;
    // Framed for the field of view the page asked for (field-of-view), as model-viewer frames.
    const fovY = (this.rig.framingFov * Math.PI) / 180;
    const stage = model && stageModel(model.localBounds, this.mirrors.floorHeight(), fovY, this.aspect(), this.reflected(), model.motionBounds);
    if (this.model) host.scene.remove(this.model);
    this.model = model;
    if (model && stage) {
      vec3.set(model.scale, stage.scale, stage.scale, stage.scale);
      vec3.copy(model.position, stage.position);
      this.rig.frame(stage.distance, stage.target);
      this.framedSize = stage.mirrorSize;
      host.scene.add(model);
      this.shown(model);
    } else {
      this.shown(null);
      this.rig.frame(null, null);
      this.framedSize = null;
    }
    if (this.givenSize === null) this.setMirrorSize(null);
    this.apply();
    host.requestRender();
  }

  /** A load failed (reported already): what the stage shows stays. */
  failed(): void {
    this.apply();
    this.host.requestRender();
  }
}
