/**
 * The S³ viewer's sampling path: a wasm `S3Sampler` whose inputs (quaternions, shape
 * parameters) and outputs (projected polylines in Line2 segment layout, projected points,
 * sampled quaternions, |ω|, knots, G¹ residuals, the reference grid, a probe) are typed-array
 * views on wasm memory (see `wasm/src/js/sphere.rs`). Views are cached and re-acquired only
 * when a buffer moved or wasm memory grew; reading an output copies nothing.
 */
import { S3Sampler, s3PoleRotation, s3Rotation } from '../../pkg/s3/shape_splines_s3.js';
import type { ProjectionId, Quat, S3Kind } from './s3api';
import { MINUS_ONE, poleRotation } from './s3pole';
import { f32View, f64View } from './views';
import { s3Wasm } from './wasm_s3';
import { s3WarningText } from './warningSource';

/** Fields of the probe (see `probe`). */
export const PROBE = { w: 0, x: 1, y: 2, z: 3, px: 4, py: 5, pz: 6, visible: 7, omega: 8, t: 9 } as const;

export class S3CurveSampler {
  private readonly s = new S3Sampler();
  private freed = false;

  /** Frees the wasm sampler and its buffers (once; the sampler is unusable afterwards). */
  free(): void {
    if (this.freed) return;
    this.freed = true;
    this.s.free();
  }
  private readonly pointsIn = f64View(s3Wasm);
  private readonly paramsIn = f64View(s3Wasm);
  private readonly probeOut = f64View(s3Wasm);
  private readonly lineOut = f32View(s3Wasm);
  private readonly polygonOut = f32View(s3Wasm);
  private readonly netOut = f32View(s3Wasm);
  private readonly gridOut = f32View(s3Wasm);
  private readonly controlOut = f32View(s3Wasm);
  private readonly quatsOut = f64View(s3Wasm);
  private readonly omegaOut = f32View(s3Wasm);
  private readonly knotsOut = f64View(s3Wasm);
  private readonly keyTimesOut = f64View(s3Wasm);
  private readonly g1Out = f64View(s3Wasm);
  private messages: string[] = [];
  /** The view: projection, plane angles of the 4D rotation, pole of `stereo-pole` (see `applyView`). */
  private projection: ProjectionId = 'stereo-neg';
  private angles: readonly number[] = [0, 0, 0, 0, 0, 0];
  private pole: readonly number[] = MINUS_ONE;
  /** Whether an input changed since the last successful update (see `update`). */
  private dirty = true;
  private sampledAt = -1;
  readonly maxPoints: number;
  readonly maxParams: number;

  constructor() {
    this.maxPoints = this.s.maxPoints();
    this.maxParams = this.s.maxParams();
  }

  /** Chooses kind and number of points; returns the number of shape parameters (throws a CurveError). */
  configure(kind: S3Kind, points: number): number {
    this.dirty = true;
    return this.s.configure(kind, points);
  }

  get pointCount(): number {
    return this.s.pointCount();
  }
  get paramCount(): number {
    return this.s.paramCount();
  }

  private pointsView(): Float64Array {
    return this.pointsIn.get(this.s.pointsPtr(), 4 * this.maxPoints);
  }

  /** Writes point i (wxyz) into wasm memory. */
  setPoint(i: number, q: Quat): void {
    this.dirty = true;
    this.pointsView().set(q, 4 * i);
  }

  setPoints(points: readonly Quat[]): void {
    this.dirty = true;
    const v = this.pointsView();
    points.slice(0, this.maxPoints).forEach((q, i) => v.set(q, 4 * i));
  }

  /** Point i as written in wasm memory (after `movePoint`: the unprojected quaternion). */
  point(i: number): [number, number, number, number] {
    const v = this.pointsView();
    return [v[4 * i]!, v[4 * i + 1]!, v[4 * i + 2]!, v[4 * i + 3]!];
  }

  /** Writes the flat shape parameters (bezier λ1..λn; spline λ1..λ3 per segment; λ, μ). */
  setParams(flat: readonly number[]): void {
    this.dirty = true;
    this.paramsIn.get(this.s.paramsPtr(), this.maxParams).set(flat.slice(0, this.maxParams));
  }

  setTangentScale(s: number): void {
    this.dirty = true;
    this.s.setTangentScale(s);
  }

  setProjection(id: ProjectionId): void {
    this.projection = id;
    this.applyView();
  }

  /**
   * The pole of `stereo-pole` (w, x, y, z; normalised by the core). Throws a CurveError for
   * a zero or non-finite quaternion, keeping the previous pole.
   */
  setPole(q: readonly number[]): void {
    const previous = this.pole;
    this.pole = [...q];
    try {
      this.applyView();
    } catch (e) {
      this.pole = previous;
      this.applyView();
      throw e;
    }
  }

  /** Angles in radians in the planes wx, wy, wz, xy, xz, yz (applied in that order). */
  setRotationAngles(a: readonly number[]): void {
    this.angles = [...a];
    this.applyView();
  }

