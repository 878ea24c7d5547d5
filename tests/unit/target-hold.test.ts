import { describe, expect, it } from 'vitest';
import type { GLDevice } from '../../src/gl/gl-device';
import { GpuCache } from '../../src/gl/gpu-cache';
import { TargetHold } from '../../src/gl/target-hold';

interface Key {
  readonly size: number;
}

/** A target that records its life: made with its key, disposed at most once. */
class FakeTarget {
  disposed = 0;
  constructor(readonly key: Key) {}
  dispose(): void {
    this.disposed++;
  }
}

function setUp() {
  const made: FakeTarget[] = [];
  const cache = new GpuCache({} as GLDevice);
  const create = (_device: GLDevice, key: Key) => {
    const target = new FakeTarget(key);
    made.push(target);
    return target;
  };
  return { cache, made, create };
}

const small: Key = { size: 256 };
const large: Key = { size: 1024 };

describe('TargetHold', () => {
  it('holds nothing at first; a key taken again is answered from the hold', () => {
    const { cache, made, create } = setUp();
    const hold = new TargetHold(cache, create);
    expect(hold.target).toBeNull();
    const a = hold.take(small);
    expect(hold.take(small)).toBe(a);
    expect(hold.target).toBe(a);
    expect(made).toHaveLength(1);
    expect(cache.countOf(FakeTarget)).toBe(1);
  });

  it('another key: the new target is made, then the old one freed', () => {
    const { cache, made, create } = setUp();
    const hold = new TargetHold(cache, create);
    const a = hold.take(small);
    const b = hold.take(large);
    expect(b).not.toBe(a);
    expect(b.key).toBe(large);
    expect(a.disposed).toBe(1);
    expect(b.disposed).toBe(0);
    expect(made).toHaveLength(2);
    expect(cache.countOf(FakeTarget)).toBe(1);
  });

  it('take(null) and release() let go; release is safe twice', () => {
    const { cache, create } = setUp();
    const hold = new TargetHold(cache, create);
    const a = hold.take(small);
    expect(hold.take(null)).toBeNull();
    expect(a.disposed).toBe(1);
    const b = hold.take(large);
    hold.release();
    hold.release();
    expect(b.disposed).toBe(1);
    expect(hold.target).toBeNull();
    expect(cache.countOf(FakeTarget)).toBe(0);
  });

  it('two holds of one key share its target, freed with the last', () => {
    const { cache, made, create } = setUp();
    const first = new TargetHold(cache, create);
    const second = new TargetHold(cache, create);
    const a = first.take(small);
    expect(second.take(small)).toBe(a);
    first.take(large);
    expect(a.disposed, 'the other hold still has it').toBe(0);
    second.release();
    expect(a.disposed).toBe(1);
    first.release();
    expect(made.every((target) => target.disposed === 1)).toBe(true);
  });

  it('swapping to a key the other hold has never makes it again', () => {
    const { cache, made, create } = setUp();
    const first = new TargetHold(cache, create);
    const second = new TargetHold(cache, create);
    first.take(small);
    const b = second.take(large);
    expect(first.take(large)).toBe(b);
    expect(made).toHaveLength(2);
  });
});
