//! The registry of curve families: one table of data — ids, names, thesis sections, degree
//! ranges and, per degree, the shape parameters with their ranges and defaults. Validation
//! here, the UI panel and the URL schema (through [`to_json`]) all come from it.
//!
//! Every parameter has two ranges: the *non-negativity range* `[min, max]`, where the basis
//! is non-negative (values there are silent), and the *hard range* `[hard_min, hard_max]`,
//! beyond which values (and non-finite ones) are errors; between the two they are accepted
//! with a warning ([`FamilySpec::warnings`]). The rule that makes one from the other, its one
//! override and the table of every parameter's ranges are in [`ranges`].
//!
//! Parameters have a *scope*: one value for the whole curve ([`Scope::Global`]), one per
//! segment ([`Scope::Segment`]) or one per joint ([`Scope::Joint`]). A family's
//! [`Topology`] says how its control polygon is cut into segments; its [`Construction`] (in
//! [`build`]) — the constructor of its basis, or the builder of its curve, carried by the
//! entry itself — turns validated [`Inputs`] into the shared [`Piecewise`] representation.

pub mod build;
mod families;
pub mod flat;
mod json;
pub mod ranges;
mod segments;

pub use build::Construction;
pub use families::FAMILIES;
pub use json::to_json;

use glam::DVec3;

use crate::basis::SharedBasis;
use crate::curve::Piecewise;
use crate::error::CurveError;
use crate::text::NumFmt;

/// Which part of a curve a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    /// One value for the whole curve.
    Global,
    /// One value per segment.
    Segment,
    /// One value per joint between consecutive segments.
    Joint,
}

impl Scope {
    /// Stable name used in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Scope::Global => "global",
            Scope::Segment => "segment",
            Scope::Joint => "joint",
        }
    }
}

/// How a family's control polygon is cut into segments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Topology {
    /// One curve on exactly n + 1 control points (n the degree).
    Single,
    /// A spline over a polygon: segment i reads the `window` points starting at i·`step`
    /// (indices mod the point count when closed). Open: points = window + (s − 1)·step for s
    /// segments; closed (when `closable`): points = s·step ≥ window.
    Spline {
        /// Control points each segment reads.
        window: usize,
        /// Points between the first points of consecutive segments.
        step: usize,
        /// Whether the polygon may be closed.
        closable: bool,
        /// Points of the default polygon.
        default_points: usize,
    },
}

/// Largest magnitude of a control-point coordinate.
pub const MAX_COORDINATE: f64 = 1e12;

/// Largest number of control points of a polygon.
pub const MAX_POINTS: usize = 16_384;

/// The inputs of one curve, as flat arrays (the layout the wasm facade shares with JS).
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a> {
    /// Degree n (fixed for most spline families).
    pub degree: usize,
    /// The control polygon.
    pub points: &'a [DVec3],
    /// Closed polygon (spline families with `closable`).
    pub closed: bool,
    /// Global parameters, in registry order.
    pub global: &'a [f64],
    /// Segment parameters: segment i's values at `i·k .. (i+1)·k`, k = number of segment parameters.
    pub segment: &'a [f64],
    /// Joint parameters, laid out like `segment`.
    pub joint: &'a [f64],
}

/// One shape parameter of a family at a given degree.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSpec {
    /// Stable key, e.g. `lambda`, `mu`, `lambda3`.
    pub key: String,
    /// Display label, e.g. `λ`, `λ3`.
    pub label: String,
    /// Lower end of the non-negativity range.
    pub min: f64,
    /// Upper end of the non-negativity range.
    pub max: f64,
    /// Lower end of the hard range.
    pub hard_min: f64,
    /// Upper end of the hard range.
    pub hard_max: f64,
    /// Default value.
    pub default: f64,
    /// Global, per segment or per joint.
    pub scope: Scope,
    /// The range the thesis states, where it differs from the sharp one (shown alongside).
    pub stated: Option<(f64, f64)>,
}

