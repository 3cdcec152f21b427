/**
 * The scripting handle, `figure.script`: the f64 values a script of a figure (the console,
 * the end-to-end tests, the benchmark) may read and the few things it may do as a user would,
 * but none of the figure's internals (no view, sampler, registry, renderer or three.js
 * object). A page exposes it with the Figure contract (figure/exposeFigure.ts).
 *
 * ```ts
 * const figure = window.shapeSplinesFigure;            // the app and the embed
 * // the teaching page: document.getElementById('fig-1-2').figure
 * figure.addEventListener('change', (e) => console.log(e.detail.state));
 * if (figure.script.space === 'r3') console.log(figure.script.points(0));   // sampled xyz of set A
 * const at = figure.script.screenPosition(1);         // where to press to drag point 1
 * ```
 *
 * Everything the handle returns is a copy (plain arrays and objects); nothing it returns
 * changes the figure. Read while the figure is suspended (off-screen), the members that need
 * the live figure throw `Error('suspended')` (the state, through the contract, stays readable).
 * Loaded with the figure (a chunk of its own), not with the page's entry.
 */
import type { S3Kind } from '../core/s3core';
import { S3_KINDS } from '../core/s3kinds';
import type { GpuMemory } from '../scene/dispose';
import type { ViewState } from '../state/schema';
import type { S3State } from '../state/s3';
import type { Figure } from './contract';
import { gizmoPoint } from './gizmoPoint';
import { curveBox, labels, toScreen, type ScreenBox, type ScreenLabel, type ScreenPoint } from './screen';
import type { R3Figure } from './r3figure';
import type { S3Figure } from './s3figure';

export type { ScreenBox, ScreenLabel, ScreenPoint };

/**
 * One drawable of the main view, as a test inspects it: its role, its name (a handle's: `P2`
 * in R³, `q2` in S³), whether it is shown, its scale (a selected handle is larger), how many
 * line segments it draws, how many values its GPU buffer holds and whether each is finite.
 */
export interface SceneObject {
  role: 'curve' | 'polygon' | 'net' | 'comb' | 'grid' | 'marker' | 'handle';
  name: string;
  visible: boolean;
  scale: number;
  segments: number;
  /** How many values the buffer it uploads holds (0: none, or a view that wasm memory growth detached). */
  values: number;
  finite: boolean;
}

/** What both spaces' handles offer. */
interface CommonScript {
  /** Frames rendered by the figure's WebGL views since it mounted (summed over its views). */
  readonly frames: number;
  /** Draws now what an update scheduled for the next frame (the plots), renders every view in this task, and returns the frame counter. */
  render(): number;
  /** Where control point (R³) or keyframe (S³) `i` is drawn in the main view's canvas; undefined when it is not drawn. */
  screenPosition(i: number): ScreenPoint | undefined;
  /** Scene coordinates [x, y, z] of the handle of point `i` (undefined when it has none). */
  handlePosition(i: number): [number, number, number] | undefined;
  /**
   * Moves point `i` to scene position `p` as one step of a pointer drag does (the figure
   * unprojects it as the drag would; `final` ends the drag: the change is committed). For
   * drags too many for a real pointer (the long-session test); a test of the drag itself
   * uses the pointer at `screenPosition`.
   */
  movePoint(i: number, p: readonly [number, number, number], final?: boolean): void;
  /** The drawables of the main view. */
  scene(): SceneObject[];
  /**
   * The screen box of the curves the main view draws (every sample of every shown set,
   * projected; the part inside the canvas), after a render; undefined when none is drawn.
   */
  curveBox(): ScreenBox | undefined;
  /** The point labels shown in the main view (their points' handles shown), after a render. */
  labels(): ScreenLabel[];
  /** What the figure's renderers hold (three's `renderer.info.memory`, summed): a debugging member for leak tests. */
  gpu(): GpuMemory;
  /** The size of the wasm linear memory (bytes): a debugging member for leak tests. */
  wasmBytes(): number;
}

/** The R³ figure's handle. */
export interface R3Script extends CommonScript {
  readonly space: 'r3';
  /** The core's registry of families: id, name and thesis section, in the core's order. */
  families(): { id: string; name: string; section: string }[];
  /** Sampled points of parameter set `set` (default A), f64 xyz. */
  points(set?: number): number[];
  /** Parameter set `set`'s curve (default A): whether it is drawn, whether every sampled output (curve, polygon, net, comb, basis, curvature, torsion, joints) is finite, its maximum curvature. */
  curve(set?: number): { drawn: boolean; finite: boolean; maxCurvature: number };
  /** Sets one parameter of the active set as its slider would; a refused value is reverted with a message. */
  setParam(scope: 'global' | 'segment' | 'joint', index: number, value: number): void;
}

