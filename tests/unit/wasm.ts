/** Loads the built wasm core in Node for the unit suites. */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { loadShapeSplines, type ShapeSplines } from '../../web/src/core/api';

export function loadCore(): Promise<ShapeSplines> {
  const bytes = readFileSync(resolve(import.meta.dirname, '../../web/pkg/shape_splines_bg.wasm'));
  return loadShapeSplines(bytes);
}
