/**
 * The S³ figure's render path for its curves: brings the samplers (one wasm sampler per
 * parameter set), the projection view, the panel, the |ω| plot, the legend, the analysis box
 * and the warnings to a state, touching only what `updateS3`'s change names — a moved point is
 * written alone, a slider's set is resampled alone, a view change (projection, rotation,
 * pole, tangent scale) goes to every sampler, and only a new layout (kind, point count, sets)
 * sets every sampler up again. A set whose curve is undefined on valid points (two of them
 * antipodal) is not an error: it is not drawn, and says why.
 */
import { isCurveError } from '../core/errors';
import type { PlaneAngles, S3Api, S3ParamSpec } from '../core/s3api';
import { S3CurveSampler } from '../core/s3sampler';
import { errorMessage } from '../i18n/errors';
import { t } from '../i18n';
import type { S3View } from '../scene/s3view';
import { S3_MAX_SETS, S3_SAMPLES, S3_SET_NAMES, fallbackPoints, flatSet, type Quat4, type S3State } from '../state/s3';
import { FrameTask } from '../ui/frameTask';
import { LinePlot, type PlotSeries } from '../ui/plot';
import { SET_COLORS } from '../ui/palette';
import type { S3Panel } from '../ui/s3panel';
import type { S3Change } from './s3actions';
import { S3_CLIP_RADIUS, analysisRows, legendLines, s3Warnings, setHead } from './s3analysis';
import type { FigureShell } from './shell';
import { applyProjector } from '../ui/projector';

