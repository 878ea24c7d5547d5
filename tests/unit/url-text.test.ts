import { describe, expect, it } from 'vitest';
import { decodeBase64Sliced, decodeUTF8Sliced } from '../../src/loaders/sliced-decoding';
import { TaskSlicer } from '../../src/loaders/task-slicer';
import { quoteURL, urlText } from '../../src/text/url-text';

describe('urlText and quoteURL', () => {
  it('replaces the user name and password of an authority, and nothing else', () => {
    expect(urlText('https://user:hunter2@example.com/a@b.glb')).toBe('https://***@example.com/a@b.glb');
    expect(urlText('//anne@cdn.example/m.glb?x=@')).toBe('//***@cdn.example/m.glb?x=@');
    expect(urlText('/models/a@2x.glb')).toBe('/models/a@2x.glb');
    expect(urlText('data:text/plain,//user:pw@host')).toBe('data:text/plain,//user:pw@host');
    expect(urlText('mailto:someone@example.com')).toBe('mailto:someone@example.com');
  });

  it('keeps a URL of 200 characters whole and cuts a longer one to 200, start and end kept', () => {
    const exact = `/${'a'.repeat(199)}`;
    expect(urlText(exact)).toBe(exact);
    expect(quoteURL(exact)).toBe(JSON.stringify(exact));
    const long = `data:application/octet-stream;base64,${'QUJD'.repeat(10_000_000)}`;
    const shown = urlText(long);
    expect(shown.length).toBe(200);
    expect(shown.startsWith('data:application/octet-stream;base64,QUJD')).toBe(true);
    expect(shown).toContain('…');
    expect(quoteURL(long)).toBe(`${JSON.stringify(shown)} (${long.length} characters)`);
  });

  it('never splits a surrogate pair where it cuts', () => {
    const emoji = '😀'.repeat(200);
    const shown = urlText(emoji);
    expect(shown.length).toBeLessThanOrEqual(200);
    expect([...shown.replace('…', '')].every((c) => c === '😀')).toBe(true);
  });
});

describe('sliced decoding', () => {
  const slicer = () => new TaskSlicer(undefined, 0);

  it('decodes UTF-8 cut inside a multi-byte sequence between pieces', async () => {
    const text = `${'x'.repeat((1 << 20) - 1)}é${'ü'.repeat(1000)}`;
    expect(await decodeUTF8Sliced(new TextEncoder().encode(text), slicer())).toBe(text);
  });

  it('decodes base64 in pieces, and text with whitespace in one go', async () => {
    const bytes = new Uint8Array(3_000_001).map((_, i) => (i * 31) & 0xff);
    const base64 = Buffer.from(bytes).toString('base64');
    const same = (decoded: Uint8Array) => Buffer.compare(Buffer.from(decoded), Buffer.from(bytes)) === 0;
    expect(same(await decodeBase64Sliced(base64, slicer()))).toBe(true);
    const spaced = `${base64.slice(0, 1001)} \n${base64.slice(1001)}`;
    expect(same(await decodeBase64Sliced(spaced, slicer()))).toBe(true);
    await expect(decodeBase64Sliced('not*base64', slicer())).rejects.toThrow();
  });

  it('an aborted load rejects with the reason before decoding', async () => {
    const controller = new AbortController();
    controller.abort(new Error('stop'));
    await expect(decodeBase64Sliced('QUJD'.repeat(1000), new TaskSlicer(controller.signal, 0))).rejects.toThrow('stop');
  });
});
