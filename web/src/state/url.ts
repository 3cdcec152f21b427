/**
 * The URL schema (hash part), version 1:
 *
 *   #v=1&family=lambda_mu&n=3&p=1,0&pts=-3,-0.4,0;-1,2.2,0;1,2.2,0;3,-0.4,0&samples=256&cam=0,0.6,9;0,0.6,0
 *
 * Parsing is field by field: a field that is missing or wrong falls back to its default (or,
 * for a number out of range, is clamped) with a notice saying what was wrong; the valid fields
 * are kept. Nothing read from a URL is executed or inserted as HTML.
 */
import type { Vec3 } from '../core/api';
import type { Registry } from '../families';
import {
  SAMPLES,
  STATE_VERSION,
  defaultParams,
  defaultPoints,
  defaultState,
  quantize,
  type ViewState,
} from './schema';

const KNOWN = new Set(['v', 'family', 'n', 'p', 'pts', 'samples', 'cam']);
/** Longest field value read (longer ones are refused, not parsed). */
const MAX_FIELD = 4096;

const num = (x: number): string => String(quantize(x));

/** The hash (without '#') for a state. */
export function stateToHash(s: ViewState): string {
  const q = new URLSearchParams();
  q.set('v', String(STATE_VERSION));
  q.set('family', s.family);
  q.set('n', String(s.degree));
  q.set('p', s.params.map(num).join(','));
  q.set('pts', s.points.map((p) => p.map(num).join(',')).join(';'));
  q.set('samples', String(s.samples));
  q.set('cam', [s.camera.position, s.camera.target].map((p) => p.map(num).join(',')).join(';'));
  // Keep separators readable: URLSearchParams escapes ',' and ';' which links do not need.
  return q.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
}

export interface ParsedState {
  state: ViewState;
  /** What was wrong with the link, one message per problem (empty for a clean link). */
  notices: string[];
}

/** Parses a finite number; undefined otherwise. */
function parseNumber(text: string): number | undefined {
  const t = text.trim();
  if (t === '' || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) return undefined;
  const x = Number(t);
  return Number.isFinite(x) ? x : undefined;
}

function parseVec3(text: string): Vec3 | undefined {
  const parts = text.split(',');
  if (parts.length !== 3) return undefined;
  const v = parts.map(parseNumber);
  if (v.some((x) => x === undefined)) return undefined;
  return [quantize(v[0]!), quantize(v[1]!), quantize(v[2]!)];
}

/** Shortens user text for a notice (notices are shown as text, never as HTML). */
function show(text: string): string {
  return JSON.stringify(text.length > 40 ? `${text.slice(0, 40)}…` : text);
}

