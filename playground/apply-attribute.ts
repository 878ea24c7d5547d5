import type { PlanarMirrorErrorDetail } from '../src/index';

/**
 * Sets (or, with null, removes) one attribute and reports whether the element accepted it.
 * The element never throws: it fires `error` synchronously and keeps its last good value, so a
 * rejected value is reverted here too, and the attributes always describe what is drawn.
 *
 * @returns the error message, or null when the value was accepted
 */
export function applyAttribute(element: Element, name: string, value: string | null): string | null {
  const previous = element.getAttribute(name);
  if (previous === value) return null;
  let message: string | null = null;
  const onError = (event: Event): void => {
    const detail = (event as CustomEvent<PlanarMirrorErrorDetail>).detail;
    if (detail && detail.type === 'attribute' && detail.attribute === name) message = detail.message;
  };
  element.addEventListener('error', onError);
  try {
    if (value === null) element.removeAttribute(name);
    else element.setAttribute(name, value);
  } finally {
    element.removeEventListener('error', onError);
  }
  // recursion above the maximum is clamped (and reported), not rejected: keep it.
  if (message !== null && name !== 'recursion') {
    if (previous === null) element.removeAttribute(name);
    else element.setAttribute(name, previous);
  }
  return message;
}
