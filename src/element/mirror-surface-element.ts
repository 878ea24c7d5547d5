import { Mirror } from '../render/mirror';
import { applyMirrorAttribute, isMirrorAttribute, MIRROR_ATTRIBUTES } from './mirror-attributes';
import { messageOf, reportError } from './report-error';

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
 * attributes as the parent's own mirror: plane, size, alpha, clipping, up, fresnel.
 *
 * @element mirror-surface
 * @fires error - A bad attribute value (the last good one is kept).
 */
export class MirrorSurfaceElement extends HTMLElement {
  static get observedAttributes(): string[] {
    return [...MIRROR_ATTRIBUTES];
  }

  /** The mirror this element describes (what the parent draws). */
  readonly mirror = new Mirror();

  connectedCallback(): void {
    this.style.display = 'none';
    if (isMirrorHost(this.parentElement)) this.parentElement.collectChildMirrors();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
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
