// Hand-written scanners for the number forms the parsers accept. Each looks at every character
// once, so a 1 MB run of digits costs a millisecond; the regular expression they replace
// (`\d+\.?\d*`) tried every split of the digits between its two runs before failing: 13 s for
// 80,000 digits followed by an `x`.

// Powers of ten that a double holds exactly.
const EXACT_POWERS_OF_TEN = [
  1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18,
  1e19, 1e20, 1e21, 1e22,
];
const MAX_EXACT_DIGITS = 15;

/**
 * The value of `text[start, end)` if it is a plain decimal, else NaN. A plain decimal is an
 * optional sign, then digits with an optional point and optional further digits, or a point and
 * digits; then an optional exponent (`e` or `E`, an optional sign, digits): `1`, `-0.5`, `+2`,
 * `3.`, `.5`, `1e-3`; not `.`, `e5`, `0x10`, `1_000`, `Infinity`. The value is the one `Number()`
 * gives (it may be ±Infinity for 1e999), in one pass and without cutting the text out.
 * Up to 15 significant digits and a net power of ten within ±22 take Clinger's fast path:
 * both factors are exact doubles, so the one multiplication or division is correctly rounded.
 * Anything else is handed to `Number()`.
 */
export function parseDecimal(text: string, start = 0, end = text.length): number {
  let i = start;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: a sign read past an empty range is followed by no digit: NaN either way.
  const sign = i < end ? text.charCodeAt(i) : 0;
  if (isSign(sign)) i++;
  let mantissa = 0;
  let significant = 0;
  let digits = 0;
  let scale = 0; // fraction digits taken into the mantissa
  for (; i < end; i++) {
    const d = text.charCodeAt(i) - 0x30;
    if (d < 0 || d > 9) break;
    digits++;
    if (mantissa !== 0 || d !== 0) significant++;
    mantissa = mantissa * 10 + d;
  }
  if (i < end && text.charCodeAt(i) === 0x2e /* . */) {
    for (i++; i < end; i++) {
      const d = text.charCodeAt(i) - 0x30;
      if (d < 0 || d > 9) break;
      digits++;
      scale++;
      if (mantissa !== 0 || d !== 0) significant++;
      mantissa = mantissa * 10 + d;
    }
  }
  if (digits === 0) return NaN;
  let exponent = 0;
  if (i < end && (text.charCodeAt(i) | 0x20) === 0x65 /* e or E */) {
    i++;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: a sign read past the end leaves no exponent digit: NaN either way.
    const exponentSign = i < end ? text.charCodeAt(i) : 0;
    if (isSign(exponentSign)) i++;
    const exponentStart = i;
    for (; i < end; i++) {
      const d = text.charCodeAt(i) - 0x30;
      if (d < 0 || d > 9) break;
      // The cap keeps the exponent a small integer; any exponent past ±22 goes to Number() below,
      // so where it stops (or whether it runs on to Infinity) never shows in the value.
      // Stryker disable next-line ConditionalExpression,EqualityOperator: see above
      if (exponent < 1e6) exponent = exponent * 10 + d;
    }
    if (i === exponentStart) return NaN;
    if (exponentSign === 0x2d) exponent = -exponent;
  }
  if (i !== end) return NaN;
  const power = exponent - scale;
  if (significant > MAX_EXACT_DIGITS || power < -22 || power > 22) return Number(text.slice(start, end));
  // Stryker disable next-line EqualityOperator: at power 0 dividing and multiplying by 1 agree.
  const magnitude = power < 0 ? mantissa / EXACT_POWERS_OF_TEN[-power] : mantissa * EXACT_POWERS_OF_TEN[power];
  return sign === 0x2d ? -magnitude : magnitude;
}

/** Whether `text[start, end)` is an optional sign followed by one or more digits. */
export function isInteger(text: string, start = 0, end = text.length): boolean {
  let i = start;
  if (i < end && isSign(text.charCodeAt(i))) i++;
  if (i === end) return false;
  for (; i < end; i++) if (!isDigit(text.charCodeAt(i))) return false;
  return true;
}

/** Whether a UTF-16 code unit is one that JavaScript's `\s` matches and `trim()` removes. */
export function isSpace(code: number): boolean {
  if (code <= 0x20) return code === 0x20 || (code >= 0x09 && code <= 0x0d);
  // Stryker disable next-line ConditionalExpression: a shortcut; no code from 0x21 to 0x9f passes the tests below either.
  if (code < 0xa0) return false;
  return code === 0xa0 || code === 0x1680 || (code >= 0x2000 && code <= 0x200a) || code === 0x2028
    || code === 0x2029 || code === 0x202f || code === 0x205f || code === 0x3000 || code === 0xfeff;
}

function isDigit(code: number): boolean {
  return code >= 0x30 && code <= 0x39;
}

function isSign(code: number): boolean {
  return code === 0x2b || code === 0x2d;
}
