// Types of scripts/uastc-solid.mjs, for the tests that transcode what it writes.
export function uastcSolidBlock(rgba: readonly number[]): Uint8Array;
export function uastcKTX2(width: number, height: number, texel: (level: number, x: number, y: number) => readonly number[]): Uint8Array;
