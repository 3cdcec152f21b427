/**
 * The R³ figure: one view, its panel, the basis / curvature / torsion plots and a message
 * area, mounted into any element. The app page, the teaching page and the embed mode all
 * mount this same component (with more or fewer controls). Data flows one way: a UI event
 * becomes an action (`r3actions.ts`), `updateR3` turns it into the next state — validated by
 * the core before it is committed — and `R3Renderer` (`r3render.ts`) brings the samplers,
 * view, panel, plots and badges to it, touching only what changed; every state change is
 * reported through `onChange` (the app writes it to the URL).
 */
import { loadShapeSplines, type Vec3 } from '../core/api';
// The samplers' warnings in the page's language (installed into the core's samplers).
import '../i18n/warnings';
import { CurveSampler } from '../core/sampler';
import type { Registry, Scope } from '../families';
import { PRESETS } from '../presets';
import { R3View } from '../scene/r3view';
import type { GpuMemory } from '../scene/dispose';
import { DEFAULT_CAMERA, quantize, type ViewState } from '../state/schema';
import { loadLinkTables, type LinkNotice } from '../state/notice';
import { addUndoButtons } from '../ui/undoButtons';
import { Panel } from '../ui/panel';
import { sampledCsv } from '../export/csv';
import { download } from '../export/download';
// The JSON reader and writer load when a file is opened or saved (the app's entry budget).
import { MAX_IMPORT_BYTES } from '../export/limits';
import { presetLabel, t } from '../i18n';
import { updateR3, type R3Action } from './r3actions';
import { r3Check } from './r3check';
import { r3Plots } from './r3plots';
import { r3Renderer } from './r3render';
import { figureShell } from './shell';

export { resamplePolygon } from './r3actions';

/** Keyboard nudge of the selected point (Shift: a tenth). */
const NUDGE = 0.1;

const snap = (x: number): number => quantize(Math.round(x * 1000) / 1000);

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
   * benchmark): recomputes every curve, comb and plot at once; a refused value is not taken
   * (the set keeps its value, the slider shows it) and a message says why.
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

/** A whole state from outside, with its point selection kept inside its polygon. */
const clamped = (s: ViewState): ViewState => (s.point >= s.points.length ? { ...s, point: -1 } : s);

