/**
 * The URL schema (hash part), version 2:
 *
 *   #v=2&family=beta&n=3&pts=x,y,z;x,y,z;…&closed=1&g=…&s=a,b;c,d&j=…&g1=…&s1=…&j1=…
 *    &active=0&sel=0,0&all=1&samples=256&comb=1&cs=1&net=0&x=t&cam=px,py,pz;tx,ty,tz
 *
 * `g`, `s`, `j` are parameter set A's global values, per-segment lists (';' between segments)
 * and per-joint lists; `g1`/`s1`/`j1` … `g3`/`s3`/`j3` are sets B–D of the overlay.
 * Version 1 (`p` = global values, no sets, no display fields) is migrated on read.
 *
 * Parsing is field by field: a field that is missing or wrong falls back to its default (a
 * number out of range is clamped) with a notice saying what was wrong; the valid fields are
 * kept. Nothing read from a URL is executed or inserted as HTML.
 */
import { parseInteger, parseNumber, show } from './fields';
import type { Vec3 } from '../core/api';
import type { FamilySpec, ParamSpec, Registry, Scope } from '../families';
import {
  COMB_SCALE,
  MAX_SETS,
  SAMPLES,
  SET_NAMES,
  STATE_VERSION,
  defaultPoints,
  defaultSet,
  defaultState,
  fitSet,
  quantize,
  type ParamSet,
  type ViewState,
} from './schema';

const SET_FIELDS = ['g', 's', 'j', 'g1', 's1', 'j1', 'g2', 's2', 'j2', 'g3', 's3', 'j3'];
const KNOWN = new Set(['v', 'family', 'n', 'pts', 'closed', 'active', 'sel', 'all', 'samples', 'comb', 'cs', 'net', 'x', 'cam', ...SET_FIELDS]);
/** Longest field value read (longer ones are refused, not parsed). */
const MAX_FIELD = 1 << 20;

const num = (x: number): string => String(quantize(x));
const list = (v: readonly number[]): string => v.map(num).join(',');
const lists = (v: readonly (readonly number[])[]): string => v.map(list).join(';');
const setKey = (base: 'g' | 's' | 'j', i: number): string => (i === 0 ? base : `${base}${i}`);

/** The hash (without '#') for a state. */
export function stateToHash(s: ViewState): string {
  const q = new URLSearchParams();
  q.set('v', String(STATE_VERSION));
  q.set('family', s.family);
  q.set('n', String(s.degree));
  q.set('pts', lists(s.points));
  if (s.closed) q.set('closed', '1');
  s.sets.forEach((set, i) => {
    if (set.global.length || i === 0) q.set(setKey('g', i), list(set.global));
    if (set.segment.length && set.segment[0]!.length) q.set(setKey('s', i), lists(set.segment));
    if (set.joint.length && set.joint[0]!.length) q.set(setKey('j', i), lists(set.joint));
  });
  if (s.active !== 0) q.set('active', String(s.active));
  if (s.segmentSel !== 0 || s.jointSel !== 0) q.set('sel', `${s.segmentSel},${s.jointSel}`);
  if (!s.allAtOnce) q.set('all', '0');
  q.set('samples', String(s.samples));
  if (s.display.comb) q.set('comb', '1');
  if (s.display.combScale !== COMB_SCALE.default) q.set('cs', num(s.display.combScale));
  if (s.display.net) q.set('net', '1');
  if (s.display.plotX !== 't') q.set('x', s.display.plotX);
  q.set('cam', lists([s.camera.position, s.camera.target]));
  // Keep separators readable: URLSearchParams escapes ',' and ';' which links do not need.
  return q.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
}

export interface ParsedState {
  state: ViewState;
  /** What was wrong with the link, one message per problem (empty for a clean link). */
  notices: string[];
}

function parseVec3(text: string): Vec3 | undefined {
  const parts = text.split(',');
  if (parts.length !== 3) return undefined;
  const v = parts.map(parseNumber);
  if (v.some((x) => x === undefined)) return undefined;
  return [quantize(v[0]!), quantize(v[1]!), quantize(v[2]!)];
}

