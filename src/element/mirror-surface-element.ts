import { css, ReactiveElement, type PropertyDeclarations } from 'lit';
import { Mirror } from '../render/mirror.js';
import { attributeProperties, defineAttributeAccessors, ElementAttributes } from './attribute-element.js';
import type { MirrorSurfaceProperties } from './generated/mirror-surface-properties.js';
import { MIRROR_ATTRIBUTE_SPECS } from './mirror-attribute-table.js';
import { mirrorHostOf } from './mirror-hosts.js';
import type { PlanarMirrorErrorDetail } from './report-error.js';
import { LateErrors } from './typed-events.js';

/** The events of `<mirror-surface>`, for typed `addEventListener`. */
export interface MirrorSurfaceElementEventMap extends Omit<HTMLElementEventMap, 'error'> {
  /** A bad attribute or property value (the last good one is kept). */
  error: CustomEvent<PlanarMirrorErrorDetail>;
}

/**
 * `<mirror-surface>`: one more mirror in its parent `<planar-mirror>`'s scene, with the same
 * attributes (and properties) as the parent's own mirror: plane, size, alpha, clipping, up,
 * center, fresnel, roughness, shape, points (see the attribute table, attribute-table.ts).
 *
 * @element mirror-surface
 * @fires {CustomEvent<PlanarMirrorErrorDetail>} error - A bad attribute or property value (the last good one is kept).
 */
// Lit's ReactiveElement, not HTMLElement: it loads in Node (server-side rendering) on lit's DOM
// stand-in, and it is a public base type. It renders nothing: its parent draws the mirror.
export class MirrorSurfaceElement extends ReactiveElement {
  static override properties: PropertyDeclarations = attributeProperties(MIRROR_ATTRIBUTE_SPECS);
  // A shadow root with no content hides the element's children; the host is display: none by
  // its own style, not by a style attribute written onto the page's element.
  static override styles = css`
    :host {
      display: none;
    }
  `;

  /** The mirror this element describes (what the parent draws). */
  readonly mirror = new Mirror();
  /** Read by the accessors defineAttributeAccessors made (hence not a #private field). */
  private readonly elementAttributes = new ElementAttributes(this, MIRROR_ATTRIBUTE_SPECS, this.mirror, () => mirrorHostOf(this.parentElement)?.childChanged());
  private readonly lateErrors = new LateErrors(this);

  override connectedCallback(): void {
    super.connectedCallback();
    mirrorHostOf(this.parentElement)?.collectChildren();
  }

  override attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (!this.elementAttributes.changed(name, value)) super.attributeChangedCallback(name, old, value);
  }

  override addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void {
    super.addEventListener(type, listener, options);
    this.lateErrors.added(type, listener);
  }

  override removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void {
    super.removeEventListener(type, listener, options);
    this.lateErrors.removed(type, listener);
  }

  override dispatchEvent(event: Event): boolean {
    this.lateErrors.dispatching(event);
    return super.dispatchEvent(event);
  }
}
defineAttributeAccessors(MirrorSurfaceElement.prototype, MIRROR_ATTRIBUTE_SPECS);

/** The typed properties of the mirror attributes (accessors made from the table) and typed events. */
export interface MirrorSurfaceElement extends MirrorSurfaceProperties {
  addEventListener<K extends keyof MirrorSurfaceElementEventMap>(type: K, listener: (this: MirrorSurfaceElement, event: MirrorSurfaceElementEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof MirrorSurfaceElementEventMap>(type: K, listener: (this: MirrorSurfaceElement, event: MirrorSurfaceElementEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'mirror-surface': MirrorSurfaceElement;
  }
}
