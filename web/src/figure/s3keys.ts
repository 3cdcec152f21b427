/**
 * The S³ projection view's keyboard: N selects the next point (Shift+N the previous), the
 * arrow keys and PageUp/PageDown turn the selected point along the view's right, up and
 * viewing directions on S³ (Shift: a tenth of the step; see s3nudge.ts), A / Insert / Delete
 * add, insert and delete spline points.
 */
import type { PlaneAngles, S3Api } from '../core/s3api';
import { errorMessage } from '../i18n/errors';
import type { S3View } from '../scene/s3view';
import { normalizeQuat, type Quat4, type S3State } from '../state/s3';
import { turnAlongView, turnKeepingHidden, type Vec3 } from './s3nudge';

/** Keyboard turn of the selected point (radians on S³; Shift: a tenth). */
export const S3_KEY_STEP = 0.02;

export interface S3KeyActions {
  api: S3Api;
  state(): S3State;
  /** The selected point. */
  selected(): number;
  names(): string[];
  editPoints(edit: 'add' | 'insert' | 'delete'): void;
  /** Selects point i (the next keyframe while one is edited). */
  next(i: number): void;
  /** Point i turned to q (undefined: it cannot turn that way in this view). */
  turn(i: number, q: Quat4 | undefined): void;
  error(message: string): void;
}

/** Listens on the view's canvas until `signal` aborts. */
export function s3Keys(view: S3View, signal: AbortSignal, a: S3KeyActions): void {
  view.renderer.domElement.addEventListener(
    'keydown',
    (e) => {
      const key = e.key;
      const count = a.state().points.length;
      const sel = a.selected();
      if (key === 'Delete' || key === 'Backspace') a.editPoints('delete');
      else if (key === 'Insert') a.editPoints('insert');
      else if (key === 'a' || key === 'A') a.editPoints('add');
      else if (key === 'n' || key === 'N') a.next((sel + (e.shiftKey ? count - 1 : 1)) % count);
      else if (key.startsWith('Arrow') || key === 'PageUp' || key === 'PageDown') {
        // The camera's right (x), up (y) and towards-the-viewer (z) axes.
        const m = view.camera.matrixWorld.elements;
        const axis = key === 'ArrowLeft' || key === 'ArrowRight' ? 0 : key === 'ArrowUp' || key === 'ArrowDown' ? 1 : 2;
        const sign = key === 'ArrowLeft' || key === 'ArrowDown' || key === 'PageDown' ? -1 : 1;
        const dir: Vec3 = [sign * m[4 * axis]!, sign * m[4 * axis + 1]!, sign * m[4 * axis + 2]!];
        nudge(sel, dir, e.shiftKey ? S3_KEY_STEP / 10 : S3_KEY_STEP);
      } else return;
      e.preventDefault();
    },
    { signal },
  );

  /** Turns point i by `angle` along the view direction `dir`; refused moves keep the point. */
  function nudge(i: number, dir: Vec3, angle: number): void {
    const state = a.state();
    const old = state.points[i]!;
    const pole = state.pole ?? [-1, 0, 0, 0];
    const rotation = a.api.rotation(state.rotation.map((d) => (d * Math.PI) / 180) as unknown as PlaneAngles);
    let q: Quat4 | undefined;
    try {
      // The w = 0 view keeps the hidden coordinate (as its drag does); the others turn freely.
      const turned =
        state.projection === 'w0'
          ? turnKeepingHidden(old, dir, angle, rotation)
          : turnAlongView(old, dir, angle, (x) => {
              const p = a.api.project([x as Quat4], state.projection, rotation, pole);
              return [p[0]!, p[1]!, p[2]!];
            });
      q = turned && normalizeQuat(turned);
    } catch (e) {
      a.error(errorMessage(e));
      return;
    }
    a.turn(i, q);
  }
}
