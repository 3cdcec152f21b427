/**
 * The share link of an S³ state (`S3State`, `s3.ts`): writing it as a location hash and reading
 * it back.
 *
 * URL schema (hash part), S³ version 1 — every S³ link starts with `space=s3`:
 *
 *   #space=s3&v=1&kind=spline&q=w,x,y,z;w,x,y,z;…&p=λ1,λ2,λ3;…&p1=…&p2=…&p3=…&lab=A;B;C
 *    &s=1&proj=stereo-neg&rot=wx,wy,wz,xy,xz,yz&pole=w,x,y,z&samples=256&active=0&seg=0&all=1
 *    &poly=1&net=0&grid=1&play=1&t=0&speed=1&key=-1&pt=0&cam=px,py,pz;tx,ty,tz&bcam=px,py,pz;tx,ty,tz
 *    &projector=1
 *
 * - `kind`: `bezier` (Algorithm 1, degree = points − 1), `spline` (G¹ spline through the
 *   points), `cumulative` (3.4, four points).
 * - `q`: the points, scalar-first quaternions (normalised by the core on entry).
 * - `p`, `p1`…`p3`: parameter sets A–D. A set is a list of lists (';' between lists, ','
 *   within): bezier one list λ1..λn; spline one [λ1, λ2, λ3] per segment; cumulative one [λ, μ].
 *   `lab`: the sets' labels (';'-separated; omitted when they are the letters A–D).
 * - `s`: the spline's tangent scale; `proj`: `stereo-neg` | `stereo-pos` | `stereo-pole` | `w0`;
 *   `rot`: the 4D rotation as angles in degrees in the planes wx, wy, wz, xy, xz, yz (applied in
 *   that order); `pole`: the unit quaternion `stereo-pole` projects from (written only when
 *   set; absent: −1).
 * - `active`: the set being edited (and driving the body); `seg`, `all`: selected spline
 *   segment and whether segment sliders act on all segments; `poly`, `net`, `grid`: display.
 * - `play`, `t`, `speed`: the orientation player (t ∈ [0, 1] is the fraction of the domain;
 *   speed in loops per 6 s); `key`: the keyframe being edited (−1: none); `pt`: the selected
 *   point (its coordinates are in the panel; the keyframe being edited, if any); `cam`: the camera of
 *   the projection view; `bcam`: the camera of the orientation view (the rigid body).
 * - `projector=1`: projector mode (thick lines, large labels; written only when on).
 *
 * Parsing is field by field: a missing or wrong field falls back to its default (a number out
 * of range is clamped) with a notice; the valid fields are kept. Nothing read from a link is
 * executed or inserted as HTML.
 */
import { parseInteger, parseNumber, show } from './fields';
import { linkFields } from './linkFields';
import { phrase, warn, type LinkNotice, type NoticeValue } from './notice';
import { quantize, type CameraState } from './schema';
import type { ProjectionId, S3Kind } from '../core/s3api';
// Only functions use these at the top level here: s3.ts re-exports this module (an import cycle).
import {
  ANGLE,
  KINDS,
  POINT_COUNTS,
  PROJECTION_IDS,
  ROTATION_PLANES,
  S3_MAX_SETS,
  S3_SAMPLES,
  S3_VERSION,
  SPEED,
  TANGENT_SCALE,
  defaultLabel,
  fallbackPoints,
  fitS3Set,
  isValidLabel,
  normalizedPole,
  paramShape,
  s3FieldLimit,
  zeroSet,
  type Quat4,
  type S3Env,
  type S3ParamSet,
  type S3State,
} from './s3';

const num = (x: number): string => String(quantize(x));
const list = (v: readonly number[]): string => v.map(num).join(',');
const lists = (v: readonly (readonly number[])[]): string => v.map(list).join(';');
const setKey = (i: number): string => (i === 0 ? 'p' : `p${i}`);
const KNOWN = new Set([
  'space', 'v', 'kind', 'q', 'p', 'p1', 'p2', 'p3', 'lab', 's', 'proj', 'rot', 'pole', 'samples', 'active', 'seg', 'all',
  'poly', 'net', 'grid', 'play', 't', 'speed', 'key', 'pt', 'cam', 'bcam', 'projector',
]);

