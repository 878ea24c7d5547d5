import { QUOTE_LIMIT } from './quote-text.js';

/** Characters of a long URL's end kept when its middle is elided: the file name is at the end. */
const TAIL = 60;

/**
 * A URL as a message shows it: the user name and password of its authority replaced by `***`
 * (they are never printed), and one longer than {@link QUOTE_LIMIT} characters cut to its start
 * and its end with `…` between, so a 40 MB `data:` URI is not repeated whole. Plain string
 * scanning, no regular expression: V8 keeps the subject of the last match alive, which would
 * hold a 40 MB URI after its model is gone.
 */
export function urlText(url: string): string {
  const shown = withoutCredentials(url);
  if (shown.length <= QUOTE_LIMIT) return shown;
  const head = cut(shown, 0, QUOTE_LIMIT - TAIL - 1);
  const tail = cut(shown, shown.length - TAIL, shown.length);
  return `${head}…${tail}`;
}

/** `url` in double quotes for a message ({@link urlText}), with its length after the quotes when it was cut. */
export function quoteURL(url: string): string {
  const shown = urlText(url);
  const quoted = JSON.stringify(shown);
  return shown.length < withoutCredentials(url).length ? `${quoted} (${url.length} characters)` : quoted;
}

/** `url` with `user:password@` in its authority replaced by `***@`; other text as it is. */
function withoutCredentials(url: string): string {
  // scheme ":" "//" authority, the authority ending at the first "/", "?" or "#" (RFC 3986 3.2).
  const colon = url.indexOf(':');
  let start = -1;
  if (colon > 0 && url.startsWith('//', colon + 1) && isScheme(url, colon)) start = colon + 3;
  else if (url.startsWith('//')) start = 2;
  if (start < 0) return url;
  let end = start;
  while (end < url.length && url[end] !== '/' && url[end] !== '?' && url[end] !== '#' && url[end] !== '\\') end++;
  const at = url.lastIndexOf('@', end - 1);
  if (at < start) return url;
  return `${url.slice(0, start)}***${url.slice(at)}`;
}

function isScheme(url: string, end: number): boolean {
  for (let i = 0; i < end; i++) {
    const c = url.charCodeAt(i);
    const letter = (c >= 65 && c <= 90) || (c >= 97 && c <= 122);
    if (!letter && (i === 0 || !((c >= 48 && c <= 57) || c === 43 || c === 45 || c === 46))) return false;
  }
  return true;
}

/** `text.slice(start, end)` moved inwards so that no surrogate pair is split. */
function cut(text: string, start: number, end: number): string {
  let from = start;
  let to = end;
  if (from > 0 && isLowSurrogate(text.charCodeAt(from))) from++;
  if (to < text.length && isLowSurrogate(text.charCodeAt(to))) to--;
  return text.slice(from, to);
}

function isLowSurrogate(code: number): boolean {
  return code >= 0xdc00 && code <= 0xdfff;
}
