import type { MirrorList } from './mirror-list.js';

/**
 * Each `<planar-mirror>`'s mirror list, by element: how a `<mirror-surface>` child tells its
 * parent that it joined, or that one of its attributes changed, without a public method on the
 * parent for it. Weak: an element that is gone takes its entry with it.
 */
const hosts = new WeakMap<Element, MirrorList>();

export function registerMirrorHost(element: Element, mirrors: MirrorList): void {
  hosts.set(element, mirrors);
}

/** The mirror list of `element` when it is a `<planar-mirror>`, else null. */
export function mirrorHostOf(element: Element | null): MirrorList | null {
  return element ? (hosts.get(element) ?? null) : null;
}
