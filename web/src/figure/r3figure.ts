/**
 * The R³ figure: one view, its panel, the basis / curvature / torsion plots and a message
 * area, mounted into any element. The app page, the teaching page and the embed mode all
 * mount this same component (with more or fewer controls). Data flows one way: UI event →
 * state → wasm samplers (one per parameter set) → typed-array views → three.js buffers and
 * plots; every state change is reported through `onChange` (the app writes it to the URL).
 */
import { loadShapeSplines, type Vec3 } from '../core/api';
import { errorMessage } from '../i18n/errors';
// The samplers' warnings in the page's language (installed into the core's samplers).
import '../i18n/warnings';
import { CurveSampler, type JointRecord } from '../core/sampler';
import type { FamilySpec, Registry, Scope } from '../families';
import { PRESETS, type PresetState } from '../presets';
import { R3View } from '../scene/r3view';
import type { GpuMemory } from '../scene/dispose';
import { globalParameter } from './globalParameter';
import {
  DEFAULT_CAMERA,
  MAX_SETS,
  SET_NAMES,
  defaultPoints,
  defaultSet,
  defaultStateFor,
  fitSet,
  quantize,
  quantize3,
  withPreset,
  type ParamSet,
  type ViewState,
} from '../state/schema';
import { Notices } from '../ui/notices';
import { addUndoButtons } from '../ui/undoButtons';
import { acceptStateFiles } from '../ui/fileDrop';
import { noticeText, type LinkNotice } from '../state/notice';
import { Panel } from '../ui/panel';
import { FrameTask } from '../ui/frameTask';
import { LinePlot, plotToSvg, type PlotSeries } from '../ui/plot';
import { sampledCsv } from '../export/csv';
import { download } from '../export/download';
import { MAX_IMPORT_BYTES, jsonToState, stateToJson } from '../export/json';
import { SET_COLORS, seriesColor } from '../ui/palette';
import { familyName, familySummary, presetLabel, t } from '../i18n';

const PLOT_SAMPLES = 256;
const URL_DEBOUNCE_MS = 250;
const NUDGE = 0.1;

const snap = (x: number): number => quantize(Math.round(x * 1000) / 1000);


/** Resamples a polygon to `count` points, uniformly along its vertex index (keeps its shape). */
export function resamplePolygon(points: readonly Vec3[], count: number): Vec3[] {
  if (points.length === count) return points.map((p) => [...p] as Vec3);
  if (points.length < 2) return defaultPoints(count);
  return Array.from({ length: count }, (_, j) => {
    const u = (j / (count - 1)) * (points.length - 1);
    const k = Math.min(points.length - 2, Math.floor(u));
    const f = u - k;
    const a = points[k]!;
    const b = points[k + 1]!;
    return quantize3([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])]);
  });
}

export interface R3Figure {
  state(): ViewState;
  /** Replaces the whole state (a pasted link, a preset). */
  setState(s: ViewState, frameCamera?: boolean): void;
  /** Sampled points of parameter set `set` (default A), f64 xyz. */
  sampledPoints(set?: number): number[];
  /** Shows a message in the figure's message area. */
  notify(message: string, kind?: 'error' | 'info' | 'warning'): void;
  /**
   * Sets one parameter of the active set as a slider would (for scripting, tests and the
   * benchmark): recomputes every curve, comb and plot at once; refused values are reverted
   * with a message.
   */
  setParam(scope: Scope, index: number, value: number): void;
  /** Draws now what an update scheduled for the next frame (the plots). */
  flush(): void;
  /**
   * Frees everything the figure holds — its wasm samplers, geometries, materials, renderer
   * and WebGL context, observers, listeners, pending frames and timers — and removes its DOM;
   * returns what the renderer still held once the scene was disposed (0 and 0: no leak).
   */
  destroy(): GpuMemory;
  /** Enables the panel's Undo and Redo buttons (when the figure has them). */
  showHistory(canUndo: boolean, canRedo: boolean): void;
  /** The WebGL views (each with a render-now, for a still image read in the same task). */
  readonly views: readonly { renderer: { domElement: HTMLCanvasElement }; renderNow(): void }[];
  view: R3View;
  samplers: CurveSampler[];
  registry: Registry;
  root: HTMLElement;
}

