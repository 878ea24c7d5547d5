import { describe, expect, it } from 'vitest';
import { FirstFrameGate } from '../../src/element/first-frame-gate';

describe('FirstFrameGate', () => {
  it('draws unseen, skips while the GPU is busy, then reveals', () => {
    const gate = new FirstFrameGate();
    expect(gate.step(false, false)).toBe('unseen');
    gate.drewUnseen();
    expect(gate.step(false, true)).toBe('skip');
    expect(gate.step(false, false)).toBe('reveal');
    gate.drewSeen();
    // Shown once: every frame is drawn as before, busy or not, model or not.
    expect(gate.step(false, true)).toBe('seen');
    expect(gate.step(true, false)).toBe('seen');
  });

  it('while the model loads: the empty stage once, then nothing until the model is on the stage', () => {
    const gate = new FirstFrameGate();
    expect(gate.step(true, false)).toBe('unseen');
    gate.drewUnseen();
    expect(gate.step(true, true)).toBe('skip');
    expect(gate.step(true, false)).toBe('skip');
    expect(gate.step(true, false)).toBe('skip');
    gate.changed();
    expect(gate.step(false, false)).toBe('unseen');
    gate.drewUnseen();
    expect(gate.step(false, true)).toBe('skip');
    expect(gate.step(false, false)).toBe('reveal');
  });

  it('a change before the reveal draws unseen again; after it, changes are drawn seen', () => {
    const gate = new FirstFrameGate();
    gate.drewUnseen();
    gate.changed();
    expect(gate.step(false, false)).toBe('unseen');
    gate.drewUnseen();
    gate.drewSeen();
    gate.changed();
    expect(gate.step(false, false)).toBe('seen');
  });

  it('a frame asked for after the unseen one is drawn afresh, not revealed; a new unseen frame clears that', () => {
    const gate = new FirstFrameGate();
    gate.invalidate();
    expect(gate.step(false, false)).toBe('unseen');
    gate.drewUnseen();
    gate.invalidate();
    expect(gate.step(false, true)).toBe('skip');
    expect(gate.step(false, false)).toBe('seen');
    gate.changed();
    gate.drewUnseen();
    expect(gate.step(false, false)).toBe('reveal');
  });
});
