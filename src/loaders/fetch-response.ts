import { PlanarMirrorError } from '../errors.js';

/** What {@link fetchResponse} checks. */
export interface FetchChecks {
  readonly signal?: AbortSignal | undefined;
  /** A declared Content-Length above this is refused before any byte is read. */
  readonly maxBytes: number;
  /** What the file should be, for the refusal of an HTML page: "a glTF file". */
  readonly kind: string;
}

/**
 * GETs `url` for a loader, with the refusals every loader makes in the same words: a URL with a
 * user name or password (fetch refuses them, and its message would print the password), a
 * network failure (its reason, never the URL again), an HTTP error, an HTML page where a file was
 * expected (a dev server's answer to an unknown path, with a 200), a Content-Length over
 * `maxBytes`. The refusal's text is a problem to put after the caller's own name of the file:
 * `could not fetch it: HTTP 404`. Aborts with `signal.reason`.
 *
 * @throws PlanarMirrorError with the problem; `signal.reason` when the signal aborts
 */
export async function fetchResponse(url: string, { signal, maxBytes, kind }: FetchChecks): Promise<Response> {
  signal?.throwIfAborted();
  if (hasCredentials(url)) throw new PlanarMirrorError('could not fetch it: its URL holds a user name or password, which fetch refuses (and which is never printed)');
  let response: Response;
  try {
    response = await fetch(url, { signal });
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`could not fetch it (${error instanceof TypeError ? 'the network request failed' : String(error)})`);
  }
  const refuse = (problem: string): never => {
    response.body?.cancel().catch(() => { /* already closed */ });
    throw new PlanarMirrorError(problem);
  };
  if (!response.ok) refuse(`could not fetch it: HTTP ${response.status}`);
  if ((response.headers.get('content-type') ?? '').includes('text/html')) refuse(`it answered with an HTML page, not ${kind}`);
  const declared = Number(response.headers.get('content-length') ?? 0);
  if (declared > maxBytes) refuse(`it is ${declared} bytes, over the ${maxBytes}-byte limit (maxBytes)`);
  return response;
}

/** Whether `url` (resolved against the page) has a user name or password in its authority. */
function hasCredentials(url: string): boolean {
  try {
    const parsed = new URL(url, typeof location !== 'undefined' ? location.href : undefined);
    return parsed.username !== '' || parsed.password !== '';
  } catch {
    // Not a URL fetch can take: fetch itself will say so.
    return false;
  }
}
