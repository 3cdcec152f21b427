/**
 * The R³ figure's plots: the basis functions of the selected segment, and the curvature and
 * torsion of every parameter set over t, the global parameter u of a spline, or the arc length
 * s. Drawn once per frame ([`FrameTask`]): an update schedules, the canvases are painted with
 * the next frame however many updates came in between. The samplers' views are read when
 * drawing, so they are current even if wasm memory grew since the update.
 */
import type { CurveSampler } from '../core/sampler';
import type { Registry } from '../families';
import { t } from '../i18n';
import { SET_NAMES, type ViewState } from '../state/schema';
import { FrameTask } from '../ui/frameTask';
import { LinePlot, plotToSvg, type PlotSeries } from '../ui/plot';
import { SET_COLORS, seriesColor } from '../ui/palette';
import { globalParameter } from './globalParameter';

/** Values per basis function in the basis plot. */
export const PLOT_SAMPLES = 256;

export type R3PlotName = 'basis' | 'curvature' | 'torsion';

export interface R3Plots {
  /** New series for a new family, degree or number of sets. */
  layout(state: ViewState): void;
  /** Draws `state`'s plots with the next frame. */
  schedule(state: ViewState): void;
  /** Draws now what was scheduled. */
  flush(): void;
  /** The three plots as one SVG document (drawn first if a frame was pending). */
  svg(): string;
  dispose(): void;
}

/** The plots in `host` (those of `shown`, default all) over the figure's samplers. */
export function r3Plots(host: HTMLElement, registry: Registry, samplers: readonly CurveSampler[], shown: readonly R3PlotName[] | undefined): R3Plots {
  const named: [R3PlotName, LinePlot][] = [
    ['basis', new LinePlot(host, t('figure.basisPlot'))],
    ['curvature', new LinePlot(host, t('figure.curvaturePlot'))],
    ['torsion', new LinePlot(host, t('figure.torsionPlot'))],
  ];
  for (const [name, plot] of named) plot.canvas.parentElement!.hidden = shown !== undefined && !shown.includes(name);
  const [basisPlot, curvaturePlot, torsionPlot] = named.map((x) => x[1]) as [LinePlot, LinePlot, LinePlot];
  let basisSeries: PlotSeries[] = [];
  let curvatureSeries: PlotSeries[] = [];
  let torsionSeries: PlotSeries[] = [];
  let state: ViewState;
  /** Per set: the global parameter u of its samples, and what it was computed from. */
  const uCache: { key: string; u: Float32Array }[] = [];

  /** The global parameter u at every sample of set `i`'s spline (see `globalParameter`). */
  function samplesU(i: number): Float32Array {
    const sm = samplers[i]!;
    const segs = Math.max(1, sm.segmentCount);
    const per = Math.floor(sm.curvature.length / segs);
    const d = registry.scoped(registry.familyOrDefault(state.family), state.degree, 'segment').findIndex((p) => p.key === 'delta');
    const spans = Array.from({ length: segs }, (_, j) => (d >= 0 ? state.sets[i]!.segment[j]?.[d] : undefined) ?? 1);
    const key = `${per}/${spans.join(',')}`;
    const cached = uCache[i];
    if (cached?.key === key) return cached.u;
    const u = globalParameter(per, spans, cached?.u);
    uCache[i] = { key, u };
    return u;
  }

  function draw(): void {
    const f = registry.familyOrDefault(state.family);
    const active = samplers[state.active]!;
    const basis = active.basis;
    for (const s of basisSeries) s.data = basis;
    const spline = f.topology.kind === 'spline';
    const title = spline ? t('figure.basisTitleSegment', { n: state.segmentSel, name: SET_NAMES[state.active]! }) : t('figure.basisTitle');
    basisPlot.draw(basisSeries, { title, refs: [0, 1], include: [0, 1] });
    // The x axis: arc length s, or the curve's parameter — t of a single segment, the
    // global parameter u (over [0, Σ Δ_j]) of a spline.
    const overArc = state.display.plotX === 's';
    const xLabel = overArc ? t('figure.arcLength') : spline ? t('figure.globalU') : 't';
    const fill = (series: PlotSeries[], of: (sm: CurveSampler) => Float32Array): void =>
      series.forEach((s, i) => {
        const sm = samplers[i]!;
        s.data = of(sm);
        s.count = sm.curvature.length;
        s.x = overArc ? sm.arclen : spline ? samplesU(i) : undefined;
      });
    fill(curvatureSeries, (sm) => sm.curvature);
    curvaturePlot.draw(curvatureSeries, { title: t('figure.curvatureTitle', { max: active.maxCurvature.toPrecision(3) }), xLabel });
    fill(torsionSeries, (sm) => sm.torsion);
    torsionPlot.draw(torsionSeries, { title: t('figure.torsionTitle'), xLabel });
  }
  const frame = new FrameTask(draw);

  return {
    layout(s) {
      const f = registry.familyOrDefault(s.family);
      const functions = f.topology.kind === 'single' ? s.degree + 1 : f.topology.window;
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
      const perSet = (key: 'figure.kappaSet' | 'figure.tauSet', single: string): PlotSeries[] =>
        s.sets.map((_, i) => ({
          data: new Float32Array(0),
          offset: 0,
          count: 0,
          color: SET_COLORS[i]!,
          label: s.sets.length > 1 ? t(key, { name: SET_NAMES[i]! }) : single,
        }));
      curvatureSeries = perSet('figure.kappaSet', 'κ');
      torsionSeries = perSet('figure.tauSet', 'τ');
    },
    schedule(s) {
      state = s;
      frame.schedule();
    },
    flush: () => frame.flush(),
    svg() {
      frame.flush();
      const svgs = named.map(([, p]) => plotToSvg(p));
      return `<svg xmlns="http://www.w3.org/2000/svg" width="480" height="${240 * svgs.length}">\n${svgs.map((x, i) => x.replace('<svg ', `<svg y="${240 * i}" `)).join('\n')}\n</svg>\n`;
    },
    dispose() {
      frame.cancel();
      for (const [, p] of named) p.dispose();
    },
  };
}
