/**
 * The Figure contract: what every page (the app, the teaching page, the embed) and the
 * `<shape-splines-figure>` element hold of an R³ or an S³ figure, whichever it is.
 *
 * ```ts
 * const figure = await mountR3(host, { initial: state });   // figure/mountR3.ts (S³: mountS3)
 * figure.addEventListener('change', (e) => save(e.detail.state, e.detail.final));
 * figure.setState(other);          // replaces the whole state
 * figure.suspend();                // off-screen: GPU and wasm released, a still image shown
 * await figure.resume();           // rebuilt from the kept state
 * figure.destroy();                // frees everything; the figure is gone
 * ```
 *
 * Lifecycle. A mounted figure is live; `suspend()` keeps its state, puts a still image of it
 * (each canvas read back as an <img>, the panel as it was, inert) in its place and destroys
 * the live figure: its wasm samplers are freed, its geometries, materials and renderers
 * disposed and its WebGL contexts released at once (`forceContextLoss`), so that a page with
 * many figures stays under the browser's cap on live contexts (about 16 in Chromium; an S³
 * figure uses two). `resume()` mounts a new live figure from the kept state; `destroy()`
 * frees everything and removes the figure (a suspended one: its still image).
 *
 * Events: `change` (a `CustomEvent` whose `detail` is `{ state, final }`: `final` is false
 * while a drag or a slider move is under way) on every change the user makes, and on undo and
 * redo; `suspend` and `resume` (plain events) when the figure goes off and comes back.
 *
 * Undo / redo (figure/history.ts): `undo()`, `redo()`, `canUndo`, `canRedo`; Ctrl+Z,
 * Ctrl+Shift+Z and Ctrl+Y on the figure (or on `keys`), and the panel's two buttons. A state
 * set from outside (`setState`: a pasted link) or loaded from a file starts a new history.
 */
import type { GpuMemory } from '../scene/dispose';
// Loaded beside the first live figure, not with the page's entry (the app's bundle budget).
import type { History } from './history';
import type { stillImage as StillImage } from './still';

export type Space = 'r3' | 's3';

/** The `detail` of a `change` event: the state after the change (a copy of its own). */
export interface ChangeDetail<S> {
  readonly state: S;
  readonly final: boolean;
}

/** What the contract needs of a live figure (`R3Figure`, `S3Figure`). */
export interface LiveFigure<S> {
  state(): S;
  setState(s: S, frameCamera?: boolean): void;
  destroy(): GpuMemory;
  readonly views: readonly { renderer: { domElement: HTMLCanvasElement }; renderNow(): void }[];
  readonly root: HTMLElement;
  /** Enables the panel's Undo and Redo buttons. */
  showHistory?(canUndo: boolean, canRedo: boolean): void;
}

/** What a live figure reports: the state after a change, whether it is final, and whether it
 * was loaded (a file: a new history starts). */
export type Report<S> = (s: S, final: boolean, loaded?: boolean) => void;

/** The undo / redo actions a live figure offers in its panel. */
export interface HistoryActions {
  undo(): void;
  redo(): void;
}

export interface FigureOptions<S> {
  /** Called on every change, as the `change` event (the app writes its URL from it). */
  onChange?(s: S, final: boolean): void;
  /** Where Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y are heard (default: the host; the app: the document). */
  keys?: EventTarget;
}

/**
 * Mounts a live figure into the contract's host: from the mount options' state (`from`
 * undefined, the first mount) or from a kept state (a resume). `report` is to be called on
 * every state change.
 */
export type MountLive<S, H extends LiveFigure<S>> = (from: { state: S; frameCamera: boolean } | undefined, report: Report<S>, history: HistoryActions) => Promise<H>;

/** Whether a key event is an undo (-1), a redo (+1) or neither (0). */
function historyKey(e: KeyboardEvent): -1 | 0 | 1 {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return 0;
  const k = e.key.toLowerCase();
  if (k === 'z') return e.shiftKey ? 1 : -1;
  if (k === 'y' && !e.shiftKey) return 1;
  return 0;
}

