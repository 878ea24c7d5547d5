/** The most `error` events kept for a listener that comes late (a page's own mistakes, repeated, need not pile up). */
export const MAX_LATE_ERRORS = 16;

/**
 * `error` events that wait for their listener. One dispatched while the element has no `error`
 * listener (a bad attribute in the markup, found as the element upgrades; a React prop applied
 * before `onError` is attached) is kept, up to {@link MAX_LATE_ERRORS}, and dispatched again, in
 * order, in a microtask after the first `error` listener is added: a page that listens right
 * after its markup still hears of it. The elements call this from their addEventListener,
 * removeEventListener and dispatchEvent (their typed overloads are interfaces merged with them).
 */
export class LateErrors {
  private kept: Event[] | null = null;
  private listeners = 0;

  constructor(private readonly host: HTMLElement) {}

  /** A listener was added. */
  added(type: string, listener: unknown): void {
    if (type !== 'error' || !listener) return;
    this.listeners++;
    const kept = this.kept;
    if (!kept) return;
    this.kept = null;
    queueMicrotask(() => {
      for (const event of kept) this.host.dispatchEvent(event);
    });
  }

  /**
   * A listener was removed. A count, not a set: removing one twice (or one never added) may
   * undercount, which only keeps an error for a listener that comes later; never below zero.
   */
  removed(type: string, listener: unknown): void {
    if (type === 'error' && listener && this.listeners > 0) this.listeners--;
  }

  /** An event is about to be dispatched: an `error` nobody listens to is kept. */
  dispatching(event: Event): void {
    if (event.type !== 'error' || this.listeners > 0 || this.host.onerror !== null) return;
    const kept = (this.kept ??= []);
    if (kept.length < MAX_LATE_ERRORS) kept.push(event);
  }
}