impl ParamSpec {
    /// The same parameter with another scope.
    pub fn scoped(mut self, scope: Scope) -> Self {
        self.scope = scope;
        self
    }

    /// The same parameter with another default.
    pub fn with_default(mut self, default: f64) -> Self {
        self.default = default;
        self
    }

    /// The same parameter with the thesis's stated range.
    pub fn with_stated(mut self, lo: f64, hi: f64) -> Self {
        self.stated = Some((lo, hi));
        self
    }
}

/// One curve family.
#[derive(Clone, Copy, Debug)]
pub struct FamilySpec {
    /// Stable id used by the API and in URLs.
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// Thesis section.
    pub section: &'static str,
    /// One-line description.
    pub summary: &'static str,
    /// Smallest degree.
    pub min_degree: usize,
    /// Largest degree.
    pub max_degree: usize,
    /// Default degree.
    pub default_degree: usize,
    /// How the polygon is cut into segments.
    pub topology: Topology,
    params: fn(usize) -> Vec<ParamSpec>,
    /// How its curve is made: the constructor of its basis, or the builder of its curve.
    pub construction: Construction,
}

/// The family with this id.
pub fn family(id: &str) -> Result<&'static FamilySpec, CurveError> {
    FAMILIES
        .iter()
        .find(|f| f.id == id)
        .ok_or_else(|| CurveError::UnknownFamily { id: id.to_owned() })
}

impl FamilySpec {
    /// Checks `1 ≤ min_degree ≤ n ≤ max_degree`.
    pub fn check_degree(&self, n: i64) -> Result<usize, CurveError> {
        if n < self.min_degree as i64 || n > self.max_degree as i64 {
            return Err(CurveError::DegreeOutOfRange {
                family: self.id,
                degree: n,
                min: self.min_degree,
                max: self.max_degree,
            });
        }
        Ok(n as usize)
    }

    /// The shape parameters at degree n (n must be valid).
    pub fn params(&self, n: usize) -> Vec<ParamSpec> {
        (self.params)(n)
    }

    /// The parameters of one scope at degree n.
    pub fn scoped(&self, n: usize, scope: Scope) -> Vec<ParamSpec> {
        self.params(n)
            .into_iter()
            .filter(|p| p.scope == scope)
            .collect()
    }

    /// Number of control points of the default polygon at degree n.
    pub fn control_points(&self, n: usize) -> usize {
        match self.topology {
            Topology::Single => n + 1,
            Topology::Spline { default_points, .. } => default_points,
        }
    }

    /// The number of segments for a polygon of `points` points, or an error saying which
    /// point counts are valid.
    pub fn segments(&self, n: usize, points: usize, closed: bool) -> Result<usize, CurveError> {
        let bad = |expected: String| CurveError::PointCount {
            family: self.id,
            given: points,
            expected,
        };
        match self.topology {
            Topology::Single => {
                if closed {
                    return Err(bad(format!("{} (an open polygon)", n + 1)));
                }
                if points != n + 1 {
                    return Err(bad(format!("{}", n + 1)));
                }
                Ok(1)
            }
            Topology::Spline {
                window,
                step,
                closable,
                ..
            } => {
                if points > MAX_POINTS {
                    return Err(bad(format!("at most {MAX_POINTS}")));
                }
                if closed {
                    if !closable {
                        return Err(bad("an open polygon".into()));
                    }
                    if points < window.max(3) || !points.is_multiple_of(step) {
                        return Err(bad(format!(
                            "a multiple of {step}, at least {} (closed)",
                            window.max(3)
                        )));
                    }
                    Ok(points / step)
                } else {
                    if points < window || !(points - window).is_multiple_of(step) {
                        return Err(bad(format!("{window} + {step}·k for k ≥ 0")));
                    }
                    Ok((points - window) / step + 1)
                }
            }
        }
    }

    /// Number of joints of a curve with `segments` segments.
    pub fn joints(&self, segments: usize, closed: bool) -> usize {
        if closed {
            segments
        } else {
            segments.saturating_sub(1)
        }
    }