  /** Hands the view to the core: `stereo-pole` as `stereo-neg` after the pole's rotation (see ./s3pole.ts). */
  private applyView(): void {
    this.dirty = true;
    const a = this.angles;
    if (this.projection !== 'stereo-pole') {
      this.s.setProjection(this.projection);
      this.s.setRotationAngles(a[0] ?? 0, a[1] ?? 0, a[2] ?? 0, a[3] ?? 0, a[4] ?? 0, a[5] ?? 0);
      return;
    }
    // The rotation of the angles, then the one sending the rotated pole to −1.
    const r = poleRotation(s3Rotation(Float64Array.from({ length: 6 }, (_, i) => a[i] ?? 0)), this.pole, s3PoleRotation);
    this.s.setProjection('stereo-neg');
    this.s.setRotation(r[0]!, r[1]!, r[2]!, r[3]!, r[4]!, r[5]!, r[6]!, r[7]!);
  }

  setClip(clipRadius: number, maxChord: number): void {
    this.dirty = true;
    this.s.setClip(clipRadius, maxChord);
  }

  get clipRadius(): number {
    return this.s.clipRadius();
  }
  get maxChord(): number {
    return this.s.maxChord();
  }

  /**
   * Validates, builds and samples. Throws a CurveError (keeping the previous outputs) on bad
   * input. Incremental: when no input changed since the last successful update at the same
   * number of samples, the outputs are still current and nothing is recomputed (a slider of
   * one parameter set leaves the other sets' samplers alone).
   */
  update(samples: number): void {
    if (!this.dirty && samples === this.sampledAt) return;
    this.s.update(samples);
    this.messages = s3WarningText(this.s); // fetched (allocating) only while a parameter is beyond its range
    this.dirty = false;
    this.sampledAt = samples;
  }

  /** Size of the wasm linear memory in bytes (for the long-session check). */
  wasmBytes(): number {
    return s3Wasm.linearMemory().buffer.byteLength;
  }

  /** Messages for the parameters outside their non-negativity box (last update). */
  get warnings(): string[] {
    return this.messages;
  }

  /** Moves point i to the point of S³ shown at (x, y, z) (see `movePoint` in the facade). */
  movePoint(i: number, x: number, y: number, z: number): boolean {
    this.dirty = true;
    return this.s.movePoint(i, x, y, z);
  }

  /** w0 view: the radius of the sphere point i is dragged on; −1 for stereographic views. */
  hiddenRadius(i: number): number {
    return this.s.hiddenRadius(i);
  }

  /**
   * Evaluates at a fraction of the domain and returns the probe view (see PROBE); undefined
   * before the first successful update. Allocates nothing (the player calls it every frame).
   */
  probe(fraction: number): Float64Array | undefined {
    if (!this.s.evaluateAt(fraction)) return undefined;
    return this.probeOut.get(this.s.probePtr(), 10);
  }

  get domainEnd(): number {
    return this.s.domainEnd();
  }
  get normError(): number {
    return this.s.normError();
  }
  get maxOmega(): number {
    return this.s.maxOmega();
  }
  /** Separate polylines of the projected curve (> 1 where it was split at infinity or the clip). */
  get runs(): number {
    return this.s.runs();
  }
  get longestSegment(): number {
    return this.s.longestSegment();
  }

  /** The projected curve in segment layout (f32, 6 per segment). */
  get line(): Float32Array {
    return this.lineOut.get(this.s.linePtr(), this.s.lineLen());
  }
  /** The control polygon: projected great arcs between consecutive points. */
  get polygon(): Float32Array {
    return this.polygonOut.get(this.s.polygonPtr(), this.s.polygonLen());
  }
  /** Elevated points Q⁰ (bezier) or each segment's Bézier net (spline), as projected arcs. */
  get net(): Float32Array {
    return this.netOut.get(this.s.netPtr(), this.s.netLen());
  }
  /** The reference grid (S² for w0; projected great circles for stereographic views). */
  get grid(): Float32Array {
    return this.gridOut.get(this.s.gridPtr(), this.s.gridLen());
  }
  /** Projected points: x, y, z, visible per point. */
  get control(): Float32Array {
    return this.controlOut.get(this.s.controlPtr(), this.s.controlLen());
  }
  /** Sampled quaternions (wxyz f64) at uniform parameters over the domain. */
  get quats(): Float64Array {
    return this.quatsOut.get(this.s.quatsPtr(), this.s.quatsLen());
  }
  /** |ω| per sample. */
  get omega(): Float32Array {
    return this.omegaOut.get(this.s.omegaPtr(), this.s.omegaLen());
  }
  /** Spline knots t_0..t_m (empty otherwise). */
  get knots(): Float64Array {
    return this.knotsOut.get(this.s.knotsPtr(), this.s.knotsLen());
  }
  /** Keyframe times as fractions of the domain, one per point. */
  get keyTimes(): Float64Array {
    return this.keyTimesOut.get(this.s.keyTimesPtr(), this.s.keyTimesLen());
  }
  /** G¹ residual per interior spline joint (rad; −1 undefined). */
  get g1(): Float64Array {
    return this.g1Out.get(this.s.g1Ptr(), this.s.g1Len());
  }
}
