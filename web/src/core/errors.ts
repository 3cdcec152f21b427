/**
 * The error both halves of the wasm core throw (`wasm/src/js/error.rs`): the core writes the
 * English message and sets the error's fields (`code`, `param`, `value`, `min`, `max`, `what`,
 * `index`, `expected`, `given`, `family`, `id`, `first`, `second`). Its text in the page's
 * language is the UI's business: `web/src/i18n/errors.ts`.
 */

/** The error the core throws; `param`/`value`/`min`/`max` are set for range errors. */
export interface CurveError extends Error {
  code: string;
  param?: string;
  value?: number;
  min?: number;
  max?: number;
  what?: string;
  index?: number;
  expected?: number | string;
  given?: number;
  family?: string;
  id?: string;
  first?: number;
  second?: number;
}

export function isCurveError(e: unknown): e is CurveError {
  return e instanceof Error && typeof (e as Partial<CurveError>).code === 'string';
}
