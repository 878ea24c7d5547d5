/** How many characters of a rejected value an error message or warning repeats. */
export const QUOTE_LIMIT = 200;

/**
 * `text` cut to its first `limit` characters, with an ellipsis and its full length when it was
 * longer: what an `error` event's `detail.value` carries, so a 1 MB attribute value is not
 * repeated whole. A surrogate pair is never split.
 */
export function clipText(text: string, limit = QUOTE_LIMIT): string {
  return text.length > limit ? `${head(text, limit)}… (${text.length} characters)` : text;
}

/** `text` in double quotes for a message, cut as {@link clipText} cuts it (the length outside the quotes). */
export function quoteText(text: string, limit = QUOTE_LIMIT): string {
  return text.length > limit
    ? `${JSON.stringify(`${head(text, limit)}…`)} (${text.length} characters)`
    : JSON.stringify(text);
}

function head(text: string, limit: number): string {
  const last = text.charCodeAt(limit - 1);
  return text.slice(0, last >= 0xd800 && last <= 0xdbff ? limit - 1 : limit);
}
