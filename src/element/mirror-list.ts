import { applyMirrorOptions, Mirror, type MirrorOptions } from '../render/mirror.js';
import { resolveMirrorOptions } from '../render/mirror-options.js';
import type { AttributeBinding } from './attribute-element.js';
import { mirrorBindings } from './mirror-attributes.js';

const OWN_MIRROR = "the element's own mirror: its attributes describe it";
const CHILD_MIRROR = "a <mirror-surface> child's mirror: remove the child element instead";

/**
 * The mirrors an element draws, in order: its own first mirror (its mirror attributes; none
 * with plane="none"), its `<mirror-surface>` children's in document order, then the ones script
 * added. Watches the children while the element is connected.
 */
export class MirrorList {
  /** The element's own mirror, described by its attributes. */
  readonly first = new Mirror();
  /** False with plane="none": only the children's and script's mirrors are drawn. */
  hasOwnMirror = true;
  /** The list the renderer draws (replaced, never changed in place: the renderer keeps it). */
  list: Mirror[] = [this.first];
  /** The bindings of the mirror attributes onto {@link first}; `plane` also takes `none`. */
  readonly bindings: Map<string, AttributeBinding>;
  private readonly childMirrors = new Map<Element, Mirror>();
  private observer: MutationObserver | null = null;

  /** `changed` is called when the list changed; `ownMirrorChanged` when plane="none" came or went. */
  constructor(
    private readonly host: HTMLElement,
    private readonly changed: () => void,
    private readonly ownMirrorChanged: () => void,
  ) {
    this.bindings = mirrorBindings(this.first);
    const plane = this.bindings.get('plane')!;
    this.bindings.set('plane', {
      read: () => (this.hasOwnMirror ? plane.read() : null),
      apply: (text) => {
        if (text !== null && text.trim().toLowerCase() === 'none') {
          this.setOwnMirror(false);
          return;
        }
        plane.apply(text);
        this.setOwnMirror(true);
      },
    });
  }

  /** Starts watching the children (the element joined the page). */
  connect(): void {
    this.observer = new MutationObserver(() => this.collectChildren());
    this.observer.observe(this.host, { childList: true });
    this.collectChildren();
  }

  disconnect(): void {
    this.observer?.disconnect();
    this.observer = null;
  }

  /** Rebuilds the list from the `<mirror-surface>` children (in document order). */
  collectChildren(): void {
    const children = [...this.childMirrors.values()];
    const scriptMirrors = this.list.filter((m) => m !== this.first && !children.includes(m));
    this.childMirrors.clear();
    for (const child of Array.from(this.host.children)) {
      const mirror = (child as { mirror?: unknown }).mirror;
      if (child.localName === 'mirror-surface' && mirror instanceof Mirror) this.childMirrors.set(child, mirror);
    }
    this.list = [...(this.hasOwnMirror ? [this.first] : []), ...this.childMirrors.values(), ...scriptMirrors];
    this.changed();
  }

  /** @throws PlanarMirrorError naming the option and the value (nothing is added) */
  add(options: MirrorOptions): Mirror {
    const mirror = new Mirror();
    applyMirrorOptions(mirror, resolveMirrorOptions(options, 'addMirror'));
    this.list = [...this.list, mirror];
    this.changed();
    return mirror;
  }

  /** Removes a script mirror; returns why not for the element's own or a child's (null: done, or unknown). */
  remove(mirror: Mirror): string | null {
    if (mirror === this.first) return `removeMirror: this is ${OWN_MIRROR}`;
    if ([...this.childMirrors.values()].includes(mirror)) return `removeMirror: this is ${CHILD_MIRROR}`;
    if (!this.list.includes(mirror)) return null;
    this.list = this.list.filter((m) => m !== mirror);
    this.changed();
    return null;
  }

  /** The height a model stands at: the element's own mirror when it is a floor, else y = 0. */
  floorHeight(): number {
    const [a, b, c, d] = this.first.plane;
    const length = Math.hypot(a, b, c);
    return this.hasOwnMirror && b > 0.99 * length ? -d / b : 0;
  }

  private setOwnMirror(own: boolean): void {
    if (own === this.hasOwnMirror) return;
    this.hasOwnMirror = own;
    const others = this.list.filter((m) => m !== this.first);
    this.list = own ? [this.first, ...others] : others;
    this.ownMirrorChanged();
  }
}
