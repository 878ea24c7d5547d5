import { PlanarMirrorError } from '../errors.js';
import { concatBytes } from './concat-bytes.js';

/** How {@link readWithLimit} reads. */
export interface ReadWithLimitOptions {
  /** Most bytes accepted, counted as they arrive: after the browser has undone any gzip. */
  readonly maxBytes: number;
  /** Stops the read: the stream is cancelled and the read rejects with `signal.reason`. */
  readonly signal?: AbortSignal | undefined;
}

/**
 * The chunks of `stream` as they arrive, with their bytes counted: at the first chunk that takes
 * the count past `maxBytes` the stream is cancelled (the download stops) and a PlanarMirrorError
 * is thrown, so a 300 KB gzip response that expands to 200 MB costs about `maxBytes`, whatever
 * its Content-Length said. An abort cancels the stream at once, even while a read waits on the
 * network, and rejects with `signal.reason` (an `AbortError` DOMException unless `abort()` was
 * given another reason). Leaving the loop early (`break`, an exception) cancels the stream too.
 * Loaders share it: OBJ text, glTF buffers.
 */
export async function* readWithLimit(
  stream: ReadableStream<Uint8Array>,
  { maxBytes, signal }: ReadWithLimitOptions,
): AsyncGenerator<Uint8Array, void, undefined> {
  signal?.throwIfAborted();
  const reader = stream.getReader();
  const cancel = (reason?: unknown) => {
    reader.cancel(reason).catch(() => { /* the stream had already failed: nothing left to stop */ });
  };
  const onAbort = () => cancel(signal?.reason);
  signal?.addEventListener('abort', onAbort, { once: true });
  let bytes = 0;
  let ended = false;
  try {
    for (;;) {
      let result: ReadableStreamReadResult<Uint8Array>;
      try {
        result = await reader.read();
      } catch (error) {
        // fetch's own signal fails the body with an error of its own; report the abort itself.
        signal?.throwIfAborted();
        throw error;
      }
      signal?.throwIfAborted();
      if (result.done) {
        ended = true;
        return;
      }
      bytes += result.value.byteLength;
      if (bytes > maxBytes) {
        throw new PlanarMirrorError(
          `the response is larger than maxBytes (${maxBytes} bytes): stopped reading at ${bytes} bytes`);
      }
      yield result.value;
    }
  } finally {
    signal?.removeEventListener('abort', onAbort);
    if (!ended) cancel();
    reader.releaseLock();
  }
}

/** The whole of `stream` (none: no bytes) in one array, read by {@link readWithLimit}. */
export async function readAllWithLimit(stream: ReadableStream<Uint8Array> | null, options: ReadWithLimitOptions): Promise<Uint8Array<ArrayBuffer>> {
  const chunks: Uint8Array[] = [];
  if (stream !== null) for await (const chunk of readWithLimit(stream, options)) chunks.push(chunk);
  return concatBytes(chunks);
}
