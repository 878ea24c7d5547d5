// Types of scripts/png.mjs, for the harnesses that write pictures with it.
export function png(width: number, height: number, pixel: (x: number, y: number) => readonly number[]): Buffer;
