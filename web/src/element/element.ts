/**
 * `<shape-splines-figure>`: a Shape Splines figure as a custom element, for any HTML page.
 *
 * ```html
 * <script type="module" src="https://example.org/shape-splines/shape-splines-figure.js"></script>
 * <shape-splines-figure state="v=2&family=lambda_mu&deg=3&g=1,0" controls="lambda,mu" plots="basis"></shape-splines-figure>
 * ```
 *
 * Attributes: `state` (a share link's hash, readable or compressed: the R³ or the S³ figure,
 * by its `space`), `controls` (comma-separated data-control ids; absent: the figure's shape
 * parameters; `full`: the whole panel; empty: none), `plots` (R³: basis, curvature, torsion;
 * S³: body, omega), `lang` (`en` or `zh`). Property `state`: the current state as a readable
 * hash (setting it replaces the state). Event `change` (`detail: { state, final }`, the state
 * as a readable hash; it bubbles out of the shadow root). `figure`: the figure under the
 * Figure contract (figure/contract.ts), once mounted.
 *
 * The figure lives in the element's shadow root with the site's stylesheet linked there
 * (resolved from this module's URL), so the host's CSS does not reach it and its CSS does not
 * reach the host; nothing is inlined (a host may forbid inline styles). An element far
 * off-screen is suspended (its WebGL contexts released, a still image shown) and resumed as
 * it comes back, so a page may hold many figures; a removed element frees everything.
 */
import stylesheet from './element.css?url';
import { loadTables, parseLang, setLang } from '../i18n';
import { r3Wasm } from '../core/wasm_r3';
import { s3Wasm } from '../core/wasm_s3';
import { mountHashFigure, spaceOfHash, type HashFigure } from './hashFigure';
import type { GpuMemory } from '../scene/dispose';
import type { Figure } from '../figure/contract';
import type { R3Figure } from '../figure/r3figure';
import type { S3Figure } from '../figure/s3figure';
import type { PublicR3Figure, PublicS3Figure } from '../figure/exposeFigure';
import type { ViewState } from '../state/schema';
import type { S3State } from '../state/s3';

const idList = (raw: string | null): string[] | 'full' | undefined => {
  if (raw === null) return undefined;
  if (raw.trim() === 'full') return 'full';
  return raw
    .split(',')
    .map((c) => c.trim())
    .filter((c) => /^[A-Za-z0-9_-]{1,40}$/.test(c));
};

/** Mounts run one after another: the language is the page's while a figure builds its text. */
let mounting: Promise<unknown> = Promise.resolve();

