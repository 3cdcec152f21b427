/**
 * Projector mode (a lecture hall): the curves and the control polygon drawn `PROJECTOR_WIDTH`
 * times as wide, and the `projector` class on the figure's root, with which `panel.css` makes
 * the point labels, axis names and tick values large and the panel's text high-contrast.
 */
import type { WasmLine } from '../scene/wasmLine';

/** How many times wider the curves and the polygon are drawn in projector mode. */
export const PROJECTOR_WIDTH = 2.5;

/**
 * Brings the figure `root` and its `lines` (curves and polygon) to projector mode `on`;
 * returns whether anything changed (the caller redraws then).
 */
export function applyProjector(root: HTMLElement, lines: readonly WasmLine[], on: boolean): boolean {
  if (root.classList.contains('projector') === on) return false;
  root.classList.toggle('projector', on);
  for (const l of lines) l.setWidthFactor(on ? PROJECTOR_WIDTH : 1);
  return true;
}
