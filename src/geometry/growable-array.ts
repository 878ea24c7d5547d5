/** A typed array constructor that {@link GrowableArray} can grow. */
type TypedArrayConstructor<T> = new (length: number) => T;

/**
 * An append-only typed array that doubles its storage when full: what a parser collects a
 * million numbers in, off the garbage-collected heap (a plain array of numbers is traced by
 * every collection, and that came to half of the time spent on a 20 MB file).
 */
export class GrowableArray<T extends Int32Array | Float64Array> {
  length = 0;
  private data: T;

  constructor(private readonly type: TypedArrayConstructor<T>, capacity = 1024) {
    this.data = new type(capacity);
  }

  /** The values so far; a view of the storage, valid until the next push. */
  get values(): T {
    return this.data.subarray(0, this.length) as T;
  }

  push(value: number): void {
    if (this.length === this.data.length) this.grow();
    this.data[this.length++] = value;
  }

  push3(a: number, b: number, c: number): void {
    if (this.length + 3 > this.data.length) this.grow();
    const data = this.data;
    data[this.length] = a;
    data[this.length + 1] = b;
    data[this.length + 2] = c;
    this.length += 3;
  }

  private grow(): void {
    const larger = new this.type(this.data.length * 2);
    larger.set(this.data);
    this.data = larger;
  }
}
