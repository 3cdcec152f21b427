/** The error both halves of the wasm core throw (`wasm/src/js/error.rs`). */

/** The error the core throws; `param`/`value`/`min`/`max` are set for range errors. */
export interface CurveError extends Error {
  code: string;
  param?: string;
  value?: number;
  min?: number;
  max?: number;
}

export function isCurveError(e: unknown): e is CurveError {
  return e instanceof Error && typeof (e as Partial<CurveError>).code === 'string';
}

/** The text to show for anything a call threw: a CurveError's message, or the error's own. */
export function errorMessage(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}
