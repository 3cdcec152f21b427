/**
 * Field parsing shared by the link parsers (R³ `url.ts`, S³ `s3.ts`): strict numbers (no
 * hex, no `Infinity`, no empty strings) and user text shortened for notices. Notices are
 * shown as text, never as HTML.
 */

/** A finite number written in decimal or exponent notation; undefined otherwise. */
export function parseNumber(text: string): number | undefined {
  const t = text.trim();
  if (t === '' || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return undefined;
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
