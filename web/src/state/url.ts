/**
 * The URL schema (hash part), version 2:
 *
 *   #v=2&family=beta&n=3&pts=x,y,z;x,y,z;…&closed=1&g=…&s=a,b;c,d&j=…&g1=…&s1=…&j1=…
 *    &active=0&sel=0,0&pt=2&all=1&samples=256&comb=1&cs=1&net=0&x=t&cam=px,py,pz;tx,ty,tz&projector=1
 *
 * `g`, `s`, `j` are parameter set A's global values, per-segment lists (';' between segments)
 * and per-joint lists; `g1`/`s1`/`j1` … `g3`/`s3`/`j3` are sets B–D of the overlay.
 * `projector=1`: projector mode (thick lines, large labels; written only when on).
 * Version 1 (`p` = global values, no sets, no display fields) is migrated on read, with an
 * info notice saying so.
 *
 * Parsing is field by field: a field that is missing or wrong falls back to its default (a
 * number out of range is clamped) with a notice saying what was wrong; the valid fields are
 * kept. Nothing read from a URL is executed or inserted as HTML.
 */
import { FIELD_LIMITS, parseInteger, parseNumber, show } from './fields';
import { linkFields } from './linkFields';
import { familyRef, info, phrase, warn, type LinkNotice, type Phrase } from './notice';
import type { Vec3 } from '../core/api';
import type { FamilySpec, ParamSpec, Registry } from '../families';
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
const KNOWN = new Set(['v', 'family', 'n', 'pts', 'closed', 'active', 'sel', 'pt', 'all', 'samples', 'comb', 'cs', 'net', 'x', 'cam', 'projector', ...SET_FIELDS]);
/** Longest value read per field (a longer one is refused by its length, not parsed): the
 * polygon and the per-segment and per-joint lists are long, global values and the camera a few
 * numbers, everything else one number or word. */
export function r3FieldLimit(key: string): number {
  if (key === 'pts' || /^[sj][123]?$/.test(key)) return FIELD_LIMITS.long;
  if (key === 'cam' || /^g[123]?$/.test(key)) return FIELD_LIMITS.short;
  return FIELD_LIMITS.scalar;
}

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
  if (s.point >= 0) q.set('pt', String(s.point));
  if (!s.allAtOnce) q.set('all', '0');
  q.set('samples', String(s.samples));
  if (s.display.comb) q.set('comb', '1');
  if (s.display.combScale !== COMB_SCALE.default) q.set('cs', num(s.display.combScale));
  if (s.display.net) q.set('net', '1');
  if (s.display.plotX !== 't') q.set('x', s.display.plotX);
  if (s.display.projector) q.set('projector', '1');
  q.set('cam', lists([s.camera.position, s.camera.target]));
  // Keep separators readable: URLSearchParams escapes ',' and ';' which links do not need.
  return q.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
}

export interface ParsedState {
  state: ViewState;
  /** What was wrong with the link (or how an older one was read), one notice per problem;
   * empty for a clean current link. `noticeText` gives their text. */
  notices: LinkNotice[];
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
  const notices: LinkNotice[] = [];
  const def = defaultState(registry);
  const fields = linkFields(hash, r3FieldLimit, notices, 'unreadable');
  if (!fields) return { state: def, notices };
  const { q, get, flag } = fields;
  // Version: links without one that use v1's `p` are v1; otherwise they are read as current.
  const v = get('v') ?? null;
  let version = STATE_VERSION;
  if (v === null) {
    version = q.has('p') ? 1 : STATE_VERSION;
    notices.push(warn('noVersion', { version }));
  } else {
    const n = parseInteger(v);
    if (n === undefined || n < 1) notices.push(warn('unknownVersion', { text: show(v), version: STATE_VERSION }));
    else if (n > STATE_VERSION)
      notices.push(warn('newerVersion', { n }));
    else version = n;
  }
  if (version < STATE_VERSION) {
    migrate(q, version);
    notices.push(info('upgraded', { from: version, to: STATE_VERSION }));
  }

  for (const k of new Set(q.keys())) {
    if (!KNOWN.has(k)) notices.push(warn('unknownField', { text: show(k) }));
  }

  const s: ViewState = def;

  const familyText = get('family');
  let family: FamilySpec = registry.familyOrDefault(s.family);
  if (familyText !== undefined) {
    const f = registry.family(familyText);
    if (f) family = f;
    else notices.push(warn('unknownFamily', { text: show(familyText), name: familyRef(family) }));
  }
  s.family = family.id;

  let degree = family.defaultDegree;
  const nText = get('n');
  if (nText !== undefined) {
    const n = parseNumber(nText);
    if (n === undefined || !Number.isInteger(n)) {
      notices.push(warn('degreeNotInteger', { text: show(nText), n: degree }));
    } else if (n < family.minDegree || n > family.maxDegree) {
      degree = Math.min(family.maxDegree, Math.max(family.minDegree, n));
      notices.push(warn('degreeOutside', { value: n, min: family.minDegree, max: family.maxDegree, name: familyRef(family), n: degree }));
    } else degree = n;
  }
  s.degree = degree;

