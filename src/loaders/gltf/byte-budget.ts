import { PlanarMirrorError } from '../../errors.js';
import { concatBytes } from '../concat-bytes.js';
import { readWithLimit } from '../read-with-limit.js';

/**
 * The bytes one load may bring in, the file and every buffer and image it names together,
 * counted as they arrive (after any gzip is undone), so a file that names a 2 GB buffer stops
 * at `maxBytes` whatever its headers said.
 */
export class ByteBudget {
  private used = 0;

  constructor(
    readonly maxBytes: number,
    private readonly signal: AbortSignal | undefined,
    private readonly onBytes: (bytes: number) => void = () => {},
  ) {}

  /** Counts bytes that are already here (a Blob's, an ArrayBuffer's). */
  take(bytes: number, what: string): void {
    this.used += bytes;
    if (this.used > this.maxBytes) {
      throw new PlanarMirrorError(`${what} takes the load past ${this.maxBytes} bytes (maxBytes): ${this.used} so far`);
    }
  }

  /** Reads a stream to the end within the budget; aborts with the signal. */
  async read(stream: ReadableStream<Uint8Array>, what: string): Promise<Uint8Array> {
    const chunks: Uint8Array[] = [];
    for await (const chunk of readWithLimit(stream, { maxBytes: this.maxBytes, signal: this.signal })) {
      this.take(chunk.byteLength, what);
      chunks.push(chunk);
      this.onBytes(chunk.byteLength);
    }
    return chunks.length === 1 ? chunks[0] : concatBytes(chunks);
  }
}