export interface R3FigureOptions {
  initial: ViewState;
  /** What was wrong with the link (or how an older one was read), shown at once in the page's language. */
  notices?: readonly LinkNotice[];
  /** 'full' panel, or only the listed controls (data-control ids, e.g. ['lambda', 'mu']). */
  controls?: 'full' | readonly string[];
  /** Which plots to show (default all). */
  plots?: readonly ('basis' | 'curvature' | 'torsion')[];
  /** Fit the camera to the polygon on mount (for states without a camera of their own). */
  frameCamera?: boolean;
  /** Called after every state change (debounce on the caller's side); `loaded`: a file was opened. */
  onChange?(s: ViewState, final: boolean, loaded?: boolean): void;
  /** Undo / redo (the Figure contract's history): with it the panel shows the two buttons. */
  history?: { undo(): void; redo(): void };
  /** The Share action (the app copies its URL); without it the Share button is hidden. */
  onShare?(): void;
  /** Receives the one-line description of the current family. */
  onSummary?(text: string): void;
  /** The "Embed this figure" action (the app shows the iframe snippet); hidden without it. */
  onEmbed?(): void;
}

/** Builds the figure's DOM inside `host` and returns its handle. */
export async function mountR3Figure(host: HTMLElement, opts: R3FigureOptions): Promise<R3Figure> {
  const ss = await loadShapeSplines();
  const registry = ss.registry;
  const root = document.createElement('div');
  root.className = 'figure r3-figure';
  const main = document.createElement('div');
  main.className = 'layout';
  const viewport = document.createElement('section');
  viewport.className = 'viewport';
  viewport.setAttribute('aria-label', t('figure.view'));
  const side = document.createElement('aside');
  side.className = 'side';
  side.setAttribute('aria-label', t('figure.side'));
  const panelHost = document.createElement('div');
  panelHost.className = 'panel';
  const plots = document.createElement('div');
  plots.className = 'plots';
  side.append(panelHost, plots);
  main.append(viewport, side);
  const messages = document.createElement('div');
  messages.className = 'messages';
  root.append(main, messages);
  host.appendChild(root);
  const notices = new Notices(messages);
  const legend = document.createElement('ol');
  legend.className = 'set-legend';
  legend.setAttribute('aria-label', t('figure.setsLegend'));
  viewport.appendChild(legend);

  let state = structuredClone(opts.initial);
  for (const n of opts.notices ?? []) notices.show(noticeText(n), n.kind, n.kind === 'info' ? 9000 : 0);

  const samplers: CurveSampler[] = [];
  const samplerFor = (i: number): CurveSampler => (samplers[i] ??= new CurveSampler());
  const family = (): FamilySpec => registry.familyOrDefault(state.family);
  const activeSet = (): ParamSet => state.sets[state.active]!;

  const view = new R3View(viewport, {
    onPointMove(i, p) {
      const q: Vec3 = [snap(p[0]), snap(p[1]), snap(p[2])];
      const old = state.points[i]!;
      state.points[i] = q;
      state.sets.forEach((_, k) => samplerFor(k).setPoint(i, q));
      if (!recompute()) {
        state.points[i] = old;
        state.sets.forEach((_, k) => samplerFor(k).setPoint(i, old));
        recompute();
      }
    },
    onPointCommit() {
      changed();
    },
    onPointSelect(i) {
      state.point = i;
      view.select(i);
      changed(); // the selection is part of the link (pt)
    },
    onCameraCommit(c) {
      state.camera = { position: quantize3(c.position), target: quantize3(c.target) };
      changed();
    },
    onJointSelect(i) {
      // A badge picks its joint for editing, when the family has per-joint parameters.
      if (registry.scoped(family(), state.degree, 'joint').length === 0 || i >= activeSet().joint.length) return;
      state.jointSel = i;
      state.allAtOnce = false;
      panel.sync(state);
      recompute();
      changed();
    },
  });

  /** Writes a parameter change; reverts it (and says why) when the core refuses it. */
  function setParam(scope: Scope, i: number, v: number, final: boolean): void {
    const set = activeSet();
    const before = structuredClone(set);
    const value = quantize(v);
    if (scope === 'global') set.global[i] = value;
    else {
      const lists = scope === 'segment' ? set.segment : set.joint;
      const sel = scope === 'segment' ? state.segmentSel : state.jointSel;
      lists.forEach((l, k) => {
        if (state.allAtOnce || k === sel) l[i] = value;
      });
    }
    pushSet(state.active);
    if (!recompute()) {
      state.sets[state.active] = before;
      pushSet(state.active);
      recompute();
      panel.sync(state);
    } else panel.showParam(scope, i, value);
    if (final) changed();
  }

  const panel = new Panel(panelHost, registry, {
    onFamily(id) {
      const f = registry.familyOrDefault(id);
      const next = defaultStateFor(registry, f);
      // Keep the polygon where the new family can use it.
      if (f.topology.kind === 'spline' && registry.validPointCount(f, next.degree, state.points.length, false)) {
        next.points = state.points;
        next.sets = [defaultSet(registry, f, next.degree, state.points.length, false)];
      } else if (f.topology.kind === 'single' && family().topology.kind === 'single') {
        next.points = resamplePolygon(state.points, next.points.length);
      }
      state = { ...next, camera: state.camera, display: state.display, samples: state.samples };
      load(false);
      changed();
    },
    onDegree(n) {
      const f = family();
      const count = registry.pointCount(f, n);
      const specs = registry.scoped(f, n, 'global');
      state.degree = n;
      state.points = f.topology.kind === 'single' ? resamplePolygon(state.points, count) : state.points;
      // Keep λ1..λk that still lie in the new degree's hard ranges.
      state.sets = state.sets.map((set) => ({
        ...defaultSet(registry, f, n, state.points.length, state.closed),
        global: specs.map((s, i) => {
          const v = set.global[i];
          return v !== undefined && v >= s.hardMin && v <= s.hardMax ? v : s.default;
        }),
      }));
      load(false);
      changed();
    },
    onClosed(closed) {
      const f = family();
      if (!registry.validPointCount(f, state.degree, state.points.length, closed)) {
        notices.show(t(closed ? 'figure.cannotClose' : 'figure.cannotOpen', { name: familyName(f), n: state.points.length }), 'error');
        panel.sync(state);
        return;
      }
      state.closed = closed;
      refit();
    },
    onParam: setParam,
    onSelect(kind, index) {
      if (kind === 'segment') state.segmentSel = index;
      else state.jointSel = index;
      panel.sync(state);
      recompute();
      changed();
    },
    onAllAtOnce(all) {
      state.allAtOnce = all;
      panel.sync(state);
      changed();
    },
    onActiveSet(i) {
      state.active = Math.min(state.sets.length - 1, Math.max(0, i));
      panel.sync(state);
      recompute();
      changed();
    },
    onAddSet() {
      if (state.sets.length >= MAX_SETS) return;
      state.sets.push(structuredClone(activeSet()));
      state.active = state.sets.length - 1;
      load(false);
      changed();
      notices.show(t('figure.addedSet', { name: SET_NAMES[state.active]! }), 'info');
    },
    onRemoveSet() {
      if (state.sets.length <= 1) return;
      state.sets.splice(state.active, 1);
      state.active = Math.max(0, state.active - 1);
      load(false);
      changed();
    },
    onSamples(n, final) {
      state.samples = Math.round(n);
      recompute();
      if (final) changed();
    },
    onDisplay(change, final) {
      state.display = { ...state.display, ...change };
      if (change.combScale !== undefined) state.display.combScale = quantize(change.combScale);
      recompute();
      if (final) changed();
    },
    onPointAction: editPoints,
    onPreset(id) {
      const p = PRESETS.find((x) => x.id === id);
      if (!p) return;
      applyPreset(p.state);
      notices.show(t('figure.preset', { label: presetLabel(p) }), 'info', undefined, 'preset');
    },
    onShare() {
      opts.onShare?.();
    },
    onExport(kind) {
      exportAs(kind);
    },
    onResetPoints() {
      state.points = defaultPoints(state.points.length, family().topology.kind === 'spline');
      load(false);
      changed();
    },
    onResetView() {
      view.setCamera(DEFAULT_CAMERA);
      view.frame(state.points);
      const c = view.cameraState();
      state.camera = { position: quantize3(c.position), target: quantize3(c.target) };
      changed();
    },
  });

  function applyPreset(p: PresetState): void {
    // A preset's own viewing direction, then the fit to its polygon (load).
    if (p.camera) view.setCamera(p.camera);
    state = withPreset(registry, state, p);
    load(true);
    changed();
  }

  /** Add, insert or delete control points of a spline polygon (by the family's step). */
  function editPoints(action: 'add' | 'insert' | 'delete'): void {
    const f = family();
    if (f.topology.kind !== 'spline') {
      notices.show(t('figure.exactPoints', { name: familyName(f), n: state.degree + 1 }), 'error');
      return;
    }
    const step = f.topology.step;
    const pts = state.points.map((p) => [...p] as Vec3);
    const at = state.point >= 0 && state.point < pts.length ? state.point : pts.length - 1;
    if (action === 'delete') {
      if (state.point < 0) {
        notices.show(t('figure.selectFirst'), 'error');
        return;
      }
      pts.splice(Math.min(at, pts.length - step), step);
    } else {
      const i = action === 'add' ? pts.length - 1 : at;
      const a = pts[i]!;
      const b = pts[i + 1];
      const fresh: Vec3[] = [];
      for (let k = 1; k <= step; k++) {
        if (b) {
          const f2 = k / (step + 1);
          fresh.push(quantize3([a[0] + f2 * (b[0] - a[0]), a[1] + f2 * (b[1] - a[1]), a[2] + f2 * (b[2] - a[2])]));
        } else {
          const prev = pts[i - 1] ?? [a[0] - 1, a[1], a[2]];
          fresh.push(quantize3([a[0] + k * (a[0] - prev[0]), a[1] + k * (a[1] - prev[1]), a[2] + k * (a[2] - prev[2])]));
        }
      }
      pts.splice(i + 1, 0, ...fresh);
    }
    if (!registry.validPointCount(f, state.degree, pts.length, state.closed)) {
      notices.show(t(state.closed ? 'figure.cannotUseClosed' : 'figure.cannotUse', { name: familyName(f), n: pts.length }), 'error');
      return;
    }
    state.points = pts;
    // Keep a selection so that repeated Delete / Insert keep working.
    state.point = action === 'delete' ? Math.min(at, pts.length - 1) : Math.min(pts.length - 1, at + (action === 'insert' ? 1 : 0));
    view.select(state.point);
    refit();
  }

  /** After a topology change: resize every set's per-segment / per-joint lists. */
  function refit(): void {
    const f = family();
    state.sets = state.sets.map((s) => fitSet(registry, f, state.degree, s, state.points.length, state.closed));
    const segs = state.sets[0]!.segment.length || 1;
    state.segmentSel = Math.min(state.segmentSel, segs - 1);
    state.jointSel = Math.min(state.jointSel, Math.max(0, state.sets[0]!.joint.length - 1));
    load(false);
    changed();
  }

  const basisPlot = new LinePlot(plots, t('figure.basisPlot'));
  const curvaturePlot = new LinePlot(plots, t('figure.curvaturePlot'));
  const torsionPlot = new LinePlot(plots, t('figure.torsionPlot'));
  let basisSeries: PlotSeries[] = [];
  let curvatureSeries: PlotSeries[] = [];
  let torsionSeries: PlotSeries[] = [];

  function pushSet(i: number): void {
    const s = samplerFor(i);
    const set = state.sets[i]!;
    s.setParams(set.global);
    s.setSegmentParams(set.segment);
    s.setJointParams(set.joint);
  }

  /** Pushes the whole state into the samplers, view and panel. */
  function load(frameCamera: boolean): void {
    try {
      state.sets.forEach((_, i) => {
        const s = samplerFor(i);
        s.setFamily(state.family, state.degree);
        s.setTopology(state.points.length, state.closed);
        s.setPoints(state.points);
        pushSet(i);
      });
    } catch (e) {
      notices.show(errorMessage(e), 'error');
      return;
    }
    const f = family();
    const functions = f.topology.kind === 'single' ? state.degree + 1 : f.topology.window;
    basisSeries = Array.from({ length: functions + 1 }, (_, i): PlotSeries => {
      const sum = i === functions;
      return {
        data: new Float32Array(0),
        offset: i * PLOT_SAMPLES,
        count: PLOT_SAMPLES,
        color: sum ? '#111827' : seriesColor(i),
        label: sum ? 'Σ bᵢ' : `b${i}`,
        dashed: sum,
        width: sum ? 2 : 1.6,
      };
    });
    curvatureSeries = state.sets.map((_, i) => ({
      data: new Float32Array(0),
      offset: 0,
      count: 0,
      color: SET_COLORS[i]!,
      label: state.sets.length > 1 ? t('figure.kappaSet', { name: SET_NAMES[i]! }) : 'κ',
    }));
    torsionSeries = state.sets.map((_, i) => ({
      data: new Float32Array(0),
      offset: 0,
      count: 0,
      color: SET_COLORS[i]!,
      label: state.sets.length > 1 ? t('figure.tauSet', { name: SET_NAMES[i]! }) : 'τ',
    }));
    opts.onSummary?.(t('app.summary', { name: familyName(f), section: f.section, summary: familySummary(f) }));
    view.setControlPoints(state.points);
    if (state.point >= state.points.length) state.point = -1;
    view.select(state.point);
    panel.sync(state);
    if (frameCamera) {
      view.frame(state.points);
      const c = view.cameraState();
      state.camera = { position: quantize3(c.position), target: quantize3(c.target) };
    }
    recompute();
  }

  /**
   * The basis, curvature and torsion plots of the current samples. Drawn once per frame
   * ([`FrameTask`]): an update computes the plots' data at once, the canvases are painted
   * with the next frame, however many updates came in between. The samplers' views are read
   * here, so they are current even if wasm memory grew since the update.
   */
  function drawPlots(): void {
    const active = samplers[state.active]!;
    const basis = active.basis;
    for (const s of basisSeries) s.data = basis;
    const title = family().topology.kind === 'spline' ? t('figure.basisTitleSegment', { n: state.segmentSel, name: SET_NAMES[state.active]! }) : t('figure.basisTitle');
    basisPlot.draw(basisSeries, { title, refs: [0, 1], include: [0, 1] });
    // The x axis: arc length s, or the curve's parameter — t of a single segment, the
    // global parameter u (over [0, Σ Δ_j]) of a spline.
    const overArc = state.display.plotX === 's';
    const spline = family().topology.kind === 'spline';
    const xOf = (i: number): ArrayLike<number> | undefined => (overArc ? samplers[i]!.arclen : spline ? samplesU(i) : undefined);
    const xLabel = overArc ? t('figure.arcLength') : spline ? t('figure.globalU') : 't';
    curvatureSeries.forEach((s, i) => {
      const sm = samplers[i]!;
      s.data = sm.curvature;
      s.count = sm.curvature.length;
      s.x = xOf(i);
    });
    curvaturePlot.draw(curvatureSeries, {
      title: t('figure.curvatureTitle', { max: active.maxCurvature.toPrecision(3) }),
      xLabel,
    });
    torsionSeries.forEach((s, i) => {
      const sm = samplers[i]!;
      s.data = sm.torsion;
      s.count = sm.curvature.length;
      s.x = xOf(i);
    });
    torsionPlot.draw(torsionSeries, { title: t('figure.torsionTitle'), xLabel });
  }

  /** Per set: the global parameter u of its samples, and what it was computed from. */
  const uCache: { key: string; u: Float32Array }[] = [];
  /** The global parameter u at every sample of set `i`'s spline (see `globalParameter`). */
  function samplesU(i: number): Float32Array {
    const sm = samplers[i]!;
    const segs = Math.max(1, sm.segmentCount);
    const per = Math.floor(sm.curvature.length / segs);
    const d = registry.scoped(family(), state.degree, 'segment').findIndex((p) => p.key === 'delta');
    const spans = Array.from({ length: segs }, (_, j) => (d >= 0 ? state.sets[i]!.segment[j]?.[d] : undefined) ?? 1);
    const key = `${per}/${spans.join(',')}`;
    const cached = uCache[i];
    if (cached?.key === key) return cached.u;
    const u = globalParameter(per, spans, cached?.u);
    uCache[i] = { key, u };
    return u;
  }
  const plotFrame = new FrameTask(drawPlots);

  /** Samples every set and redraws; false (with the error shown) when an input is invalid. */
  function recompute(): boolean {
    const comb = state.display.comb ? state.display.combScale : 0;
    for (let i = 0; i < state.sets.length; i++) {
      try {
        samplerFor(i).update(state.samples, PLOT_SAMPLES, state.segmentSel, comb);
      } catch (e) {
        notices.show(state.sets.length > 1 ? t('figure.setMessage', { name: SET_NAMES[i]!, message: errorMessage(e) }) : errorMessage(e), 'error');
        return false;
      }
    }
    view.setControlPoints(state.points);
    for (let i = 0; i < MAX_SETS; i++) view.setCurve(i, i < state.sets.length ? samplers[i]!.line : null);
    const active = samplers[state.active]!;
    const primary = samplers[0]!;
    view.setPolygon(primary.polygon);
    view.setNet(state.display.net ? active.net : null);
    view.setComb(state.display.comb ? active.comb : null);

    plotFrame.schedule();
    view.setJoints(jointMarkers(active.jointRecords));

    const warnings: string[] = [];
    state.sets.forEach((_, i) => {
      for (const w of samplers[i]!.warnings) warnings.push(state.sets.length > 1 ? t('figure.setMessage', { name: SET_NAMES[i]!, message: w }) : w);
    });
    if (active.undefinedCurvature > 0) {
      warnings.push(t('figure.degenerate', { n: active.undefinedCurvature }));
    }
    notices.setWarnings(warnings);
    drawLegend();
    const set = activeSet();
    const f = family();
    panel.markWarnings(
      { global: set.global, segment: set.segment[state.segmentSel] ?? [], joint: set.joint[state.jointSel] ?? [] },
      { global: registry.scoped(f, state.degree, 'global'), segment: registry.scoped(f, state.degree, 'segment'), joint: registry.scoped(f, state.degree, 'joint') },
    );
    return true;
  }

  /** Joint badges from the active set's joint analysis (CurveSampler.jointRecords). */
  function jointMarkers(joints: readonly JointRecord[]): { position: Vec3; badge: string; level: number; detail: string }[] {
    const e = (x: number): string => (x < 0 ? t('figure.undefined') : x.toExponential(1));
    const segments = Math.max(1, samplers[state.active]!.segmentCount);
    return joints.map((j) => ({
      position: j.position,
      badge: j.gLevel < 0 ? t('figure.jointBroken') : j.cLevel >= 1 ? `C${j.cLevel} G${j.gLevel}` : `G${j.gLevel}`,
      level: j.gLevel,
      detail: t('figure.jointDetail', {
        a: j.incoming,
        // The outgoing segment; a closed curve's last joint leads back to segment 0.
        b: (j.incoming + 1) % segments,
        gap: e(j.gap),
        angle: e(j.angle),
        kappa: e(j.curvatureVector),
        d1: e(j.d1),
        d2: e(j.d2),
      }),
    }));
  }

  /**
   * The overlay legend: one line per parameter set with its colour and its global,
   * per-segment and per-joint values (so that sets differing only at a joint are told apart).
   */
  let legendText = '';
  function drawLegend(): void {
    const f = family();
    const g = registry.scoped(f, state.degree, 'global');
    const sg = registry.scoped(f, state.degree, 'segment');
    const jt = registry.scoped(f, state.degree, 'joint');
    const describe = (set: ParamSet): string => {
      const parts = g.map((p, k) => `${p.label} = ${set.global[k]}`);
      // Per-segment and per-joint parameters: one value when all agree, else the list in order.
      const scoped = (specs: typeof sg, lists: readonly (readonly number[])[]): void => {
        if (lists.length === 0) return;
        specs.forEach((p, k) => {
          const v = lists.map((l) => l[k]!);
          parts.push(v.every((x) => x === v[0]) ? `${p.label} = ${v[0]}` : `${p.label} = (${v.join(', ')})`);
        });
      };
      scoped(sg, set.segment);
      scoped(jt, set.joint);
      return parts.join(', ');
    };
    const lines = state.sets.length > 1 ? state.sets.map((set, i) => `${SET_NAMES[i]}: ${describe(set)}`) : [];
    const text = lines.join('\n') + `|${state.active}`;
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

  /** Removes the figure's own listeners on destroy. */
  const listening = new AbortController();
  let destroyed = false;

  // Keyboard on the focused canvas: edit and nudge the selected control point.
  view.renderer.domElement.addEventListener('keydown', (e) => {
    const key = e.key;
    if (key === 'Delete' || key === 'Backspace') editPoints('delete');
    else if (key === 'Insert') editPoints('insert');
    else if (key === 'a' || key === 'A') editPoints('add');
    else if (key === 'Tab' && e.shiftKey === false && e.altKey) return;
    else if (key.startsWith('Arrow') || key === 'PageUp' || key === 'PageDown') {
      if (state.point < 0) {
        state.point = 0;
        view.select(0);
      }
      const d = e.shiftKey ? NUDGE / 10 : NUDGE;
      const p: [number, number, number] = [...state.points[state.point]!];
      if (key === 'ArrowLeft') p[0] -= d;
      if (key === 'ArrowRight') p[0] += d;
      if (key === 'ArrowUp') p[1] += d;
      if (key === 'ArrowDown') p[1] -= d;
      if (key === 'PageUp') p[2] += d;
      if (key === 'PageDown') p[2] -= d;
      view.setControlPoint(state.point, p);
      view.events.onPointMove(state.point, p);
      changed();
    } else if (key === 'n' || key === 'N') {
      state.point = (state.point + 1) % state.points.length;
      view.select(state.point);
      changed();
    } else return;
    e.preventDefault();
  }, { signal: listening.signal });

  /** Reports the state to the host (the app writes its URL from it). */
  function changed(final = true, loaded = false): void {
    opts.onChange?.(state, final, loaded);
  }

  // Export / import (JSON, CSV, PNG, SVG) and drag-and-drop of a state file.
  const fileInput = acceptStateFiles(root, notices, MAX_IMPORT_BYTES, importFile);

  async function importFile(file: File): Promise<void> {
    const text = await file.text();
    if (destroyed) return;
    const result = jsonToState(text, registry);
    if (!result.ok) {
      notices.show(t('figure.fileMessage', { file: file.name, message: result.error }), 'error');
      return;
    }
    for (const n of result.parsed.notices) notices.show(t('figure.fileMessage', { file: file.name, message: noticeText(n) }), n.kind, 0);
    state = result.parsed.state;
    view.setCamera(state.camera);
    load(false);
    changed(true, true);
    notices.show(t('figure.opened', { file: file.name }), 'info');
  }

  function exportAs(kind: 'json' | 'open' | 'csv' | 'png' | 'svg' | 'embed'): void {
    if (kind === 'json') download('shape-splines-state.json', stateToJson(state), 'application/json');
    else if (kind === 'open') fileInput.click();
    else if (kind === 'csv') download('shape-splines-samples.csv', sampledCsv(state, samplers), 'text/csv');
    else if (kind === 'png') {
      // Render and read back in the same task (the drawing buffer is not preserved).
      view.renderNow();
      view.renderer.domElement.toBlob((b) => (b ? download('shape-splines-view.png', b) : notices.show(t('figure.noCapture'), 'error')), 'image/png');
    } else if (kind === 'svg') {
      plotFrame.flush();
      const svgs = [basisPlot, curvaturePlot, torsionPlot].map((p) => plotToSvg(p));
      const doc = `<svg xmlns="http://www.w3.org/2000/svg" width="480" height="${240 * svgs.length}">\n${svgs.map((x, i) => x.replace('<svg ', `<svg y="${240 * i}" `)).join('\n')}\n</svg>\n`;
      download('shape-splines-plots.svg', doc, 'image/svg+xml');
    } else if (kind === 'embed') opts.onEmbed?.();
  }

  const undoButtons = opts.history ? addUndoButtons(panel.gui, opts.history) : undefined;
  panel.configure({ controls: opts.controls ?? 'full', share: opts.onShare !== undefined, embed: opts.onEmbed !== undefined });
  for (const [name, plot] of [['basis', basisPlot], ['curvature', curvaturePlot], ['torsion', torsionPlot]] as const) {
    plot.canvas.parentElement!.hidden = opts.plots !== undefined && !opts.plots.includes(name);
  }
  view.setCamera(state.camera);
  load(opts.frameCamera ?? false);
  changed();

  return {
    state: () => structuredClone(state),
    setState(s, frameCamera = false) {
      state = structuredClone(s);
      view.setCamera(state.camera);
      load(frameCamera);
    },
    sampledPoints: (set = 0) => Array.from(samplers[set]?.points ?? []),
    notify: (m, kind = 'info') => notices.show(m, kind),
    setParam(scope, index, value) {
      setParam(scope, index, value, false);
      // The slider shows what the set now holds (the value, or the old one if it was refused).
      const set = activeSet();
      const list = scope === 'global' ? set.global : scope === 'segment' ? set.segment[state.segmentSel] : set.joint[state.jointSel];
      if (list?.[index] !== undefined) panel.syncParam(scope, index, list[index]);
    },
    flush: () => plotFrame.flush(),
    showHistory: (canUndo, canRedo) => undoButtons?.show(canUndo, canRedo),
    destroy() {
      if (destroyed) return { geometries: 0, textures: 0 };
      destroyed = true;
      listening.abort();
      plotFrame.cancel();
      notices.dispose();
      for (const p of [basisPlot, curvaturePlot, torsionPlot]) p.dispose();
      panel.gui.destroy();
      const left = view.dispose();
      for (const sm of samplers.splice(0)) sm.free();
      root.remove();
      return left;
    },
    views: [view],
    view,
    samplers,
    registry,
    root,
  };
}