    /// Checks the parameter count, finiteness and hard ranges of global parameters.
    pub fn validate(&self, n: usize, values: &[f64]) -> Result<(), CurveError> {
        validate_values(&self.scoped(n, Scope::Global), values)
    }

    /// Validates every input of a curve: degree, point count, finite coordinates, and every
    /// parameter of every scope against its hard range. Returns the segment count.
    pub fn validate_inputs(&self, inputs: &Inputs) -> Result<usize, CurveError> {
        let n = self.check_degree(inputs.degree as i64)?;
        let segments = self.segments(n, inputs.points.len(), inputs.closed)?;
        if let Some(index) = inputs
            .points
            .iter()
            .flat_map(|p| p.to_array())
            .position(|v| !v.is_finite())
        {
            return Err(CurveError::NotFinite {
                what: "control point coordinates",
                index,
            });
        }
        // Coordinates are bounded so that every derived value (up to r‴ · 6³ of a degree-10
        // basis) stays far inside the f64 range and sampled points stay representable in f32.
        if let Some(v) = inputs
            .points
            .iter()
            .flat_map(|p| p.to_array())
            .find(|v| v.abs() > MAX_COORDINATE)
        {
            return Err(CurveError::ParamOutOfRange {
                param: "control point coordinate".into(),
                value: v,
                min: -MAX_COORDINATE,
                max: MAX_COORDINATE,
            });
        }
        let joints = self.joints(segments, inputs.closed);
        let specs = self.params(n);
        let scoped = |scope: Scope, values: &[f64], copies: usize| -> Result<(), CurveError> {
            let list: Vec<&ParamSpec> = specs.iter().filter(|p| p.scope == scope).collect();
            let k = list.len();
            if values.len() != k * copies {
                return Err(CurveError::WrongLength {
                    what: match scope {
                        Scope::Global => "shape parameters",
                        Scope::Segment => "segment parameters",
                        Scope::Joint => "joint parameters",
                    },
                    expected: k * copies,
                    given: values.len(),
                });
            }
            for (i, v) in values.iter().enumerate() {
                let s = list[i % k];
                if !v.is_finite() || *v < s.hard_min || *v > s.hard_max {
                    let at = match scope {
                        Scope::Global => String::new(),
                        Scope::Segment => format!(" of segment {}", i / k),
                        Scope::Joint => format!(" at joint {}", i / k),
                    };
                    return Err(CurveError::ParamOutOfRange {
                        param: format!("{}{at}", s.label),
                        value: *v,
                        min: s.hard_min,
                        max: s.hard_max,
                    });
                }
            }
            Ok(())
        };
        scoped(Scope::Global, inputs.global, 1)?;
        scoped(Scope::Segment, inputs.segment, segments)?;
        scoped(Scope::Joint, inputs.joint, joints)?;
        Ok(segments)
    }

    /// Validates `inputs` and builds the curve into `out` (reusing its allocations).
    pub fn build(&self, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
        self.validate_inputs(inputs)?;
        build::build(self, inputs, out)
    }

    /// One message per global parameter outside its non-negativity range (values valid),
    /// numbers written by `num` ([`crate::text`]).
    pub fn warnings(&self, n: usize, values: &[f64], num: NumFmt) -> Vec<String> {
        self.scoped(n, Scope::Global)
            .iter()
            .zip(values)
            .filter(|(s, v)| **v < s.min || **v > s.max)
            .map(|(s, v)| warning(&s.label, *v, s.min, s.max, num))
            .collect()
    }

    /// Number of parameters of every scope outside their non-negativity range (no allocation
    /// beyond the spec list).
    pub fn warning_count(&self, inputs: &Inputs) -> usize {
        let specs = self.params(inputs.degree);
        let mut count = 0;
        for (scope, values) in self.scoped_inputs(inputs) {
            let list: Vec<&ParamSpec> = specs.iter().filter(|p| p.scope == scope).collect();
            if list.is_empty() {
                continue;
            }
            for (i, v) in values.iter().enumerate() {
                let s = list[i % list.len()];
                count += usize::from(*v < s.min || *v > s.max);
            }
        }
        count
    }

