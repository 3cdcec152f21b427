/**
 * The S³ figure's orientation player: plays q(t) of the active set on the rigid body (t, play
 * and speed are part of the state), scrubs, and edits a keyframe — the body then shows that
 * point, and turning it with the gizmo moves the point. Also the body, the marker on the
 * projected curve and the readout, brought to the state after every draw. Where the active
 * set's curve is undefined there is no q(t): the body stays, the marker is hidden.
 */
import { PROBE, type S3CurveSampler } from '../core/s3sampler';
import { t as tr } from '../i18n';
import { Player, type BodyView } from '../scene/body';
import type { S3View } from '../scene/s3view';
import { quantize } from '../state/schema';
import type { S3State } from '../state/s3';
import type { S3Panel } from '../ui/s3panel';

/** The readout is written at most this often while playing (ms). */
const READOUT_MS = 120;
/** The t slider follows the player at most this often (ms). */
const SLIDER_MS = 250;
const f3 = (x: number): string => (Math.abs(x) < 5e-4 ? '0.000' : x.toFixed(3));

export interface S3PlayerHost {
  /** The figure's state (read and replaced here: t, play, speed, keyframe). */
  state: S3State;
  samplers: readonly S3CurveSampler[];
  defined(i: number): boolean;
  /** The projected points as drawn (x, y, z, visible per point). */
  shown(): Float32Array<ArrayBufferLike>;
  view: S3View;
  body: BodyView;
  readout: HTMLElement;
  editHint: HTMLElement;
  names(): string[];
  /** Selects point i (view, panel, label). */
  pick(i: number): void;
  panel(): S3Panel;
  /** Reports the state. */
  changed(): void;
  /** Shows the state in the panel. */
  sync(): void;
}

export interface S3Player {
  readonly playing: boolean;
  pause(): void;
  setPlaying(on: boolean): void;
  /** Edits keyframe i (−1: none); reported unless `report` is false. */
  setKeyframe(i: number, report?: boolean): void;
  /** Moves the player to t (pauses, leaves keyframe editing); `showT`: also in the panel. */
  scrub(t: number, final: boolean, showT?: boolean): void;
  setSpeed(v: number, final: boolean): void;
  /** Body, marker and readout from the keyframe being edited, or from q(t). */
  updateBody(): void;
  /** After a draw: the body follows (`moveBody`), or only both views are drawn again. */
  afterDraw(moveBody: boolean): void;
}

export function s3Player(h: S3PlayerHost): S3Player {
  const { view, body } = h;
  let lastReadout = 0;
  // The t slider's own clock: the readout's is reset by every readout written, so a test of
  // it against a longer interval never held (the slider stayed at 0 while playing).
  let lastSlider = 0;
  let gizmoDragging = false;
  body.gizmo.addEventListener('dragging-changed', (e) => (gizmoDragging = !!e.value));
  const player = new Player((t) => {
    h.state = { ...h.state, t };
    updateBody();
    const now = performance.now();
    if (now - lastSlider > SLIDER_MS) {
      lastSlider = now;
      h.panel().showT(quantize(t));
    }
  });
  player.speed = h.state.speed;
  player.t = h.state.t;

  function updateBody(): void {
    const state = h.state;
    const probe = h.defined(state.active) ? h.samplers[state.active]!.probe(state.t) : undefined;
    const k = state.keyframe;
    if (k >= 0 && k < state.points.length) {
      const q = state.points[k]!;
      if (!body.isEditing || !gizmoDragging) body.setOrientation(...q);
      const c = h.shown();
      view.setMarker(c[4 * k] ?? 0, c[4 * k + 1] ?? 0, c[4 * k + 2] ?? 0, (c[4 * k + 3] ?? 0) > 0);
      h.editHint.textContent = tr('s3.figure.editingKeyframe', { name: h.names()[k]! });
    } else if (probe) {
      body.setOrientation(probe[PROBE.w]!, probe[PROBE.x]!, probe[PROBE.y]!, probe[PROBE.z]!);
      view.setMarker(probe[PROBE.px]!, probe[PROBE.py]!, probe[PROBE.pz]!, probe[PROBE.visible]! > 0);
      h.editHint.textContent = '';
    } else {
      view.setMarker(0, 0, 0, false);
      h.editHint.textContent = '';
    }
    const now = performance.now();
    if (!player.playing || now - lastReadout > READOUT_MS) {
      lastReadout = now;
      h.readout.textContent = probe
        ? `t = ${state.t.toFixed(3)}   q(t) = (${f3(probe[PROBE.w]!)}, ${f3(probe[PROBE.x]!)}, ${f3(probe[PROBE.y]!)}, ${f3(probe[PROBE.z]!)})` +
          `   |ω| = ${probe[PROBE.omega]!.toPrecision(3)}`
        : `t = ${state.t.toFixed(3)}   q(t) ${tr('figure.undefined')}`;
    }
    if (player.playing) {
      view.renderNow();
      body.renderNow();
    }
  }

  function setPlaying(on: boolean): void {
    if (on) {
      if (h.state.keyframe >= 0) setKeyframe(-1, false);
      player.t = h.state.t;
      player.speed = h.state.speed;
      player.play();
    } else {
      player.pause();
      h.state = { ...h.state, t: quantize(h.state.t) };
      h.panel().showT(h.state.t);
    }
    h.state = { ...h.state, play: on };
    h.panel().setPlaying(on);
  }

  function setKeyframe(i: number, report = true): void {
    h.state = { ...h.state, keyframe: i };
    if (i >= 0) {
      if (player.playing) setPlaying(false);
      const state = h.state;
      if (h.defined(state.active)) h.state = { ...state, t: quantize(h.samplers[state.active]!.keyTimes[i] ?? 0) };
      h.panel().showT(h.state.t);
      h.pick(i);
    }
    body.setEditing(i >= 0);
    h.sync();
    updateBody();
    if (report) h.changed();
  }

  return {
    get playing() {
      return player.playing;
    },
    pause: () => player.pause(),
    setPlaying,
    setKeyframe,
    scrub(t, final, showT = false) {
      if (player.playing) setPlaying(false);
      if (h.state.keyframe >= 0) setKeyframe(-1, false);
      h.state = { ...h.state, t: quantize(t) };
      if (showT) h.panel().showT(h.state.t);
      updateBody();
      if (final) h.changed();
    },
    setSpeed(v, final) {
      h.state = { ...h.state, speed: quantize(v) };
      player.speed = h.state.speed;
      if (final) h.changed();
    },
    updateBody,
    afterDraw(moveBody) {
      if (moveBody) updateBody();
      else {
        view.renderNow();
        body.requestRender();
      }
    },
  };
}