/** A text field keeps its own Ctrl+Z (undoing the typing). */
function isTextField(t: EventTarget | null): boolean {
  const el = t as HTMLElement | null;
  if (!el || !('tagName' in el)) return false;
  if (el.tagName === 'TEXTAREA' || el.isContentEditable) return true;
  return el.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'range'].includes((el as HTMLInputElement).type);
}

const NOTHING: GpuMemory = { geometries: 0, textures: 0 };

export class Figure<S, H extends LiveFigure<S> = LiveFigure<S>> extends EventTarget {
  private live: H | undefined;
  private kept: S | undefined;
  private frameOnResume = false;
  private still: HTMLElement | undefined;
  private resuming: Promise<void> | undefined;
  private suspendAfterResume = false;
  private destroyed = false;
  /** True while a live figure is being mounted (its own first report is not a change). */
  private quiet = true;
  /** What the renderers still held when the last live figure was destroyed (both 0: no leak). */
  lastRelease: GpuMemory = NOTHING;
  private history!: History<S>;
  private still_!: typeof StillImage;
  private readonly keyTarget: EventTarget;
  private readonly actions: HistoryActions = { undo: () => this.undo(), redo: () => this.redo() };

  private constructor(
    readonly space: Space,
    readonly host: HTMLElement,
    private readonly mountLive: MountLive<S, H>,
    private readonly options: FigureOptions<S>,
  ) {
    super();
    this.keyTarget = options.keys ?? host;
    // Capture: lil-gui's controllers stop the keys that reach them from going further.
    this.keyTarget.addEventListener('keydown', this.onKey, true);
  }

  /** Mounts the first live figure and returns the contract over it. */
  static async create<S, H extends LiveFigure<S>>(space: Space, host: HTMLElement, mountLive: MountLive<S, H>, options: FigureOptions<S> = {}): Promise<Figure<S, H>> {
    const f = new Figure<S, H>(space, host, mountLive, options);
    try {
      const [{ History }, { stillImage }, live] = await Promise.all([import('./history'), import('./still'), mountLive(undefined, f.report, f.actions)]);
      f.history = new History<S>();
      f.still_ = stillImage;
      f.live = live;
    } catch (e) {
      f.keyTarget.removeEventListener('keydown', f.onKey, true);
      throw e;
    }
    f.history.reset(f.live.state());
    f.showHistory();
    f.quiet = false;
    return f;
  }

  private readonly onKey = (e: Event): void => {
    const k = e as KeyboardEvent;
    const dir = historyKey(k);
    if (dir === 0 || k.defaultPrevented || isTextField(k.target)) return;
    // Heard on the document (the app): only when no other figure or field has the focus.
    if (this.keyTarget !== this.host && k.target instanceof Node && k.target !== document.body && !this.host.contains(k.target)) return;
    k.preventDefault();
    if (dir < 0) this.undo();
    else this.redo();
  };

  private showHistory(): void {
    this.live?.showHistory?.(this.history.canUndo, this.history.canRedo);
  }

  get canUndo(): boolean {
    return this.history.canUndo;
  }
  get canRedo(): boolean {
    return this.history.canRedo;
  }
  /** Steps that can be undone and redone. */
  get steps(): { undo: number; redo: number } {
    return this.history.size;
  }

  /** Undoes the last step (no-op when there is none); reported as a final change. */
  undo(): void {
    if (this.quiet) return;
    this.travel(this.history.undo(this.getState()));
  }

  /** Redoes the last undone step. */
  redo(): void {
    if (this.quiet) return;
    this.travel(this.history.redo(this.getState()));
  }

  private travel(target: S | undefined): void {
    if (target === undefined || this.destroyed) return;
    this.applyQuietly(target, false);
    const now = this.getState();
    this.history.settle(now);
    this.showHistory();
    this.emit(now, true);
  }

