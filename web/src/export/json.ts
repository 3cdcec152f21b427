/**
 * The full R³ state as a JSON file, and its import. An imported file is validated by the same
 * field-by-field parser as a link (every field is re-encoded as link text and parsed): a
 * wrong field falls back with a notice, and a file that is not a Shape Splines state at all
 * is refused with a message, the current state kept. `readEnvelope` is the part both spaces
 * share (the S³ state file: `s3json.ts`).
 */
import type { Registry } from '../families';
import { t } from '../i18n';
import { STATE_VERSION, type ViewState } from '../state/schema';
import { hashToState, type ParsedState } from '../state/url';

export const FORMAT = 'shape-splines';

import { MAX_IMPORT_BYTES } from './limits';

export { MAX_IMPORT_BYTES };

export function stateToJson(s: ViewState): string {
  return JSON.stringify({ format: FORMAT, version: STATE_VERSION, space: 'r3', state: s }, null, 2);
}

export const text = (v: unknown): string => (typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean' ? String(v) : '');
export const list = (v: unknown): string => (Array.isArray(v) ? v.map(text).join(',') : text(v));
export const lists = (v: unknown): string => (Array.isArray(v) ? v.map(list).join(';') : text(v));
export const flag = (v: unknown): string => (v === true ? '1' : v === false ? '0' : text(v));
const isRecord = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
/** `v` when it is a plain object (not null, not an array); `{}` otherwise. */
export const record = (v: unknown): Record<string, unknown> => (isRecord(v) ? v : {});
const typeName = (v: unknown): string => (v === null ? 'null' : Array.isArray(v) ? 'array' : typeof v);

/** The structure of a state file: which keys hold objects, and which hold a list of objects. */
export interface Structure {
  objects: readonly string[];
  listsOfObjects: readonly string[];
}
const R3_STRUCTURE: Structure = { objects: ['display', 'camera'], listsOfObjects: ['sets'] };

/**
 * The refusal message for a state whose structure is wrong (a key that holds an object or a
 * list of objects holds something else), undefined when it is right. Leaf values of a wrong
 * type are left to the link parser, which replaces each by its default with a notice.
 */
export function structureError(state: Record<string, unknown>, structure: Structure): string | undefined {
  for (const k of structure.objects) {
    if (k in state && !isRecord(state[k])) return t('io.badStructure', { field: k, expected: 'object', found: typeName(state[k]) });
  }
  for (const k of structure.listsOfObjects) {
    if (!(k in state)) continue;
    const v = state[k];
    if (!Array.isArray(v)) return t('io.badStructure', { field: k, expected: 'array', found: typeName(v) });
    const i = v.findIndex((x) => !isRecord(x));
    if (i >= 0) return t('io.badStructure', { field: `${k}[${i}]`, expected: 'object', found: typeName(v[i]) });
  }
  return undefined;
}

/** Re-encodes a parsed JSON state as link text, without trusting any field's type. */
function toHash(state: Record<string, unknown>, version: unknown): string {
  const q = new URLSearchParams();
  q.set('v', text(version));
  const put = (k: string, v: string | undefined): void => {
    if (v !== undefined) q.set(k, v);
  };
  if ('family' in state) put('family', text(state.family));
  if ('degree' in state) put('n', text(state.degree));
  if ('points' in state) put('pts', lists(state.points));
  if ('closed' in state) put('closed', flag(state.closed));
  if (Array.isArray(state.sets)) {
    state.sets.slice(0, 8).forEach((set: unknown, i: number) => {
      const s = record(set);
      const key = (b: string): string => (i === 0 ? b : `${b}${i}`);
      put(key('g'), list(s.global));
      if (Array.isArray(s.segment) && s.segment.length && Array.isArray(s.segment[0]) && s.segment[0].length) put(key('s'), lists(s.segment));
      if (Array.isArray(s.joint) && s.joint.length && Array.isArray(s.joint[0]) && s.joint[0].length) put(key('j'), lists(s.joint));
    });
  }
  if ('active' in state) put('active', text(state.active));
  if ('segmentSel' in state || 'jointSel' in state) put('sel', `${text(state.segmentSel ?? 0)},${text(state.jointSel ?? 0)}`);
  if ('allAtOnce' in state) put('all', flag(state.allAtOnce));
  if ('samples' in state) put('samples', text(state.samples));
  const d = record(state.display);
  if ('comb' in d) put('comb', flag(d.comb));
  if ('combScale' in d) put('cs', text(d.combScale));
  if ('net' in d) put('net', flag(d.net));
  if ('plotX' in d) put('x', text(d.plotX));
  if ('camera' in state) {
    const c = record(state.camera);
    put('cam', lists([c.position, c.target]));
  }
  return q.toString();
}

export type ImportResult = { ok: true; parsed: ParsedState } | { ok: false; error: string };

/** A state file's envelope: its untrusted state object and version, or why it is refused. */
export type Envelope = { ok: true; state: Record<string, unknown>; version: unknown } | { ok: false; error: string };

/**
 * Checks a state file's text up to its state object: size, JSON syntax, the `format` marker
 * and the space (`r3` or `s3`; a file without `space` is an R³ file, as written before S³
 * files existed). The fields themselves are left to the link parser.
 */
export function readEnvelope(textIn: string, space: 'r3' | 's3'): Envelope {
  if (textIn.length > MAX_IMPORT_BYTES) return { ok: false, error: t('io.tooLargeText', { size: textIn.length, max: MAX_IMPORT_BYTES }) };
  let doc: unknown;
  try {
    doc = JSON.parse(textIn);
  } catch (e) {
    return { ok: false, error: t('io.notJson', { message: e instanceof Error ? e.message : String(e) }) };
  }
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc)) return { ok: false, error: t('io.noObject') };
  const o = doc as Record<string, unknown>;
  if (o.format !== FORMAT) return { ok: false, error: t('io.wrongFormat', { format: JSON.stringify(o.format ?? null) }) };
  const fileSpace = o.space ?? 'r3';
  if (fileSpace !== space) {
    if (fileSpace === 'r3' || fileSpace === 's3') return { ok: false, error: t('io.otherSpace', { tab: t(fileSpace === 's3' ? 'tabs.s3' : 'tabs.r3') }) };
    return { ok: false, error: t('io.unknownSpace', { space: JSON.stringify(fileSpace) }) };
  }
  if (typeof o.state !== 'object' || o.state === null || Array.isArray(o.state)) return { ok: false, error: t('io.noState') };
  return { ok: true, state: o.state as Record<string, unknown>, version: o.version };
}

/**
 * `read()`, or the refusal message if it throws: whatever a file holds, an import ends in its
 * result or in "the file was refused because …", never in an uncaught error.
 */
export function refuseOnThrow<T>(read: () => T): T | { ok: false; error: string } {
  try {
    return read();
  } catch (e) {
    return { ok: false, error: t('io.unreadable', { message: e instanceof Error ? e.message : String(e) }) };
  }
}

/** Validates an imported R³ file's text. */
export function jsonToState(textIn: string, registry: Registry): ImportResult {
  return refuseOnThrow((): ImportResult => {
    const env = readEnvelope(textIn, 'r3');
    if (!env.ok) return env;
    const error = structureError(env.state, R3_STRUCTURE);
    if (error) return { ok: false, error };
    return { ok: true, parsed: hashToState(toHash(env.state, env.version), registry) };
  });
}
