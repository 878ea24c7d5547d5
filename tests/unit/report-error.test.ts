import { afterEach, describe, expect, it, vi } from 'vitest';
import { type PlanarMirrorErrorDetail, reportError } from '../../src/element/report-error';
import { clipText, quoteText } from '../../src/text/quote-text';

/** Just enough of an element for reportError: a name and an event target. */
function fakeHost(): { host: HTMLElement; events: CustomEvent<PlanarMirrorErrorDetail>[] } {
  const events: CustomEvent<PlanarMirrorErrorDetail>[] = [];
  const target = new EventTarget();
  target.addEventListener('error', (event) => events.push(event as CustomEvent<PlanarMirrorErrorDetail>));
  return { host: Object.assign(target, { localName: 'planar-mirror' }) as unknown as HTMLElement, events };
}

afterEach(() => {
  vi.restoreAllMocks();
});

describe('reportError', () => {
  it('quotes a short value whole, in the warning and the event', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const { host, events } = fakeHost();
    reportError(host, { type: 'attribute', message: 'alpha "x" is not a number', attribute: 'alpha', value: 'x' });
    expect(warn.mock.calls).toEqual([['<planar-mirror> alpha="x": alpha "x" is not a number']]);
    expect(events.map((e) => e.detail)).toEqual([{ type: 'attribute', message: 'alpha "x" is not a number', attribute: 'alpha', value: 'x' }]);
  });

  it('cuts a 1 MB value to 200 characters and its length, in the warning and in detail.value', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const { host, events } = fakeHost();
    const value = `<img src=x onerror=alert(1)>${'9'.repeat(1_000_000)}`;
    reportError(host, { type: 'attribute', message: 'plane: bad', attribute: 'plane', value });
    const warning = String(warn.mock.calls[0][0]);
    expect(warning.length).toBeLessThan(300);
    expect(warning).toContain(`plane="<img src=x onerror=alert(1)>999`);
    expect(warning).toContain('…" (1000028 characters): plane: bad');
    const detail = events[0].detail;
    expect(detail.value?.length).toBeLessThan(230);
    expect(detail.value).toBe(`${value.slice(0, 200)}… (1000028 characters)`);
  });
});

describe('quoteText and clipText', () => {
  it('leave text up to the limit alone and never split a surrogate pair', () => {
    expect(quoteText('a"b')).toBe('"a\\"b"');
    expect(clipText('x'.repeat(200))).toBe('x'.repeat(200));
    expect(quoteText('abcdef', 3)).toBe('"abc…" (6 characters)');
    expect(clipText('ab🫖cd', 3)).toBe('ab… (6 characters)');
  });

  it('cut before a high surrogate only (0xd800 to 0xdbff), keeping any other last character', () => {
    expect(clipText('abcd', 3)).toBe('abc… (4 characters)');
    expect(quoteText('abc', 3)).toBe('"abc"');
    expect(clipText('ab\ud800\udc00', 3)).toBe('ab… (4 characters)');
    expect(clipText('ab\udbff\udfff', 3)).toBe('ab… (4 characters)');
    // A lone low surrogate or the character below the range is no pair's first half.
    expect(clipText('ab\udc00d', 3)).toBe('ab\udc00… (4 characters)');
    expect(clipText('ab\ud7ffd', 3)).toBe('ab\ud7ff… (4 characters)');
    expect(quoteText('ab\ud800\udc00', 3)).toBe('"ab…" (4 characters)');
  });
});