  private readonly report: Report<S> = (s, final, loaded = false): void => {
    if (this.quiet) return;
    if (loaded) this.history.reset(s);
    else if (final) this.history.commit(s);
    if (final) this.showHistory();
    this.emit(s, final);
  };

  private emit(s: S, final: boolean): void {
    this.options.onChange?.(s, final);
    let copy: S | undefined;
    this.dispatchEvent(
      new CustomEvent<ChangeDetail<S>>('change', {
        detail: {
          final,
          // Copied when read: a drag reports every move, most listeners read only some.
          get state() {
            return (copy ??= structuredClone(s));
          },
        },
      }),
    );
  };

  /** The live figure (its extra methods: notify, sampled points…); undefined while suspended or destroyed. */
  get inner(): H | undefined {
    return this.live;
  }

  get suspended(): boolean {
    return !this.destroyed && this.live === undefined;
  }

  get isDestroyed(): boolean {
    return this.destroyed;
  }

  /** The current state (a copy). */
  getState(): S {
    if (this.live) return this.live.state();
    if (this.kept === undefined) throw new Error('destroyed'); // a programming error (the figure was destroyed), not a message for the page
    return structuredClone(this.kept);
  }

  /** Replaces the whole state (kept for the resume while suspended) and starts a new history; no `change` event. */
  setState(s: S, frameCamera = false): void {
    if (this.destroyed) return;
    this.applyQuietly(s, frameCamera);
    this.history.reset(this.getState());
    this.showHistory();
  }

  /** Gives the live figure (or the kept state) a new state; what the figure reports while it
   * takes it (a panel rebuilt, a selection clamped) is part of it, not a change of its own. */
  private applyQuietly(s: S, frameCamera: boolean): void {
    if (!this.live) {
      this.kept = structuredClone(s);
      this.frameOnResume ||= frameCamera;
      return;
    }
    const was = this.quiet;
    this.quiet = true;
    try {
      this.live.setState(s, frameCamera);
    } finally {
      this.quiet = was;
    }
  }

  /** Releases the live figure and shows its still image (no-op when already suspended). */
  suspend(): void {
    if (this.destroyed) return;
    if (this.resuming) {
      this.suspendAfterResume = true;
      return;
    }
    const live = this.live;
    if (!live) return;
    this.kept = live.state();
    this.frameOnResume = false;
    const still = this.still_(live);
    live.root.before(still);
    this.still = still;
    this.live = undefined;
    this.lastRelease = live.destroy();
    this.dispatchEvent(new Event('suspend'));
  }

  /** Mounts a live figure again from the kept state (resolves when it is drawn). */
  resume(): Promise<void> {
    this.suspendAfterResume = false;
    if (this.destroyed || this.live) return Promise.resolve();
    this.resuming ??= (async () => {
      this.quiet = true;
      try {
        const live = await this.mountLive({ state: this.kept!, frameCamera: this.frameOnResume }, this.report, this.actions);
        if (this.destroyed) {
          this.lastRelease = live.destroy();
          return;
        }
        this.live = live;
        this.kept = undefined;
        this.still?.remove();
        this.still = undefined;
        this.showHistory();
      } finally {
        this.quiet = false;
        this.resuming = undefined;
      }
      this.dispatchEvent(new Event('resume'));
      if (this.suspendAfterResume) {
        this.suspendAfterResume = false;
        this.suspend();
      }
    })();
    return this.resuming;
  }

  /** Frees everything (wasm, GPU, listeners, observers, frames, timers) and removes the figure's DOM. */
  destroy(): GpuMemory {
    if (this.destroyed) return NOTHING;
    this.destroyed = true;
    this.keyTarget.removeEventListener('keydown', this.onKey, true);
    this.still?.remove();
    this.still = undefined;
    this.kept = undefined;
    if (this.live) this.lastRelease = this.live.destroy();
    this.live = undefined;
    return this.lastRelease;
  }
}
