/**
 * The S³ figure: the projected view of curves on S³, the orientation view (a rigid body turned
 * by q(t)), the panel, a plot of |ω(t)|, an analysis box and a message area, mounted into any
 * element. The app page mounts it with the full panel; the teaching page and the embed mode
 * can mount it with a preset and a reduced control list (same option and handle shape as
 * `mountR3Figure`). Data flows one way: UI event → state → wasm samplers (one per parameter
 * set) → typed-array views → three.js buffers, body, plot; every state change is reported
 * through `onChange` (the app writes it to the URL).
 *
 * Keyboard on the focused projection view: N selects the next point (Shift+N the previous; the
 * next keyframe while one is edited), the arrow keys and PageUp/PageDown turn the selected
 * point along the view's right, up and viewing directions on S³ (Shift: a tenth of the step),
 * A / Insert / Delete add, insert and delete spline points; a live region says what is selected. Exports and imports: `s3io.ts`.
 *
 * Invalid input (a parameter out of range, a zero quaternion) is refused with a message. Valid
 * points on which a curve is undefined — two of them antipodal, so that the great circle
 * through them is not determined — are kept: that curve is not drawn, a warning says why, the
 * points concerned are marked, everything else stays drawn, and the curve comes back as soon
 * as the points move apart.
 */
import { loadS3, type PlaneAngles, type S3Api, type S3ParamSpec, S3_KINDS } from '../core/s3api';
import { isCurveError } from '../core/errors';
import { errorMessage } from '../i18n/errors';
// The samplers' warnings in the page's language (installed into the core's samplers).
import '../i18n/warnings';
import { t, type UiKey } from '../i18n';
import { PROBE, S3CurveSampler } from '../core/s3sampler';
import { buildS3Presets, defaultS3State, s3Env, withS3Preset, type S3Preset } from '../presets_s3';
import { BodyView, LOOP_SECONDS, Player, prefersReducedMotion } from '../scene/body';
import { attachS3Io } from './s3io';
import { turnAlongView, turnKeepingHidden, type Vec3 } from './s3nudge';
import { brokenJoints } from './s3joints';
import { S3View } from '../scene/s3view';
import type { GpuMemory } from '../scene/dispose';
import { quantize, type CameraState } from '../state/schema';
import {
  POINT_COUNTS,
  S3_DEFAULT_CAMERA,
  S3_MAX_SETS,
  S3_SAMPLES,
  S3_SET_NAMES,
  fallbackPoints,
  fitS3Set,
  flatSet,
  isValidLabel,
  normalizeQuat,
  normalizedPole,
  zeroSet,
  type Quat4,
  type S3State,
} from '../state/s3';
import { Notices } from '../ui/notices';
import { addUndoButtons } from '../ui/undoButtons';
import { noticeText, type LinkNotice } from '../state/notice';
import { FrameTask } from '../ui/frameTask';
import { LinePlot, type PlotSeries } from '../ui/plot';
import { SET_COLORS } from '../ui/palette';
import { S3Panel, kindLabel } from '../ui/s3panel';

/** Drawn segments at most this long, points within this radius of the origin. */
export const S3_CLIP_RADIUS = 12;
export const S3_MAX_CHORD = 0.03;
const READOUT_MS = 120;
/** Keyboard turn of the selected point (radians on S³; Shift: a tenth). */
export const S3_KEY_STEP = 0.02;

export interface S3Figure {
  state(): S3State;
  /** Replaces the whole state (a pasted link, a preset). */
  setState(s: S3State, frameCamera?: boolean): void;
  /** Sampled quaternions q(t_k) (wxyz, f64) of parameter set `set` (default: the active set), at t_k = k/(samples − 1) of the domain. */
  sampledQuaternions(set?: number): number[];
  /** Keyframe times as fractions of the domain (spline: the chord-length knots t_i/t_m; otherwise i/n), active set. */
  keyframeTimes(): number[];
  /** The spline's knots t_0..t_m of the active set (empty for other kinds). */
  knots(): number[];
  /**
   * The orientation track of set `set` (default: the active set) as the player shows it, for
   * exporters (e.g. a glTF rotation channel — note glTF stores quaternions as xyzw): one loop
   * lasts `seconds` (6 s at speed 1); `times` (s) and `quaternions` (wxyz, continuous on S³:
   * no sign flips between samples) are the sampled curve; `keyTimes` (s) and `keyframes`
   * (wxyz, normalised) are its points (for a spline the data points, at their chord-length knots).
   */
  animation(set?: number): { seconds: number; times: number[]; quaternions: number[]; keyTimes: number[]; keyframes: number[] };
  /** The body's orientation [w, x, y, z]. */
  bodyQuaternion(): [number, number, number, number];
  play(): void;
  pause(): void;
  readonly playing: boolean;
  /** Moves the player to t ∈ [0, 1] (pauses, leaves keyframe editing). */
  scrub(t: number): void;
  /** Sets parameter k of the active set as its slider would (spline: of the selected segment, or all). */
  setParam(k: number, value: number): void;
  /** Draws now what an update scheduled for the next frame (the |ω| plot). */
  flush(): void;
  notify(message: string, kind?: 'error' | 'info' | 'warning'): void;
  /** Frees everything the figure holds (as `R3Figure.destroy`; both views' renderers summed). */
  destroy(): GpuMemory;
  /** Enables the panel's Undo and Redo buttons (when the figure has them). */
  showHistory(canUndo: boolean, canRedo: boolean): void;
  /** The WebGL views (projection, orientation), each with a render-now. */
  readonly views: readonly { renderer: { domElement: HTMLCanvasElement }; renderNow(): void }[];
  view: S3View;
  body: BodyView;
  samplers: S3CurveSampler[];
  api: S3Api;
  presets: readonly S3Preset[];
  root: HTMLElement;
}

