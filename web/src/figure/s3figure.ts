/**
 * The S³ figure: the projected view of curves on S³, the orientation view (a rigid body turned
 * by q(t)), the panel, a plot of |ω(t)|, an analysis box and a message area, mounted into any
 * element. The app page mounts it with the full panel; the teaching page and the embed mode
 * can mount it with a preset and a reduced control list (same option and handle shape as
 * `mountR3Figure`). Data flows one way: a UI event becomes an action (`s3actions.ts`),
 * `updateS3` turns it into the next state — validated by the core before it is committed — and
 * `s3Renderer` (`s3render.ts`) brings samplers, view, panel, plot and analysis to it, touching
 * only what changed; the orientation player (`s3player.ts`) shows q(t) on the body. Every
 * state change is reported through `onChange` (the app writes it to the URL).
 *
 * Keyboard on the focused projection view (`s3keys.ts`): N selects the next point (Shift+N the
 * previous; the next keyframe while one is edited), the arrow keys and PageUp/PageDown turn the
 * selected point along the view's right, up and viewing directions on S³ (Shift: a tenth of the
 * step), A / Insert / Delete add, insert and delete spline points; a live region says what is
 * selected. Exports and imports: `s3io.ts`.
 *
 * Invalid input (a parameter out of range, a zero quaternion) is refused with a message. Valid
 * points on which a curve is undefined — two of them antipodal, so that the great circle
 * through them is not determined — are kept: that curve is not drawn, a warning says why, the
 * points concerned are marked, everything else stays drawn, and the curve comes back as soon
 * as the points move apart.
 */
import { loadS3 } from '../core/s3api';
// The samplers' warnings in the page's language (installed into the core's samplers).
import '../i18n/warnings';
import { t } from '../i18n';
import type { S3CurveSampler } from '../core/s3sampler';
import { buildS3Presets, defaultS3State, s3Env } from '../presets_s3';
import { BodyView, prefersReducedMotion } from '../scene/body';
import { S3View } from '../scene/s3view';
import { MAX_IMPORT_BYTES } from '../export/limits';
import type { S3State } from '../state/s3';
import { addUndoButtons } from '../ui/undoButtons';
import { S3Panel } from '../ui/s3panel';
import { quantizeCamera, updateS3, type S3Action } from './s3actions';
import { s3Summary } from './s3analysis';
import { s3Core } from './s3check';
import { s3Handle, type S3Figure, type S3FigureOptions } from './s3handle';
import { attachS3Io, parseS3File } from './s3io';
import { s3Keys } from './s3keys';
import { s3PanelEvents } from './s3panelActions';
import { s3Player } from './s3player';
import { s3Renderer } from './s3render';
import { loadLinkTables } from '../state/notice';
import { figureShell } from './shell';

export type { S3Figure, S3FigureOptions } from './s3handle';
export { S3_CLIP_RADIUS, setHead } from './s3analysis';
export { S3_MAX_CHORD } from './s3render';
export { S3_KEY_STEP } from './s3keys';