/** The hash (without '#') for an S³ state. */
export function s3StateToHash(s: S3State): string {
  const q = new URLSearchParams();
  q.set('space', 's3');
  q.set('v', String(S3_VERSION));
  q.set('kind', s.kind);
  q.set('q', lists(s.points));
  s.sets.forEach((set, i) => q.set(setKey(i), lists(set.params)));
  if (s.sets.some((set, i) => set.label !== defaultLabel(i))) q.set('lab', s.sets.map((x) => x.label).join(';'));
  q.set('s', num(s.tangentScale));
  q.set('proj', s.projection);
  q.set('rot', list(s.rotation));
  if (s.pole) q.set('pole', list(s.pole));
  q.set('samples', String(s.samples));
  q.set('active', String(s.active));
  q.set('seg', String(s.segmentSel));
  q.set('all', s.allAtOnce ? '1' : '0');
  q.set('poly', s.display.polygon ? '1' : '0');
  q.set('net', s.display.net ? '1' : '0');
  q.set('grid', s.display.grid ? '1' : '0');
  q.set('play', s.play ? '1' : '0');
  q.set('t', num(s.t));
  q.set('speed', num(s.speed));
  q.set('key', String(s.keyframe));
  q.set('pt', String(s.point));
  q.set('cam', lists([s.camera.position, s.camera.target]));
  q.set('bcam', lists([s.bodyCamera.position, s.bodyCamera.target]));
  if (s.display.projector) q.set('projector', '1');
  return q.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
}


export interface ParsedS3State {
  state: S3State;
  /** What was wrong with the link, one notice per problem (`noticeText` gives their text). */
  notices: LinkNotice[];
}

function parseList(text: string, n: number): number[] | undefined {
  const parts = text.split(',');
  if (parts.length !== n) return undefined;
  const v = parts.map(parseNumber);
  return v.some((x) => x === undefined) ? undefined : v.map((x) => quantize(x!));
}

