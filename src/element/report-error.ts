import { clipText, quoteText } from '../text/quote-text.js';

/** What an `error` event carries in its `detail`. */
export interface PlanarMirrorErrorDetail {
  /** 'attribute' (a bad attribute or property value), 'webgl-unavailable', 'context-lost', 'render', 'scene', 'environment' (an environment-image that did not load), 'model' (a src that did not load). */
  type: 'attribute' | 'webgl-unavailable' | 'context-lost' | 'render' | 'scene' | 'environment' | 'model';
  message: string;
  /** For types 'model' and 'environment': the URL that did not load. */
  url?: string;
  /** For type 'attribute': the attribute (or property) name. */
  attribute?: string;
  /** For type 'attribute': the rejected value, as given (cut to 200 characters, with its length, when longer). */
  value?: string;
}

/**
 * Tells the page that something went wrong without throwing into it: a console warning that
 * names the element, the attribute and the value, and a plain `error` CustomEvent
 * (not bubbling, as model-viewer's) whose detail says the same.
 */
export function reportError(host: HTMLElement, detail: PlanarMirrorErrorDetail): void {
  const where = detail.attribute === undefined ? '' : ` ${detail.attribute}=${quoteText(detail.value ?? '')}`;
  console.warn(`<${host.localName}>${where}: ${detail.message}`);
  // A 1 MB value is not repeated whole: the event carries its start and its length.
  const sent = detail.value === undefined ? detail : { ...detail, value: clipText(detail.value) };
  host.dispatchEvent(new CustomEvent<PlanarMirrorErrorDetail>('error', { detail: sent }));
}