/** Reads a state from a location hash ('#…' or '…'). An empty hash gives the default state. */
export function hashToState(hash: string, registry: Registry): ParsedState {
  const notices: string[] = [];
  const def = defaultState(registry);
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  if (raw.trim() === '') return { state: def, notices };
  let q: URLSearchParams;
  try {
    q = new URLSearchParams(raw);
  } catch {
    return { state: def, notices: ['The link could not be read; showing the default scene.'] };
  }
  const get = (k: string): string | undefined => {
    const v = q.get(k);
    if (v === null) return undefined;
    if (v.length > MAX_FIELD) {
      notices.push(`Field "${k}" is too long (${v.length} characters); it was ignored.`);
      return undefined;
    }
    return v;
  };

  for (const k of new Set(q.keys())) {
    if (!KNOWN.has(k)) notices.push(`Unknown field ${show(k)} in the link was ignored.`);
  }

  // Version: v=1 is current. Links without a version, or from another version, are read field
  // by field as v1 (future versions add migrations here, oldest first).
  const v = get('v');
  if (v === undefined) {
    notices.push(`The link has no version; it was read as version ${STATE_VERSION}.`);
  } else if (v !== String(STATE_VERSION)) {
    const n = parseNumber(v);
    notices.push(
      n !== undefined && Number.isInteger(n) && n > STATE_VERSION
        ? `The link is from a newer version (v=${n}) of Shape Splines; fields this version understands were kept.`
        : `Unknown link version ${show(v)}; it was read as version ${STATE_VERSION}.`,
    );
  }

  const s: ViewState = def;

  const familyText = get('family');
  let family = registry.familyOrDefault(s.family);
  if (familyText !== undefined) {
    const f = registry.family(familyText);
    if (f) family = f;
    else notices.push(`Unknown curve family ${show(familyText)}; using ${family.name}.`);
  }
  s.family = family.id;

  let degree = family.defaultDegree;
  const nText = get('n');
  if (nText !== undefined) {
    const n = parseNumber(nText);
    if (n === undefined || !Number.isInteger(n)) {
      notices.push(`Degree n = ${show(nText)} is not an integer; using n = ${degree}.`);
    } else if (n < family.minDegree || n > family.maxDegree) {
      degree = Math.min(family.maxDegree, Math.max(family.minDegree, n));
      notices.push(
        `Degree n = ${n} is outside [${family.minDegree}, ${family.maxDegree}] for ${family.name}; using n = ${degree}.`,
      );
    } else degree = n;
  }
  s.degree = degree;

  const specs = registry.params(family, degree);
  s.params = defaultParams(registry, family, degree);
  const pText = get('p');
  if (pText !== undefined) {
    const parts = pText === '' ? [] : pText.split(',');
    if (parts.length !== specs.length) {
      notices.push(
        `Expected ${specs.length} shape parameters for ${family.name} (n = ${degree}), got ${parts.length}; missing ones use their defaults.`,
      );
    }
    specs.forEach((spec, i) => {
      const t = parts[i];
      if (t === undefined) return;
      const x = parseNumber(t);
      if (x === undefined) {
        notices.push(`${spec.label} = ${show(t)} is not a number; using ${spec.default}.`);
      } else if (x < spec.hardMin || x > spec.hardMax) {
        const c = Math.min(spec.hardMax, Math.max(spec.hardMin, x));
        notices.push(`${spec.label} = ${x} is outside the allowed range [${spec.hardMin}, ${spec.hardMax}]; clamped to ${c}.`);
        s.params[i] = quantize(c);
      } else s.params[i] = quantize(x);
    });
  }

  const count = registry.pointCount(family, degree);
  const fallback = defaultPoints(count);
  s.points = fallback;
  const ptsText = get('pts');
  if (ptsText !== undefined) {
    const parts = ptsText.split(';');
    if (parts.length !== count) {
      notices.push(`Expected ${count} control points, got ${parts.length}; using the default polygon.`);
    } else {
      s.points = parts.map((t, i) => {
        const p = parseVec3(t);
        if (!p) notices.push(`Control point P${i} = ${show(t)} is not three numbers; using its default.`);
        return p ?? fallback[i]!;
      });
    }
  }

  const samplesText = get('samples');
  if (samplesText !== undefined) {
    const n = parseNumber(samplesText);
    if (n === undefined || !Number.isInteger(n)) {
      notices.push(`samples = ${show(samplesText)} is not an integer; using ${SAMPLES.default}.`);
    } else if (n < SAMPLES.min || n > SAMPLES.max) {
      s.samples = Math.min(SAMPLES.max, Math.max(SAMPLES.min, n));
      notices.push(`samples = ${n} is outside [${SAMPLES.min}, ${SAMPLES.max}]; clamped to ${s.samples}.`);
    } else s.samples = n;
  }

  const camText = get('cam');
  if (camText !== undefined) {
    const parts = camText.split(';').map(parseVec3);
    const [pos, target] = parts;
    if (parts.length !== 2 || !pos || !target) {
      notices.push('The camera in the link is not two points; using the default view.');
    } else if (pos.every((x, i) => x === target[i])) {
      notices.push('The camera position equals its target; using the default view.');
    } else s.camera = { position: pos, target };
  }

  return { state: s, notices };
}
