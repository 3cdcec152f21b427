/**
 * What a page hands to scripts of its figures: the Figure contract (figure/contract.ts)
 * without the live figure (`inner`), with the scripting handle (`script`, figure/scripting.ts).
 * The app and the embed set it as `window.shapeSplinesFigure`, the teaching page as `figure` on
 * each figure's `<figure>` element, and `<shape-splines-figure>` as its `figure` property.
 */
import type { GpuMemory } from '../scene/dispose';
import type { ViewState } from '../state/schema';
import type { S3State } from '../state/s3';
import type { ChangeDetail, Figure, Space } from './contract';
import type { R3Figure } from './r3figure';
import type { S3Figure } from './s3figure';
import { r3Script, s3Script, type R3Script, type S3Script } from './scripting';

/** The Figure contract as a page exposes it, with its scripting handle. */
export interface PublicFigure<S, X> {
  readonly space: Space;
  getState(): S;
  setState(s: S): void;
  addEventListener(type: 'change', listener: (e: CustomEvent<ChangeDetail<S>>) => void): void;
  addEventListener(type: 'suspend' | 'resume', listener: (e: Event) => void): void;
  removeEventListener(type: string, listener: (e: never) => void): void;
  suspend(): void;
  resume(): Promise<void>;
  destroy(): GpuMemory;
  undo(): void;
  redo(): void;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  readonly steps: { undo: number; redo: number };
  readonly suspended: boolean;
  readonly isDestroyed: boolean;
  readonly script: X;
}

export type PublicR3Figure = PublicFigure<ViewState, R3Script>;
export type PublicS3Figure = PublicFigure<S3State, S3Script>;

declare global {
  interface Window {
    /** The page's figure (the app, the embed) as `exposeFigure` gives it; set before `<body data-ready="true">`. */
    shapeSplinesFigure?: PublicR3Figure | PublicS3Figure;
  }
}

/** A teaching figure's `<figure>` element: its figure, once it has mounted (teach/figures.ts). */
export interface FigureElement extends HTMLElement {
  figure?: PublicR3Figure | PublicS3Figure;
}

/** The contract of `f` as a page exposes it (no `inner`), with its scripting handle. */
export function exposeFigure(f: Figure<ViewState, R3Figure>): PublicR3Figure;
export function exposeFigure(f: Figure<S3State, S3Figure>): PublicS3Figure;
export function exposeFigure(f: Figure<ViewState, R3Figure> | Figure<S3State, S3Figure>): PublicR3Figure | PublicS3Figure {
  const script = f.space === 'r3' ? r3Script(f as Figure<ViewState, R3Figure>) : s3Script(f as Figure<S3State, S3Figure>);
  const g = f as Figure<unknown>;
  const exposed = {
    space: f.space,
    getState: () => g.getState(),
    setState: (s: unknown) => g.setState(s),
    addEventListener: (type: string, l: EventListener) => g.addEventListener(type, l),
    removeEventListener: (type: string, l: EventListener) => g.removeEventListener(type, l),
    suspend: () => g.suspend(),
    resume: () => g.resume(),
    destroy: () => g.destroy(),
    undo: () => g.undo(),
    redo: () => g.redo(),
    get canUndo() {
      return g.canUndo;
    },
    get canRedo() {
      return g.canRedo;
    },
    get steps() {
      return g.steps;
    },
    get suspended() {
      return g.suspended;
    },
    get isDestroyed() {
      return g.isDestroyed;
    },
    script,
  };
  return Object.freeze(exposed) as unknown as PublicR3Figure | PublicS3Figure;
}
