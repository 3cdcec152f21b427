/**
 * `shape-splines/s3`: the S³ API of the package (thesis chapter 3: unit quaternions, the
 * shape-parameter spherical Bézier curve, the G¹ spline, the cumulative curve, projections),
 * over the same library module as `shape-splines`.
 *
 * ```ts
 * import { loadS3 } from 'shape-splines/s3';
 * const s3 = await loadS3();
 * s3.evaluate({ kind: 'bezier', points: [[1,0,0,0],[0.8,0.6,0,0],[0.6,0,0.8,0],[0,0,1,0]], lambdas: [0.5,-1,0.25] }, [0.5]);
 * ```
 */
import type { S3Batching } from '../core/batch.js';
import type { S3Api } from '../core/s3core.js';
import type { S3Constructions } from '../core/s3constructions.js';
import type { ArenaInput, ArenaResult } from '../core/s3arena.js';
import { S3UniformSampling } from '../core/s3uniform.js';
import { loadAll } from './index.js';
import type { WasmSource } from './source.js';

export { isCurveError, type CurveError } from '../core/errors.js';
export type { S3Api, S3CurveSpec, S3Kind, S3ParamSpec, S3Examples, Quat, ProjectionId, Rotation4, PlaneAngles } from '../core/s3core.js';
export { S3_KINDS, PROJECTIONS } from '../core/s3core.js';
export { S3Batching } from '../core/batch.js';
export type { S3BezierSpec, S3SplineSpec, S3JointCheck, S3Limits, S3Constructions } from '../core/s3constructions.js';
export { S3UniformSampling, MAX_UNIFORM_POINTS } from '../core/s3uniform.js';
export { ARENA_METHODS, type ArenaMethod, type ArenaMethodId, type ArenaTimes, type ArenaAlignment, type ArenaContinuity, type ArenaInput, type ArenaJoint, type ArenaMetrics, type ArenaMethodResult, type ArenaResult } from '../core/s3arena.js';
export type { WasmSource } from './source.js';

/** The S³ API of the package: `evaluate`, `derivative`, `sampleUniform` on the fast kernels, and zero-copy forms. */
export interface S3Library extends S3Api {
  /** Every construction of chapter 3 in f64: the algebra on any quaternion, Algorithm 1's levels, Theorem 1, the spline's quantities. */
  readonly constructions: S3Constructions;
  /** A new zero-copy batch for any kind (t and the output in wasm memory). */
  batch(): S3Batching;
  /** A new zero-copy uniform sampler of an Algorithm-1 curve. */
  uniform(): S3UniformSampling;
  /** The rotation-spline arena: methods on the same keyframes, times and alignment, sampled and measured (continuity, max |ω|, |ω̇|, energy, turning, spread, angle to a reference). */
  arena(input: ArenaInput): ArenaResult;
}

/** Loads the library module once (see `loadShapeSplines`) and returns the S³ API. */
export async function loadS3(source?: WasmSource): Promise<S3Library> {
  const lib = await loadAll(source);
  return { ...lib.s3, constructions: lib.s3c, batch: () => lib.s3Batch(), uniform: () => new S3UniformSampling(), arena: lib.arena };
}