  // Topology: closed flag and polygon.
  let closed = flag('closed', false);
  if (closed && !(family.topology.kind === 'spline' && family.topology.closable)) {
    notices.push(warn('cannotClose', { name: familyRef(family) }));
    closed = false;
  }
  const spline = family.topology.kind === 'spline';
  const fallbackCount = registry.pointCount(family, degree);
  let points = defaultPoints(fallbackCount, spline);
  const ptsText = get('pts');
  if (ptsText !== undefined) {
    const parts = ptsText.split(';');
    if (!registry.validPointCount(family, degree, parts.length, closed)) {
      notices.push(warn(closed ? 'pointCountClosed' : 'pointCount', { name: familyRef(family), count: parts.length }));
      closed = false;
    } else {
      const fallback = defaultPoints(parts.length, spline);
      points = parts.map((t, i) => {
        const p = parseVec3(t);
        if (!p) notices.push(warn('pointNotThree', { i, text: show(t) }));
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
  const readValues = (text: string, specs: ParamSpec[], where: Phrase): number[] => {
    const parts = text === '' ? [] : text.split(',');
    const out = specs.map((p) => p.default);
    if (parts.length !== specs.length) {
      notices.push(warn('valueCount', { expected: specs.length, where, given: parts.length }));
    }
    specs.forEach((spec, i) => {
      const t = parts[i];
      if (t === undefined) return;
      const x = parseNumber(t);
      if (x === undefined) {
        const vars = { what: spec.label, where, text: show(t), fallback: spec.default };
        notices.push(warn(where.key === 'where.shapeParams' || where.key === 'where.shapeParamsOfSet' ? 'notNumber' : 'notNumberWhere', vars));
      } else if (x < spec.hardMin || x > spec.hardMax) {
        const c = Math.min(spec.hardMax, Math.max(spec.hardMin, x));
        notices.push(warn('outsideAllowed', { what: spec.label, value: x, min: spec.hardMin, max: spec.hardMax, clamped: c }));
        out[i] = quantize(c);
      } else out[i] = quantize(x);
    });
    return out;
  };
  const readLists = (text: string, scope: 'segment' | 'joint', count: number, setName: string): number[][] => {
    const specs = registry.scoped(family, degree, scope);
    const parts = text.split(';');
    if (parts.length !== count) notices.push(warn(`${scope}ListCount`, { expected: count, set: setName, given: parts.length }));
    return parts.slice(0, count).map((t, i) => readValues(t, specs, phrase(`where.${scope}OfSet`, { i, set: setName })));
  };
  const sets: ParamSet[] = [];
  for (let i = 0; i < MAX_SETS; i++) {
    const g = get(setKey('g', i));
    const sg = get(setKey('s', i));
    const jn = get(setKey('j', i));
    if (i > 0 && g === undefined && sg === undefined && jn === undefined) break;
    const name = SET_NAMES[i]!;
    const set = defaultSet(registry, family, degree, points.length, closed);
    if (g !== undefined) set.global = readValues(g, registry.scoped(family, degree, 'global'), i === 0 ? phrase('where.shapeParams') : phrase('where.shapeParamsOfSet', { set: name }));
    if (sg !== undefined) set.segment = readLists(sg, 'segment', segments, name);
    if (jn !== undefined) set.joint = readLists(jn, 'joint', joints, name);
    sets.push(fitSet(registry, family, degree, set, points.length, closed));
  }
  s.sets = sets;

  const activeText = get('active');
  if (activeText !== undefined) {
    const a = parseInteger(activeText);
    if (a === undefined || a < 0 || a >= sets.length) notices.push(warn('badActive', { text: show(activeText) }));
    else s.active = a;
  }
  const selText = get('sel');
  if (selText !== undefined) {
    const [a, b] = selText.split(',').map(parseInteger);
    if (a === undefined || b === undefined || a < 0 || b < 0) notices.push(warn('badSel', { text: show(selText) }));
    else {
      s.segmentSel = Math.min(a, segments - 1);
      s.jointSel = Math.min(b, Math.max(0, joints - 1));
    }
  }
  const ptText = get('pt');
  if (ptText !== undefined) {
    const p = parseInteger(ptText);
    if (p === undefined || p < -1) notices.push(warn('badPoint', { text: show(ptText) }));
    else s.point = Math.min(p, points.length - 1);
  }
  s.allAtOnce = flag('all', true);

  const samplesText = get('samples');
  if (samplesText !== undefined) {
    const n = parseNumber(samplesText);
    if (n === undefined || !Number.isInteger(n)) {
      notices.push(warn('notInteger', { what: 'samples', text: show(samplesText), fallback: SAMPLES.default }));
    } else if (n < SAMPLES.min || n > SAMPLES.max) {
      s.samples = Math.min(SAMPLES.max, Math.max(SAMPLES.min, n));
      notices.push(warn('outside', { what: 'samples', value: n, min: SAMPLES.min, max: SAMPLES.max, clamped: s.samples }));
    } else s.samples = n;
  }

  s.display.comb = flag('comb', false);
  s.display.net = flag('net', false);
  if (flag('projector', false)) s.display.projector = true;
  const cs = get('cs');
  if (cs !== undefined) {
    const x = parseNumber(cs);
    if (x === undefined) notices.push(warn('notNumber', { what: 'cs', text: show(cs), fallback: COMB_SCALE.default }));
    else {
      const c = Math.min(COMB_SCALE.max, Math.max(COMB_SCALE.min, x));
      if (c !== x) notices.push(warn('outside', { what: 'cs', value: x, min: COMB_SCALE.min, max: COMB_SCALE.max, clamped: c }));
      s.display.combScale = quantize(c);
    }
  }
  const xText = get('x');
  if (xText !== undefined) {
    if (xText === 't' || xText === 's') s.display.plotX = xText;
    else notices.push(warn('badPlotX', { text: show(xText) }));
  }

  const camText = get('cam');
  if (camText !== undefined) {
    const parts = camText.split(';').map(parseVec3);
    const [pos, target] = parts;
    if (parts.length !== 2 || !pos || !target) {
      notices.push(warn('cameraNotTwo'));
    } else if (pos.every((x, i) => x === target[i])) {
      notices.push(warn('cameraDegenerate'));
    } else s.camera = { position: pos, target };
  }

  return { state: s, notices };
}
