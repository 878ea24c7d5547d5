import { ReactiveElement } from 'lit';
import { Mirror } from '../render/mirror.js';
import { applyMirrorAttribute, isMirrorAttribute, MIRROR_ATTRIBUTES } from './mirror-attributes.js';
import { messageOf, reportError } from './report-error.js';

/** The parent's side of the conversation: what a `<mirror-surface>` tells its `<planar-mirror>`. */
interface MirrorHost extends Element {
  collectChildMirrors(): void;
  requestRender(): void;
}

function isMirrorHost(element: Element | null): element is MirrorHost {
  return !!element && typeof (element as Partial<MirrorHost>).collectChildMirrors === 'function';
}


/**
 * `<mirror-surface>`: one more mirror in its parent `<planar-mirror>`'s scene, with the same
 * attributes as the parent's own mirror: plane, size, alpha, clipping, up, center, fresnel, shape,
 * points.
 *
 * @element mirror-surface
 * @attr {string} [plane=0 1 0 0] - The mirror's plane a b c d (a x + b y + c z + d = 0; the normal points to the reflecting side).
 * @attr {string} [size=8 8] - The mirror's width and height, each above 0 and at most 10000.
 * @attr {number} [alpha=0.4] - Opacity of the surface over its reflection, 0..1: 0 a perfect mirror, 1 opaque.
 * @attr {'oblique' | 'discard' | 'none'} [clipping=oblique] - How geometry behind the mirror is kept out of the reflection.
 * @attr {string} up - The direction x y z of the mirror quad's up edge; unset: world +Y (world -Z for floors and ceilings).
 * @attr {string} center - A point x y z the mirror quad is centred on, projected onto the plane (so one slightly off it works); unset: the plane's point nearest the origin.
 * @attr {boolean} [fresnel=off] - A switch (present, on or off): opacity rises towards grazing angles.
 * @attr {'rectangle' | 'ellipse' | 'polygon'} [shape=rectangle] - The mirror's outline: the size rectangle, the ellipse inscribed in it, or the polygon of points.
 * @attr {string} points - The polygon's corners "x y, x y, …" (3 to 1024) in the mirror's frame: x along its right edge, y along up, from its centre; either winding, not crossing itself. Used with shape="polygon"; unset: the size rectangle.
 * @fires error - A bad attribute value (the last good one is kept).
 */
// Lit's ReactiveElement, not HTMLElement: it loads in Node (server-side rendering) on lit's DOM
// stand-in, and it is a public base type. It declares no reactive properties and renders nothing.
export class MirrorSurfaceElement extends ReactiveElement {
  static override get observedAttributes(): string[] {
    return [...super.observedAttributes, ...MIRROR_ATTRIBUTES];
  }

  /** The mirror this element describes (what the parent draws). */
  readonly mirror = new Mirror();

  /** No shadow root: the element shows nothing (its parent draws the mirror). */
  protected override createRenderRoot(): HTMLElement {
    return this;
  }

  override connectedCallback(): void {
    super.connectedCallback();
    this.style.display = 'none';
    if (isMirrorHost(this.parentElement)) this.parentElement.collectChildMirrors();
  }

  override attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    super.attributeChangedCallback(name, old, value);
    if (old === value || !isMirrorAttribute(name)) return;
    try {
      applyMirrorAttribute(this.mirror, name, value);
    } catch (error) {
      reportError(this, { type: 'attribute', message: messageOf(error), attribute: name, value: value ?? '' });
      return;
    }
    if (isMirrorHost(this.parentElement)) this.parentElement.requestRender();
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'mirror-surface': MirrorSurfaceElement;
  }
}
