import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

// The page's one animation-frame callback: a fake requestAnimationFrame records what is asked.
let callbacks: FrameRequestCallback[] = [];

beforeEach(() => {
  callbacks = [];
  vi.stubGlobal('requestAnimationFrame', (callback: FrameRequestCallback) => callbacks.push(callback));
  vi.resetModules();
});

afterEach(() => vi.unstubAllGlobals());

async function scheduler() {
  return (await import('../../src/element/frame-scheduler')).frameScheduler;
}

function runAnimationFrame(now: number): void {
  const pending = callbacks;
  callbacks = [];
  for (const callback of pending) callback(now);
}

describe('frameScheduler', () => {
  it('draws every requested frame in one animation frame, once each, in the order asked', async () => {
    const frames = await scheduler();
    const order: string[] = [];
    const a = { runFrame: () => order.push('a') };
    const b = { runFrame: () => order.push('b') };
    frames.request(a);
    frames.request(b);
    frames.request(a);
    expect(callbacks).toHaveLength(1);
    runAnimationFrame(16);
    expect(order).toEqual(['a', 'b']);
    expect(callbacks).toHaveLength(0);
  });

  it('a frame that asks for the next one (an animation) is drawn in the next animation frame, not again in this one', async () => {
    const frames = await scheduler();
    let count = 0;
    const animated = {
      runFrame: () => {
        count++;
        frames.request(animated);
      },
    };
    frames.request(animated);
    runAnimationFrame(16);
    expect(count).toBe(1);
    expect(callbacks).toHaveLength(1);
    runAnimationFrame(33);
    expect(count).toBe(2);
  });

  it('a cancelled request is not drawn', async () => {
    const frames = await scheduler();
    const drawn: string[] = [];
    const a = { runFrame: () => drawn.push('a') };
    const b = { runFrame: () => drawn.push('b') };
    frames.request(a);
    frames.request(b);
    frames.cancel(a);
    runAnimationFrame(16);
    expect(drawn).toEqual(['b']);
  });

  it('wake asks for one animation frame with nothing to draw (the presenter is chosen there)', async () => {
    const frames = await scheduler();
    frames.wake();
    frames.wake();
    expect(callbacks).toHaveLength(1);
    expect(() => runAnimationFrame(16)).not.toThrow();
  });
});
