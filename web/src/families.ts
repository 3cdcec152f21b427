/**
 * The registry of curve families, as the wasm core publishes it (`families()`): names, thesis
 * sections, degree ranges and, per degree, every shape parameter's non-negativity range
 * `[min, max]`, hard range `[hardMin, hardMax]` and default. The panel, the URL schema and
 * validation are generated from this one table.
 */
export type Scope = 'global' | 'segment' | 'joint';

export interface ParamSpec {
  key: string;
  label: string;
  /** One value for the curve, one per segment, or one per joint. */
  scope: Scope;
  /** The range the thesis states, where it differs from the sharp one. */
  stated?: [number, number];
  /** Non-negativity range of the basis (sharp; MATH.md). */
  min: number;
  max: number;
  /** Hard range: values beyond the non-negativity range but inside this one are allowed with a warning. */
  hardMin: number;
  hardMax: number;
  default: number;
}

export type Topology =
  | { kind: 'single' }
  | { kind: 'spline'; window: number; step: number; closable: boolean; defaultPoints: number };

export interface FamilySpec {
  topology: Topology;
  id: string;
  name: string;
  section: string;
  summary: string;
  minDegree: number;
  maxDegree: number;
  defaultDegree: number;
  /** Parameters per degree, keyed by the degree as a string. */
  params: Record<string, ParamSpec[]>;
}

/** Largest number of control points (the core's MAX_POINTS). */
export const MAX_POINTS = 16_384;

export class Registry {
  constructor(readonly families: readonly FamilySpec[]) {}

  /** Parses the JSON the core returns. */
  static fromJson(json: string): Registry {
    return new Registry(JSON.parse(json) as FamilySpec[]);
  }

  family(id: string): FamilySpec | undefined {
    return this.families.find((f) => f.id === id);
  }

  /** The family with this id, or the first one. */
  familyOrDefault(id: string): FamilySpec {
    return this.family(id) ?? this.families[0]!;
  }

  params(family: FamilySpec, degree: number): ParamSpec[] {
    return family.params[String(degree)] ?? [];
  }

  scoped(family: FamilySpec, degree: number, scope: Scope): ParamSpec[] {
    return this.params(family, degree).filter((p) => p.scope === scope);
  }

  /** Number of control points of the default polygon of this family and degree. */
  pointCount(family: FamilySpec, degree: number): number {
    return family.topology.kind === 'single' ? degree + 1 : family.topology.defaultPoints;
  }

  /** Whether a polygon of `points` points (closed or not) is valid for the family. */
  validPointCount(family: FamilySpec, degree: number, points: number, closed: boolean): boolean {
    const t = family.topology;
    if (t.kind === 'single') return !closed && points === degree + 1;
    if (points > MAX_POINTS) return false;
    if (closed) return t.closable && points >= Math.max(3, t.window) && points % t.step === 0;
    return points >= t.window && (points - t.window) % t.step === 0;
  }

  /** Segments of a valid polygon. */
  segmentCount(family: FamilySpec, degree: number, points: number, closed: boolean): number {
    const t = family.topology;
    if (t.kind === 'single') return 1;
    return closed ? points / t.step : (points - t.window) / t.step + 1;
  }

  jointCount(segments: number, closed: boolean): number {
    return closed ? segments : Math.max(0, segments - 1);
  }
}
