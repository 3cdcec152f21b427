/**
 * The full S³ state as a JSON file (`{ format: 'shape-splines', version, space: 's3', state }`),
 * and its import. An imported file is checked by `readEnvelope` (size, JSON, format, space) and
 * its fields are validated by the S³ link parser `hashToS3State`: every field is re-encoded
 * as link text without trusting its type, so a wrong field falls back with the same notice a
 * link would give and the valid fields are kept; a file that is no S³ state is refused.
 */
import { S3_MAX_SETS, S3_VERSION, hashToS3State, type ParsedS3State, type S3Env, type S3State } from '../state/s3';
import { FORMAT, flag, list, lists, readEnvelope, record, refuseOnThrow, structureError, text, type Structure } from './json';

const S3_STRUCTURE: Structure = { objects: ['display', 'camera', 'bodyCamera'], listsOfObjects: ['sets'] };

export function s3StateToJson(s: S3State): string {
  return JSON.stringify({ format: FORMAT, version: S3_VERSION, space: 's3', state: s }, null, 2);
}

/** Re-encodes a parsed JSON S³ state as S³ link text (schema in state/s3.ts), trusting no field's type. */
function toS3Hash(state: Record<string, unknown>, version: unknown): string {
  const q = new URLSearchParams();
  q.set('space', 's3');
  q.set('v', text(version));
  const put = (k: string, v: string): void => {
    q.set(k, v);
  };
  const has = (k: string): boolean => k in state;
  if (has('kind')) put('kind', text(state.kind));
  if (has('points')) put('q', lists(state.points));
  if (Array.isArray(state.sets)) {
    const sets = state.sets.slice(0, S3_MAX_SETS).map(record);
    sets.forEach((s, i) => put(i === 0 ? 'p' : `p${i}`, lists(s.params)));
    if (sets.some((s) => 'label' in s)) put('lab', sets.map((s, i) => ('label' in s ? text(s.label) : 'ABCD'[i]!)).join(';'));
  }
  if (has('active')) put('active', text(state.active));
  if (has('tangentScale')) put('s', text(state.tangentScale));
  if (has('projection')) put('proj', text(state.projection));
  if (has('rotation')) put('rot', list(state.rotation));
  if (has('samples')) put('samples', text(state.samples));
  if (has('segmentSel')) put('seg', text(state.segmentSel));
  if (has('allAtOnce')) put('all', flag(state.allAtOnce));
  const d = record(state.display);
  if ('polygon' in d) put('poly', flag(d.polygon));
  if ('net' in d) put('net', flag(d.net));
  if ('grid' in d) put('grid', flag(d.grid));
  if (has('play')) put('play', flag(state.play));
  if (has('t')) put('t', text(state.t));
  if (has('speed')) put('speed', text(state.speed));
  if (has('keyframe')) put('key', text(state.keyframe));
  if (has('camera')) {
    const c = record(state.camera);
    put('cam', lists([c.position, c.target]));
  }
  if (has('bodyCamera')) {
    const b = record(state.bodyCamera);
    put('bcam', lists([b.position, b.target]));
  }
  return q.toString();
}

export type S3ImportResult = { ok: true; parsed: ParsedS3State } | { ok: false; error: string };

/** Validates an imported S³ file's text (`env` as for links: parameter ranges, the default scene). */
export function jsonToS3State(textIn: string, env: S3Env): S3ImportResult {
  return refuseOnThrow((): S3ImportResult => {
    const e = readEnvelope(textIn, 's3');
    if (!e.ok) return e;
    const error = structureError(e.state, S3_STRUCTURE);
    if (error) return { ok: false, error };
    return { ok: true, parsed: hashToS3State(toS3Hash(e.state, e.version), env) };
  });
}
