/**
 * The registry of curve families, as the wasm core publishes it (`families()`): names, thesis
 * sections, degree ranges and, per degree, every shape parameter's non-negativity range
 * `[min, max]`, hard range `[hardMin, hardMax]` and default. The panel, the URL schema and
 * validation are generated from this one table.
 */
export interface ParamSpec {
  key: string;
  label: string;
  /** Non-negativity range of the basis (sharp; MATH.md). */
  min: number;
  max: number;
  /** Hard range: values beyond the non-negativity range but inside this one are allowed with a warning. */
  hardMin: number;
  hardMax: number;
  default: number;
}

export interface FamilySpec {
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

  /** Number of control points of a curve of this family and degree. */
  pointCount(_family: FamilySpec, degree: number): number {
    return degree + 1;
  }
}
