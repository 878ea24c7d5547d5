// The text layer: parsers for the text attributes and script options take (decimals, number
// lists, planes, sizes, switches, choices) and the quoting of bad values in messages.
//
// Layer order, each importing only those before it: errors.ts and limits.ts <- math/ <- text/
// <- geometry/, render/, element/. Text sits above math because parsePlane builds its plane with
// math's normalisation (math/plane.ts); math keeps numbers and never imports text.
//
// `planar-mirror/core` re-exports this file (src/core.ts): the parse functions it exported from
// math/ before the split.
export { parseNumberList } from './number-list.js';
export { parsePlane } from './plane-text.js';
export { parseSize } from './size-text.js';