/** Reads an S³ state from a location hash. An empty hash gives the default state. */
export function hashToS3State(hash: string, env: S3Env): ParsedS3State {
  const notices: LinkNotice[] = [];
  const s = env.defaultState();
  const fields = linkFields(hash, s3FieldLimit, notices, 's3.unreadable');
  if (!fields) return { state: s, notices };
  const { q, get, flag } = fields;
  const ranged = (k: string, what: NoticeValue, lo: number, hi: number, fallback: number, integer = false): number => {
    const t = get(k);
    if (t === undefined) return fallback;
    const x = integer ? parseInteger(t) : parseNumber(t);
    if (x === undefined) {
      notices.push(warn(integer ? 'notInteger' : 'notNumber', { what, text: show(t), fallback }));
      return fallback;
    }
    if (x < lo || x > hi) {
      const c = quantize(Math.min(hi, Math.max(lo, x)));
      notices.push(warn('outside', { what, value: x, min: lo, max: hi, clamped: c }));
      return c;
    }
    return quantize(x);
  };

  if (q.get('space') !== 's3') notices.push(warn('s3.notS3'));
  const v = get('v');
  // A link of nothing but the space (`#space=s3`, as the README gives it) has nothing to misread: no notice.
  if (v === undefined) {
    if ([...q.keys()].some((k) => k !== 'space')) notices.push(warn('s3.noVersion', { version: S3_VERSION }));
  }
  else {
    const n = parseInteger(v);
    if (n === undefined || n < 1) notices.push(warn('s3.unknownVersion', { text: show(v), version: S3_VERSION }));
    else if (n > S3_VERSION) notices.push(warn('newerVersion', { n }));
  }
  for (const k of new Set(q.keys())) {
    if (!KNOWN.has(k)) notices.push(warn('unknownField', { text: show(k) }));
  }

  // Kind and points.
  const kindText = get('kind');
  let kind = s.kind;
  if (kindText !== undefined) {
    if ((KINDS as readonly string[]).includes(kindText)) kind = kindText as S3Kind;
    else notices.push(warn('s3.unknownKind', { text: show(kindText), kind }));
  }
  const counts = POINT_COUNTS[kind];
  let points = kind === s.kind ? s.points : fallbackPoints(4);
  const qText = get('q');
  if (qText !== undefined) {
    const parts = qText.split(';');
    if (parts.length < counts.min || parts.length > counts.max) {
      const takes = counts.min === counts.max ? counts.min : phrase('count.range', { min: counts.min, max: counts.max });
      notices.push(warn('s3.pointCount', { kind, count: parts.length, takes }));
    } else {
      const fallback = fallbackPoints(parts.length);
      points = parts.map((t, i) => {
        const p = parseList(t, 4);
        if (!p) {
          notices.push(warn('s3.pointNotFour', { i, text: show(t) }));
          return fallback[i]!;
        }
        if (p.every((x) => x === 0)) {
          notices.push(warn('s3.pointZero', { i }));
          return fallback[i]!;
        }
        return p as Quat4;
      });
    }
  }
  if (points.length < counts.min || points.length > counts.max) points = fallbackPoints(Math.min(counts.max, Math.max(counts.min, points.length)));
  const changedShape = kind !== s.kind || points.length !== s.points.length;
  s.kind = kind;
  s.points = points;
  const count = points.length;

  // Parameter sets.
  const specs = env.listSpecs(kind, count);
  const { lists: nLists, per } = paramShape(kind, count);
  const readSet = (text: string, name: string): number[][] => {
    const parts = text.split(';');
    if (parts.length !== nLists) notices.push(warn(nLists > 1 ? 's3.listCount' : 's3.listCountOne', { expected: nLists, set: name, given: parts.length }));
    const out: number[][] = [];
    for (let i = 0; i < nLists; i++) {
      const t = parts[i];
      if (t === undefined) {
        out.push([...(out[i - 1] ?? new Array<number>(per).fill(0))]);
        continue;
      }
      const vals = t === '' ? [] : t.split(',');
      const where = kind === 'spline' ? phrase('where.segmentOfSet', { i, set: name }) : phrase('where.set', { set: name });
      if (vals.length !== per) notices.push(warn('s3.valueCount', { expected: per, where, given: vals.length }));
      out.push(
        specs.map((spec, k) => {
          const vt = vals[k];
          if (vt === undefined) return 0;
          const x = parseNumber(vt);
          if (x === undefined) {
            notices.push(warn('notNumberWhere', { what: spec.label, where, text: show(vt), fallback: 0 }));
            return 0;
          }
          if (x < spec.hardMin || x > spec.hardMax) {
            const c = Math.min(spec.hardMax, Math.max(spec.hardMin, x));
            notices.push(warn('outsideAllowedWhere', { what: spec.label, where, value: x, min: spec.hardMin, max: spec.hardMax, clamped: c }));
            return quantize(c);
          }
          return quantize(x);
        }),
      );
    }
    return out;
  };
  const sets: S3ParamSet[] = [];
  for (let i = 0; i < S3_MAX_SETS; i++) {
    const t = get(setKey(i));
    if (t === undefined) {
      if (i === 0) {
        // No parameters in the link: keep the default sets when they fit, else zeros.
        if (!changedShape && q.get('q') === null) sets.push(...s.sets.map((x) => fitS3Set(kind, count, x)));
        else sets.push(zeroSet(kind, count));
      }
      break;
    }
    sets.push({ label: defaultLabel(i), params: readSet(t, defaultLabel(i)) });
  }
  const labText = get('lab');
  if (labText !== undefined) {
    labText.split(';').forEach((l, i) => {
      const set = sets[i];
      if (!set) return;
      if (isValidLabel(l)) set.label = l;
      else notices.push(warn('s3.badLabel', { set: defaultLabel(i), text: show(l) }));
    });
  }
  s.sets = sets;

  s.tangentScale = ranged('s', phrase('what.tangentScale'), TANGENT_SCALE.min, TANGENT_SCALE.max, s.tangentScale);
  const proj = get('proj');
  if (proj !== undefined) {
    if ((PROJECTION_IDS as readonly string[]).includes(proj)) s.projection = proj as ProjectionId;
    else notices.push(warn('s3.unknownProjection', { text: show(proj), projection: s.projection }));
  }
  const rot = get('rot');
  if (rot !== undefined) {
    const parts = rot.split(',');
    if (parts.length !== 6) notices.push(warn('s3.badRot', { text: show(rot) }));
    s.rotation = ROTATION_PLANES.map((plane, i) => {
      const t = parts[i];
      if (t === undefined) return 0;
      const x = parseNumber(t);
      if (x === undefined) {
        notices.push(warn('s3.rotNotNumber', { plane, text: show(t) }));
        return 0;
      }
      if (x < ANGLE.min || x > ANGLE.max) {
        const c = quantize(Math.min(ANGLE.max, Math.max(ANGLE.min, x)));
        notices.push(warn('s3.rotOutside', { plane, value: x, clamped: c }));
        return c;
      }
      return quantize(x);
    });
  }
  const pole = get('pole');
  if (pole !== undefined) {
    const p = normalizedPole(pole.split(',').map((t) => parseNumber(t) ?? NaN));
    if (p) s.pole = p;
    else notices.push(warn('s3.badPole', { text: show(pole) }));
  }
  s.samples = ranged('samples', 'samples', S3_SAMPLES.min, S3_SAMPLES.max, s.samples, true);
  s.active = ranged('active', 'active', 0, sets.length - 1, Math.min(s.active, sets.length - 1), true);
  s.segmentSel = ranged('seg', 'seg', 0, nLists - 1, Math.min(s.segmentSel, nLists - 1), true);
  s.allAtOnce = flag('all', s.allAtOnce);
  s.display = { polygon: flag('poly', s.display.polygon), net: flag('net', s.display.net), grid: flag('grid', s.display.grid) };
  if (flag('projector', false)) s.display.projector = true;
  s.play = flag('play', s.play);
  s.t = ranged('t', 't', 0, 1, s.t);
  s.speed = ranged('speed', 'speed', SPEED.min, SPEED.max, s.speed);
  s.keyframe = ranged('key', 'key', -1, count - 1, Math.min(s.keyframe, count - 1), true);
  s.point = ranged('pt', 'pt', 0, count - 1, Math.min(s.point, count - 1), true);
  if (s.keyframe >= 0) s.point = s.keyframe;
  /** A camera field: two points, position ≠ target; undefined (with a notice) otherwise. */
  const camera = (k: string, notTwo: LinkNotice, degenerate: LinkNotice): CameraState | undefined => {
    const text = get(k);
    if (text === undefined) return undefined;
    const parts = text.split(';').map((t) => parseList(t, 3));
    const [pos, target] = parts;
    if (parts.length !== 2 || !pos || !target) notices.push(notTwo);
    else if (pos.every((x, i) => x === target[i])) notices.push(degenerate);
    else return { position: [pos[0]!, pos[1]!, pos[2]!], target: [target[0]!, target[1]!, target[2]!] };
    return undefined;
  };
  s.camera = camera('cam', warn('cameraNotTwo'), warn('cameraDegenerate')) ?? s.camera;
  s.bodyCamera = camera('bcam', warn('s3.bodyCameraNotTwo'), warn('s3.bodyCameraDegenerate')) ?? s.bodyCamera;
  return { state: s, notices };
}