    /// One message per parameter of any scope outside its non-negativity range — one per run
    /// of consecutive segments or joints with the same value (`λ (segments 0–4)`) — numbers
    /// written by `num` ([`crate::text`]).
    pub fn warnings_for(&self, inputs: &Inputs, num: NumFmt) -> Vec<String> {
        self.warning_fields(inputs)
            .into_iter()
            .map(|(label, v, min, max)| warning(&label, v, min, max, num))
            .collect()
    }

    /// What [`FamilySpec::warnings_for`] speaks of, in its order: each parameter's label
    /// (with its segment or joint, or their run), value and non-negativity range — for
    /// messages composed in another language.
    pub fn warning_fields(&self, inputs: &Inputs) -> Vec<(String, f64, f64, f64)> {
        let specs = self.params(inputs.degree);
        let mut out = Vec::new();
        for (scope, values) in self.scoped_inputs(inputs) {
            let list: Vec<&ParamSpec> = specs.iter().filter(|p| p.scope == scope).collect();
            if list.is_empty() {
                continue;
            }
            let items = values.len() / list.len();
            for (p, s) in list.iter().enumerate() {
                let outside = |j: usize| {
                    let v = values[j * list.len() + p];
                    (v < s.min || v > s.max).then_some(v)
                };
                let mut j = 0;
                while j < items {
                    let Some(v) = outside(j) else {
                        j += 1;
                        continue;
                    };
                    let mut end = j;
                    while end + 1 < items && outside(end + 1) == Some(v) {
                        end += 1;
                    }
                    let at = match (scope, end > j) {
                        (Scope::Global, _) => String::new(),
                        (Scope::Segment, false) => format!(" (segment {j})"),
                        (Scope::Segment, true) => format!(" (segments {j}–{end})"),
                        (Scope::Joint, false) => format!(" (joint {j})"),
                        (Scope::Joint, true) => format!(" (joints {j}–{end})"),
                    };
                    out.push((format!("{}{at}", s.label), v, s.min, s.max));
                    j = end + 1;
                }
            }
        }
        out
    }

    fn scoped_inputs<'a>(&self, inputs: &Inputs<'a>) -> [(Scope, &'a [f64]); 3] {
        [
            (Scope::Global, inputs.global),
            (Scope::Segment, inputs.segment),
            (Scope::Joint, inputs.joint),
        ]
    }

    /// The validated basis of a single-curve family for degree `n` and parameter values
    /// (an error for spline families, whose bases belong to their segments).
    pub fn basis(&self, n: i64, values: &[f64]) -> Result<SharedBasis, CurveError> {
        let Construction::Single(basis) = self.construction else {
            return Err(CurveError::NotSingle { family: self.id });
        };
        let n = self.check_degree(n)?;
        self.validate(n, values)?;
        Ok(basis(n, values))
    }
}

fn warning(label: &str, v: f64, min: f64, max: f64, num: NumFmt) -> String {
    format!(
        "{label} = {} is outside [{}, {}], where the basis is non-negative: \
         the curve may leave the convex hull of its control polygon",
        num(v),
        num(min),
        num(max)
    )
}

/// Checks `values` against `specs`: the count, finiteness and the hard ranges.
pub fn validate_values(specs: &[ParamSpec], values: &[f64]) -> Result<(), CurveError> {
    if values.len() != specs.len() {
        return Err(CurveError::WrongLength {
            what: "shape parameters",
            expected: specs.len(),
            given: values.len(),
        });
    }
    for (s, v) in specs.iter().zip(values) {
        if !v.is_finite() || *v < s.hard_min || *v > s.hard_max {
            return Err(CurveError::ParamOutOfRange {
                param: s.label.clone(),
                value: *v,
                min: s.hard_min,
                max: s.hard_max,
            });
        }
    }
    Ok(())
}

