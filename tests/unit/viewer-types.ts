/**
 * Compile-time check (tsc --noEmit, no test runner): the declarations the package ships for
 * `shape-splines/viewer` (web/src/package/viewer.d.ts) describe the real element class — the
 * real one must be assignable to the declared one, member by member.
 */
import type { ShapeSplinesFigure as Real } from '../../web/src/element/element';
import type { ShapeSplinesFigure as Declared } from '../../web/src/package/viewer';

export const realIsDeclared = (r: Real): Declared => r;
export const realStatics = (r: typeof import('../../web/src/element/element').ShapeSplinesFigure): { observedAttributes: readonly string[]; wasmMemoryBytes(): number } => r;
