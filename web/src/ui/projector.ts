/**
 * Projector mode (a lecture hall): the curves and the control polygon drawn `PROJECTOR_WIDTH`
 * times as wide, faint reference lines (the S³ grid) in a darker grey, and the `projector`
 * class on the figure's root, with which `panel.css` makes the point labels, axis names and
 * tick values large and the panel's text high-contrast.
 */
import type { WasmLine } from '../scene/wasmLine';

/** How many times wider the curves and the polygon are drawn in projector mode. */
export const PROJECTOR_WIDTH = 2.5;
/** The colour of faint reference lines in projector mode (a washed-out projector loses light greys). */
export const PROJECTOR_REFERENCE = '#6b7280';
const ownColour = new WeakMap<WasmLine, string>();

/**
 * Brings the figure `root`, its `lines` (curves and polygon) and its `reference` lines to
 * projector mode `on`; returns whether anything changed (the caller redraws then).
 */
export function applyProjector(root: HTMLElement, lines: readonly WasmLine[], on: boolean, reference: readonly WasmLine[] = []): boolean {
  if (root.classList.contains('projector') === on) return false;
  root.classList.toggle('projector', on);
  for (const l of lines) l.setWidthFactor(on ? PROJECTOR_WIDTH : 1);
  for (const l of reference) {
    if (!ownColour.has(l)) ownColour.set(l, `#${l.material.color.getHexString()}`);
    l.material.color.set(on ? PROJECTOR_REFERENCE : ownColour.get(l)!);
  }
  return true;
}
