import { describe, expect, it } from 'vitest';
import { WarmBudget, type Settling } from '../../src/gl/warm-budget';

/** A program whose compile finishes when the test says; counts its status reads. */
function program(): Settling & { done: boolean; reads: number } {
  return {
    done: false,
    reads: 0,
    settle() {
      if (!this.done) return false;
      this.reads++;
      return true;
    },
  };
}

describe('WarmBudget', () => {
  it('lets every upload through until limited, then one, recording what it refused', () => {
    const budget = new WarmBudget();
    expect([budget.takeUpload(), budget.takeUpload(), budget.takeUpload()]).toEqual([true, true, true]);
    expect(budget.deferred).toBe(false);
    budget.limit(1);
    expect(budget.limited).toBe(true);
    expect(budget.takeUpload()).toBe(true);
    expect(budget.deferred).toBe(false);
    expect(budget.takeUpload()).toBe(false);
    expect(budget.deferred).toBe(true);
    budget.lift();
    expect(budget.limited).toBe(false);
    expect(budget.takeUpload()).toBe(true);
    // A new limited frame starts with nothing left out.
    budget.limit(1);
    expect(budget.deferred).toBe(false);
    expect(budget.skipsDraws).toBe(false);
    budget.defer();
    expect(budget.deferred).toBe(true);
    // The rest of a limited frame that left something out is not drawn; an unlimited frame is.
    expect(budget.skipsDraws).toBe(true);
    budget.lift();
    expect(budget.skipsDraws).toBe(false);
  });

  it('reads a tracked program\'s status at the start of a limited frame once it has compiled, and only once', () => {
    const budget = new WarmBudget();
    const slow = program();
    const quick = program();
    const gone = program();
    budget.track(slow);
    budget.track(quick);
    budget.track(gone);
    budget.forget(gone);
    gone.done = true;
    quick.done = true;
    budget.limit(1);
    expect([slow.reads, quick.reads, gone.reads]).toEqual([0, 1, 0]);
    slow.done = true;
    budget.limit(1);
    budget.limit(1);
    expect([slow.reads, quick.reads, gone.reads]).toEqual([1, 1, 0]);
  });

  it('pumps one strip an animation frame, from one image at a time, until none is left', () => {
    const budget = new WarmBudget();
    const image = (strips: number) => ({ sent: 0, get done() { return this.sent >= strips; }, next() { this.sent++; } });
    const a = image(2);
    const b = image(1);
    const gone = image(5);
    expect(budget.pump()).toBe(false);
    budget.stream(a);
    budget.stream(b);
    budget.stream(gone);
    budget.forgetStream(gone);
    const pumped: boolean[] = [];
    for (let frame = 0; frame < 5; frame++) pumped.push(budget.pump());
    expect(pumped).toEqual([true, true, true, false, false]);
    expect([a.sent, b.sent, gone.sent]).toEqual([2, 1, 0]);
  });
});
