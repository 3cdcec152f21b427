/**
 * The app page: one R³ view, the panel, the basis and curvature plots, the message area, and
 * the URL state. Data flows one way: UI event → state → wasm sampler → typed-array views →
 * three.js buffers and plots; the URL is written from the state (debounced `replaceState`)
 * and read at load and when the user edits the hash.
 */
import { isCurveError, loadShapeSplines, type Vec3 } from '../core/api';
import { CurveSampler } from '../core/sampler';
import type { Registry } from '../families';
import { PRESETS } from '../presets';
import { R3View } from '../scene/r3view';
import {
  DEFAULT_CAMERA,
  defaultParams,
  defaultPoints,
  quantize,
  quantize3,
  type ViewState,
} from '../state/schema';
import { hashToState, stateToHash } from '../state/url';
import { Notices } from '../ui/notices';
import { Panel } from '../ui/panel';
import { LinePlot, type PlotSeries } from '../ui/plot';
import { CURVE_COLOR, seriesColor } from '../ui/palette';

const PLOT_SAMPLES = 256;
const URL_DEBOUNCE_MS = 250;

/** Resamples a polygon to `count` points, uniformly along its vertex index (degree changes keep its shape). */
function resamplePolygon(points: readonly Vec3[], count: number): Vec3[] {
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

const snap = (x: number): number => quantize(Math.round(x * 1000) / 1000);

function message(e: unknown): string {
  if (isCurveError(e)) return e.message;
  return e instanceof Error ? e.message : String(e);
}

export interface AppHandle {
  state(): ViewState;
  sampledPoints(): number[];
  view: R3View;
  sampler: CurveSampler;
  registry: Registry;
}

export async function mountApp(root: HTMLElement): Promise<AppHandle> {
  const ss = await loadShapeSplines();
  const registry = ss.registry;
  const viewport = root.querySelector<HTMLElement>('#viewport')!;
  const side = root.querySelector<HTMLElement>('#side')!;
  const notices = new Notices(root.querySelector<HTMLElement>('#messages')!);
  const summary = root.querySelector<HTMLElement>('#summary')!;

  const parsed = hashToState(location.hash, registry);
  let state = parsed.state;
  for (const n of parsed.notices) notices.show(n, 'warning', 0);

  const sampler = new CurveSampler();
  const view = new R3View(viewport, {
    onPointMove(i, p) {
      const q: Vec3 = [snap(p[0]), snap(p[1]), snap(p[2])];
      const old = state.points[i]!;
      state.points[i] = q;
      sampler.setPoint(i, q);
      if (!recompute()) {
        state.points[i] = old;
        sampler.setPoint(i, old);
      }
    },
    onPointCommit() {
      scheduleUrl();
    },
    onCameraCommit(c) {
      state.camera = { position: quantize3(c.position), target: quantize3(c.target) };
      scheduleUrl();
    },
  });

  const panel = new Panel(side.querySelector<HTMLElement>('#panel')!, registry, {
    onFamily(id) {
      const family = registry.familyOrDefault(id);
      const degree = family.defaultDegree;
      setConfig({ family: family.id, degree, params: defaultParams(registry, family, degree) });
    },
    onDegree(n) {
      const family = registry.familyOrDefault(state.family);
      setConfig({ family: family.id, degree: n, params: resizeParams(family.id, n) });
    },
    onParam(i, v, final) {
      const old = state.params[i]!;
      state.params[i] = quantize(v);
      sampler.setParam(i, state.params[i]!);
      if (!recompute()) {
        state.params[i] = old;
        sampler.setParam(i, old);
        recompute();
        panel.sync(state);
      }
      if (final) scheduleUrl();
    },
    onSamples(n, final) {
      state.samples = Math.round(n);
      recompute();
      if (final) scheduleUrl();
    },
    onPreset(id) {
      const p = PRESETS.find((x) => x.id === id);
      if (!p) return;
      state = { ...state, ...structuredClone(p.state), points: p.state.points.map((q) => [...q] as Vec3) };
      load(true);
      notices.show(`Preset: ${p.label}`, 'info');
    },
    onShare() {
      writeUrl();
      const link = location.href;
      const done = (): void => notices.show('Link copied to the clipboard.', 'info');
      const manual = (): void => notices.show(`Copy this link: ${link}`, 'info', 15000);
      if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(done, manual);
      else manual();
    },
    onResetPoints() {
      state.points = defaultPoints(state.points.length);
      load(false);
      scheduleUrl();
    },
    onResetView() {
      state.camera = structuredClone(DEFAULT_CAMERA);
      view.setCamera(state.camera);
      view.frame(state.points);
      state.camera = { position: quantize3(view.cameraState().position), target: quantize3(view.cameraState().target) };
      scheduleUrl();
    },
  });

  const plots = side.querySelector<HTMLElement>('#plots')!;
  const basisPlot = new LinePlot(plots, 'Basis functions over t from 0 to 1, and their sum');
  const curvaturePlot = new LinePlot(plots, 'Curvature of the curve over t');
  let basisSeries: PlotSeries[] = [];
  const curvatureSeries: PlotSeries[] = [
    { data: new Float32Array(0), offset: 0, count: 0, color: CURVE_COLOR, label: 'κ(t)' },
  ];

  function resizeParams(familyId: string, n: number): number[] {
    const family = registry.familyOrDefault(familyId);
    const specs = registry.params(family, n);
    // Keep λ1..λk that still lie in the new degree's hard ranges.
    return specs.map((s, i) => {
      const v = state.params[i];
      return v !== undefined && v >= s.hardMin && v <= s.hardMax ? v : s.default;
    });
  }

  function setConfig(c: Pick<ViewState, 'family' | 'degree' | 'params'>): void {
    const count = registry.pointCount(registry.familyOrDefault(c.family), c.degree);
    state = { ...state, ...c, points: resamplePolygon(state.points, count) };
    load(false);
    scheduleUrl();
  }

  /** Pushes the whole state into the sampler, view and panel. */
  function load(frameCamera: boolean): void {
    try {
      sampler.setFamily(state.family, state.degree);
    } catch (e) {
      notices.show(message(e), 'error');
      return;
    }
    sampler.setPoints(state.points);
    sampler.setParams(state.params);
    const family = registry.familyOrDefault(state.family);
    basisSeries = Array.from({ length: state.degree + 2 }, (_, i): PlotSeries => {
      const sum = i === state.degree + 1;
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
    summary.textContent = `${family.name} — thesis §${family.section}. ${family.summary}`;
    view.setControlPoints(state.points);
    panel.sync(state);
    if (frameCamera) view.frame(state.points);
    recompute();
  }

  let lastWarningMask = -1;
  let wasDegenerate = false;
  /** Samples the curve and redraws; false (with the error shown) when the input is invalid. */
  function recompute(): boolean {
    try {
      sampler.update(state.samples, PLOT_SAMPLES);
    } catch (e) {
      notices.show(message(e), 'error');
      return false;
    }
    view.setControlPoints(state.points);
    view.setCurve(sampler.line, sampler.polygon);
    const basis = sampler.basis;
    for (const s of basisSeries) s.data = basis;
    basisPlot.draw(basisSeries, { title: 'Basis functions bᵢ(t) and Σ bᵢ', refs: [0, 1], include: [0, 1] });
    const c = curvatureSeries[0]!;
    c.data = sampler.curvature;
    c.count = state.samples;
    curvaturePlot.draw(curvatureSeries, { title: `Curvature κ(t)   max ${sampler.maxCurvature.toPrecision(3)}` });
    const mask = sampler.warningMask;
    const degenerate = sampler.undefinedCurvature > 0;
    if (mask !== lastWarningMask || mask !== 0 || degenerate || wasDegenerate) {
      wasDegenerate = degenerate;
      // Messages carry the current values: refresh them while a slider moves beyond range.
      const warnings = mask ? sampler.currentWarnings() : [];
      if (degenerate) {
        warnings.push(`The curve is degenerate at ${sampler.undefinedCurvature} of ${state.samples} samples (r′ = 0): curvature is undefined there and shown as 0.`);
      }
      notices.setWarnings(warnings);
      panel.markWarnings(mask);
      lastWarningMask = mask;
    }
    return true;
  }

  let urlTimer = 0;
  function writeUrl(): void {
    clearTimeout(urlTimer);
    urlTimer = 0;
    const hash = `#${stateToHash(state)}`;
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }
  function scheduleUrl(): void {
    clearTimeout(urlTimer);
    urlTimer = window.setTimeout(writeUrl, URL_DEBOUNCE_MS);
  }

  // A hash edited by hand (or a pasted link) is read like a fresh load.
  window.addEventListener('hashchange', () => {
    if (location.hash === `#${stateToHash(state)}`) return;
    const p = hashToState(location.hash, registry);
    state = p.state;
    for (const n of p.notices) notices.show(n, 'warning', 0);
    load(false);
    view.setCamera(state.camera);
  });

  view.setCamera(state.camera);
  // A link without a camera gets a view fitted to its polygon and to this screen's aspect.
  const linkHasCamera = new URLSearchParams(location.hash.slice(1)).has('cam');
  load(!linkHasCamera);
  if (!linkHasCamera) {
    const c = view.cameraState();
    state.camera = { position: quantize3(c.position), target: quantize3(c.target) };
  }
  writeUrl();

  return {
    state: () => structuredClone(state),
    sampledPoints: () => Array.from(sampler.points),
    view,
    sampler,
    registry,
  };
}