/// Bit i set when parameter i lies outside its non-negativity range (no allocation).
pub fn out_of_range_mask(specs: &[ParamSpec], values: &[f64]) -> u32 {
    specs
        .iter()
        .zip(values)
        .enumerate()
        .filter(|(_, (s, v))| **v < s.min || **v > s.max)
        .fold(0, |m, (i, _)| m | (1 << i))
}

/// The single curve of `family` at `degree` with the flat `params` on the flat control
/// points `control` (xyz each), every input validated: [`FamilySpec::basis`], then
/// [`control_points`] for as many points as the basis has functions.
pub fn bezier_curve(
    family: &str,
    degree: i32,
    params: &[f64],
    control: &[f64],
) -> Result<crate::curve::BasisBezier, CurveError> {
    let basis = self::family(family)?.basis(degree as i64, params)?;
    let pts = control_points(control, basis.count())?;
    Ok(crate::curve::BasisBezier::with_shared(basis, &pts))
}

/// Reads `count` control points from flat xyz coordinates, checking length and finiteness.
pub fn control_points(flat: &[f64], count: usize) -> Result<Vec<DVec3>, CurveError> {
    if flat.len() != 3 * count {
        return Err(CurveError::WrongLength {
            what: "control point coordinates",
            expected: 3 * count,
            given: flat.len(),
        });
    }
    if let Some(index) = flat.iter().position(|v| !v.is_finite()) {
        return Err(CurveError::NotFinite {
            what: "control point coordinates",
            index,
        });
    }
    Ok(flat
        .chunks_exact(3)
        .map(|c| DVec3::new(c[0], c[1], c[2]))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::rust_num;

    #[test]
    fn lambda_mu_ranges() {
        let f = family("lambda_mu").unwrap();
        let p = f.params(3);
        assert_eq!(
            (p[0].min, p[0].max, p[0].hard_min, p[0].hard_max),
            (-3.0, 1.0, -7.0, 5.0)
        );
        // Figure 2-6's λ = 3 is accepted with a warning.
        assert!(f.validate(3, &[3.0, 0.0]).is_ok());
        assert_eq!(f.warnings(3, &[3.0, 0.0], rust_num).len(), 1);
        assert!(f.warnings(3, &[1.0, -3.0], rust_num).is_empty());
    }

    #[test]
    fn errors_name_param_value_and_range() {
        let f = family("lambda_mu").unwrap();
        let e = f.validate(3, &[0.0, 9.5]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "μ = 9.5 is outside the allowed range [-7, 5]"
        );
        let e = f.validate(3, &[f64::NAN, 0.0]).unwrap_err();
        assert!(e.to_string().contains("not a finite number"));
        let e = family("gen_bernstein")
            .unwrap()
            .basis(11, &[])
            .err()
            .unwrap();
        assert_eq!(e.code(), "degree-out-of-range");
        // A spline's bases belong to its segments: no single basis.
        let e = family("beta").unwrap().basis(3, &[]).err().unwrap();
        assert_eq!(e.code(), "not-single");
        assert!(family("nope").is_err());
        assert!(control_points(&[0.0, 1.0], 1).is_err());
        assert!(control_points(&[0.0, f64::INFINITY, 1.0], 1).is_err());
    }

    /// Every family builds from its default inputs at every degree, open and (where it can)
    /// closed, into segments that join continuously in position.
    #[test]
    fn every_family_builds_from_defaults() {
        use crate::analysis::ParamCurve3;
        for f in FAMILIES {
            for n in f.min_degree..=f.max_degree {
                for closed in [false, true] {
                    let count = match (f.topology, closed) {
                        (Topology::Single, true) => continue,
                        (
                            Topology::Spline {
                                closable: false, ..
                            },
                            true,
                        ) => continue,
                        _ => f.control_points(n),
                    };
                    let points: Vec<DVec3> = (0..count)
                        .map(|i| {
                            let a = i as f64 * 0.9;
                            DVec3::new(a.cos() * (1.0 + 0.1 * i as f64), a.sin(), 0.2 * i as f64)
                        })
                        .collect();
                    let segs = f.segments(n, count, closed).unwrap();
                    let joints = f.joints(segs, closed);
                    let k = |scope| {
                        f.scoped(n, scope)
                            .into_iter()
                            .map(|p| p.default)
                            .collect::<Vec<_>>()
                    };
                    let (g, sv, jv) = (k(Scope::Global), k(Scope::Segment), k(Scope::Joint));
                    let segment: Vec<f64> = (0..segs).flat_map(|_| sv.clone()).collect();
                    let joint: Vec<f64> = (0..joints).flat_map(|_| jv.clone()).collect();
                    let inputs = Inputs {
                        degree: n,
                        points: &points,
                        closed,
                        global: &g,
                        segment: &segment,
                        joint: &joint,
                    };
                    let mut out = Piecewise::uniform(Vec::new(), false);
                    f.build(&inputs, &mut out)
                        .unwrap_or_else(|e| panic!("{} n={n}: {e}", f.id));
                    assert_eq!(out.len(), segs, "{}", f.id);
                    for (a, b) in out.joints() {
                        let gap =
                            (out.segments[a].point(1.0) - out.segments[b].point(0.0)).length();
                        assert!(gap < 1e-12, "{} n={n} closed={closed}: gap {gap}", f.id);
                    }
                    assert_eq!(
                        f.warning_count(&inputs),
                        0,
                        "{}: defaults must be in range",
                        f.id
                    );
                }
            }
        }
    }

    #[test]
    fn point_counts_are_checked() {
        let xw = family("xu_wang_cubic").unwrap();
        assert_eq!(xw.segments(3, 4, false), Ok(1));
        assert_eq!(xw.segments(3, 7, false), Ok(4));
        assert_eq!(xw.segments(3, 7, true), Ok(7));
        let e = xw.segments(3, 3, false).unwrap_err();
        assert_eq!(
            e.to_string(),
            "xu_wang_cubic cannot use 3 control points: it needs 4 + 1·k for k ≥ 0"
        );
        assert!(family("lambda_mu").unwrap().segments(3, 4, true).is_err());
    }

    #[test]
    fn json_lists_every_family_and_degree() {
        let j = to_json(rust_num);
        assert!(j.starts_with("[{\"id\":\"lambda_mu\""));
        assert!(j.contains("\"10\":[{\"key\":\"lambda1\""));
        let expected: usize = FAMILIES
            .iter()
            .map(|f| {
                (f.min_degree..=f.max_degree)
                    .map(|n| f.params(n).len())
                    .sum::<usize>()
            })
            .sum();
        assert_eq!(j.matches("\"hardMin\"").count(), expected);
        assert!(j.contains("\"stated\":[-2,1]"));
    }

    #[test]
    fn warnings_name_runs_of_segments_with_the_same_value_once() {
        let f = family("beta").unwrap();
        let points: Vec<DVec3> = (0..8)
            .map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.0))
            .collect();
        // Segments 0–4: λ, μ; λ = 3 on segments 1–3 (outside [-3, 1]), 0.5 elsewhere; μ = 2 on 4.
        let segment = [0.5, 0.0, 3.0, 0.0, 3.0, 0.0, 3.0, 0.0, 0.5, 2.0];
        let joint = [1.0, 0.0].repeat(4);
        let inputs = Inputs {
            degree: 3,
            points: &points,
            closed: false,
            global: &[],
            segment: &segment,
            joint: &joint,
        };
        assert_eq!(f.warning_count(&inputs), 4);
        let fields = f.warning_fields(&inputs);
        let labels: Vec<&str> = fields.iter().map(|w| w.0.as_str()).collect();
        assert_eq!(labels, ["λ (segments 1–3)", "μ (segment 4)"]);
        let text = f.warnings_for(&inputs, rust_num);
        assert_eq!(text.len(), 2);
        assert!(
            text[0].starts_with("λ (segments 1–3) = 3 is outside [-3, 1]"),
            "{}",
            text[0]
        );
    }
}
