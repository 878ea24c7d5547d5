// Types of scripts/rgbe.mjs, for the browser tests that write .hdr files with it.
type RGB = [number, number, number];
export function pixelDirection(x: number, y: number, width: number, height: number): RGB;
export function pixelSolidAngle(y: number, width: number, height: number): number;
export function decodedRGBE(rgb: readonly number[]): RGB;
export function encodeHDR(title: string, width: number, height: number, radianceOf: (direction: RGB, x: number, y: number) => readonly number[]): Uint8Array;
