/**
 * Undo / redo of a figure's state (Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y, and the panel's buttons).
 * A step stores what changed — the leaves of the state that differ between the states before
 * and after, each with both values — not the states themselves: a drag stores one point, a
 * slider one number (arrays of a new length, e.g. points added, are stored whole). At most
 * `limit` steps are kept (500; the oldest go first).
 *
 * What makes a step: a final change (a drag's release, a slider's release, a typed value, an
 * action) that changes more than the selection. View fields — the cameras, the player's t and
 * play — are never part of a step: moving the camera is not undone, and undoing keeps the
 * camera where it is. A change of the selection alone (a picked point, the active set) is not
 * a step either, but a step records the selection it changed with. Loading a link or a file
 * starts a new, empty history (`reset`).
 */

type Path = readonly (string | number)[];
/** One changed leaf: its path in the state and its values before and after (undefined: absent). */
interface Change {
  path: Path;
  before: unknown;
  after: unknown;
}
type Step = readonly Change[];

/** Never part of a step (the views' cameras, the player). */
const VIEW_KEYS = new Set(['camera', 'bodyCamera', 't', 'play']);
/** A step records them, but a change of these alone is not a step. */
const SELECTION_KEYS = new Set(['point', 'keyframe', 'segmentSel', 'jointSel', 'active', 'allAtOnce']);

const isRecord = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);

/** Appends the changed leaves between `a` and `b` under `path` to `out`. */
function diff(a: unknown, b: unknown, path: Path, out: Change[]): void {
  if (Object.is(a, b)) return;
  if (Array.isArray(a) && Array.isArray(b) && a.length === b.length) {
    a.forEach((x, i) => diff(x, b[i], [...path, i], out));
    return;
  }
  if (isRecord(a) && isRecord(b)) {
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
      if (path.length === 0 && VIEW_KEYS.has(k)) continue;
      diff(a[k], b[k], [...path, k], out);
    }
    return;
  }
  out.push({ path, before: structuredClone(a), after: structuredClone(b) });
}

/** A copy of `state` with the step's values (`side`) written at their paths. */
function apply<S>(state: S, step: Step, side: 'before' | 'after'): S {
  const out = structuredClone(state) as unknown as Record<string | number, unknown>;
  for (const c of step) {
    const value = c[side];
    let node = out;
    c.path.slice(0, -1).forEach((k) => {
      node = node[k] as Record<string | number, unknown>;
    });
    const last = c.path[c.path.length - 1]!;
    if (value === undefined) delete node[last];
    else node[last] = structuredClone(value);
  }
  return out as unknown as S;
}

export class History<S> {
  private base: S | undefined;
  private readonly undos: Step[] = [];
  private readonly redos: Step[] = [];

  constructor(readonly limit = 500) {}

  get canUndo(): boolean {
    return this.undos.length > 0;
  }
  get canRedo(): boolean {
    return this.redos.length > 0;
  }
  /** Steps that can be undone / redone. */
  get size(): { undo: number; redo: number } {
    return { undo: this.undos.length, redo: this.redos.length };
  }

  /** Starts an empty history at `state` (a mount, a loaded link or file, a state set from outside). */
  reset(state: S): void {
    this.base = structuredClone(state);
    this.undos.length = 0;
    this.redos.length = 0;
  }

  /** Records a final change to `state`; true when it became a step. */
  commit(state: S): boolean {
    if (this.base === undefined) {
      this.reset(state);
      return false;
    }
    const changes: Change[] = [];
    diff(this.base, state, [], changes);
    this.base = structuredClone(state);
    if (changes.every((c) => SELECTION_KEYS.has(String(c.path[0])))) return false;
    this.undos.push(changes);
    if (this.undos.length > this.limit) this.undos.shift();
    this.redos.length = 0;
    return true;
  }

  /** The state one step back from `current` (undefined when there is none); the step moves to the redo list. */
  undo(current: S): S | undefined {
    const step = this.undos.pop();
    if (!step) return undefined;
    this.redos.push(step);
    return apply(current, step, 'before');
  }

  /** The state one step forward from `current` (undefined when there is none). */
  redo(current: S): S | undefined {
    const step = this.redos.pop();
    if (!step) return undefined;
    this.undos.push(step);
    return apply(current, step, 'after');
  }

  /** The state the figure shows after an undo or redo (it may have normalised it): the base of the next step. */
  settle(state: S): void {
    this.base = structuredClone(state);
  }
}