export interface S3FigureOptions {
  initial: S3State;
  /** What was wrong with the link (or how an older one was read), shown at once in the page's language. */
  notices?: readonly LinkNotice[];
  /** 'full' panel, or only the listed controls (data-control ids, e.g. ['lambda1', 'proj', 'play', 't']). */
  controls?: 'full' | readonly string[];
  /** Which plots to show (default all). */
  plots?: readonly 'omega'[];
  /** Show the orientation view (default true). */
  body?: boolean;
  /** Fit the camera to the points on mount. */
  frameCamera?: boolean;
  /** Called after every state change (debounce on the caller's side); `loaded`: a file was opened. */
  onChange?(s: S3State, final: boolean, loaded?: boolean): void;
  /** Undo / redo (the Figure contract's history): with it the panel shows the two buttons. */
  history?: { undo(): void; redo(): void };
  /** The Share action; without it the Share button is hidden. */
  onShare?(): void;
  /** The Embed action (the app's Embed dialog); without it the Embed button is hidden. */
  onEmbed?(): void;
  /** Receives the one-line description of the current curve kind. */
  onSummary?(text: string): void;
}

const SUMMARIES: Record<S3State['kind'], UiKey> = {
  bezier: 's3.summary.bezier',
  spline: 's3.summary.spline',
  cumulative: 's3.summary.cumulative',
};

const quantizeCamera = (c: CameraState): CameraState => ({
  position: [quantize(c.position[0]), quantize(c.position[1]), quantize(c.position[2])],
  target: [quantize(c.target[0]), quantize(c.target[1]), quantize(c.target[2])],
});


/** Whether a sampler refused valid input because the curve is undefined on it (two points antipodal). */
const isUndefinedCurve = (e: unknown): boolean => isCurveError(e) && e.code === 'antipodal';

