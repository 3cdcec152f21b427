/**
 * `shape-splines/viewer`: the `<shape-splines-figure>` Web Component (web/src/element), a
 * prebuilt module of the site's build (`dist/shape-splines-figure.js` and its `element/`
 * chunks, stylesheet and wasm). Importing it defines the element:
 *
 * ```ts
 * import 'shape-splines/viewer';
 * const el = document.createElement('shape-splines-figure');
 * el.setAttribute('controls', 'lambda,mu');
 * el.state = '#v=2&family=lambda_mu&g=1,0';
 * el.addEventListener('change', (e) => console.log(e.detail.state));
 * document.body.append(el);
 * ```
 *
 * These declarations are checked against the element's class by tsc
 * (tests/unit/viewer-types.ts).
 */
export interface ShapeSplinesFigureChange {
  /** The figure's state as a readable share-link hash. */
  state: string;
  /** False while a drag or a slider drag goes on, true when it ends. */
  final: boolean;
}

export declare class ShapeSplinesFigure extends HTMLElement {
  /** `state` (a share-link hash), `controls`, `plots` and `lang`. */
  static readonly observedAttributes: string[];
  /** Bytes of wasm linear memory of the page's Shape Splines modules (diagnostics). */
  static wasmMemoryBytes(): number;
  /** Resolves when the figure has mounted (again after a remount). */
  ready: Promise<void>;
  /** What the renderers still held when the last figure was destroyed (diagnostics; both 0: no leak). */
  lastRelease: { geometries: number; textures: number };
  /** The space of the figure. */
  readonly space: 'r3' | 's3';
  /** The current state as a readable share-link hash; setting it changes the figure. */
  get state(): string;
  set state(hash: string);
}

declare global {
  interface HTMLElementTagNameMap {
    'shape-splines-figure': ShapeSplinesFigure;
  }
}