export class ShapeSplinesFigure extends HTMLElement {
  static readonly observedAttributes = ['state', 'controls', 'plots', 'lang'];
  /** Bytes of wasm linear memory of the page's Shape Splines modules (diagnostics). */
  static wasmMemoryBytes(): number {
    return wasmMemoryBytes();
  }
  private readonly shadow: ShadowRoot;
  private readonly frame: HTMLDivElement;
  private live: HashFigure | undefined;
  /** The live figure as scripts see it (the contract and `script`, no internals). */
  private exposed: PublicR3Figure | PublicS3Figure | undefined;
  /** The state before the figure mounts, or while it remounts. */
  private pending: string | undefined;
  private generation = 0;
  private observer: IntersectionObserver | undefined;
  private near = false;
  /** A mount is under way. */
  private inFlight = false;
  private readyResolve: (() => void) | undefined;
  /** Resolves when the figure has mounted (again after a remount). */
  ready: Promise<void> = new Promise((r) => (this.readyResolve = r));
  /** What the renderers still held when the last figure was destroyed (diagnostics; both 0: no leak). */
  lastRelease: GpuMemory = { geometries: 0, textures: 0 };

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    const link = document.createElement('link');
    link.rel = 'stylesheet';
    link.href = new URL(stylesheet, import.meta.url).href;
    this.frame = document.createElement('div');
    this.frame.className = 'ss-root';
    this.shadow.append(link, this.frame);
  }

  /** The figure under the Figure contract, with its scripting handle (figure/exposeFigure.ts), as the app exposes its own; undefined before it mounts. */
  get figure(): PublicR3Figure | PublicS3Figure | undefined {
    return this.live ? this.exposed : undefined;
  }

  /** The space of the figure ('r3' or 's3'). */
  get space(): 'r3' | 's3' {
    return this.live?.space ?? spaceOfHash(this.state);
  }

  /** The current state as a readable share-link hash. */
  get state(): string {
    if (this.live && this.pending === undefined) return this.live.hash();
    return this.pending ?? this.getAttribute('state') ?? '';
  }

  set state(hash: string) {
    this.applyState(String(hash));
  }

  private applyState(hash: string): void {
    if (this.live && this.pending === undefined && spaceOfHash(hash) === this.live.space) {
      if (hash.replace(/^#/, '') !== this.live.hash()) this.live.setHash(hash);
      return;
    }
    this.pending = hash;
    if (this.live) this.remount();
  }

  connectedCallback(): void {
    this.observer = new IntersectionObserver(
      (entries) => {
        this.near = entries[entries.length - 1]!.isIntersecting;
        if (!this.live && !this.inFlight && this.near) this.remount();
        const f = this.live?.figure;
        if (!f) return;
        if (this.near && f.suspended) this.resume(f);
        else if (!this.near && !f.suspended) f.suspend();
      },
      // Live from a screen away; suspended beyond it.
      { rootMargin: '100% 0px' },
    );
    this.observer.observe(this);
  }

  disconnectedCallback(): void {
    this.observer?.disconnect();
    this.observer = undefined;
    this.teardown();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value || !this.isConnected) return;
    if (name === 'state') this.applyState(value ?? '');
    else if (this.live) {
      this.pending = this.state;
      this.remount();
    }
  }

  /** Resumes a suspended figure in its own language, queued like a mount (the strings are the page's). */
  private resume(f: HashFigure['figure']): void {
    const lang = this.lang_();
    const generation = this.generation;
    mounting = mounting
      .then(async () => {
        if (generation !== this.generation || !f.suspended || !this.near) return;
        await loadTables(lang);
        setLang(lang);
        await f.resume();
      })
      .catch((e: unknown) => console.error('shape-splines-figure:', e));
  }

  private lang_(): 'en' | 'zh' {
    return parseLang(this.getAttribute('lang')) ?? 'en';
  }

  private teardown(): void {
    this.generation++;
    this.inFlight = false;
    if (this.live) {
      this.pending ??= this.live.hash();
      this.lastRelease = this.live.figure.destroy();
      this.live = undefined;
      this.ready = new Promise((r) => (this.readyResolve = r));
    }
  }

  /** (Re)mounts the figure from the pending state (or the attribute's). */
  private remount(): void {
    this.teardown();
    const generation = this.generation;
    const hash = this.pending ?? this.getAttribute('state') ?? '';
    const lang = this.lang_();
    const opts = {
      controls: idList(this.getAttribute('controls')),
      plots: (idList(this.getAttribute('plots')) as string[] | undefined) ?? [],
      onChange: (state: string, final: boolean) => this.dispatchEvent(new CustomEvent('change', { detail: { state, final }, bubbles: true, composed: true })),
    };
    this.inFlight = true;
    const run = mounting.then(async () => {
      if (generation !== this.generation) return;
      await loadTables(lang);
      setLang(lang);
      const [live, { exposeFigure }] = await Promise.all([mountHashFigure(this.frame, hash, { ...opts, controls: opts.controls === 'full' ? 'full' : opts.controls }), import('../figure/exposeFigure')]);
      if (generation !== this.generation) {
        live.figure.destroy();
        return;
      }
      this.live = live;
      this.exposed = live.space === 'r3' ? exposeFigure(live.figure as Figure<ViewState, R3Figure>) : exposeFigure(live.figure as unknown as Figure<S3State, S3Figure>);
      this.pending = undefined;
      live.figure.inner?.root.classList.add('embedded', 'in-element');
      if (opts.plots.length === 0) live.figure.inner?.root.classList.add('no-plots');
      if (opts.controls !== undefined && opts.controls !== 'full' && opts.controls.length === 0) live.figure.inner?.root.classList.add('no-controls');
      live.figure.addEventListener('resume', () => live.figure.inner?.root.classList.add('embedded', 'in-element'));
      if (!this.near) live.figure.suspend();
      this.readyResolve?.();
      this.dispatchEvent(new Event('ready'));
    });
    mounting = run
      .catch((e: unknown) => {
        console.error('shape-splines-figure:', e);
      })
      .finally(() => {
        if (generation === this.generation) this.inFlight = false;
      });
  }
}

/** Bytes of wasm linear memory in use by the page's Shape Splines modules (diagnostics). */
export function wasmMemoryBytes(): number {
  return r3Wasm.bytes() + s3Wasm.bytes();
}

if (!customElements.get('shape-splines-figure')) customElements.define('shape-splines-figure', ShapeSplinesFigure);
