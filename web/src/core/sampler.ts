/**
 * The viewer's sampling path: a wasm `Sampler` whose inputs and outputs are typed-array views
 * on wasm memory (see `wasm/src/js/sampler.rs`). Writing a control point or a parameter and
 * reading the sampled polyline copy nothing across the boundary and allocate nothing per
 * update.
 */
import { Sampler } from '../../pkg/shape_splines.js';
import { f32View, f64View } from './views';
import type { Vec3 } from './api';

const MAX_FUNCTIONS = 11;

export class CurveSampler {
  private readonly s = new Sampler();
  private readonly controlIn = f64View();
  private readonly paramsIn = f64View();
  private readonly pointsOut = f64View();
  private readonly lineOut = f32View();
  private readonly polygonOut = f32View();
  private readonly curvatureOut = f32View();
  private readonly basisOut = f32View();
  private mask = 0;
  private warningList: string[] = [];
  private plotSamples = 2;

  /** Chooses family and degree (throws a CurveError for an unknown family or degree). */
  setFamily(family: string, degree: number): void {
    this.s.setFamily(family, degree);
  }

  get pointCount(): number {
    return this.s.pointCount();
  }

  get paramCount(): number {
    return this.s.paramCount();
  }

  /** Writes control point i into wasm memory. */
  setPoint(i: number, p: Vec3): void {
    this.controlIn.get(this.s.controlPtr(), 3 * MAX_FUNCTIONS).set(p, 3 * i);
  }

  setPoints(points: readonly Vec3[]): void {
    points.slice(0, MAX_FUNCTIONS).forEach((p, i) => this.setPoint(i, p));
  }

  setParams(params: readonly number[]): void {
    this.paramsIn.get(this.s.paramsPtr(), MAX_FUNCTIONS).set(params.slice(0, MAX_FUNCTIONS));
  }

  setParam(i: number, value: number): void {
    this.paramsIn.get(this.s.paramsPtr(), MAX_FUNCTIONS)[i] = value;
  }

  /** Validates and samples. Throws a CurveError and keeps the previous outputs on bad input. */
  update(samples: number, plotSamples: number): void {
    this.s.update(samples, plotSamples);
    this.plotSamples = plotSamples;
    const mask = this.s.warningMask();
    // The messages are built (allocating) only when the set of out-of-range parameters or
    // their values change the mask; the mask itself is a plain number.
    if (mask !== this.mask) {
      this.mask = mask;
      this.warningList = mask ? this.s.warnings() : [];
    }
  }

  /** Bit i set when parameter i is outside its non-negativity range (last update). */
  get warningMask(): number {
    return this.mask;
  }

  /** Messages for the out-of-range parameters of the last update whose mask changed. */
  get warnings(): string[] {
    return this.warningList;
  }

  /** Fresh messages for the current values (allocates; for display when values move). */
  currentWarnings(): string[] {
    return this.mask ? this.s.warnings() : [];
  }

  /** Sampled points, f64 xyz. */
  get points(): Float64Array {
    return this.pointsOut.get(this.s.pointsPtr(), this.s.pointsLen());
  }

  /** Polyline in Line2's segment layout (f32, 6 per segment). */
  get line(): Float32Array {
    return this.lineOut.get(this.s.linePtr(), this.s.lineLen());
  }

  /** Control polygon in segment layout. */
  get polygon(): Float32Array {
    return this.polygonOut.get(this.s.polygonPtr(), this.s.polygonLen());
  }

  /** Curvature per sample (0 where undefined). */
  get curvature(): Float32Array {
    return this.curvatureOut.get(this.s.curvaturePtr(), this.s.curvatureLen());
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

  get basisSamples(): number {
    return this.plotSamples;
  }
}