/** Builds the figure's DOM inside `host` and returns its handle. */
export async function mountR3Figure(host: HTMLElement, opts: R3FigureOptions): Promise<R3Figure> {
  // A link's notices are shown at once: their text tables first (a chunk of their own).
  const [ss] = await Promise.all([loadShapeSplines(), opts.notices?.length ? loadLinkTables() : undefined]);
  const registry = ss.registry;
  let state = clamped(structuredClone(opts.initial));
  let destroyed = false;

  const shell = figureShell<ViewState>(host, {
    kind: 'r3-figure',
    views: [{ className: 'viewport', label: t('figure.view') }],
    notices: opts.notices,
    maxFileBytes: MAX_IMPORT_BYTES,
    async parse(text) {
      const { jsonToState } = await import('../export/json');
      const r = jsonToState(text, registry);
      return r.ok ? { ok: true, state: r.parsed.state, notices: r.parsed.notices } : { ok: false, error: r.error };
    },
    open(s) {
      if (destroyed) return false;
      // The file's state, seen as the projector mode says (a presentation choice, not the file's).
      state = clamped({ ...s, display: { ...s.display, ...(state.display.projector ? { projector: true } : {}) } });
      view.setCamera(state.camera);
      renderer.layout(state);
      changed(true, true);
      return true;
    },
  });
  const notices = shell.notices;
  const samplers: CurveSampler[] = [];
  const check = r3Check(registry);

  /**
   * Applies a user action: the next state from `updateR3` (checked by the core first), drawn
   * by the renderer; a refused action leaves state, samplers and drawing as they were, says
   * why, and puts the panel and the dragged handle back. True when it was taken.
   */
  function apply(action: R3Action): boolean {
    const out = updateR3(state, action, check);
    if (!out.ok) {
      notices.show(out.message, 'error');
      panel.sync(state);
      view.setControlPoints(state.points);
      return false;
    }
    const c = out.change;
    const nothing = out.state === state && !c.layout && !c.selection && !c.display && !c.camera && c.points.length + c.sets.length === 0;
    if (nothing) return false;
    state = out.state;
    renderer.render(state, c);
    if (out.info) notices.show(out.info, 'info');
    return true;
  }

  /** Applies an action and reports the state (`final`: not in the middle of a drag or a slider move). */
  function dispatch(action: R3Action, final = true): void {
    if (apply(action) && final) changed();
  }

  /** Fits the camera to the polygon (the camera is part of the state). */
  function frameCamera(): void {
    view.frame(state.points);
    apply({ kind: 'camera', camera: view.cameraState() });
  }

  const view = new R3View(shell.views[0]!, {
    onPointMove(i, p) {
      dispatch({ kind: 'movePoint', index: i, to: [snap(p[0]), snap(p[1]), snap(p[2])] }, false);
    },
    onPointCommit() {
      changed();
    },
    onPointSelect(i) {
      dispatch({ kind: 'selectPoint', index: i }); // the selection is part of the link (pt)
    },
    onCameraCommit(c) {
      dispatch({ kind: 'camera', camera: c });
    },
    onJointSelect(i) {
      // A badge picks its joint for editing, when the family has per-joint parameters.
      dispatch({ kind: 'pickJoint', index: i });
    },
  });

  const panel = new Panel(shell.panelHost, registry, {
    onFamily: (id) => dispatch({ kind: 'family', id }),
    onDegree: (degree) => dispatch({ kind: 'degree', degree }),
    onClosed: (closed) => dispatch({ kind: 'closed', closed }),
    onParam: (scope, index, value, final) => dispatch({ kind: 'param', scope, index, value }, final),
    onSelect: (what, index) => dispatch({ kind: 'select', what, index }),
    onAllAtOnce: (all) => dispatch({ kind: 'allAtOnce', all }),
    onActiveSet: (index) => dispatch({ kind: 'activeSet', index }),
    onAddSet: () => dispatch({ kind: 'addSet' }),
    onRemoveSet: () => dispatch({ kind: 'removeSet' }),
    onSamples: (samples, final) => dispatch({ kind: 'samples', samples }, final),
    onDisplay: (change, final) => dispatch({ kind: 'display', change }, final),
    onPointAction: (edit) => dispatch({ kind: 'editPoints', edit }),
    onPreset(id) {
      const p = PRESETS.find((x) => x.id === id);
      if (!p || !apply({ kind: 'preset', preset: p.state })) return;
      // A preset's own viewing direction (spatial ones: oblique), then the fit to its polygon.
      if (p.state.camera) view.setCamera(p.state.camera);
      frameCamera();
      changed();
      notices.show(t('figure.preset', { label: presetLabel(p) }), 'info', undefined, 'preset');
    },
    onShare() {
      opts.onShare?.();
    },
    onExport: exportAs,
    onResetPoints: () => dispatch({ kind: 'resetPoints' }),
    onResetView() {
      view.setCamera(DEFAULT_CAMERA);
      frameCamera();
      changed();
    },
  });

  const plots = r3Plots(shell.plots, registry, samplers, opts.plots);
  const renderer = r3Renderer({ registry, samplers, view, panel, plots, shell, newSampler: () => new CurveSampler(), onSummary: opts.onSummary });

  /** Removes the figure's own listeners on destroy. */
  const listening = new AbortController();

  // Keyboard on the focused canvas: edit and nudge the selected control point.
  view.renderer.domElement.addEventListener('keydown', (e) => {
    const key = e.key;
    if (key === 'Delete' || key === 'Backspace') dispatch({ kind: 'editPoints', edit: 'delete' });
    else if (key === 'Insert') dispatch({ kind: 'editPoints', edit: 'insert' });
    else if (key === 'a' || key === 'A') dispatch({ kind: 'editPoints', edit: 'add' });
    else if (key === 'Tab' && e.shiftKey === false && e.altKey) return;
    else if (key.startsWith('Arrow') || key === 'PageUp' || key === 'PageDown') {
      if (state.point < 0) apply({ kind: 'selectPoint', index: 0 });
      const d = e.shiftKey ? NUDGE / 10 : NUDGE;
      const p: [number, number, number] = [...state.points[state.point]!];
      if (key === 'ArrowLeft') p[0] -= d;
      if (key === 'ArrowRight') p[0] += d;
      if (key === 'ArrowUp') p[1] += d;
      if (key === 'ArrowDown') p[1] -= d;
      if (key === 'PageUp') p[2] += d;
      if (key === 'PageDown') p[2] -= d;
      apply({ kind: 'movePoint', index: state.point, to: p.map(snap) as unknown as Vec3 });
      changed();
    } else if (key === 'n' || key === 'N') {
      dispatch({ kind: 'selectPoint', index: (state.point + 1) % state.points.length });
    } else return;
    e.preventDefault();
  }, { signal: listening.signal });

  /** Reports the state to the host (the app writes its URL from it). */
  function changed(final = true, loaded = false): void {
    opts.onChange?.(state, final, loaded);
  }

  // Export / import (JSON, CSV, PNG, SVG); drag-and-drop of a state file is the shell's.
  function exportAs(kind: 'json' | 'open' | 'csv' | 'png' | 'svg' | 'embed'): void {
    if (kind === 'json') {
      const s = state;
      void import('../export/json').then(({ stateToJson }) => download('shape-splines-state.json', stateToJson(s), 'application/json'));
    }
    else if (kind === 'open') shell.fileInput.click();
    else if (kind === 'csv') download('shape-splines-samples.csv', sampledCsv(state, samplers), 'text/csv');
    else if (kind === 'png') shell.png(view, 'shape-splines-view.png');
    else if (kind === 'svg') download('shape-splines-plots.svg', plots.svg(), 'image/svg+xml');
    else if (kind === 'embed') opts.onEmbed?.();
  }

  /** Shows a whole new state (the mount's, a link's): every sampler set up, the camera its own or fitted. */
  function load(s: ViewState, fit: boolean): void {
    state = clamped(s);
    view.setCamera(state.camera);
    if (renderer.layout(state) && fit) frameCamera();
  }

  const undoButtons = opts.history ? addUndoButtons(panel.gui, opts.history) : undefined;
  panel.configure({ controls: opts.controls ?? 'full', share: opts.onShare !== undefined, embed: opts.onEmbed !== undefined });
  load(state, opts.frameCamera ?? false);
  changed();

  return {
    state: () => structuredClone(state),
    setState(s, fit = false) {
      load(structuredClone(s), fit);
    },
    sampledPoints: (set = 0) => Array.from(samplers[set]?.points ?? []),
    notify: (m, kind = 'info') => notices.show(m, kind),
    // As the slider does: a final change, reported (the URL, the history).
    setParam(scope, index, value) {
      dispatch({ kind: 'param', scope, index, value });
    },
    flush: () => plots.flush(),
    showHistory: (canUndo, canRedo) => undoButtons?.show(canUndo, canRedo),
    destroy() {
      if (destroyed) return { geometries: 0, textures: 0 };
      destroyed = true;
      listening.abort();
      plots.dispose();
      panel.gui.destroy();
      const left = view.dispose();
      for (const sm of samplers.splice(0)) sm.free();
      check.free();
      shell.destroy();
      return left;
    },
    views: [view],
    view,
    samplers,
    registry,
    root: shell.root,
  };
}
