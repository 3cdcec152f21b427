/** Helpers for the section files. */
import { PRESETS, type PresetState } from '../presets';

/** A preset of web/src/presets.ts by id (the teaching page shows the app's own presets). */
export function preset(id: string): PresetState {
  const p = PRESETS.find((x) => x.id === id);
  if (!p) throw new Error(`teaching page: unknown preset ${id}`);
  return p.state;
}

/** TeX without escaping backslashes. */
export const tex = String.raw;
