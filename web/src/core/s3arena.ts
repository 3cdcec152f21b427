/**
 * The rotation-spline arena (issue 16) over the library module (`web/pkg/lib`, cargo
 * feature `api`; the facade is `wasm/src/js/arena.rs`, the mathematics
 * `wasm/src/sphere/arena/`): the thesis's S³ curves against the standard methods of
 * animation, on the same keyframes with the same keyframe times and one hemisphere
 * alignment, each sampled and measured.
 *
 * Conventions: a quaternion is `[w, x, y, z]` (scalar first), keyframes normalised on entry.
 * ω = q⁻¹q′ (pure; |ω| is the speed on S³, half the body's rotation rate), ω̇ its derivative.
 * Continuity is measured at each interior break (the keyframes; Kim–Kim–Shin's uniform knots).
 *
 * ```ts
 * const lib = await loadLibrary();
 * const r = lib.arena({ keyframes, times: 'centripetal', methods: [{ method: 'squad' }, { method: 'kim-kim-shin' }], samples: 200 });
 * r.methods[1].metrics.continuity;                  // 'C2'
 * ```
 */
import type * as lib from '../../pkg/lib/shape_splines_lib.js';
import { flatQuats, type Quat } from './s3core.js';

/** One method with its parameters. */
export type ArenaMethod =
  /** Piecewise slerp: interpolating, C⁰. */
  | { method: 'slerp' }
  /** Shoemake's squad with its standard intermediate points: interpolating, C¹ at uniform times (G¹ otherwise). */
  | { method: 'squad' }
  /** Catmull–Rom on S³: cubic Bézier by slerp de Casteljau with the Catmull–Rom tangents; interpolating, C¹. */
  | { method: 'catmull-rom' }
  /** Kochanek–Bartels, tension, continuity, bias ∈ [−1, 1] (all 0: Catmull–Rom); interpolating, C¹ for continuity 0. */
  | { method: 'kochanek-bartels'; tension: number; continuity: number; bias: number }
  /** The Barry–Goldman pyramid of slerps: non-uniform Catmull–Rom, a different curve; interpolating, C¹. */
  | { method: 'barry-goldman' }
  /** The cumulative cubic B-spline of Kim, Kim and Shin: approximating (ends interpolated), C²; uniform knots over [t0, tm]. */
  | { method: 'kim-kim-shin' }
  /** The thesis's G¹ spline (3.2), one (λ1, λ2, λ3) for every segment, tangent scale s (default 1); interpolating, G¹. */
  | { method: 'shape-spline'; lambdas: readonly [number, number, number]; tangentScale?: number }
  /** The thesis's cumulative λμ-B curve (3.4), exactly 4 keyframes: through q0 and q3 only. */
  | { method: 'cumulative'; lambda: number; mu: number };

/** The method ids, in the table's order. */
export const ARENA_METHODS = ['slerp', 'squad', 'catmull-rom', 'kochanek-bartels', 'barry-goldman', 'kim-kim-shin', 'shape-spline', 'cumulative'] as const;
export type ArenaMethodId = (typeof ARENA_METHODS)[number];

/** Keyframe times: uniform t_i = i; chordal Δ_i = θ_i = ∠(q_i, q_{i+1}) on S³; centripetal Δ_i = √θ_i; or given (increasing, one per keyframe). */
export type ArenaTimes = 'uniform' | 'chordal' | 'centripetal' | readonly number[];
/** Keyframes as given, or each flipped (q ↦ −q) into its aligned predecessor's hemisphere. */
export type ArenaAlignment = 'given' | 'predecessor';
/** A measured continuity class, in order: none < C0 < G1 < C1 < C2. */
export type ArenaContinuity = 'none' | 'C0' | 'G1' | 'C1' | 'C2';
const CLASSES: readonly ArenaContinuity[] = ['none', 'C0', 'G1', 'C1', 'C2'];

export interface ArenaInput {
  /** q0..qm (2 to 4096), wxyz. */
  keyframes: readonly Quat[];
  /** Default `uniform`. */
  times?: ArenaTimes;
  /** Default `given`. */
  alignment?: ArenaAlignment;
  /** 1 to 16 methods. */
  methods: readonly ArenaMethod[];
  /** Samples per method, evenly over [t0, tm] (2 to 100 000). */
  samples: number;
  /** Index into `methods` of the reference for `maxAngleToReference`. */
  reference?: number;
}

