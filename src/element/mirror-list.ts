import type { ReactiveController, ReactiveControllerHost } from 'lit';
import { Mirror, type MirrorOptions } from '../render/mirror.js';

const OWN_MIRROR = "the element's own mirror: its attributes describe it";
const CHILD_MIRROR = "a <mirror-surface> child's mirror: remove the child element instead";

/**
 * The mirrors an element draws, in order: its own first mirror (its mirror attributes; none
 * with plane="none"), its `<mirror-surface>` children's in document order, then the ones script
 * added. Watches the children while the element is connected.
 */
export class MirrorList implements ReactiveController {
  /** The element's own mirror, described by its attributes. */
  readonly first = new Mirror();
  /** False with plane="none": only the children's and script's mirrors are drawn. */
  hasOwnMirror = true;
  /** The list the renderer draws (replaced, never changed in place: the renderer keeps it). */
  list: Mirror[] = [this.first];
  private readonly childMirrors = new Map<Element, Mirror>();
  private observer: MutationObserver | null = null;

  /** `ownMirrorChanged` is called when plane="none" came or went (the stage's floor follows). */
  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement & { requestRender(): void },
    private readonly ownMirrorChanged: () => void,
  ) {
    host.addController(this);
  }

  /**
   * The element's `plane`: `none` takes its own mirror away; a plane (or null, the default)
   * gives it back, set by `applyPlane` (the mirror row's own set, which may throw first).
   */
  setOwnPlane(plane: number[] | 'none' | null, applyPlane: (plane: number[] | null) => void): void {
    if (plane === 'none') {
      this.setOwnMirror(false);
      return;
    }
    applyPlane(plane);
    this.setOwnMirror(true);
  }

  /** Starts watching the children (the element joined the page). */
  hostConnected(): void {
    this.observer = new MutationObserver(() => this.collectChildren());
    this.observer.observe(this.host, { childList: true });
    this.collectChildren();
  }

  hostDisconnected(): void {
    this.observer?.disconnect();
    this.observer = null;
  }

  /** A `<mirror-surface>` child's mirror changed: draw again. */
  childChanged(): void {
    this.host.requestRender();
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
    this.host.requestRender();
  }

  /** @throws PlanarMirrorError naming the option and the value (nothing is added) */
  add(options: MirrorOptions): Mirror {
    const mirror = new Mirror(options, 'addMirror');
    this.list = [...this.list, mirror];
    this.host.requestRender();
    return mirror;
  }

  /** Removes a script mirror; returns why not for the element's own or a child's (null: done, or unknown). */
  remove(mirror: Mirror): string | null {
    if (mirror === this.first) return `removeMirror: this is ${OWN_MIRROR}`;
    if ([...this.childMirrors.values()].includes(mirror)) return `removeMirror: this is ${CHILD_MIRROR}`;
    if (!this.list.includes(mirror)) return null;
    this.list = this.list.filter((m) => m !== mirror);
    this.host.requestRender();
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
