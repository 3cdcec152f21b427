/**
 * The viewer's sampling path: a wasm `Sampler` whose inputs and outputs are typed-array views
 * on wasm memory (see `wasm/src/js/sampler.rs`). Writing a control point or a parameter and
 * reading the sampled polyline copy nothing across the boundary and allocate nothing per
 * update.
 */
import { Sampler } from '../../pkg/r3/shape_splines_r3.js';
import { f32View, f64View } from './views';
import { r3Wasm } from './wasm_r3';
import { r3WarningText } from './warningSource';
import type { Vec3 } from './api';

const MAX_GLOBAL = 16;

/**
 * The layout of one joint in the Sampler's joint buffer (`wasm/src/js/sampler.rs`,
 * `JOINT_STRIDE`): the offset of each field. Relative residuals as in
 * `wasm/src/analysis/continuity.rs`; −1 where undefined.
 */
export const JOINT_RECORD = {
  stride: 11,
  /** The joint point x, y, z. */
  x: 0,
  y: 1,
  z: 2,
  /** Position gap relative to the polygon size. */
  gap: 3,
  /** Tangent angle, radians. */
  angle: 4,
  /** |ΔS′|, |ΔS″| in the global parameter, relative. */
  d1: 5,
  d2: 6,
  /** Curvature-vector difference, relative. */
  curvatureVector: 7,
  /** C and G level (−1: not even C0 / G0, or undefined). */
  cLevel: 8,
  gLevel: 9,
  /** The incoming segment. */
  incoming: 10,
} as const;

/** One joint of the viewer's joint analysis, named ({@link JOINT_RECORD}; −1 where undefined). */
export interface JointRecord {
  position: Vec3;
  gap: number;
  angle: number;
  d1: number;
  d2: number;
  curvatureVector: number;
  cLevel: number;
  gLevel: number;
  incoming: number;
}

/** Decodes the Sampler's joint buffer into named records. */
export function jointRecords(j: Float64Array): JointRecord[] {
  const r = JOINT_RECORD;
  const out: JointRecord[] = [];
  for (let k = 0; k + r.stride <= j.length; k += r.stride) {
    const f = (o: number): number => j[k + o]!;
    out.push({
      position: [f(r.x), f(r.y), f(r.z)],
      gap: f(r.gap),
      angle: f(r.angle),
      d1: f(r.d1),
      d2: f(r.d2),
      curvatureVector: f(r.curvatureVector),
      cLevel: f(r.cLevel),
      gLevel: f(r.gLevel),
      incoming: f(r.incoming),
    });
  }
  return out;
}

export class CurveSampler {
  private readonly s = new Sampler();
  private freed = false;

  /** Frees the wasm sampler and its buffers (once; the sampler is unusable afterwards). */
  free(): void {
    if (this.freed) return;
    this.freed = true;
    this.s.free();
  }
  private readonly controlIn = f64View(r3Wasm);
  private readonly globalIn = f64View(r3Wasm);
  private readonly segmentIn = f64View(r3Wasm);
  private readonly jointIn = f64View(r3Wasm);
  private readonly pointsOut = f64View(r3Wasm);
  private readonly lineOut = f32View(r3Wasm);
  private readonly polygonOut = f32View(r3Wasm);
  private readonly netOut = f32View(r3Wasm);
  private readonly combOut = f32View(r3Wasm);
  private readonly curvatureOut = f32View(r3Wasm);
  private readonly arclenOut = f32View(r3Wasm);
  private readonly torsionOut = f32View(r3Wasm);
  private readonly jointsOut = f64View(r3Wasm);
  private readonly basisOut = f32View(r3Wasm);
  private plotSamples = 2;
  /** Samples per segment of the last update, and the segments it resampled [first, end). */
  private perSegment = 2;
  private readonly changedRange: [number, number] = [0, 0];
  private readonly lineRange: [number, number] = [0, 0];
  private readonly combRange: [number, number] = [0, 0];
  private messages: string[] = [];
  /** Whether an input changed since the last successful update, and that update's arguments. */
  private dirty = true;
  private readonly lastArgs = [NaN, NaN, NaN, NaN];
  /** Current input capacity in points (grows with setTopology). */
  get maxPoints(): number {
    return this.s.maxPoints();
  }