export const S3_MAX_CHORD = 0.03;
const NONE: readonly number[] = [];
const dot4 = (a: readonly number[], b: readonly number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;

/** Whether a sampler refused valid input because the curve is undefined on it (two points antipodal). */
const isUndefinedCurve = (e: unknown): boolean => isCurveError(e) && e.code === 'antipodal';

export interface S3RenderParts {
  api: S3Api;
  samplers: S3CurveSampler[];
  view: S3View;
  panel: S3Panel;
  shell: FigureShell;
  /** The analysis box. */
  analysis: HTMLElement;
  /** Shown plots (default all). */
  plots?: readonly 'omega'[];
  /** After every draw: the body, marker and readout (`moveBody` false while the gizmo turns the body). */
  afterDraw(moveBody: boolean): void;
}

export interface S3Renderer {
  /** Sets every sampler, the plot's series and the panel up for `state` and draws it; false (the error shown) when refused. */
  layout(state: S3State): boolean;
  /** Brings the figure to `state`, touching only what `change` names. */
  render(state: S3State, change: S3Change, moveBody?: boolean): boolean;
  /** Samples every set and redraws (a sampler whose inputs did not change skips its work). */
  draw(state: S3State, moveBody?: boolean): boolean;
  /** Whether set i's curve is drawn (defined on the current points). */
  defined(i: number): boolean;
  /** Why set i's curve is undefined ('' when drawn). */
  why(i: number): string;
  /** The projected points as drawn (x, y, z, visible per point). */
  readonly shownControl: Float32Array<ArrayBufferLike>;
  /** The point names: q0… for a spline, P0… otherwise. */
  names(state: S3State): string[];
  /** The specs of one parameter list of the state's kind. */
  listSpecs(state: S3State): S3ParamSpec[];
  omegaPlot: LinePlot;
  flushPlot(): void;
  dispose(): void;
}

const radians = (s: S3State): number[] => s.rotation.map((d) => (d * Math.PI) / 180);
const pole = (s: S3State): Quat4 => s.pole ?? [-1, 0, 0, 0];

export function s3Renderer(p: S3RenderParts): S3Renderer {
  const { api, samplers, view, panel, shell } = p;
  /** Per parameter set: why its curve is undefined for the current points ('' when it is drawn). */
  const undefinedWhy: string[] = [];
  const defined = (i: number): boolean => !undefinedWhy[i];
  let shownControl: Float32Array<ArrayBufferLike> = new Float32Array(0);
  let gridOnly: S3CurveSampler | undefined;
  let state: S3State;
  const names = (s: S3State): string[] => s.points.map((_, i) => (s.kind === 'spline' ? `q${i}` : `P${i}`));
  const listSpecs = (s: S3State): S3ParamSpec[] => api.params(s.kind, s.kind === 'spline' ? 2 : s.points.length);
  const samplerFor = (i: number): S3CurveSampler => {
    let s = samplers[i];
    if (!s) {
      s = new S3CurveSampler();
      s.setClip(S3_CLIP_RADIUS, S3_MAX_CHORD);
      samplers[i] = s;
    }
    return s;
  };

  const omegaPlot = new LinePlot(shell.plots, t('s3.figure.omegaPlot'));
  omegaPlot.canvas.parentElement!.hidden = p.plots !== undefined && !p.plots.includes('omega');
  let omegaSeries: PlotSeries[] = [];
  /** The |ω| plot, drawn once per frame; the samplers' views are read here (current after a memory growth). */
  const omegaFrame = new FrameTask(() => {
    const ok = defined(state.active);
    omegaSeries.forEach((s, i) => {
      const sm = samplers[i]!;
      s.data = sm.omega;
      s.count = defined(i) ? sm.omega.length : 0;
    });
    omegaPlot.draw(omegaSeries, { title: t('s3.figure.omegaTitle', { max: ok ? samplers[state.active]!.maxOmega.toPrecision(3) : t('figure.undefined') }) });
  });

  /** The view (projection, rotation, pole, tangent scale) into sampler i. */
  function pushView(s: S3State, i: number): void {
    const sm = samplerFor(i);
    sm.setTangentScale(s.tangentScale);
    sm.setProjection(s.projection);
    sm.setRotationAngles(radians(s));
    sm.setPole(pole(s));
  }

  function layout(s: S3State): boolean {
    try {
      s.sets.forEach((set, i) => {
        const sm = samplerFor(i);
        sm.configure(s.kind, s.points.length);
        sm.setPoints(s.points);
        sm.setParams(flatSet(set));
        pushView(s, i);
      });
    } catch (e) {
      shell.notices.show(errorMessage(e), 'error');
      return false;
    }
    panel.sync(s, listSpecs(s), names(s));
    omegaSeries = s.sets.map((set, i) => ({
      data: new Float32Array(0),
      offset: 0,
      count: 0,
      color: SET_COLORS[i]!,
      label: s.sets.length > 1 ? `|ω|, ${setHead(S3_SET_NAMES[i]!, set.label)}` : '|ω|',
    }));
    return draw(s);
  }

  /** The points projected as a sampler shows them (x, y, z, visible), when no set has a curve to sample. */
  function projectedPoints(s: S3State): Float32Array {
    const out = new Float32Array(4 * s.points.length);
    const rotation = api.rotation(radians(s) as unknown as PlaneAngles);
    s.points.forEach((q, i) => {
      try {
        const x = api.project([q], s.projection, rotation, pole(s));
        if (Math.hypot(x[0]!, x[1]!, x[2]!) <= S3_CLIP_RADIUS) out.set([x[0]!, x[1]!, x[2]!, 1], 4 * i);
      } catch {
        // At the pole of the projection: not shown (as the samplers do).
      }
    });
    return out;
  }

  /** The reference grid when no set has a curve: from a sampler of a fixed curve that is always defined. */
  function bareGrid(s: S3State): Float32Array {
    if (!gridOnly) {
      gridOnly = new S3CurveSampler();
      gridOnly.setClip(S3_CLIP_RADIUS, S3_MAX_CHORD);
      gridOnly.setPoints(fallbackPoints(4));
    }
    gridOnly.setProjection(s.projection);
    gridOnly.setRotationAngles(radians(s));
    gridOnly.setPole(pole(s));
    gridOnly.update(S3_SAMPLES.min);
    return gridOnly.grid;
  }

  /** Points antipodal to a neighbour (where a curve through them is undefined). */
  function antipodalPoints(s: S3State): number[] {
    const out = new Set<number>();
    for (let i = 0; i + 1 < s.points.length; i++) {
      const a = s.points[i]!;
      const b = s.points[i + 1]!;
      if (dot4(a, b) < -(1 - 1e-12) * Math.hypot(...a) * Math.hypot(...b)) out.add(i).add(i + 1);
    }
    return [...out];
  }

  function draw(s: S3State, moveBody = true): boolean {
    for (let i = 0; i < s.sets.length; i++) {
      try {
        samplerFor(i).update(s.samples);
        undefinedWhy[i] = '';
      } catch (e) {
        if (isUndefinedCurve(e)) {
          undefinedWhy[i] = errorMessage(e);
          continue;
        }
        shell.notices.show(s.sets.length > 1 ? t('figure.setMessage', { name: S3_SET_NAMES[i]!, message: errorMessage(e) }) : errorMessage(e), 'error');
        return false;
      }
    }
    state = s;
    undefinedWhy.length = s.sets.length;
    const a = samplers[s.active]!;
    const ok = defined(s.active);
    // Points, polygon and grid are the same in every set's sampler: any set with a curve has them.
    const drawn = s.sets.findIndex((_, i) => defined(i));
    const shape = drawn >= 0 ? samplers[drawn]! : undefined;
    shownControl = shape ? shape.control : projectedPoints(s);
    // Each line with its source: a view detached by wasm memory growth is taken again (WasmLine.revive).
    for (let i = 0; i < S3_MAX_SETS; i++) {
      const sm = samplers[i];
      view.setCurve(i, i < s.sets.length && defined(i) ? sm!.line : null, i === s.active, () => sm!.line);
    }
    view.setPolygon(s.display.polygon && shape ? shape.polygon : null, () => shape!.polygon);
    if (applyProjector(shell.root, [...view.curves, view.polygon], !!s.display.projector, [view.grid])) view.requestRender();
    view.setNet(s.display.net && ok ? a.net : null, () => a.net);
    const grid = s.display.grid ? (shape ? shape.grid : bareGrid(s)) : null;
    view.setGrid(grid, shape ? () => shape.grid : undefined);
    view.setControlPoints(shownControl, names(s));
    view.flagPoints(undefinedWhy.some((w) => w) ? antipodalPoints(s) : NONE);
    // From a chosen pole the axes are those after the pole's rotation: primed.
    view.setProjection(s.projection, s.rotation.some((x) => x !== 0) || s.projection === 'stereo-pole');
    omegaFrame.schedule();
    shell.notices.setWarnings(s3Warnings(s, samplers, undefinedWhy));
    shell.showLegend(legendLines(s), s.active);
    p.analysis.replaceChildren(
      ...analysisRows(s, a, ok).map(([k, v]) => {
        const row = document.createElement('p');
        const b = document.createElement('b');
        b.textContent = `${k}: `;
        row.append(b, document.createTextNode(v));
        return row;
      }),
    );
    p.afterDraw(moveBody);
    return true;
  }

  return {
    layout,
    render(s, change, moveBody = true) {
      if (change.layout) return layout(s);
      for (const i of change.points) {
        const q = s.points[i]!;
        for (let k = 0; k < s.sets.length; k++) samplerFor(k).setPoint(i, q);
      }
      for (const k of change.sets) samplerFor(k).setParams(flatSet(s.sets[k]!));
      if (change.view) {
        try {
          for (let k = 0; k < s.sets.length; k++) pushView(s, k);
        } catch (e) {
          shell.notices.show(errorMessage(e), 'error');
        }
      }
      if (change.selection) panel.sync(s, listSpecs(s), names(s));
      else if (change.sets.includes(s.active)) panel.syncParams(s, listSpecs(s));
      for (const i of change.points) panel.showPoint(s, i);
      if (change.points.length || change.sets.length || change.view || change.display || change.selection) return draw(s, moveBody);
      return true;
    },
    draw,
    defined,
    why: (i) => undefinedWhy[i] ?? '',
    get shownControl() {
      return shownControl;
    },
    names,
    listSpecs,
    omegaPlot,
    flushPlot: () => omegaFrame.flush(),
    dispose() {
      omegaFrame.cancel();
      omegaPlot.dispose();
      gridOnly?.free();
      gridOnly = undefined;
    },
  };
}