const e1 = (x: number): string => (x < 0 ? t('figure.undefined') : x === 0 ? '0' : x.toExponential(1));
const f3 = (x: number): string => (Math.abs(x) < 5e-4 ? '0.000' : x.toFixed(3));
const dot4 = (a: readonly number[], b: readonly number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
const NONE: readonly number[] = [];

/** Builds the figure's DOM inside `host` and returns its handle. */
/** A set's name in a legend: its letter, its label when that starts with the letter, else both (never "A: A"). */
export function setHead(letter: string, label: string): string {
  return label === letter ? letter : label.startsWith(letter) ? label : `${letter}: ${label}`;
}

export async function mountS3Figure(host: HTMLElement, opts: S3FigureOptions): Promise<S3Figure> {
  const api = await loadS3();
  const presets = buildS3Presets(api.examples);
  const root = document.createElement('div');
  root.className = 'figure s3-figure';
  const main = document.createElement('div');
  main.className = 'layout';
  const views = document.createElement('div');
  views.className = 's3-views';
  const viewport = document.createElement('section');
  viewport.className = 'viewport s3-viewport';
  viewport.setAttribute('aria-label', t('s3.figure.view'));
  const bodyport = document.createElement('section');
  bodyport.className = 'viewport body-viewport';
  bodyport.setAttribute('aria-label', t('s3.figure.bodyView'));
  bodyport.hidden = opts.body === false;
  views.append(viewport, bodyport);
  const side = document.createElement('aside');
  side.className = 'side';
  side.setAttribute('aria-label', t('figure.side'));
  const panelHost = document.createElement('div');
  panelHost.className = 'panel';
  const analysis = document.createElement('div');
  analysis.className = 's3-analysis';
  analysis.setAttribute('role', 'status');
  const plots = document.createElement('div');
  plots.className = 'plots';
  side.append(panelHost, analysis, plots);
  main.append(views, side);
  const messages = document.createElement('div');
  messages.className = 'messages';
  root.append(main, messages);
  host.appendChild(root);
  const notices = new Notices(messages);
  const legend = document.createElement('ol');
  legend.className = 'set-legend';
  legend.setAttribute('aria-label', t('figure.setsLegend'));
  viewport.appendChild(legend);
  const readout = document.createElement('div');
  readout.className = 'body-readout';
  readout.setAttribute('aria-live', 'off');
  const editHint = document.createElement('div');
  editHint.className = 'body-hint';
  bodyport.append(readout, editHint);
  const live = document.createElement('div');
  live.className = 's3-live';
  live.setAttribute('role', 'status');
  live.setAttribute('aria-live', 'polite');
  viewport.appendChild(live);

  let state: S3State = structuredClone(opts.initial);
  for (const n of opts.notices ?? []) notices.show(noticeText(n), n.kind, n.kind === 'info' ? 9000 : 0);
  const samplers: S3CurveSampler[] = [];
  const samplerFor = (i: number): S3CurveSampler => {
    let s = samplers[i];
    if (!s) {
      s = new S3CurveSampler();
      s.setClip(S3_CLIP_RADIUS, S3_MAX_CHORD);
      samplers[i] = s;
    }
    return s;
  };
  const active = (): S3CurveSampler => samplerFor(state.active);
  /** Per parameter set: why its curve is undefined for the current points ('' when it is drawn). */
  const undefinedWhy: string[] = [];
  const defined = (i: number): boolean => !undefinedWhy[i];
  /** The projected points as drawn (x, y, z, visible per point). */
  let shownControl: Float32Array<ArrayBufferLike> = new Float32Array(0);
  let gridOnly: S3CurveSampler | undefined;
  const names = (): string[] => state.points.map((_, i) => (state.kind === 'spline' ? `q${i}` : `P${i}`));
  const listSpecs = (): S3ParamSpec[] => api.params(state.kind, state.kind === 'spline' ? 2 : state.points.length);
  const rotated = (): boolean => state.rotation.some((a) => a !== 0);
  const radians = (): number[] => state.rotation.map((d) => (d * Math.PI) / 180);
  /** The pole of `stereo-pole` (−1 unless chosen). */
  const pole = (): Quat4 => state.pole ?? [-1, 0, 0, 0];

  const view = new S3View(viewport, {
    onPointSelect(i) {
      selectPoint(i);
      if (state.keyframe >= 0 && state.keyframe !== i) setKeyframe(i);
      else changed();
    },
    onPointMove(i, p) {
      const s0 = samplerFor(0);
      const old = state.points[i]!;
      if (!s0.movePoint(i, p[0], p[1], p[2])) return;
      const q = normalizeQuat(s0.point(i));
      if (!q) return;
      setPointEverywhere(i, q);
      if (!recompute()) {
        setPointEverywhere(i, old);
        recompute();
      }
      panel.showPoint(state, i);
    },
    onPointCommit() {
      changed();
    },
    onCameraCommit(c) {
      state.camera = quantizeCamera(c);
      changed();
    },
  });
  view.dragRadius = (i) => samplerFor(0).hiddenRadius(i);

  const body = new BodyView(bodyport, {
    onRotate(w, x, y, z) {
      const k = state.keyframe;
      if (k < 0) return;
      const old = state.points[k]!;
      // Orientation → point of S³: the representative nearest the old keyframe (q ≡ −q as a
      // rotation, but not as a point of the curve).
      const s = dot4([w, x, y, z], old) < 0 ? -1 : 1;
      const q = normalizeQuat([s * w, s * x, s * y, s * z]);
      if (!q) return;
      setPointEverywhere(k, q);
      if (!recompute(false)) {
        setPointEverywhere(k, old);
        recompute(false);
        body.setOrientation(...old);
      }
      panel.showPoint(state, k);
    },
    onRotateEnd() {
      updateBody();
      changed();
    },
    onCameraCommit(c) {
      state.bodyCamera = quantizeCamera(c);
      changed();
    },
  });

  let lastReadout = 0;
  const player = new Player((t) => {
    state.t = t;
    updateBody();
    const now = performance.now();
    if (now - lastReadout > 250) panel.showT(quantize(t));
  });
  player.speed = state.speed;
  player.t = state.t;

  function setPointEverywhere(i: number, q: Quat4): void {
    state.points[i] = q;
    state.sets.forEach((_, k) => samplerFor(k).setPoint(i, q));
  }

  function selectPoint(i: number): void {
    state.point = i;
    view.select(i);
    panel.showPoint(state, i);
    view.renderer.domElement.setAttribute('aria-label', t('s3.figure.canvasLabel', { name: names()[i] ?? '' }));
  }

  /** Says in the live region which point is selected and where it is. */
  function announce(i: number): void {
    const q = state.points[i];
    if (!q) return;
    live.textContent = t(state.keyframe === i ? 's3.figure.keyframeSelected' : 's3.figure.pointSelected', { name: names()[i]!, q: q.map(f3).join(', ') });
  }

  /** Writes one set's inputs into its sampler. */
  function pushSet(i: number): void {
    const s = samplerFor(i);
    s.configure(state.kind, state.points.length);
    s.setPoints(state.points);
    s.setParams(flatSet(state.sets[i]!));
    s.setTangentScale(state.tangentScale);
    s.setProjection(state.projection);
    s.setRotationAngles(radians());
    s.setPole(pole());
  }

  /** Pushes the whole state into the samplers, views and panel. */
  function load(frameCamera: boolean): boolean {
    try {
      state.sets.forEach((_, i) => pushSet(i));
    } catch (e) {
      notices.show(errorMessage(e), 'error');
      return false;
    }
    opts.onSummary?.(
      t('app.summary', { name: kindLabel(state.kind), section: S3_KINDS.find((k) => k.id === state.kind)!.section, summary: t(SUMMARIES[state.kind]) }),
    );
    panel.sync(state, listSpecs(), names());
    omegaSeries = state.sets.map((set, i) => ({
      data: new Float32Array(0),
      offset: 0,
      count: 0,
      color: SET_COLORS[i]!,
      label: state.sets.length > 1 ? `|ω|, ${setHead(S3_SET_NAMES[i]!, set.label)}` : '|ω|',
    }));
    const ok = recompute();
    if (frameCamera) {
      view.frame(shownControl, true);
      const c = view.cameraState();
      state.camera = quantizeCamera(c);
    }
    return ok;
  }

  const omegaPlot = new LinePlot(plots, t('s3.figure.omegaPlot'));
  omegaPlot.canvas.parentElement!.hidden = opts.plots !== undefined && !opts.plots.includes('omega');
  let omegaSeries: PlotSeries[] = [];

  /**
   * The |ω| plot of the current samples, drawn once per frame ([`FrameTask`]: an update
   * computes the data, the canvas is painted with the next frame). The samplers' views are
   * read here, so they are current even if wasm memory grew since the update.
   */
  function drawOmega(): void {
    const ok = defined(state.active);
    omegaSeries.forEach((s, i) => {
      const sm = samplers[i]!;
      s.data = sm.omega;
      s.count = defined(i) ? sm.omega.length : 0;
    });
    omegaPlot.draw(omegaSeries, { title: t('s3.figure.omegaTitle', { max: ok ? active().maxOmega.toPrecision(3) : t('figure.undefined') }) });
  }
  const omegaFrame = new FrameTask(drawOmega);

  /**
   * Samples every set and redraws; false (with the error shown) when an input is invalid. A set
   * whose curve is undefined on valid points is not an error: it is not drawn, and says why.
   */
  function recompute(moveBody = true): boolean {
    for (let i = 0; i < state.sets.length; i++) {
      try {
        samplerFor(i).update(state.samples);
        undefinedWhy[i] = '';
      } catch (e) {
        if (isUndefinedCurve(e)) {
          undefinedWhy[i] = errorMessage(e);
          continue;
        }
        notices.show(state.sets.length > 1 ? t('figure.setMessage', { name: S3_SET_NAMES[i]!, message: errorMessage(e) }) : errorMessage(e), 'error');
        return false;
      }
    }
    undefinedWhy.length = state.sets.length;
    const a = active();
    const ok = defined(state.active);
    // Points, polygon and grid are the same in every set's sampler: any set with a curve has them.
    const drawn = state.sets.findIndex((_, i) => defined(i));
    const shape = drawn >= 0 ? samplers[drawn]! : undefined;
    shownControl = shape ? shape.control : projectedPoints();
    for (let i = 0; i < S3_MAX_SETS; i++) view.setCurve(i, i < state.sets.length && defined(i) ? samplers[i]!.line : null, i === state.active);
    view.setPolygon(state.display.polygon && shape ? shape.polygon : null);
    view.setNet(state.display.net && ok ? a.net : null);
    view.setGrid(state.display.grid ? (shape ? shape.grid : bareGrid()) : null);
    view.setControlPoints(shownControl, names());
    const why = undefinedWhy.filter((w) => w);
    view.flagPoints(why.length > 0 ? antipodalPoints() : NONE);
    // From a chosen pole the axes are those after the pole's rotation: primed.
    view.setProjection(state.projection, rotated() || state.projection === 'stereo-pole');
    omegaFrame.schedule();
    const warnings: string[] = [];
    if (why.length === state.sets.length && why.every((w) => w === why[0])) warnings.push(t('s3.figure.undefinedCurve', { message: why[0]! }));
    else {
      undefinedWhy.forEach((w, i) => {
        if (w) warnings.push(t('figure.setMessage', { name: S3_SET_NAMES[i]!, message: t('s3.figure.undefinedCurve', { message: w }) }));
      });
    }
    state.sets.forEach((_, i) => {
      for (const w of samplers[i]!.warnings) warnings.push(state.sets.length > 1 ? t('figure.setMessage', { name: S3_SET_NAMES[i]!, message: w }) : w);
    });
    if (ok && state.kind === 'spline' && Array.from(a.g1).some((r) => r < 0)) {
      warnings.push(t('s3.figure.jointVanishes'));
    }
    if (ok && state.kind === 'spline') {
      const broken = brokenJoints(a.g1, state.sets[state.active]!.params);
      for (const cause of ['cusp', 'wrapped'] as const) {
        const at = broken.filter((b) => b.cause === cause);
        if (at.length === 0) continue;
        const angle = Math.max(...at.map((b) => b.angle));
        warnings.push(t(cause === 'cusp' ? 's3.figure.cusp' : 's3.figure.wrapped', { points: at.map((b) => `q${b.point}`).join(', '), angle: angle.toFixed(3) }));
      }
    }
    if (state.kind === 'cumulative' && state.projection === 'w0') {
      warnings.push(t('s3.figure.w0Cumulative'));
    }
    if (ok && a.runs > 1) warnings.push(t('s3.figure.pole', { n: a.runs }));
    notices.setWarnings(warnings);
    drawLegend();
    drawAnalysis();
    if (moveBody) updateBody();
    else {
      view.renderNow();
      body.requestRender();
    }
    return true;
  }

  /** The points projected as a sampler shows them (x, y, z, visible), when no set has a curve to sample. */
  function projectedPoints(): Float32Array {
    const out = new Float32Array(4 * state.points.length);
    const rotation = api.rotation(radians() as unknown as PlaneAngles);
    state.points.forEach((q, i) => {
      try {
        const p = api.project([q], state.projection, rotation, pole());
        if (Math.hypot(p[0]!, p[1]!, p[2]!) <= S3_CLIP_RADIUS) out.set([p[0]!, p[1]!, p[2]!, 1], 4 * i);
      } catch {
        // At the pole of the projection: not shown (as the samplers do).
      }
    });
    return out;
  }

  /** The reference grid when no set has a curve: from a sampler of a fixed curve that is always defined. */
  function bareGrid(): Float32Array {
    if (!gridOnly) {
      gridOnly = new S3CurveSampler();
      gridOnly.setClip(S3_CLIP_RADIUS, S3_MAX_CHORD);
      gridOnly.setPoints(fallbackPoints(4));
    }
    gridOnly.setProjection(state.projection);
    gridOnly.setRotationAngles(radians());
    gridOnly.setPole(pole());
    gridOnly.update(S3_SAMPLES.min);
    return gridOnly.grid;
  }

  /** Points antipodal to a neighbour (where a curve through them is undefined). */
  function antipodalPoints(): number[] {
    const out = new Set<number>();
    for (let i = 0; i + 1 < state.points.length; i++) {
      const p = state.points[i]!;
      const q = state.points[i + 1]!;
      if (dot4(p, q) < -(1 - 1e-12) * Math.hypot(...p) * Math.hypot(...q)) out.add(i).add(i + 1);
    }
    return [...out];
  }

  /**
   * Body, marker and readout from the keyframe being edited, or from q(t). Where the active
   * set's curve is undefined there is no q(t): the body stays, the marker is hidden.
   */
  function updateBody(): void {
    const probe = defined(state.active) ? active().probe(state.t) : undefined;
    const k = state.keyframe;
    if (k >= 0 && k < state.points.length) {
      const q = state.points[k]!;
      if (!body.isEditing || !gizmoDragging) body.setOrientation(...q);
      const c = shownControl;
      view.setMarker(c[4 * k] ?? 0, c[4 * k + 1] ?? 0, c[4 * k + 2] ?? 0, (c[4 * k + 3] ?? 0) > 0);
      editHint.textContent = t('s3.figure.editingKeyframe', { name: names()[k]! });
    } else if (probe) {
      body.setOrientation(probe[PROBE.w]!, probe[PROBE.x]!, probe[PROBE.y]!, probe[PROBE.z]!);
      view.setMarker(probe[PROBE.px]!, probe[PROBE.py]!, probe[PROBE.pz]!, probe[PROBE.visible]! > 0);
      editHint.textContent = '';
    } else {
      view.setMarker(0, 0, 0, false);
      editHint.textContent = '';
    }
    const now = performance.now();
    if (!player.playing || now - lastReadout > READOUT_MS) {
      lastReadout = now;
      readout.textContent = probe
        ? `t = ${state.t.toFixed(3)}   q(t) = (${f3(probe[PROBE.w]!)}, ${f3(probe[PROBE.x]!)}, ${f3(probe[PROBE.y]!)}, ${f3(probe[PROBE.z]!)})` +
          `   |ω| = ${probe[PROBE.omega]!.toPrecision(3)}`
        : `t = ${state.t.toFixed(3)}   q(t) ${t('figure.undefined')}`;
    }
    if (player.playing) {
      view.renderNow();
      body.renderNow();
    }
  }
  let gizmoDragging = false;
  body.gizmo.addEventListener('dragging-changed', (e) => (gizmoDragging = !!e.value));

  let legendText = '';
  function drawLegend(): void {
    const fmtList = (l: readonly number[]): string => `(${l.join(', ')})`;
    const describe = (i: number): string => {
      const set = state.sets[i]!;
      const letter = S3_SET_NAMES[i]!;
      const uniform = set.params.every((l) => l.every((v, k) => v === set.params[0]![k]));
      const values = `${state.kind === 'cumulative' ? '(λ, μ)' : 'λ'} = ${uniform ? fmtList(set.params[0]!) : t('s3.figure.perSegment')}`;
      const head = setHead(letter, set.label);
      return set.label.includes('=') || set.label.includes('per segment') || set.label.includes(t('s3.figure.perSegment')) ? head : `${head}: ${values}`;
    };
    const lines = state.sets.length > 1 ? state.sets.map((_, i) => describe(i)) : [];
    const text = `${lines.join('\n')}|${state.active}`;
    if (text === legendText) return;
    legendText = text;
    legend.replaceChildren(
      ...lines.map((line, i) => {
        const li = document.createElement('li');
        li.style.setProperty('--set-color', SET_COLORS[i]!);
        li.classList.toggle('active', i === state.active);
        li.textContent = line;
        return li;
      }),
    );
    legend.hidden = lines.length === 0;
  }

  function drawAnalysis(): void {
    const a = active();
    const rows: [string, string][] = [];
    if (!defined(state.active)) rows.push([t('s3.figure.drawn'), t('s3.figure.notDrawn')]);
    else {
      rows.push([t('s3.figure.normError'), t('s3.figure.normErrorValue', { err: a.normError.toExponential(1), n: state.samples, name: S3_SET_NAMES[state.active]! })]);
      if (state.kind === 'spline') {
        const g = Array.from(a.g1);
        rows.push([t('s3.figure.g1Residual'), g.length ? g.map(e1).join(', ') : t('s3.figure.noJoints')]);
        rows.push([t('s3.figure.knots'), Array.from(a.knots, (k) => k.toFixed(3)).join(', ')]);
      }
      rows.push([t('s3.figure.drawn'), a.runs > 1 ? t('s3.figure.pieces', { n: a.runs, r: S3_CLIP_RADIUS }) : t('s3.figure.onePiece')]);
    }
    analysis.replaceChildren(
      ...rows.map(([k, v]) => {
        const p = document.createElement('p');
        const b = document.createElement('b');
        b.textContent = `${k}: `;
        p.append(b, document.createTextNode(v));
        return p;
      }),
    );
  }

  /** Reports the state to the host. */
  function changed(final = true, loaded = false): void {
    // The selected point stays a point of the curve (the panel shows the last one when points go).
    state.point = Math.min(state.point, state.points.length - 1);
    opts.onChange?.(state, final, loaded);
  }

  function setPlaying(on: boolean): void {
    if (on) {
      if (state.keyframe >= 0) setKeyframe(-1, false);
      player.t = state.t;
      player.speed = state.speed;
      player.play();
    } else {
      player.pause();
      state.t = quantize(state.t);
      panel.showT(state.t);
    }
    state.play = on;
    panel.setPlaying(on);
  }

  function setKeyframe(i: number, report = true): void {
    state.keyframe = i;
    if (i >= 0) {
      if (player.playing) setPlaying(false);
      if (defined(state.active)) state.t = quantize(active().keyTimes[i] ?? 0);
      panel.showT(state.t);
      selectPoint(i);
    }
    body.setEditing(i >= 0);
    panel.sync(state, listSpecs(), names());
    updateBody();
    if (report) changed();
  }

  /** Points resampled to `count` along the control polygon (piecewise slerp by index). */
  function resample(points: readonly Quat4[], count: number): Quat4[] {
    if (points.length === count) return points.map((q) => [...q] as Quat4);
    if (points.length < 2) return fallbackPoints(count);
    try {
      return Array.from({ length: count }, (_, j) => {
        const u = (j / (count - 1)) * (points.length - 1);
        const k = Math.min(points.length - 2, Math.floor(u));
        const q = api.slerpPoints(points[k]!, points[k + 1]!, [u - k]);
        return normalizeQuat(q)!;
      });
    } catch {
      return fallbackPoints(count);
    }
  }

  function applyPreset(p: S3Preset): void {
    const next = withS3Preset(state, p.state);
    const before = state;
    state = next;
    if (p.state.camera) view.setCamera(state.camera);
    if (!load(!p.state.camera)) {
      state = before;
      load(false);
      return;
    }
    body.setEditing(false);
    changed();
    // One preset's note at a time (older messages are about the previous scene).
    notices.clear();
    notices.show(p.note, 'info', 9000);
  }

  /** Writes a parameter change of the active set; reverts it (and says why) when refused. */
  function setParam(k: number, v: number, final: boolean): void {
    const set = state.sets[state.active]!;
    const before = structuredClone(set);
    const value = quantize(v);
    set.params.forEach((l, i) => {
      if (state.kind !== 'spline' || state.allAtOnce || i === state.segmentSel) l[k] = value;
    });
    active().setParams(flatSet(set));
    if (!recompute()) {
      state.sets[state.active] = before;
      active().setParams(flatSet(before));
      recompute();
      panel.sync(state, listSpecs(), names());
    } else panel.syncParams(state, listSpecs());
    if (final) changed();
  }

  /** Changes the spline's data points (add / insert / delete), keeping the per-segment lists aligned. */
  function editPoints(action: 'add' | 'insert' | 'delete'): void {
    if (state.kind !== 'spline') {
      notices.show(t('s3.figure.onlySpline'), 'error');
      return;
    }
    const pts = state.points.map((q) => [...q] as Quat4);
    const sets = structuredClone(state.sets);
    const m = pts.length - 1;
    const sel = Math.min(panel.selectedPoint, m);
    if (action === 'delete') {
      if (pts.length <= POINT_COUNTS.spline.min) {
        notices.show(t('s3.figure.minPoints'), 'error');
        return;
      }
      pts.splice(sel, 1);
      // Segment sel (sel − 1 for the last point) goes: its neighbour now spans the gap.
      for (const s of sets) s.params.splice(Math.min(sel, s.params.length - 1), 1);
    } else {
      if (pts.length >= POINT_COUNTS.spline.max) {
        notices.show(t('s3.figure.maxPoints', { n: POINT_COUNTS.spline.max }), 'error');
        return;
      }
      const i = action === 'add' || sel === m ? m : sel;
      try {
        // Insert: the arc midpoint to the next point; add: continue the last arc by half its length.
        const q = action === 'insert' && i < m ? api.slerpPoints(pts[i]!, pts[i + 1]!, [0.5]) : api.slerpPoints(pts[m - 1]!, pts[m]!, [1.5]);
        pts.splice(i + 1, 0, normalizeQuat(q)!);
      } catch (e) {
        notices.show(errorMessage(e), 'error');
        return;
      }
      // The new segment copies the parameters of the one it splits (or of the last one).
      for (const s of sets) {
        const j = Math.min(i, s.params.length - 1);
        s.params.splice(j + 1, 0, [...s.params[j]!]);
      }
    }
    const before = structuredClone(state);
    state.points = pts;
    state.sets = sets.map((s) => fitS3Set('spline', pts.length, s));
    state.segmentSel = Math.min(state.segmentSel, pts.length - 2);
    state.keyframe = Math.min(state.keyframe, pts.length - 1);
    if (!load(false)) {
      state = before;
      load(false);
      return;
    }
    const nextSel = action === 'delete' ? Math.min(sel, pts.length - 1) : action === 'add' ? pts.length - 1 : sel + 1;
    selectPoint(nextSel);
    changed();
  }

  const panel = new S3Panel(panelHost, presets, {
    onKind(kind) {
      const range = POINT_COUNTS[kind];
      const count = Math.min(range.max, Math.max(range.min, state.points.length));
      const points = resample(state.points, count);
      const before = state;
      state = { ...state, kind, points, sets: [zeroSet(kind, count)], active: 0, segmentSel: 0, keyframe: -1 };
      if (!load(false)) {
        state = before;
        load(false);
      }
      body.setEditing(false);
      changed();
    },
    onDegree(n) {
      if (state.kind !== 'bezier') return;
      const points = resample(state.points, n + 1);
      const specs = api.params('bezier', n + 1);
      const before = state;
      state = {
        ...state,
        points,
        sets: state.sets.map((s) => {
          const f = fitS3Set('bezier', n + 1, s);
          f.params[0] = f.params[0]!.map((v, k) => (v >= specs[k]!.hardMin && v <= specs[k]!.hardMax ? v : 0));
          return f;
        }),
        keyframe: -1,
      };
      if (!load(false)) {
        state = before;
        load(false);
      }
      body.setEditing(false);
      changed();
    },
    onPreset(id) {
      const p = presets.find((x) => x.id === id);
      if (p) applyPreset(p);
    },
    onProjection(id) {
      state.projection = id;
      state.sets.forEach((_, i) => samplerFor(i).setProjection(id));
      recompute();
      // The same points land elsewhere in another projection: framed again (same direction).
      view.frame(shownControl);
      state.camera = quantizeCamera(view.cameraState());
      changed();
    },
    onRotation(plane, degrees, final) {
      state.rotation[plane] = quantize(degrees);
      state.sets.forEach((_, i) => samplerFor(i).setRotationAngles(radians()));
      recompute();
      if (final) changed();
    },
    onPole(c, value) {
      const q: number[] = [...pole()];
      q[c] = value;
      setPole(normalizedPole(q));
    },
    onPoleFromPoint() {
      setPole(normalizedPole(state.points[panel.selectedPoint] ?? []));
    },
    onResetRotation() {
      state.rotation = [0, 0, 0, 0, 0, 0];
      state.sets.forEach((_, i) => samplerFor(i).setRotationAngles(radians()));
      panel.sync(state, listSpecs(), names());
      recompute();
      changed();
    },
    onDisplay(change) {
      state.display = { ...state.display, ...change };
      recompute();
      changed();
    },
    onSamples(n, final) {
      state.samples = Math.round(n);
      recompute();
      if (final) changed();
    },
    onParam: setParam,
    onTangentScale(s, final) {
      const before = state.tangentScale;
      state.tangentScale = quantize(s);
      try {
        state.sets.forEach((_, i) => samplerFor(i).setTangentScale(state.tangentScale));
      } catch (e) {
        notices.show(errorMessage(e), 'error');
      }
      if (!recompute()) {
        state.tangentScale = before;
        state.sets.forEach((_, i) => samplerFor(i).setTangentScale(before));
        recompute();
        panel.sync(state, listSpecs(), names());
      }
      if (final) changed();
    },
    onSegment(i) {
      state.segmentSel = i;
      panel.sync(state, listSpecs(), names());
      changed();
    },
    onAllAtOnce(all) {
      state.allAtOnce = all;
      panel.sync(state, listSpecs(), names());
      changed();
    },
    onActiveSet(i) {
      state.active = Math.min(state.sets.length - 1, Math.max(0, i));
      panel.sync(state, listSpecs(), names());
      recompute();
      changed();
    },
    onLabel(text) {
      const set = state.sets[state.active]!;
      if (!isValidLabel(text)) {
        notices.show(t('s3.figure.badLabel'), 'error');
      } else set.label = text;
      panel.sync(state, listSpecs(), names());
      drawLegend();
      changed();
    },
    onAddSet() {
      if (state.sets.length >= S3_MAX_SETS) return;
      const copy = structuredClone(state.sets[state.active]!);
      copy.label = S3_SET_NAMES[state.sets.length]!;
      state.sets.push(copy);
      state.active = state.sets.length - 1;
      load(false);
      changed();
      notices.show(t('figure.addedSet', { name: S3_SET_NAMES[state.active]! }), 'info');
    },
    onRemoveSet() {
      if (state.sets.length <= 1) return;
      state.sets.splice(state.active, 1);
      state.active = Math.max(0, state.active - 1);
      load(false);
      changed();
    },
    onPointSelect(i) {
      selectPoint(i);
      announce(i);
      changed();
    },
    onPointComponent(c, value) {
      const i = panel.selectedPoint;
      const old = state.points[i]!;
      const q = [...old];
      q[c] = value;
      const n = normalizeQuat(q);
      if (!n) {
        notices.show(t('s3.figure.zeroQuat'), 'error');
      } else {
        setPointEverywhere(i, n);
        if (!recompute()) {
          setPointEverywhere(i, old);
          recompute();
        } else changed();
      }
      panel.showPoint(state, i);
    },
    onPointAction: editPoints,
    onPlay() {
      setPlaying(!player.playing);
      changed();
    },
    onScrub(t, final) {
      if (player.playing) setPlaying(false);
      if (state.keyframe >= 0) setKeyframe(-1, false);
      state.t = quantize(t);
      updateBody();
      if (final) changed();
    },
    onSpeed(v, final) {
      state.speed = quantize(v);
      player.speed = state.speed;
      if (final) changed();
    },
    onKeyframe(i) {
      setKeyframe(i);
    },
    onShare() {
      opts.onShare?.();
    },
    onEmbed() {
      opts.onEmbed?.();
    },
    onExport(kind) {
      if (kind === 'glb' && !defined(state.active)) {
        notices.show(t('s3.figure.undefinedCurve', { message: undefinedWhy[state.active]! }), 'error');
        return;
      }
      exportAs(kind);
    },
    onResetView() {
      view.setCamera(S3_DEFAULT_CAMERA);
      view.frame(shownControl);
      const c = view.cameraState();
      state.camera = quantizeCamera(c);
      changed();
    },
  });
  const undoButtons = opts.history ? addUndoButtons(panel.gui, opts.history) : undefined;
  panel.configure({ controls: opts.controls ?? 'full', share: opts.onShare !== undefined, embed: opts.onEmbed !== undefined });

  /**
   * Starts from `s` (the link's state); when it cannot be drawn, the default scene — or, with
   * `keep`, the state before (and false is returned).
   */
  function start(s: S3State, frameCamera: boolean, keep = false): boolean {
    player.pause();
    const before = state;
    state = structuredClone(s);
    view.setCamera(state.camera);
    body.setCamera(state.bodyCamera);
    let ok = true;
    if (!load(frameCamera)) {
      ok = false;
      if (keep) state = before;
      else {
        notices.show(t('s3.figure.fallback'), 'error', 0);
        state = defaultS3State(presets);
      }
      view.setCamera(state.camera);
      body.setCamera(state.bodyCamera);
      load(!keep);
    }
    body.setEditing(state.keyframe >= 0);
    selectPoint(state.keyframe >= 0 ? state.keyframe : Math.min(state.point, state.points.length - 1));
    const wantPlay = state.play && state.keyframe < 0;
    if (wantPlay && prefersReducedMotion()) {
      notices.show(t('s3.figure.reducedMotion'), 'info', 8000);
      state.play = false;
    }
    setPlaying(state.play && state.keyframe < 0);
    updateBody();
    return ok;
  }

  /** Removes the figure's own listeners on destroy. */
  const listening = new AbortController();
  let destroyed = false;

  // Keyboard on the focused projection view: select, and turn the selected point on S³.
  view.renderer.domElement.addEventListener('keydown', (e) => {
    const key = e.key;
    const count = state.points.length;
    const sel = Math.min(panel.selectedPoint, count - 1);
    if (key === 'Delete' || key === 'Backspace') editPoints('delete');
    else if (key === 'Insert') editPoints('insert');
    else if (key === 'a' || key === 'A') editPoints('add');
    else if (key === 'n' || key === 'N') {
      const next = (sel + (e.shiftKey ? count - 1 : 1)) % count;
      if (state.keyframe >= 0) setKeyframe(next);
      else {
        selectPoint(next);
        changed();
      }
      announce(next);
    } else if (key.startsWith('Arrow') || key === 'PageUp' || key === 'PageDown') {
      // The camera's right (x), up (y) and towards-the-viewer (z) axes.
      const m = view.camera.matrixWorld.elements;
      const axis = key === 'ArrowLeft' || key === 'ArrowRight' ? 0 : key === 'ArrowUp' || key === 'ArrowDown' ? 1 : 2;
      const sign = key === 'ArrowLeft' || key === 'ArrowDown' || key === 'PageDown' ? -1 : 1;
      const dir: Vec3 = [sign * m[4 * axis]!, sign * m[4 * axis + 1]!, sign * m[4 * axis + 2]!];
      nudge(sel, dir, e.shiftKey ? S3_KEY_STEP / 10 : S3_KEY_STEP);
    } else return;
    e.preventDefault();
  }, { signal: listening.signal });

  /** Makes `p` the pole of `stereo-pole` (refused, with a message, when undefined: a zero quaternion). */
  function setPole(p: Quat4 | undefined): void {
    if (!p) notices.show(t('s3.figure.zeroPole'), 'error');
    else {
      state.pole = p;
      state.sets.forEach((_, i) => samplerFor(i).setPole(p));
      recompute();
      changed();
    }
    panel.sync(state, listSpecs(), names());
  }

  /** Turns point i by `angle` along the view direction `dir` (see s3nudge.ts); refused moves keep the point. */
  function nudge(i: number, dir: Vec3, angle: number): void {
    const old = state.points[i]!;
    const rotation = api.rotation(radians() as unknown as PlaneAngles);
    let q: Quat4 | undefined;
    try {
      // The w = 0 view keeps the hidden coordinate (as its drag does); the others turn freely.
      const turned =
        state.projection === 'w0'
          ? turnKeepingHidden(old, dir, angle, rotation)
          : turnAlongView(old, dir, angle, (x) => {
              const p = api.project([x as Quat4], state.projection, rotation, pole());
              return [p[0]!, p[1]!, p[2]!];
            });
      q = turned && normalizeQuat(turned);
    } catch (e) {
      notices.show(errorMessage(e), 'error');
      return;
    }
    if (!q) {
      live.textContent = t('s3.figure.cannotTurn', { name: names()[i]! });
      return;
    }
    selectPoint(i);
    setPointEverywhere(i, q);
    if (!recompute()) {
      setPointEverywhere(i, old);
      recompute();
    } else changed();
    panel.showPoint(state, i);
    announce(i);
  }

  const exportAs = attachS3Io({
    root,
    api,
    env: s3Env(api, presets),
    notices,
    state: () => state,
    samplers,
    defined,
    views: [view, body],
    body: body.body,
    animation: () => handle.animation(),
    omegaPlot,
    flushPlot: () => omegaFrame.flush(),
    importState(s) {
      if (destroyed) return false;
      if (!start(s, false, true)) return false;
      changed(true, true);
      return true;
    },
  });

  start(state, opts.frameCamera ?? false);
  view.renderer.domElement.setAttribute('aria-label', t('s3.figure.canvasLabel', { name: names()[panel.selectedPoint] ?? '' }));
  changed();

  const handle: S3Figure = {
    state: () => structuredClone(state),
    setState(s, frameCamera = false) {
      start(s, frameCamera);
    },
    sampledQuaternions: (set = state.active) => (set < state.sets.length && defined(set) ? Array.from(samplers[set]?.quats ?? []) : []),
    animation(set = state.active) {
      const i = Math.min(set, state.sets.length - 1);
      const sm = samplers[i]!;
      const seconds = LOOP_SECONDS / state.speed;
      // An undefined curve has no track (its sampler still holds the last curve's).
      const n = defined(i) ? sm.quats.length / 4 : 0;
      return {
        seconds,
        times: Array.from({ length: n }, (_, k) => (n > 1 ? (seconds * k) / (n - 1) : 0)),
        quaternions: n > 0 ? Array.from(sm.quats) : [],
        keyTimes: n > 0 ? Array.from(sm.keyTimes, (f) => f * seconds) : [],
        keyframes: state.points.flatMap((q) => normalizeQuat(q) ?? q),
      };
    },
    keyframeTimes: () => (defined(state.active) ? Array.from(active().keyTimes) : []),
    knots: () => (defined(state.active) ? Array.from(active().knots) : []),
    bodyQuaternion: () => body.orientation(),
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    get playing() {
      return player.playing;
    },
    scrub(t) {
      if (player.playing) setPlaying(false);
      if (state.keyframe >= 0) setKeyframe(-1, false);
      state.t = quantize(Math.min(1, Math.max(0, t)));
      panel.showT(state.t);
      updateBody();
      changed();
    },
    setParam: (k, v) => setParam(k, v, true),
    flush: () => omegaFrame.flush(),
    notify: (m, kind = 'info') => notices.show(m, kind),
    showHistory: (canUndo, canRedo) => undoButtons?.show(canUndo, canRedo),
    destroy() {
      if (destroyed) return { geometries: 0, textures: 0 };
      destroyed = true;
      listening.abort();
      player.pause();
      omegaFrame.cancel();
      notices.dispose();
      omegaPlot.dispose();
      panel.gui.destroy();
      const a = view.dispose();
      const b = body.dispose();
      for (const sm of samplers.splice(0)) sm.free();
      gridOnly?.free();
      gridOnly = undefined;
      root.remove();
      return { geometries: a.geometries + b.geometries, textures: a.textures + b.textures };
    },
    views: [view, body],
    view,
    body,
    samplers,
    api,
    presets,
    root,
  };
  return handle;
}