  /** Chooses family and degree (throws a CurveError for an unknown family or degree). */
  setFamily(family: string, degree: number): void {
    this.dirty = true;
    this.s.setFamily(family, degree);
  }

  /** Sets the polygon's point count and closure; returns the number of segments. */
  setTopology(points: number, closed: boolean): number {
    this.dirty = true;
    return this.s.setTopology(points, closed);
  }

  get pointCount(): number {
    return this.s.pointCount();
  }
  get segmentCount(): number {
    return this.s.segmentCount();
  }
  get jointCount(): number {
    return this.s.jointCount();
  }
  get paramCount(): number {
    return this.s.paramCount();
  }

  /** Writes control point i into wasm memory. */
  setPoint(i: number, p: Vec3): void {
    this.dirty = true;
    this.controlIn.get(this.s.controlPtr(), 3 * this.maxPoints).set(p, 3 * i);
  }

  setPoints(points: readonly Vec3[]): void {
    points.slice(0, this.maxPoints).forEach((p, i) => this.setPoint(i, p));
  }

  setParams(params: readonly number[]): void {
    this.dirty = true;
    this.globalIn.get(this.s.paramsPtr(), MAX_GLOBAL).set(params.slice(0, MAX_GLOBAL));
  }

  setParam(i: number, value: number): void {
    this.dirty = true;
    this.globalIn.get(this.s.paramsPtr(), MAX_GLOBAL)[i] = value;
  }

  /** Writes per-segment values: `values[i]` is segment i's parameter list. */
  setSegmentParams(values: readonly (readonly number[])[]): void {
    this.dirty = true;
    const k = this.s.segmentParamCount();
    const view = this.segmentIn.get(this.s.segmentParamsPtr(), this.s.scopedCapacity());
    values.forEach((v, i) => view.set(v.slice(0, k), i * k));
  }

  /** Writes per-joint values: `values[j]` is joint j's parameter list. */
  setJointParams(values: readonly (readonly number[])[]): void {
    this.dirty = true;
    const k = this.s.jointParamCount();
    const view = this.jointIn.get(this.s.jointParamsPtr(), this.s.scopedCapacity());
    values.forEach((v, j) => view.set(v.slice(0, k), j * k));
  }

  /** Samples only the points (f64 xyz, `samples` per segment): the lean scripting path. */
  samplePoints(samples: number): Float64Array {
    this.dirty = true;
    this.s.samplePoints(samples);
    return this.points;
  }

  /** Whether every output of the last update is finite (nothing non-finite reaches the GPU). */
  outputsFinite(): boolean {
    return this.s.outputsFinite();
  }

  /** Size of the wasm linear memory in bytes (for the long-session check). */
  wasmBytes(): number {
    return r3Wasm.linearMemory().buffer.byteLength;
  }

  /**
   * Validates and samples. Throws a CurveError and keeps the previous outputs on bad input.
   * Incremental: when no input changed since the last successful update with the same
   * arguments, the outputs are current and nothing is recomputed (moving a slider of one
   * parameter set leaves the other sets' samplers alone).
   */
  update(samples: number, plotSamples: number, basisSegment = 0, combScale = 0): void {
    const a = this.lastArgs;
    if (!this.dirty && a[0] === samples && a[1] === plotSamples && a[2] === basisSegment && a[3] === combScale) {
      this.changedRange[0] = this.changedRange[1] = 0;
      return;
    }
    this.s.update(samples, plotSamples, basisSegment, combScale);
    this.perSegment = samples;
    this.changedRange[0] = this.s.changedFirst();
    this.changedRange[1] = this.s.changedEnd();
    this.plotSamples = plotSamples;
    // Messages are fetched (allocating) only while some parameter is beyond its range.
    this.messages = r3WarningText(this.s);
    this.dirty = false;
    a[0] = samples;
    a[1] = plotSamples;
    a[2] = basisSegment;
    a[3] = combScale;
  }