/** One parameter set's curve of the S³ figure (f64 where the core computes in f64). */
export interface S3Curve {
  /** G¹ residual per joint (rad; the spline). */
  g1: number[];
  /** Largest | |q(t)| − 1 | over the samples. */
  normError: number;
  /** How many pieces the projected curve is drawn in (split at the pole). */
  runs: number;
  /** The clip radius and the longest chord a drawn segment may have. */
  clipRadius: number;
  maxChord: number;
  /** The drawn curve and polygon in segment layout (6 values per segment, view coordinates). */
  line: number[];
  polygon: number[];
  /** Per point: projected x, y, z and 1 if it is drawn, 0 if not (the pole). */
  control: number[];
  /** The keyframe times as fractions of the domain. */
  keyTimes: number[];
  /** |ω(t)| per sample (the |ω| plot's values). */
  omega: number[];
}

/** The S³ figure's handle. */
export interface S3Script extends CommonScript {
  readonly space: 's3';
  /** The core's curve kinds: id, label and thesis section, in the core's order. */
  kinds(): { id: S3Kind; label: string; section: string }[];
  /** The presets the panel offers: id and label. */
  presets(): { id: string; label: string }[];
  /** Sampled quaternions (wxyz, f64) of set `set` (default: the active set). */
  quaternions(set?: number): number[];
  /** q at `fraction` of the domain of set `set` (default: the active set), wxyz; undefined when the curve is undefined. */
  probe(fraction: number, set?: number): [number, number, number, number] | undefined;
  /** Keyframe times as fractions of the domain (active set). */
  keyframeTimes(): number[];
  /** The spline's knots (active set; empty for the other kinds). */
  knots(): number[];
  /** The orientation track of set `set` as the player shows it (see `S3Figure.animation`). */
  animation(set?: number): ReturnType<S3Figure['animation']>;
  /** The rigid body's orientation [w, x, y, z]. */
  bodyQuaternion(): [number, number, number, number];
  readonly playing: boolean;
  play(): void;
  pause(): void;
  /** Moves the player to t ∈ [0, 1]. */
  scrub(t: number): void;
  /** Sets parameter k of the active set as its slider would. */
  setParam(k: number, value: number): void;
  /** The analysis of set `set`'s curve (default: the active set). */
  curve(set?: number): S3Curve;
  /** The projected reference grid (segment layout). */
  grid(): number[];
  /**
   * A point of the orientation view's rotate gizmo ring about `axis` that the gizmo's own
   * hover test picks (also 3 px around it), in CSS pixels of the orientation view's canvas:
   * where to press to turn the keyframe like a user. Undefined when the gizmo is not shown.
   */
  gizmoPoint(axis: 'X' | 'Y' | 'Z'): ScreenPoint | undefined;
}

type Renderers = readonly { info: { render: { frame: number }; memory: GpuMemory } }[];
type Drawable = { name: string; visible: boolean; scale: { x: number }; geometry?: { instanceCount?: number; attributes?: Record<string, { data?: { array: ArrayLike<number> } }> } };

/** The live figure under the contract (a suspended figure has none). */
function live<H>(f: { readonly inner: H | undefined }): H {
  const h = f.inner;
  if (!h) throw new Error('suspended');
  return h;
}

const finite = (a: ArrayLike<number>): boolean => {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i]!)) return false;
  return true;
};

function describe(o: Drawable, role: SceneObject['role']): SceneObject {
  const arr = o.geometry?.attributes?.instanceStart?.data?.array;
  // A line never given data has three's default instance count, Infinity: it draws nothing.
  const n = o.geometry?.instanceCount ?? 0;
  return { role, name: o.name, visible: o.visible, scale: o.scale.x, segments: Number.isFinite(n) ? n : 0, values: arr?.length ?? 0, finite: arr ? finite(arr) : true };
}

const frameCount = (r: Renderers): number => r.reduce((n, x) => n + x.info.render.frame, 0);
const memory = (r: Renderers): GpuMemory => r.reduce((m, x) => ({ geometries: m.geometries + x.info.memory.geometries, textures: m.textures + x.info.memory.textures }), { geometries: 0, textures: 0 });

const handleOf = (objects: readonly Drawable[], name: string): (Drawable & { position: { x: number; y: number; z: number; clone(): never } }) | undefined =>
  objects.find((o) => o.name === name) as never;

