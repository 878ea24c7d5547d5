import { html, type ReactiveController, type ReactiveControllerHost, type TemplateResult } from 'lit';
import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import { createRayHit, rayPlacedMesh, type RayHit } from '../math/ray-mesh.js';
import type { OrbitCamera } from '../render/orbit-camera.js';
import { rayMeshObjects } from '../scene/scene-ray.js';
import type { SceneObject } from '../scene/scene-object.js';
import { parseLengthTriple } from '../text/css-units.js';
import { messageOf } from '../errors.js';
import { reportError } from './report-error.js';

/** What updateHotspot takes (model-viewer's): the hotspot's slot name and its new position and normal, as text. */
export interface HotspotUpdate {
  /** The hotspot's slot name (`hotspot-…`). */
  name: string;
  /** Its new data-position, "x y z" (metres, or m / cm / mm), in the model's own space. */
  position?: string;
  /** Its new data-normal, "x y z". */
  normal?: string;
}

/** A point on the model and the surface's normal there, in the model's own space (metres), as model-viewer's. */
export interface PositionAndNormal {
  /** The point, in the model's own space (what a hotspot's data-position takes). */
  position: { x: number; y: number; z: number };
  /** The surface's unit normal there, facing the camera, in the model's own space. */
  normal: { x: number; y: number; z: number };
}

/** One child with slot="hotspot-…": where it points, in the model's space (the world's without a `src` model). */
interface Hotspot {
  readonly name: string;
  readonly element: Element;
  readonly position: vec3;
  readonly normal: vec3 | null;
  /** The shadow wrapper placed over the point (found after the element renders). */
  wrapper: HTMLElement | null;
  x: number;
  y: number;
  visible: boolean | null;
}

/** The ray reaching the point must not meet the model before this fraction of the way (the point itself lies on the surface). */
const OCCLUSION_MARGIN = 0.995;

const world = vec3.create();
const worldNormal = vec3.create();
const toCamera = vec3.create();
const clip = vec4.create();
const viewProjection = mat4.create();
const inverse = mat4.create();
const normalMatrix = mat3.create();
const near = vec3.create();
const far = vec3.create();
const hit: RayHit = createRayHit();

/**
 * Hotspots, as model-viewer's: the element's children with `slot="hotspot-…"` and
 * `data-position="x y z"` (metres, on the model: the `src` model's own space, the world's
 * without one) and optionally `data-normal`. Each drawn frame places each one's shadow wrapper
 * over its point (CSS pixels, centred) and toggles `data-visible` on the child: present while
 * the point faces the camera (the normal towards it) and nothing hides it (a ray from the camera
 * meets nothing of the model, nor of the scene's meshes: the teapot preset, a page's shapes,
 * first). Hidden ones fade to `--min-hotspot-opacity`.
 * Hotspots are page elements over the canvas: the mirrors do not reflect them.
 */
export class Hotspots implements ReactiveController {
  private list: Hotspot[] = [];
  private observer: MutationObserver | null = null;

  constructor(private readonly host: ReactiveControllerHost & HTMLElement & { requestRender(): void; readonly renderRoot: ParentNode }) {
    host.addController(this);
  }

  hostConnected(): void {
    if (typeof MutationObserver !== 'function') return;
    this.observer = new MutationObserver(() => this.scan());
    this.observer.observe(this.host, { childList: true, subtree: true, attributes: true, attributeFilter: ['slot', 'data-position', 'data-normal'] });
    this.scan();
  }

  hostDisconnected(): void {
    this.observer?.disconnect();
    this.observer = null;
  }

  /** A slot per hotspot, each in the wrapper that is moved over its point. */
  template(): TemplateResult {
    return html`<div class="hotspots">${this.list.map((h) => html`<div class="hotspot" data-hotspot=${h.name}><slot name=${h.name}></slot></div>`)}</div>`;
  }

  /** model-viewer's updateHotspot: a new position and normal for the hotspot of that slot name. */
  update({ name, position, normal }: HotspotUpdate): void {
    const element = this.list.find((h) => h.name === name)?.element;
    if (!element) return;
    if (position !== undefined) element.setAttribute('data-position', position);
    if (normal !== undefined) element.setAttribute('data-normal', normal);
    this.scan();
  }

  /** Reads the hotspot children again (a child came, went or changed its data). */
  scan(): void {
    const list: Hotspot[] = [];
    for (const element of this.host.children) {
      const name = element.getAttribute('slot');
      if (!name?.startsWith('hotspot')) continue;
      const position = this.read(element, 'data-position');
      if (!position) continue;
      const normalText = element.hasAttribute('data-normal') ? this.read(element, 'data-normal') : null;
      const normal = normalText && vec3.length(normalText) > 0 ? vec3.normalize(normalText, normalText) : null;
      // The wrappers are found again after the next render: lit reuses its divs by position.
      list.push({ name, element, position, normal, wrapper: null, x: NaN, y: NaN, visible: null });
    }
    this.list = list;
    this.host.requestUpdate();
    this.host.requestRender();
  }

  private read(element: Element, attribute: string): vec3 | null {
    const text = element.getAttribute(attribute) ?? '';
    try {
      return vec3.fromValues(...parseLengthTriple(text, attribute));
    } catch (error) {
      reportError(this.host, { type: 'attribute', attribute: `${element.getAttribute('slot')} ${attribute}`, value: text, message: messageOf(error) });
      return null;
    }
  }