/** The measurements at one interior break, from the one-sided limits of the two pieces. */
export interface ArenaJoint {
  t: number;
  /** ‖q(t⁻) − q(t⁺)‖. */
  gap: number;
  /** Angle between q′(t⁻) and q′(t⁺) (radians); null where one vanishes. */
  tangentAngle: number | null;
  /** |ω(t⁺) − ω(t⁻)|. */
  omegaJump: number;
  /** |ω̇(t⁺) − ω̇(t⁻)|. */
  omegaDotJump: number;
  /** C0 if gap ≤ 1e-9, G1 if the angle ≤ 1e-6 too, C1 if |Δω| ≤ 1e-7 (1 + |ω|), C2 if |Δω̇| ≤ 1e-5 (1 + |ω̇| + (1 + |ω|)²) too. */
  continuity: ArenaContinuity;
}

/** One row of the table. */
export interface ArenaMetrics {
  interpolates: boolean;
  /** The least class over the breaks (C2 for one analytic piece). */
  continuity: ArenaContinuity;
  maxOmega: number;
  maxOmegaDot: number;
  /** ∫|ω̇|² dt over the piece interiors + Σ|Δω|² over the breaks. */
  energy: number;
  energyInterior: number;
  energyJumps: number;
  /** ∫|ω| dt: the length on S³. */
  turning: number;
  /** Time-weighted standard deviation of |ω|. */
  spread: number;
  /** max ∠(q(t), q_ref(t)) on S³ at the sample times; null without a reference. */
  maxAngleToReference: number | null;
}

export interface ArenaMethodResult {
  spec: ArenaMethod;
  metrics: ArenaMetrics;
  joints: ArenaJoint[];
  /** q at each sample time, wxyz (4 per sample). */
  q: Float64Array;
  /** |ω| at each sample time. */
  omega: Float64Array;
  /** |ω̇| at each sample time. */
  omegaDot: Float64Array;
}

export interface ArenaResult {
  /** The keyframe times t0..tm. */
  times: Float64Array;
  /** The keyframes as the methods used them (normalised, aligned). */
  keyframes: Quat[];
  /** The sample times. */
  t: Float64Array;
  methods: ArenaMethodResult[];
}

type Lib = typeof lib;

function paramsOf(m: ArenaMethod): number[] {
  switch (m.method) {
    case 'kochanek-bartels':
      return [m.tension, m.continuity, m.bias];
    case 'shape-spline':
      return [...m.lambdas, m.tangentScale ?? 1];
    case 'cumulative':
      return [m.lambda, m.mu];
    default:
      return [];
  }
}

const ROW_HEAD = 11;
const JOINT = 6;

/** The arena over an instantiated library module. */
export function s3ArenaOn(l: Lib): (input: ArenaInput) => ArenaResult {
  return (input) => {
    const times = input.times ?? 'uniform';
    const named = typeof times === 'string';
    const out = l.s3Arena(
      flatQuats(input.keyframes),
      named ? times : 'given',
      Float64Array.from(named ? [] : times),
      input.alignment ?? 'given',
      input.methods.map((m) => m.method).join(','),
      Float64Array.from(input.methods.flatMap(paramsOf)),
      input.samples,
      input.reference ?? -1,
    );
    const [k, m, n] = [out[0]!, out[1]!, out[2]!];
    let at = 3;
    const take = (len: number): Float64Array => out.slice(at, (at += len));
    const tk = take(k);
    const kf = take(4 * k);
    const keyframes = Array.from({ length: k }, (_, i): Quat => [kf[4 * i]!, kf[4 * i + 1]!, kf[4 * i + 2]!, kf[4 * i + 3]!]);
    const t = take(n);
    const methods: ArenaMethodResult[] = [];
    for (let i = 0; i < m; i++) {
      const h = take(ROW_HEAD);
      const joints: ArenaJoint[] = [];
      for (let j = 0; j < h[10]!; j++) {
        const v = take(JOINT);
        joints.push({ t: v[0]!, gap: v[1]!, tangentAngle: v[2]! < 0 ? null : v[2]!, omegaJump: v[3]!, omegaDotJump: v[4]!, continuity: CLASSES[v[5]!]! });
      }
      const metrics: ArenaMetrics = {
        interpolates: h[0] === 1,
        continuity: CLASSES[h[1]!]!,
        maxOmega: h[2]!,
        maxOmegaDot: h[3]!,
        energy: h[4]!,
        energyInterior: h[5]!,
        energyJumps: h[6]!,
        turning: h[7]!,
        spread: h[8]!,
        maxAngleToReference: h[9]! < 0 ? null : h[9]!,
      };
      methods.push({ spec: input.methods[i]!, metrics, joints, q: take(4 * n), omega: take(n), omegaDot: take(n) });
    }
    return { times: tk, keyframes, t, methods };
  };
}