/** The R³ figure's scripting handle. */
export function r3Script(f: Figure<ViewState, R3Figure>): R3Script {
  const h = (): R3Figure => live(f);
  const renderers = (): Renderers => [h().view.renderer as never];
  return {
    space: 'r3',
    get frames() {
      return frameCount(renderers());
    },
    render() {
      h().flush();
      h().view.renderNow();
      return frameCount(renderers());
    },
    screenPosition(i) {
      const v = h().view;
      const o = handleOf(v.objects() as never, `P${i}`);
      return o?.visible ? toScreen(o.position, v.camera, v.renderer.domElement) : undefined;
    },
    handlePosition(i) {
      const o = handleOf(h().view.objects() as never, `P${i}`);
      return o ? [o.position.x, o.position.y, o.position.z] : undefined;
    },
    movePoint(i, p, final = false) {
      const v = h().view;
      v.events.onPointMove(i, [p[0], p[1], p[2]]);
      if (final) v.events.onPointCommit(i);
    },
    scene() {
      const v = h().view;
      const lines = (
        [...v.curves.map((c) => [c.object, 'curve'] as const), [v.polygon.object, 'polygon'], [v.net.object, 'net'], [v.comb.object, 'comb']] as const
      ).map(([o, role]) => describe(o as never, role));
      const handles = (v.objects() as unknown as Drawable[]).filter((o) => /^P\d+$/.test(o.name)).map((o) => describe(o, 'handle'));
      return [...lines, ...handles];
    },
    curveBox() {
      this.render();
      return curveBox(h().view as never);
    },
    labels() {
      this.render();
      return labels(h().view as never, /^P\d+$/);
    },
    gpu: () => memory(renderers()),
    wasmBytes: () => h().samplers[0]!.wasmBytes(),
    families: () => h().registry.families.map((x) => ({ id: x.id, name: x.name, section: x.section })),
    points: (set = 0) => h().sampledPoints(set),
    curve(set = 0) {
      const s = h().samplers[set];
      if (!s) return { drawn: false, finite: true, maxCurvature: 0 };
      return {
        drawn: s.line.length > 0,
        finite: s.outputsFinite() && [s.line, s.polygon, s.net, s.comb, s.basis, s.curvature, s.torsion, s.joints].every(finite),
        maxCurvature: s.maxCurvature,
      };
    },
    setParam: (scope, index, value) => h().setParam(scope, index, value),
  };
}

/** The S³ figure's handle. */
export function s3Script(f: Figure<S3State, S3Figure>): S3Script {
  const h = (): S3Figure => live(f);
  const renderers = (): Renderers => [h().view.renderer as never, h().body.renderer as never];
  const sampler = (set: number | undefined) => {
    const fig = h();
    const s = fig.samplers[set ?? fig.state().active];
    if (!s) throw new RangeError(`set ${set}`);
    return s;
  };
  return {
    space: 's3',
    get frames() {
      return frameCount(renderers());
    },
    render() {
      h().flush();
      h().view.renderNow();
      h().body.renderNow();
      return frameCount(renderers());
    },
    screenPosition: (i) => h().view.screenPosition(i),
    handlePosition(i) {
      const o = handleOf(h().view.objects() as never, `q${i}`);
      return o ? [o.position.x, o.position.y, o.position.z] : undefined;
    },
    movePoint(i, p, final = false) {
      const v = h().view;
      v.events.onPointMove(i, [p[0], p[1], p[2]]);
      if (final) v.events.onPointCommit(i);
    },
    scene() {
      const v = h().view;
      const lines = (
        [...v.curves.map((c) => [c.object, 'curve'] as const), [v.polygon.object, 'polygon'], [v.net.object, 'net'], [v.grid.object, 'grid'], [v.marker, 'marker']] as const
      ).map(([o, role]) => describe(o as never, role));
      const handles = (v.objects() as unknown as Drawable[]).filter((o) => /^q\d+$/.test(o.name)).map((o) => describe(o, 'handle'));
      return [...lines, ...handles];
    },
    curveBox() {
      this.render();
      return curveBox(h().view as never);
    },
    labels() {
      this.render();
      return labels(h().view as never, /^q\d+$/);
    },
    gpu: () => memory(renderers()),
    wasmBytes: () => h().samplers[0]!.wasmBytes(),
    kinds: () => S3_KINDS.map((k) => ({ ...k })),
    presets: () => h().presets.map((p) => ({ id: p.id, label: p.label })),
    quaternions: (set) => h().sampledQuaternions(set),
    probe(fraction, set) {
      const q = sampler(set).probe(fraction);
      return q ? [q[0]!, q[1]!, q[2]!, q[3]!] : undefined;
    },
    keyframeTimes: () => h().keyframeTimes(),
    knots: () => h().knots(),
    animation: (set) => h().animation(set),
    bodyQuaternion: () => h().bodyQuaternion(),
    get playing() {
      return h().playing;
    },
    play: () => h().play(),
    pause: () => h().pause(),
    scrub: (t) => h().scrub(t),
    setParam: (k, value) => h().setParam(k, value),
    curve(set) {
      const s = sampler(set);
      return {
        g1: Array.from(s.g1),
        normError: s.normError,
        runs: s.runs,
        clipRadius: s.clipRadius,
        maxChord: s.maxChord,
        line: Array.from(s.line),
        polygon: Array.from(s.polygon),
        control: Array.from(s.control),
        keyTimes: Array.from(s.keyTimes),
        omega: Array.from(s.omega),
      };
    },
    grid: () => Array.from(h().samplers[0]!.grid),
    gizmoPoint: (axis) => gizmoPoint(h(), axis),
  };
}
