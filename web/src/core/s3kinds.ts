/**
 * The S³ curve kinds as the core declares them (`wasm/src/sphere/kinds.rs`, the table `KINDS`):
 * ids, labels, thesis sections, point counts, the layout of the shape parameters and every
 * parameter's label, key, non-negativity box and hard range. Nothing here re-declares them: the
 * table is read from the S³ module when it loads (`s3KindNumbers`, `s3KindText`, see
 * `wasm_s3.ts`), and `KINDS`, `POINT_COUNTS`, `S3_KINDS` are filled in place then — before any
 * S³ figure, parser or API call can run, since all of them await the module first.
 *
 * This file imports no wasm, so that the R³ page (which only asks `isS3Hash`) stays free of it.
 */
import type { S3Kind, S3ParamSpec } from './s3core.js';

/** One kind: its row of the core's table. */
export interface S3KindRow {
  id: S3Kind;
  label: string;
  section: string;
  minPoints: number;
  /** The viewer's maximum (the spline: the 64 points the sampler holds). */
  maxPoints: number;
  /** `degree`: one list of points − 1 values; `segments`: one list per segment; `fixed`: one list. */
  layout: 'degree' | 'segments' | 'fixed';
  /** The specs of a list, by its length. */
  lists: Map<number, S3ParamSpec[]>;
  /** Values per list for the fixed and per-segment layouts. */
  per: number;
}

/** The kinds, in the core's order. */
export const S3_KIND_ROWS: S3KindRow[] = [];
/** The kinds' ids, in the core's order. */
export const KINDS: S3Kind[] = [];
/** Point counts per kind (the viewer's). */
export const POINT_COUNTS = {} as Record<S3Kind, { min: number; max: number }>;
/** Id, label and thesis section per kind. */
export const S3_KINDS: { id: S3Kind; label: string; section: string }[] = [];

const LAYOUTS = ['degree', 'segments', 'fixed'] as const;

/** Names of a list's entry i: one name is numbered 1..n, several name the entries one by one. */
const entryName = (names: string[], i: number): string => (names.length === 1 ? `${names[0]}${i + 1}` : names[i]!);

/**
 * Reads the core's table (the numbers and text of `wasm/src/sphere/kinds.rs`, `table_numbers`
 * and `TABLE_TEXT`) into the arrays above, replacing what they held.
 */
export function readS3Kinds(numbers: ArrayLike<number>, text: string): void {
  const lines = text.split('\n').filter((l) => l.length > 0);
  const rows: S3KindRow[] = [];
  let at = 0;
  for (const line of lines) {
    const [id, label, section, keyText, labelText] = line.split('\t') as [S3Kind, string, string, string, string];
    const keys = keyText.split(',').filter((k) => k.length > 0);
    const labels = labelText.split(',').filter((k) => k.length > 0);
    const minPoints = numbers[at++]!;
    const maxPoints = numbers[at++]!;
    const layout = LAYOUTS[numbers[at++]!]!;
    const lists = new Map<number, S3ParamSpec[]>();
    let per = 0;
    for (let n = numbers[at++]!; n > 0; n = numbers[at++]!) {
      per = n;
      const specs: S3ParamSpec[] = [];
      for (let i = 0; i < n; i++, at += 4) {
        specs.push({ key: entryName(keys, i), label: entryName(labels, i), min: numbers[at]!, max: numbers[at + 1]!, hardMin: numbers[at + 2]!, hardMax: numbers[at + 3]! });
      }
      lists.set(n, specs);
    }
    rows.push({ id, label, section, minPoints, maxPoints, layout, lists, per });
  }
  S3_KIND_ROWS.splice(0, S3_KIND_ROWS.length, ...rows);
  KINDS.splice(0, KINDS.length, ...rows.map((r) => r.id));
  S3_KINDS.splice(0, S3_KINDS.length, ...rows.map(({ id, label, section }) => ({ id, label, section })));
  for (const k of Object.keys(POINT_COUNTS)) delete POINT_COUNTS[k as S3Kind];
  for (const r of rows) POINT_COUNTS[r.id] = { min: r.minPoints, max: r.maxPoints };
}

function row(kind: S3Kind): S3KindRow {
  const r = S3_KIND_ROWS.find((k) => k.id === kind);
  if (!r) throw new Error(S3_KIND_ROWS.length ? `unknown S³ kind ${kind}` : 'the S³ kind table is not loaded: await the S³ core first');
  return r;
}

/** Lists per set and values per list for `count` points. */
export function paramShape(kind: S3Kind, count: number): { lists: number; per: number } {
  const r = row(kind);
  const m = Math.max(1, count - 1);
  if (r.layout === 'degree') return { lists: 1, per: m };
  return { lists: r.layout === 'segments' ? m : 1, per: r.per };
}

/** The specs of ONE parameter list of `kind` on `count` points (bezier n, spline 3, cumulative 2). */
export function listSpecs(kind: S3Kind, count: number): S3ParamSpec[] {
  const r = row(kind);
  const specs = r.lists.get(paramShape(kind, count).per);
  if (!specs || !(count >= r.minPoints)) {
    const e = new Error(`${kind} takes ${r.minPoints} to ${r.maxPoints} points, not ${count}`);
    throw Object.assign(e, { name: 'CurveError', code: 'point-count', family: kind, given: count });
  }
  return specs.map((s) => ({ ...s }));
}

/** The specs of all flat parameters of `kind` on `count` points (lists one after the other). */
export function paramSpecs(kind: S3Kind, count: number): S3ParamSpec[] {
  const { lists } = paramShape(kind, count);
  return Array.from({ length: lists }, () => listSpecs(kind, count)).flat();
}
