import { describe, expect, it } from 'vitest';
import { Playback } from '../../src/animation/playback';

// The element's playback arithmetic (animation-player.ts): repetitions, pingpong, loops, the end,
// backwards play and seeking, on a clip of 2 s.

/** Advances in `steps` equal steps of `seconds` and sums what they crossed. */
function play(playback: Playback, seconds: number, steps = 1): { loops: number; finished: boolean } {
  let loops = 0;
  let finished = false;
  for (let i = 0; i < steps; i++) {
    const step = playback.advance(seconds / steps);
    loops += step.loops;
    finished ||= step.finished;
  }
  return { loops, finished };
}

describe('Playback', () => {
  it('for ever: wraps round, a loop each time', () => {
    const p = new Playback(2);
    expect(play(p, 1.5)).toEqual({ loops: 0, finished: false });
    expect(p.localTime()).toBeCloseTo(1.5);
    expect(play(p, 1)).toEqual({ loops: 1, finished: false });
    expect(p.localTime()).toBeCloseTo(0.5);
    expect(play(p, 4, 40)).toEqual({ loops: 2, finished: false });
    expect(p.localTime()).toBeCloseTo(0.5);
  });

  it('three repetitions: two loops, then finished, holding the last key', () => {
    const p = new Playback(2, 3);
    expect(play(p, 7, 70)).toEqual({ loops: 2, finished: true });
    expect(p.finished).toBe(true);
    expect(p.localTime()).toBe(2);
    expect(p.advance(1)).toEqual({ loops: 0, finished: false });
    expect(p.localTime()).toBe(2);
  });

  it('pingpong: every second repetition runs backwards; two repetitions end where they began', () => {
    const p = new Playback(2, 2, true);
    play(p, 1.5);
    expect(p.localTime()).toBeCloseTo(1.5);
    play(p, 1);
    expect(p.localTime()).toBeCloseTo(1.5);
    expect(play(p, 3)).toEqual({ loops: 0, finished: true });
    expect(p.localTime()).toBe(0);
  });

  it('pingpong for ever, three repetitions end at the far end', () => {
    const p = new Playback(2, 3, true);
    play(p, 10, 100);
    expect(p.localTime()).toBe(2);
  });

  it('backwards (a negative time scale): wraps below zero for ever, ends at 0 with repetitions', () => {
    const forever = new Playback(2);
    expect(play(forever, -0.5)).toEqual({ loops: 1, finished: false });
    expect(forever.localTime()).toBeCloseTo(1.5);
    const once = new Playback(2, 1);
    once.seek(1);
    expect(play(once, -3)).toEqual({ loops: 0, finished: true });
    expect(once.localTime()).toBe(0);
  });

  it('seek: clamped to the clip, its end showing the last key until it plays on', () => {
    const p = new Playback(2);
    p.seek(5);
    expect(p.localTime()).toBe(2);
    p.seek(-1);
    expect(p.localTime()).toBe(0);
    p.seek(2);
    expect(play(p, 0.25)).toEqual({ loops: 1, finished: false });
    expect(p.localTime()).toBeCloseTo(0.25);
  });

  it('a clip of no length stands at 0 (and ends at once when it has repetitions)', () => {
    const forever = new Playback(0);
    expect(play(forever, 5)).toEqual({ loops: 0, finished: false });
    expect(forever.localTime()).toBe(0);
    const once = new Playback(0, 1);
    expect(play(once, 1)).toEqual({ loops: 0, finished: true });
  });

  it('the same time in one step or many gives the same time in the clip', () => {
    const a = new Playback(2, Infinity, true);
    const b = new Playback(2, Infinity, true);
    play(a, 4.6);
    play(b, 4.6, 276);
    expect(b.localTime()).toBeCloseTo(a.localTime(), 9);
  });
});
