/**
 * The R³ figure's one render path: brings the samplers (one wasm sampler per parameter set),
 * the view, the panel, the plots, the badges, the warnings and the legend to a state. Driven by
 * `updateR3`'s change description, it touches only what changed: a dragged point is written
 * into every sampler alone, a slider's set is resampled alone (the other sets' samplers see no
 * new input and skip their update), and only a new layout (family, degree, point count,
 * closure, number of sets) sets every sampler up again.
 */
import { errorMessage } from '../i18n/errors';
import { familyName, familySummary, t } from '../i18n';
import type { CurveSampler } from '../core/sampler';
import type { Registry } from '../families';
import type { R3View } from '../scene/r3view';
import { MAX_SETS, SET_NAMES, type ViewState } from '../state/schema';
import type { Panel } from '../ui/panel';
import type { R3Change } from './r3actions';
import { jointBadges, legendLines } from './r3badges';
import { PLOT_SAMPLES, type R3Plots } from './r3plots';
import type { FigureShell } from './shell';
import { applyProjector } from '../ui/projector';

export interface R3RenderParts {
  registry: Registry;
  /** The samplers, one per set (grown here as sets are added; the figure frees them). */
  samplers: CurveSampler[];
  view: R3View;
  panel: Panel;
  plots: R3Plots;
  shell: FigureShell;
  /** A new sampler for a new set. */
  newSampler(): CurveSampler;
  /** Receives the one-line description of the current family. */
  onSummary?(text: string): void;
}

export interface R3Renderer {
  /**
   * Sets every sampler, the plots' series, the view's points and the panel up for `state`
   * and draws it (a new layout, or a whole new state). False, with the error shown, when a
   * sampler refuses it.
   */
  layout(state: ViewState): boolean;
  /** Brings the figure from its last state to `state`, touching only what `change` names. */
  render(state: ViewState, change: R3Change): boolean;
}

export function r3Renderer(p: R3RenderParts): R3Renderer {
  const { registry, samplers, view, panel, plots, shell } = p;

  /** Writes set `i`'s parameter values into its sampler. */
  function pushSet(state: ViewState, i: number): void {
    const s = samplers[i]!;
    const set = state.sets[i]!;
    s.setParams(set.global);
    s.setSegmentParams(set.segment);
    s.setJointParams(set.joint);
  }

  function layout(state: ViewState): boolean {
    try {
      state.sets.forEach((_, i) => {
        const s = (samplers[i] ??= p.newSampler());
        s.setFamily(state.family, state.degree);
        s.setTopology(state.points.length, state.closed);
        s.setPoints(state.points);
        pushSet(state, i);
      });
    } catch (e) {
      shell.notices.show(errorMessage(e), 'error');
      return false;
    }
    const f = registry.familyOrDefault(state.family);
    plots.layout(state);
    p.onSummary?.(t('app.summary', { name: familyName(f), section: f.section, summary: familySummary(f) }));
    view.setControlPoints(state.points);
    view.select(state.point);
    panel.sync(state);
    return draw(state);
  }

  /** The active set's values in its sliders (what is shown is what is applied). */
  function showValues(state: ViewState): void {
    const set = state.sets[state.active]!;
    const f = registry.familyOrDefault(state.family);
    const lists = { global: set.global, segment: set.segment[state.segmentSel] ?? [], joint: set.joint[state.jointSel] ?? [] };
    for (const scope of ['global', 'segment', 'joint'] as const) {
      registry.scoped(f, state.degree, scope).forEach((_, i) => {
        const v = lists[scope][i];
        if (v !== undefined) panel.showParam(scope, i, v);
      });
    }
  }

  /**
   * Samples every set (a sampler whose inputs did not change skips its work) and redraws
   * curves, polygon, net, comb, badges, plots, warnings and legend; false (with the error
   * shown) when a sampler refuses its input.
   */
  function draw(state: ViewState): boolean {
    const comb = state.display.comb ? state.display.combScale : 0;
    const many = state.sets.length > 1;
    const named = (i: number, message: string): string => (many ? t('figure.setMessage', { name: SET_NAMES[i]!, message }) : message);
    for (let i = 0; i < state.sets.length; i++) {
      try {
        samplers[i]!.update(state.samples, PLOT_SAMPLES, state.segmentSel, comb);
      } catch (e) {
        shell.notices.show(named(i, errorMessage(e)), 'error');
        return false;
      }
    }
    view.setControlPoints(state.points);
    // Each line with its source: a view detached by wasm memory growth is taken again (WasmLine.revive).
    for (let i = 0; i < MAX_SETS; i++) {
      const sm = samplers[i];
      view.setCurve(i, i < state.sets.length ? sm!.line : null, () => sm!.line, sm?.changedLine);
    }
    const active = samplers[state.active]!;
    const first = samplers[0]!;
    view.setPolygon(first.polygon, () => first.polygon);
    const projector = !!state.display.projector;
    panel.showProjector(projector);
    if (applyProjector(shell.root, [...view.curves, view.polygon], projector)) view.requestRender();
    view.setNet(state.display.net ? active.net : null, () => active.net);
    view.setComb(state.display.comb ? active.comb : null, () => active.comb, active.changedComb);
    plots.schedule(state);
    view.setJoints(jointBadges(active.jointRecords, active.segmentCount));
    const warnings: string[] = [];
    state.sets.forEach((_, i) => {
      for (const w of samplers[i]!.warnings) warnings.push(named(i, w));
    });
    if (active.undefinedCurvature > 0) warnings.push(t('figure.degenerate', { n: active.undefinedCurvature }));
    shell.notices.setWarnings(warnings);
    const f = registry.familyOrDefault(state.family);
    shell.showLegend(legendLines(registry, f, state), state.active);
    const set = state.sets[state.active]!;
    panel.markWarnings(
      { global: set.global, segment: set.segment[state.segmentSel] ?? [], joint: set.joint[state.jointSel] ?? [] },
      { global: registry.scoped(f, state.degree, 'global'), segment: registry.scoped(f, state.degree, 'segment'), joint: registry.scoped(f, state.degree, 'joint') },
    );
    return true;
  }

  return {
    layout,
    render(state, change) {
      if (change.layout) return layout(state);
      for (const i of change.points) {
        const q = state.points[i]!;
        for (let k = 0; k < state.sets.length; k++) samplers[k]!.setPoint(i, q);
      }
      for (const k of change.sets) pushSet(state, k);
      if (change.selection) {
        view.select(state.point);
        panel.sync(state);
      } else if (change.sets.includes(state.active)) showValues(state);
      if (change.points.length || change.sets.length || change.display || change.selection) return draw(state);
      return true;
    },
  };
}
