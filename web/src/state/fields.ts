/**
 * Field parsing shared by the link parsers (R³ `url.ts`, S³ `s3.ts`) and, through them, the
 * state files: strict numbers (no hex, no `Infinity`, no empty strings), the length limit of
 * every field, and user text shortened for notices. Notices are shown as text, never as HTML.
 *
 * Everything here is linear in its input: numbers are read by a hand-written scanner (no
 * regular expression with competing quantifiers, which a million-digit field followed by one
 * bad character turned into minutes of backtracking), and a field longer than its limit is
 * refused by its length before anything reads it.
 */

/** Longest text read as one number (a number written by the app has at most about 20). */
export const MAX_NUMBER_CHARS = 64;

/** Field length limits (characters) by what the field holds. */
export const FIELD_LIMITS = {
  /** A number, a flag, an id or a short pair (`sel`). */
  scalar: 64,
  /** A few numbers: a camera (two points), the 4D rotation (6 angles), the pole, global values. */
  short: 1024,
  /** A long list: an R³ polygon, per-segment or per-joint lists (up to 16,384 entries). */
  long: 1 << 20,
} as const;

const isDigit = (c: number): boolean => c >= 48 && c <= 57;

/**
 * Whether `t` is a decimal number: `[+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?`,
 * scanned once from left to right.
 */
function isDecimal(t: string): boolean {
  const n = t.length;
  let i = 0;
  if (i < n && (t.charCodeAt(i) === 43 || t.charCodeAt(i) === 45)) i++;
  let mantissa = 0;
  while (i < n && isDigit(t.charCodeAt(i))) (i++, mantissa++);
  if (i < n && t.charCodeAt(i) === 46) {
    i++;
    while (i < n && isDigit(t.charCodeAt(i))) (i++, mantissa++);
  }
  if (mantissa === 0) return false;
  if (i < n && (t.charCodeAt(i) === 101 || t.charCodeAt(i) === 69)) {
    i++;
    if (i < n && (t.charCodeAt(i) === 43 || t.charCodeAt(i) === 45)) i++;
    let exponent = 0;
    while (i < n && isDigit(t.charCodeAt(i))) (i++, exponent++);
    if (exponent === 0) return false;
  }
  return i === n;
}

/** A finite number written in decimal or exponent notation; undefined otherwise (also for
 * text longer than `MAX_NUMBER_CHARS`). */
export function parseNumber(text: string): number | undefined {
  if (text.length > MAX_NUMBER_CHARS) return undefined;
  const t = text.trim();
  if (!isDecimal(t)) return undefined;
  const x = Number(t);
  return Number.isFinite(x) ? x : undefined;
}

/** An integer (see `parseNumber`); undefined otherwise. */
export function parseInteger(text: string): number | undefined {
  const x = parseNumber(text);
  return x !== undefined && Number.isInteger(x) ? x : undefined;
}

/** User text for a notice: quoted, and shortened to 40 characters. */
export function show(text: string): string {
  return JSON.stringify(text.length > 40 ? `${text.slice(0, 40)}…` : text);
}
