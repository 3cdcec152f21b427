/**
 * What the S³ figure writes beside its curves, as text: the kind's summary, the sets legend's lines, the analysis
 * box (normalisation error, G¹ residuals and knots of a spline, how the curve is drawn) and the
 * warnings (undefined curves, parameters beyond their range, vanishing or broken joints, the
 * w = 0 view of a cumulative curve, a curve cut at the pole).
 */
import { S3_KINDS, type S3Kind } from '../core/s3api';
import type { S3CurveSampler } from '../core/s3sampler';
import { t, type UiKey } from '../i18n';
import { kindLabel } from '../ui/s3names';
import { S3_SET_NAMES, type S3State } from '../state/s3';
import { brokenJoints } from './s3joints';

/** Drawn segments at most this long, points within this radius of the origin. */
export const S3_CLIP_RADIUS = 12;

const SUMMARIES: Record<S3Kind, UiKey> = {
  bezier: 's3.summary.bezier',
  spline: 's3.summary.spline',
  cumulative: 's3.summary.cumulative',
};

/** The one-line description of a curve kind (its name, section and summary). */
export const s3Summary = (kind: S3Kind): string =>
  t('app.summary', { name: kindLabel(kind), section: S3_KINDS.find((k) => k.id === kind)!.section, summary: t(SUMMARIES[kind]) });

const e1 = (x: number): string => (x < 0 ? t('figure.undefined') : x === 0 ? '0' : x.toExponential(1));

/** A set's name in a legend: its letter, its label when that starts with the letter, else both (never "A: A"). */
export function setHead(letter: string, label: string): string {
  return label === letter ? letter : label.startsWith(letter) ? label : `${letter}: ${label}`;
}

/** The legend's lines: one per set when there are several (none for one set). */
export function legendLines(state: S3State): string[] {
  if (state.sets.length <= 1) return [];
  const fmtList = (l: readonly number[]): string => `(${l.join(', ')})`;
  return state.sets.map((set, i) => {
    const uniform = set.params.every((l) => l.every((v, k) => v === set.params[0]![k]));
    const values = `${state.kind === 'cumulative' ? '(λ, μ)' : 'λ'} = ${uniform ? fmtList(set.params[0]!) : t('s3.figure.perSegment')}`;
    const head = setHead(S3_SET_NAMES[i]!, set.label);
    return set.label.includes('=') || set.label.includes('per segment') || set.label.includes(t('s3.figure.perSegment')) ? head : `${head}: ${values}`;
  });
}

/** The analysis box's rows (label, value) for the active set. */
export function analysisRows(state: S3State, a: S3CurveSampler, drawn: boolean): [string, string][] {
  const rows: [string, string][] = [];
  if (!drawn) rows.push([t('s3.figure.drawn'), t('s3.figure.notDrawn')]);
  else {
    rows.push([t('s3.figure.normError'), t('s3.figure.normErrorValue', { err: a.normError.toExponential(1), n: state.samples, name: S3_SET_NAMES[state.active]! })]);
    if (state.kind === 'spline') {
      const g = Array.from(a.g1);
      rows.push([t('s3.figure.g1Residual'), g.length ? g.map(e1).join(', ') : t('s3.figure.noJoints')]);
      rows.push([t('s3.figure.knots'), Array.from(a.knots, (k) => k.toFixed(3)).join(', ')]);
    }
    rows.push([t('s3.figure.drawn'), a.runs > 1 ? t('s3.figure.pieces', { n: a.runs, r: S3_CLIP_RADIUS }) : t('s3.figure.onePiece')]);
  }
  return rows;
}

/** The warnings of the drawn state; `why[i]`: why set i's curve is undefined ('' when drawn). */
export function s3Warnings(state: S3State, samplers: readonly S3CurveSampler[], why: readonly string[]): string[] {
  const warnings: string[] = [];
  const named = (i: number, message: string): string => t('figure.setMessage', { name: S3_SET_NAMES[i]!, message });
  const undefinedOnes = why.filter((w) => w);
  if (undefinedOnes.length === state.sets.length && undefinedOnes.every((w) => w === undefinedOnes[0])) {
    warnings.push(t('s3.figure.undefinedCurve', { message: undefinedOnes[0]! }));
  } else {
    why.forEach((w, i) => {
      if (w) warnings.push(named(i, t('s3.figure.undefinedCurve', { message: w })));
    });
  }
  state.sets.forEach((_, i) => {
    for (const w of samplers[i]!.warnings) warnings.push(state.sets.length > 1 ? named(i, w) : w);
  });
  const a = samplers[state.active]!;
  const ok = !why[state.active];
  if (ok && state.kind === 'spline') {
    if (Array.from(a.g1).some((r) => r < 0)) warnings.push(t('s3.figure.jointVanishes'));
    const broken = brokenJoints(a.g1, state.sets[state.active]!.params);
    for (const cause of ['cusp', 'wrapped'] as const) {
      const at = broken.filter((b) => b.cause === cause);
      if (at.length === 0) continue;
      const angle = Math.max(...at.map((b) => b.angle));
      warnings.push(t(cause === 'cusp' ? 's3.figure.cusp' : 's3.figure.wrapped', { points: at.map((b) => `q${b.point}`).join(', '), angle: angle.toFixed(3) }));
    }
  }
  if (state.kind === 'cumulative' && state.projection === 'w0') warnings.push(t('s3.figure.w0Cumulative'));
  if (ok && a.runs > 1) warnings.push(t('s3.figure.pole', { n: a.runs }));
  return warnings;
}