/** Migrates older link versions to the current field names, oldest first. */
export function migrate(q: URLSearchParams, version: number): void {
  if (version < 2) {
    // v1 → v2: the global parameters were `p`; there was one parameter set and no display fields.
    const p = q.get('p');
    q.delete('p');
    if (p !== null && !q.has('g')) q.set('g', p);
  }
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

  // Version: links without one that use v1's `p` are v1; otherwise they are read as current.
  const v = q.get('v');
  let version = STATE_VERSION;
  if (v === null) {
    version = q.has('p') ? 1 : STATE_VERSION;
    notices.push(`The link has no version; it was read as version ${version}.`);
  } else {
    const n = parseInteger(v);
    if (n === undefined || n < 1) notices.push(`Unknown link version ${show(v)}; it was read as version ${STATE_VERSION}.`);
    else if (n > STATE_VERSION)
      notices.push(`The link is from a newer version (v=${n}) of Shape Splines; fields this version understands were kept.`);
    else version = n;
  }
  if (version < STATE_VERSION) migrate(q, version);

  const get = (k: string): string | undefined => {
    const value = q.get(k);
    if (value === null) return undefined;
    if (value.length > MAX_FIELD) {
      notices.push(`Field "${k}" is too long (${value.length} characters); it was ignored.`);
      return undefined;
    }
    return value;
  };
  const flag = (k: string, fallback: boolean): boolean => {
    const t = get(k);
    if (t === undefined) return fallback;
    if (t === '1' || t === '0') return t === '1';
    notices.push(`${k} = ${show(t)} should be 0 or 1; using ${fallback ? 1 : 0}.`);
    return fallback;
  };

  for (const k of new Set(q.keys())) {
    if (!KNOWN.has(k)) notices.push(`Unknown field ${show(k)} in the link was ignored.`);
  }

  const s: ViewState = def;

  const familyText = get('family');
  let family: FamilySpec = registry.familyOrDefault(s.family);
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
      notices.push(`Degree n = ${n} is outside [${family.minDegree}, ${family.maxDegree}] for ${family.name}; using n = ${degree}.`);
    } else degree = n;
  }
  s.degree = degree;

  // Topology: closed flag and polygon.
  let closed = flag('closed', false);
  if (closed && !(family.topology.kind === 'spline' && family.topology.closable)) {
    notices.push(`${family.name} cannot be closed; the polygon was opened.`);
    closed = false;
  }
  const spline = family.topology.kind === 'spline';
  const fallbackCount = registry.pointCount(family, degree);
  let points = defaultPoints(fallbackCount, spline);
  const ptsText = get('pts');
  if (ptsText !== undefined) {
    const parts = ptsText.split(';');
    if (!registry.validPointCount(family, degree, parts.length, closed)) {
      notices.push(`${family.name} cannot use ${parts.length} control points${closed ? ' (closed)' : ''}; using the default polygon.`);
      closed = false;
    } else {
      const fallback = defaultPoints(parts.length, spline);
      points = parts.map((t, i) => {
        const p = parseVec3(t);
        if (!p) notices.push(`Control point P${i} = ${show(t)} is not three numbers; using its default.`);
        return p ?? fallback[i]!;
      });
    }
  }
  if (closed && !registry.validPointCount(family, degree, points.length, true)) closed = false;
  s.points = points;
  s.closed = closed;

  // Parameter sets A–D.
  const segments = registry.segmentCount(family, degree, points.length, closed);
  const joints = registry.jointCount(segments, closed);
  const readValues = (text: string, specs: ParamSpec[], where: string): number[] => {
    const parts = text === '' ? [] : text.split(',');
    const out = specs.map((p) => p.default);
    if (parts.length !== specs.length) {
      notices.push(`Expected ${specs.length} values for ${where}, got ${parts.length}; missing ones use their defaults.`);
    }
    specs.forEach((spec, i) => {
      const t = parts[i];
      if (t === undefined) return;
      const x = parseNumber(t);
      if (x === undefined) {
        notices.push(`${spec.label}${where.startsWith('the') ? '' : ` (${where})`} = ${show(t)} is not a number; using ${spec.default}.`);
      } else if (x < spec.hardMin || x > spec.hardMax) {
        const c = Math.min(spec.hardMax, Math.max(spec.hardMin, x));
        notices.push(`${spec.label} = ${x} is outside the allowed range [${spec.hardMin}, ${spec.hardMax}]; clamped to ${c}.`);
        out[i] = quantize(c);
      } else out[i] = quantize(x);
    });
    return out;
  };
  const readLists = (text: string, scope: Scope, count: number, name: string, setName: string): number[][] => {
    const specs = registry.scoped(family, degree, scope);
    const parts = text.split(';');
    if (parts.length !== count) notices.push(`Expected ${count} ${name} lists in set ${setName}, got ${parts.length}; the others use neighbouring values.`);
    return parts.slice(0, count).map((t, i) => readValues(t, specs, `${name} ${i} of set ${setName}`));
  };
  const sets: ParamSet[] = [];
  for (let i = 0; i < MAX_SETS; i++) {
    const g = get(setKey('g', i));
    const sg = get(setKey('s', i));
    const jn = get(setKey('j', i));
    if (i > 0 && g === undefined && sg === undefined && jn === undefined) break;
    const name = SET_NAMES[i]!;
    const set = defaultSet(registry, family, degree, points.length, closed);
    if (g !== undefined) set.global = readValues(g, registry.scoped(family, degree, 'global'), i === 0 ? 'the shape parameters' : `the shape parameters of set ${name}`);
    if (sg !== undefined) set.segment = readLists(sg, 'segment', segments, 'segment', name);
    if (jn !== undefined) set.joint = readLists(jn, 'joint', joints, 'joint', name);
    sets.push(fitSet(registry, family, degree, set, points.length, closed));
  }
  s.sets = sets;

  const activeText = get('active');
  if (activeText !== undefined) {
    const a = parseInteger(activeText);
    if (a === undefined || a < 0 || a >= sets.length) notices.push(`active = ${show(activeText)} is not a parameter set of this link; using set A.`);
    else s.active = a;
  }
  const selText = get('sel');
  if (selText !== undefined) {
    const [a, b] = selText.split(',').map(parseInteger);
    if (a === undefined || b === undefined || a < 0 || b < 0) notices.push(`sel = ${show(selText)} is not a segment and a joint index; using 0,0.`);
    else {
      s.segmentSel = Math.min(a, segments - 1);
      s.jointSel = Math.min(b, Math.max(0, joints - 1));
    }
  }
  s.allAtOnce = flag('all', true);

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

  s.display.comb = flag('comb', false);
  s.display.net = flag('net', false);
  const cs = get('cs');
  if (cs !== undefined) {
    const x = parseNumber(cs);
    if (x === undefined) notices.push(`cs = ${show(cs)} is not a number; using ${COMB_SCALE.default}.`);
    else {
      const c = Math.min(COMB_SCALE.max, Math.max(COMB_SCALE.min, x));
      if (c !== x) notices.push(`cs = ${x} is outside [${COMB_SCALE.min}, ${COMB_SCALE.max}]; clamped to ${c}.`);
      s.display.combScale = quantize(c);
    }
  }
  const xText = get('x');
  if (xText !== undefined) {
    if (xText === 't' || xText === 's') s.display.plotX = xText;
    else notices.push(`x = ${show(xText)} should be t or s; using t.`);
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