  /**
   * The segments the last `update` resampled, [first, end) (a local edit: those its window
   * reaches; everything after a global change; none when it had nothing to do).
   */
  get changedSegments(): readonly [number, number] {
    return this.changedRange;
  }

  /** The floats of `line` the last update rewrote, [start, end) (for a ranged GPU upload). */
  get changedLine(): readonly [number, number] {
    const k = 6 * (this.perSegment - 1);
    this.lineRange[0] = k * this.changedRange[0];
    this.lineRange[1] = k * this.changedRange[1];
    return this.lineRange;
  }

  /** The floats of `comb` the last update rewrote, [start, end). */
  get changedComb(): readonly [number, number] {
    const k = 6 * (2 * this.perSegment - 1);
    this.combRange[0] = k * this.changedRange[0];
    this.combRange[1] = k * this.changedRange[1];
    return this.combRange;
  }

  /** Messages for the parameters outside their non-negativity range (last update). */
  get warnings(): string[] {
    return this.messages;
  }

  /** Sampled points, f64 xyz, segment after segment. */
  get points(): Float64Array {
    return this.pointsOut.get(this.s.pointsPtr(), this.s.pointsLen());
  }

  /** Polyline in Line2's segment layout (f32, 6 per line segment). */
  get line(): Float32Array {
    return this.lineOut.get(this.s.linePtr(), this.s.lineLen());
  }

  /** Control polygon in segment layout. */
  get polygon(): Float32Array {
    return this.polygonOut.get(this.s.polygonPtr(), this.s.polygonLen());
  }

  /** The segments' control nets in segment layout. */
  get net(): Float32Array {
    return this.netOut.get(this.s.netPtr(), this.s.netLen());
  }

  /** Curvature comb (teeth and envelope) in segment layout. */
  get comb(): Float32Array {
    return this.combOut.get(this.s.combPtr(), this.s.combLen());
  }

  /** Curvature per sample (0 where undefined). */
  get curvature(): Float32Array {
    return this.curvatureOut.get(this.s.curvaturePtr(), this.s.curvatureLen());
  }

  /** Torsion per sample (0 where undefined). */
  get torsion(): Float32Array {
    return this.torsionOut.get(this.s.torsionPtr(), this.s.curvatureLen());
  }

  /**
   * The joint analysis buffer the viewer draws its badges from, {@link JOINT_RECORD} per joint
   * (read it through {@link CurveSampler.jointRecords}; the mathematics with absolute residuals
   * is `loadLibrary().r3c.joints`).
   */
  get joints(): Float64Array {
    return this.jointsOut.get(this.s.jointsPtr(), this.s.jointsLen());
  }

  /** The joint analysis as named records (decoded from {@link CurveSampler.joints}). */
  get jointRecords(): JointRecord[] {
    return jointRecords(this.joints);
  }

  /** Cumulative arc length per sample (made from the per-segment prefix sums when read). */
  get arclen(): Float32Array {
    const n = this.s.finishArclen();
    return this.arclenOut.get(this.s.arclenPtr(), n);
  }

  get maxCurvature(): number {
    return this.s.maxCurvature();
  }

  /** Number of samples where the curvature is undefined (r′ = 0: degenerate polygon). */
  get undefinedCurvature(): number {
    return this.s.undefinedCurvature();
  }

  /** Basis plot rows: functions 0..n then their sum, `plotSamples` values each. */
  get basis(): Float32Array {
    return this.basisOut.get(this.s.basisPtr(), this.s.basisLen());
  }

  get basisFunctions(): number {
    return this.s.basisFunctions();
  }

  get basisSamples(): number {
    return this.plotSamples;
  }
}
