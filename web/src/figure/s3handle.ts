/**
 * The S³ figure's handle (`S3Figure`): what a page, the Figure contract and scripts hold of a
 * mounted S³ figure — its state, the sampled curves and their orientation track, the player,
 * and its lifecycle — built over the figure's parts (`s3figure.ts`).
 */
import type { S3Api } from '../core/s3api';
import type { S3CurveSampler } from '../core/s3sampler';
import type { S3Preset } from '../presets_s3';
import { LOOP_SECONDS, type BodyView } from '../scene/body';
import type { GpuMemory } from '../scene/dispose';
import type { S3View } from '../scene/s3view';
import type { LinkNotice } from '../state/notice';
import { normalizeQuat, type S3State } from '../state/s3';
import type { S3Player } from './s3player';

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

/** What the handle is built over. */
export interface S3HandleParts extends Pick<S3Figure, 'setParam' | 'flush' | 'notify' | 'showHistory' | 'destroy' | 'view' | 'body' | 'samplers' | 'api' | 'presets' | 'root'> {
  /** The figure's current state (not a copy). */
  state(): S3State;
  /** Starts from a whole new state (camera fitted with `frame`). */
  start(s: S3State, frame: boolean): void;
  defined(i: number): boolean;
  player: S3Player;
}

export function s3Handle(p: S3HandleParts): S3Figure {
  const { samplers, defined, player, body } = p;
  const state = p.state;
  return {
    state: () => structuredClone(state()),
    setState(s, frame = false) {
      p.start(s, frame);
    },
    sampledQuaternions: (set = state().active) => (set < state().sets.length && defined(set) ? Array.from(samplers[set]?.quats ?? []) : []),
    animation(set = state().active) {
      const s = state();
      const i = Math.min(set, s.sets.length - 1);
      const sm = samplers[i]!;
      const seconds = LOOP_SECONDS / s.speed;
      // An undefined curve has no track (its sampler still holds the last curve's).
      const n = defined(i) ? sm.quats.length / 4 : 0;
      return {
        seconds,
        times: Array.from({ length: n }, (_, k) => (n > 1 ? (seconds * k) / (n - 1) : 0)),
        quaternions: n > 0 ? Array.from(sm.quats) : [],
        keyTimes: n > 0 ? Array.from(sm.keyTimes, (f) => f * seconds) : [],
        keyframes: s.points.flatMap((q) => normalizeQuat(q) ?? q),
      };
    },
    keyframeTimes: () => (defined(state().active) ? Array.from(samplers[state().active]!.keyTimes) : []),
    knots: () => (defined(state().active) ? Array.from(samplers[state().active]!.knots) : []),
    bodyQuaternion: () => body.orientation(),
    play: () => player.setPlaying(true),
    pause: () => player.setPlaying(false),
    get playing() {
      return player.playing;
    },
    scrub(t) {
      player.scrub(Math.min(1, Math.max(0, t)), true, true);
    },
    setParam: p.setParam,
    flush: p.flush,
    notify: (m, kind = 'info') => p.notify(m, kind),
    showHistory: p.showHistory,
    destroy: p.destroy,
    views: [p.view, body],
    view: p.view,
    body,
    samplers,
    api: p.api,
    presets: p.presets,
    root: p.root,
  };
}