const f3 = (x: number): string => (Math.abs(x) < 5e-4 ? '0.000' : x.toFixed(3));
const dot4 = (a: readonly number[], b: readonly number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;

/** Builds the figure's DOM inside `host` and returns its handle. */
export async function mountS3Figure(host: HTMLElement, opts: S3FigureOptions): Promise<S3Figure> {
  // A link's notices are shown at once: their text tables first (a chunk of their own).
  const [api] = await Promise.all([loadS3(), opts.notices?.length ? loadLinkTables() : undefined]);
  const presets = buildS3Presets(api.examples);
  const env = s3Env(api, presets);
  let state: S3State = structuredClone(opts.initial);
  let destroyed = false;
  const analysis = document.createElement('div');
  analysis.className = 's3-analysis';
  analysis.setAttribute('role', 'status');
  const shell = figureShell<S3State>(host, {
    kind: 's3-figure',
    wrap: 's3-views',
    views: [
      { className: 'viewport s3-viewport', label: t('s3.figure.view') },
      { className: 'viewport body-viewport', label: t('s3.figure.bodyView'), hidden: opts.body === false },
    ],
    side: [analysis],
    notices: opts.notices,
    maxFileBytes: MAX_IMPORT_BYTES,
    parse: (text) => parseS3File(text, env),
    open(s) {
      // The file's state, seen as the projector mode says (a presentation choice, not the file's).
      const shown = { ...s, display: { ...s.display, ...(state.display.projector ? { projector: true } : {}) } };
      if (destroyed || !start(shown, false, true)) return false;
      changed(true, true);
      return true;
    },
  });
  const notices = shell.notices;
  const [viewport, bodyport] = shell.views as [HTMLElement, HTMLElement];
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

  const samplers: S3CurveSampler[] = [];
  const core = s3Core(api);
  const check = core;
  const names = (): string[] => renderer.names(state);
  const defined = (i: number): boolean => renderer.defined(i);

  /**
   * Applies a user action: the next state from `updateS3` (checked by the core first), drawn
   * by the renderer; a refused action leaves state, samplers and drawing as they were, says
   * why and puts the panel and the dragged handle back. True when it was taken.
   */
  function apply(action: S3Action, moveBody = true): boolean {
    const out = updateS3(state, action, core);
    if (!out.ok) {
      notices.show(out.message, 'error');
      panel.sync(state, renderer.listSpecs(state), names());
      view.setControlPoints(renderer.shownControl, names());
      return false;
    }
    if (out.state === state) return false;
    state = out.state;
    renderer.render(state, out.change, moveBody);
    if (out.info) notices.show(out.info, 'info');
    return true;
  }

  /** Applies an action and reports the state (`final`: not in the middle of a drag or a slider move). */
  function dispatch(action: S3Action, final = true): void {
    if (apply(action) && final) changed();
  }

  const view = new S3View(viewport, {
    onPointSelect(i) {
      pick(i);
      if (state.keyframe >= 0 && state.keyframe !== i) player.setKeyframe(i);
      else changed();
    },
    onPointMove(i, p) {
      // The core unprojects the drag into sampler A's input; read back, then restored there:
      // the renderer writes the point, once accepted, into every sampler.
      const s0 = samplers[0]!;
      if (!s0.movePoint(i, p[0], p[1], p[2])) return;
      const q = s0.point(i);
      s0.setPoint(i, state.points[i]!);
      apply({ kind: 'movePoint', index: i, to: q });
    },
    onPointCommit() {
      changed();
    },
    onCameraCommit: (c) => dispatch({ kind: 'camera', camera: c }),
  });
  view.dragRadius = (i) => samplers[0]!.hiddenRadius(i);

  const body = new BodyView(bodyport, {
    onRotate(w, x, y, z) {
      const k = state.keyframe;
      if (k < 0) return;
      const old = state.points[k]!;
      // Orientation → point of S³: the representative nearest the old keyframe (q ≡ −q as a
      // rotation, but not as a point of the curve).
      const s = dot4([w, x, y, z], old) < 0 ? -1 : 1;
      if (!apply({ kind: 'movePoint', index: k, to: [s * w, s * x, s * y, s * z] }, false)) body.setOrientation(...old);
    },
    onRotateEnd() {
      player.updateBody();
      changed();
    },
    onCameraCommit: (c) => dispatch({ kind: 'bodyCamera', camera: c }),
  });

  const player = s3Player({
    get state() {
      return state;
    },
    set state(s) {
      state = s;
    },
    samplers,
    defined,
    shown: () => renderer.shownControl,
    view,
    body,
    readout,
    editHint,
    names,
    pick,
    panel: () => panel,
    changed: () => changed(),
    sync: () => panel.sync(state, renderer.listSpecs(state), names()),
  });

  /** Selects point i: the view, the panel's point fields and the canvas's label. */
  function pick(i: number): void {
    state = updateS3(state, { kind: 'selectPoint', index: i }, core).state;
    view.select(state.point);
    panel.showPoint(state, state.point);
    view.renderer.domElement.setAttribute('aria-label', t('s3.figure.canvasLabel', { name: names()[state.point] ?? '' }));
  }

  /** Says in the live region which point is selected and where it is. */
  function announce(i: number): void {
    const q = state.points[i];
    if (!q) return;
    live.textContent = t(state.keyframe === i ? 's3.figure.keyframeSelected' : 's3.figure.pointSelected', { name: names()[i]!, q: q.map(f3).join(', ') });
  }

  /** Fits the projection view's camera to the drawn points (the camera is part of the state). */
  function frameCamera(): void {
    view.frame(renderer.shownControl, true);
    state = { ...state, camera: quantizeCamera(view.cameraState()) };
  }

  /** Changes the spline's data points (add / insert / delete) at the panel's selected point. */
  function editPoints(edit: 'add' | 'insert' | 'delete'): void {
    if (!apply({ kind: 'editPoints', edit, at: panel.selectedPoint })) return;
    pick(state.point);
    changed();
  }

  const panel: S3Panel = new S3Panel(
    shell.panelHost,
    presets,
    s3PanelEvents({
      state: () => state,
      apply,
      dispatch,
      changed,
      panel: () => panel,
      player,
      body,
      view,
      renderer: () => renderer,
      notices,
      presets,
      frameCamera,
      editPoints,
      pick,
      announce,
      exportAs: (kind) => exportAs(kind),
      onShare: () => opts.onShare?.(),
      onEmbed: () => opts.onEmbed?.(),
    }),
  );
  const undoButtons = opts.history ? addUndoButtons(panel.gui, opts.history) : undefined;
  panel.configure({ controls: opts.controls ?? 'full', share: opts.onShare !== undefined, embed: opts.onEmbed !== undefined });

  const renderer = s3Renderer({ api, samplers, view, panel, shell, analysis, plots: opts.plots, afterDraw: (moveBody) => player.afterDraw(moveBody) });

  /** Sets everything up for the whole state; false when a sampler refuses it. */
  function load(frame: boolean): boolean {
    if (!renderer.layout(state)) return false;
    opts.onSummary?.(s3Summary(state.kind));
    if (frame) frameCamera();
    return true;
  }

  /**
   * Starts from `s` (the link's state); when it cannot be drawn, the default scene — or, with
   * `keep`, the state before (and false is returned).
   */
  function start(s: S3State, frame: boolean, keep = false): boolean {
    player.pause();
    const before = state;
    state = structuredClone(s);
    view.setCamera(state.camera);
    body.setCamera(state.bodyCamera);
    let ok = true;
    if (!load(frame)) {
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
    pick(state.keyframe >= 0 ? state.keyframe : Math.min(state.point, state.points.length - 1));
    if (state.play && state.keyframe < 0 && prefersReducedMotion()) {
      notices.show(t('s3.figure.reducedMotion'), 'info', 8000);
      state = { ...state, play: false };
    }
    player.setPlaying(state.play && state.keyframe < 0);
    player.updateBody();
    return ok;
  }

  /** Removes the figure's own listeners on destroy. */
  const listening = new AbortController();
  s3Keys(view, listening.signal, {
    api,
    state: () => state,
    selected: () => Math.min(panel.selectedPoint, state.points.length - 1),
    names,
    editPoints,
    next(i) {
      if (state.keyframe >= 0) player.setKeyframe(i);
      else {
        pick(i);
        changed();
      }
      announce(i);
    },
    turn(i, q) {
      if (!q) {
        live.textContent = t('s3.figure.cannotTurn', { name: names()[i]! });
        return;
      }
      pick(i);
      if (apply({ kind: 'movePoint', index: i, to: q })) changed();
      panel.showPoint(state, i);
      announce(i);
    },
    error: (m) => notices.show(m, 'error'),
  });

  /** Reports the state to the host. */
  function changed(final = true, loaded = false): void {
    // The selected point stays a point of the curve (the panel shows the last one when points go).
    if (state.point > state.points.length - 1) state = { ...state, point: state.points.length - 1 };
    opts.onChange?.(state, final, loaded);
  }

  const exportAs = attachS3Io({
    shell,
    api,
    state: () => state,
    samplers,
    defined,
    views: [view, body],
    body: body.body,
    animation: () => handle.animation(),
    omegaPlot: renderer.omegaPlot,
    flushPlot: () => renderer.flushPlot(),
  });

  start(state, opts.frameCamera ?? false);
  view.renderer.domElement.setAttribute('aria-label', t('s3.figure.canvasLabel', { name: names()[panel.selectedPoint] ?? '' }));
  changed();

  const handle = s3Handle({
    state: () => state,
    start,
    samplers,
    defined,
    player,
    body,
    view,
    api,
    presets,
    root: shell.root,
    setParam: (k, v) => dispatch({ kind: 'param', index: k, value: v }),
    flush: () => renderer.flushPlot(),
    notify: (m, kind) => notices.show(m, kind),
    showHistory: (canUndo, canRedo) => undoButtons?.show(canUndo, canRedo),
    destroy() {
      if (destroyed) return { geometries: 0, textures: 0 };
      destroyed = true;
      listening.abort();
      player.pause();
      renderer.dispose();
      panel.gui.destroy();
      const a = view.dispose();
      const b = body.dispose();
      for (const sm of samplers.splice(0)) sm.free();
      check.free();
      shell.destroy();
      return { geometries: a.geometries + b.geometries, textures: a.textures + b.textures };
    },
  });
  return handle;
}