  /**
   * After a frame: each hotspot over its point of `camera`'s view (`width` x `height` CSS pixels),
   * visible or not (hidden by `model` or by a mesh among the scene's `objects`). Writes the DOM
   * only where a hotspot moved or changed visibility.
   */
  place(camera: OrbitCamera, width: number, height: number, model: GLTFModel | null, objects: readonly SceneObject[]): void {
    if (this.list.length === 0) return;
    mat4.multiply(viewProjection, camera.projection, camera.view);
    const placement = model ? model.modelMatrix() : null;
    if (placement) mat3.normalFromMat4(normalMatrix, placement);
    const list = this.list;
    for (let i = 0; i < list.length; i++) {
      const h = list[i];
      // Found once, after the element rendered the hotspot's slot (the selector is text: not per frame).
      h.wrapper ??= this.host.renderRoot.querySelector<HTMLElement>(`.hotspot[data-hotspot="${CSS.escape(h.name)}"]`);
      if (!h.wrapper) continue;
      vec3.copy(world, h.position);
      if (placement) vec3.transformMat4(world, world, placement);
      vec4.set(clip, world[0], world[1], world[2], 1);
      vec4.transformMat4(clip, clip, viewProjection);
      const inFront = clip[3] > 0;
      const x = inFront ? (clip[0] / clip[3] * 0.5 + 0.5) * width : -1e4;
      const y = inFront ? (0.5 - clip[1] / clip[3] * 0.5) * height : -1e4;
      vec3.subtract(toCamera, camera.position, world);
      let visible = inFront;
      if (visible && h.normal) {
        vec3.copy(worldNormal, h.normal);
        if (placement) vec3.transformMat3(worldNormal, worldNormal, normalMatrix);
        visible = vec3.dot(worldNormal, toCamera) > 0;
      }
      if (visible) visible = !this.hidden(model, objects, camera.position, world);
      if (x !== h.x || y !== h.y) {
        h.x = x;
        h.y = y;
        // A CSS transform is text: written only when the hotspot moved (a still camera writes nothing).
        h.wrapper.style.transform = `translate(${x.toFixed(2)}px, ${y.toFixed(2)}px)`;
      }
      if (visible !== h.visible) {
        h.visible = visible;
        h.wrapper.toggleAttribute('data-visible', visible);
        h.element.toggleAttribute('data-visible', visible);
      }
    }
  }

  /** Whether the model, or a mesh of the scene (the teapot, a page's shapes), lies between the camera and the point. */
  private hidden(model: GLTFModel | null, objects: readonly SceneObject[], eye: vec3, point: vec3): boolean {
    vec3.subtract(toCamera, point, eye);
    hit.t = OCCLUSION_MARGIN;
    if (model && raycastModel(model, eye, toCamera)) return true;
    return rayMeshObjects(hit, objects, eye, toCamera);
  }

  /**
   * model-viewer's positionAndNormalFromPoint: the model's surface under the pixel (`x`, `y`
   * CSS pixels from the element's top-left corner), in the model's own space, or null where
   * the pixel shows no part of the `src` model.
   */
  pick(camera: OrbitCamera, width: number, height: number, model: GLTFModel | null, x: number, y: number): PositionAndNormal | null {
    if (!model || !(width > 0 && height > 0)) return null;
    mat4.multiply(viewProjection, camera.projection, camera.view);
    if (!mat4.invert(inverse, viewProjection)) return null;
    const nx = (x / width) * 2 - 1;
    const ny = 1 - (y / height) * 2;
    vec3.transformMat4(near, vec3.set(near, nx, ny, -1), inverse);
    vec3.transformMat4(far, vec3.set(far, nx, ny, 1), inverse);
    vec3.subtract(far, far, near);
    hit.t = 1;
    if (!raycastModel(model, near, far)) return null;
    // Back into the model's own space, where data-position is given.
    mat4.invert(inverse, model.modelMatrix());
    vec3.transformMat4(world, hit.point, inverse);
    mat3.normalFromMat4(normalMatrix, model.modelMatrix());
    mat3.invert(normalMatrix, normalMatrix);
    vec3.transformMat3(worldNormal, hit.normal, normalMatrix);
    vec3.normalize(worldNormal, worldNormal);
    return { position: { x: world[0], y: world[1], z: world[2] }, normal: { x: worldNormal[0], y: worldNormal[1], z: worldNormal[2] } };
  }
}

const partWorld = mat4.create();

/** The ray `origin + t·direction`, 0 < t < hit.t, against every part of `model` (skinned parts in their rest pose); fills `hit`. */
function raycastModel(model: GLTFModel, origin: vec3, direction: vec3): boolean {
  const placement = model.modelMatrix();
  let any = false;
  const parts = model.parts;
  for (let i = 0; i < parts.length; i++) {
    const part = parts[i];
    if (part.skin >= 0) mat4.copy(partWorld, placement);
    else mat4.multiply(partWorld, placement, part.matrix);
    if (rayPlacedMesh(hit, part.mesh.positions, part.mesh.indices, partWorld, origin, direction)) any = true;
  }
  return any;
}
