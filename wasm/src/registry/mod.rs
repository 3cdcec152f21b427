//! The registry of curve families: one table of data — ids, names, thesis sections, degree
//! ranges and, per degree, the shape parameters with their ranges and defaults. Validation
//! here, the UI panel and the URL schema (through [`to_json`]) all come from it.
//!
//! Every parameter has two ranges. The *non-negativity range* `[min, max]` is where the basis
//! is non-negative (sharp, MATH.md); values there are silent. The *hard range*
//! `[hard_min, hard_max]` extends it by its own width on each side — wide enough for the
//! thesis's own figures (figure 2-6 plots λ = 3 outside [−3, 1]) — and values between the
//! two ranges are accepted with a warning ([`FamilySpec::warnings`]). Values outside the hard
//! range, or not finite, are errors.
//!
//! Parameters have a *scope*: one value for the whole curve ([`Scope::Global`]), one per
//! segment ([`Scope::Segment`]) or one per joint ([`Scope::Joint`]). A family's
//! [`Topology`] says how its control polygon is cut into segments; its [`Construction`] (in
//! [`build`]) — the constructor of its basis, or the builder of its curve, carried by the
//! entry itself — turns validated [`Inputs`] into the shared [`Piecewise`] representation.

pub mod build;
mod json;

pub use build::Construction;
pub use json::to_json;

use glam::DVec3;

use crate::basis::gen_bernstein::{self, MAX_DEGREE};
use crate::basis::{liu_tan, wu, wu_xia, xu_wang};
use crate::basis::{
    shared, GenBernstein, LambdaMu, LiuTanCubic, LiuTanQuartic, SharedBasis, WuB, WuU, WuXia,
    XuWangCubic, XuWangQuartic,
};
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
    /// A global parameter with non-negativity range [min, max], hard range widened by the
    /// range's width on each side, default 0.
    pub fn new(key: String, label: String, min: f64, max: f64) -> Self {
        let w = max - min;
        Self {
            key,
            label,
            min,
            max,
            hard_min: min - w,
            hard_max: max + w,
            default: 0.0,
            scope: Scope::Global,
            stated: None,
        }
    }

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

    /// The same parameter with an explicit hard range.
    pub fn with_hard(mut self, hard_min: f64, hard_max: f64) -> Self {
        self.hard_min = hard_min;
        self.hard_max = hard_max;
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

fn lambda_mu_params(_n: usize) -> Vec<ParamSpec> {
    vec![
        ParamSpec::new("lambda".into(), "λ".into(), -3.0, 1.0),
        ParamSpec::new("mu".into(), "μ".into(), -3.0, 1.0),
    ]
}

fn gen_bernstein_params(n: usize) -> Vec<ParamSpec> {
    (1..=n)
        .map(|i| {
            let (lo, hi) = gen_bernstein::range(n, i);
            ParamSpec::new(format!("lambda{i}"), format!("λ{i}"), lo, hi)
        })
        .collect()
}

fn single_lambda(range: (f64, f64), stated: Option<(f64, f64)>) -> Vec<ParamSpec> {
    let p = ParamSpec::new("lambda".into(), "λ".into(), range.0, range.1);
    vec![match stated {
        Some((lo, hi)) => p.with_stated(lo, hi),
        None => p,
    }]
}

fn wu_params(_n: usize) -> Vec<ParamSpec> {
    // Type b: the thesis says λ ∈ R, but the basis goes negative outside [−4, 1] (MATH.md).
    single_lambda(wu::SHARP_RANGE, None)
}

fn wu_xia_params(n: usize) -> Vec<ParamSpec> {
    wu_xia::layout(n)
        .enumerate()
        .map(|(k, p)| {
            let (lo, hi) = wu_xia::param_range(n, k);
            let (key, label) = match p {
                wu_xia::Param::Lambda(i) => (format!("lambda{i}"), format!("λ{i}")),
                wu_xia::Param::Mu(i) => (format!("mu{i}"), format!("μ{i}")),
            };
            ParamSpec::new(key, label, lo, hi)
        })
        .collect()
}

fn segment_lambda(range: (f64, f64), stated: (f64, f64), default: f64) -> Vec<ParamSpec> {
    vec![
        ParamSpec::new("lambda".into(), "λ".into(), range.0, range.1)
            .scoped(Scope::Segment)
            .with_stated(stated.0, stated.1)
            .with_default(default),
    ]
}

fn liu_tan_cubic_params(_n: usize) -> Vec<ParamSpec> {
    segment_lambda(liu_tan::CUBIC_SHARP_RANGE, liu_tan::THESIS_RANGE, 0.0)
}

fn liu_tan_quartic_params(_n: usize) -> Vec<ParamSpec> {
    segment_lambda(liu_tan::QUARTIC_SHARP_RANGE, liu_tan::THESIS_RANGE, 0.0)
}

fn xu_wang_cubic_params(_n: usize) -> Vec<ParamSpec> {
    // λ = 1 is the uniform cubic B-spline.
    segment_lambda(xu_wang::CUBIC_SHARP_RANGE, xu_wang::THESIS_RANGE, 1.0)
}

fn xu_wang_quartic_params(_n: usize) -> Vec<ParamSpec> {
    segment_lambda(xu_wang::QUARTIC_SHARP_RANGE, xu_wang::THESIS_RANGE, 0.0)
}

const fn b_spline_like(window: usize) -> Topology {
    Topology::Spline {
        window,
        step: 1,
        closable: true,
        default_points: 7,
    }
}

/// λ, μ of a λμ-B segment in a spline: non-negative basis on [−3, 1]; accepted up to 5
/// (figures 2-6 to 2-9 use 3). At −3 the end tangent vanishes and joints degenerate (the
/// builders report the zero denominator).
fn segment_lambda_mu() -> [ParamSpec; 2] {
    [
        ParamSpec::new("lambda".into(), "λ".into(), -3.0, 1.0)
            .scoped(Scope::Segment)
            .with_hard(-3.0, 5.0),
        ParamSpec::new("mu".into(), "μ".into(), -3.0, 1.0)
            .scoped(Scope::Segment)
            .with_hard(-3.0, 5.0),
    ]
}

/// A joint or segment quantity without a non-negativity range (its range is its hard range).
fn free(key: &str, label: &str, scope: Scope, lo: f64, hi: f64, default: f64) -> ParamSpec {
    ParamSpec::new(key.into(), label.into(), lo, hi)
        .scoped(scope)
        .with_hard(lo, hi)
        .with_default(default)
}

fn beta1() -> ParamSpec {
    free("beta1", "β1", Scope::Joint, 0.05, 10.0, 1.0)
}

fn beta2() -> ParamSpec {
    free("beta2", "β2", Scope::Joint, -40.0, 40.0, 0.0)
}

fn chain_g2_params(_n: usize) -> Vec<ParamSpec> {
    let [l, m] = segment_lambda_mu();
    vec![l, m, beta1(), beta2()]
}

fn chain_g1_params(_n: usize) -> Vec<ParamSpec> {
    let [l, m] = segment_lambda_mu();
    vec![l, m, beta1()]
}

fn gamma_params(_n: usize) -> Vec<ParamSpec> {
    let [l, m] = segment_lambda_mu();
    vec![
        l,
        m,
        free("delta", "Δ", Scope::Segment, 0.05, 10.0, 1.0),
        free("r", "r", Scope::Joint, 0.05, 10.0, 1.0),
    ]
}

fn beta_params(_n: usize) -> Vec<ParamSpec> {
    let [l, m] = segment_lambda_mu();
    vec![l, m, beta1(), beta2()]
}

/// The table of families.
pub static FAMILIES: &[FamilySpec] = &[
    FamilySpec {
        id: "lambda_mu",
        name: "λμ-B cubic Bézier",
        section: "1.1",
        summary: "Cubic Bézier curve on the λμ-B basis: λ pulls the curve to P1, μ to P2.",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: Topology::Single,
        params: lambda_mu_params,
        construction: Construction::Single(|_, g| shared(LambdaMu::new(g[0], g[1]))),
    },
    FamilySpec {
        id: "gen_bernstein",
        name: "Generalized Bernstein Bézier",
        section: "3.1.1",
        summary: "Degree-n Bézier curve on the generalized Bernstein basis with λ1..λn.",
        min_degree: 1,
        max_degree: MAX_DEGREE,
        default_degree: 3,
        topology: Topology::Single,
        params: gen_bernstein_params,
        construction: Construction::Single(|n, g| shared(GenBernstein::new(n, g))),
    },
    FamilySpec {
        id: "wu_b",
        name: "Wu quartic extension, type b",
        section: "1.2.1",
        summary: "Five control points, quintic polynomial blending functions with one λ (λ = 0: quartic Bernstein); non-negative for λ ∈ [−4, 1], not all λ ∈ R as printed.",
        min_degree: 4,
        max_degree: 4,
        default_degree: 4,
        topology: Topology::Single,
        params: wu_params,
        construction: Construction::Single(|_, g| shared(WuB::new(g[0]))),
    },
    FamilySpec {
        id: "wu_u",
        name: "Wu quartic extension, type u",
        section: "1.2.1",
        summary: "Five control points, quintic polynomial blending functions with one λ (λ = 0: quartic Bernstein); non-negative for λ ∈ [−4, 1].",
        min_degree: 4,
        max_degree: 4,
        default_degree: 4,
        topology: Topology::Single,
        params: wu_params,
        construction: Construction::Single(|_, g| shared(WuU::new(g[0]))),
    },
    FamilySpec {
        id: "wu_xia",
        name: "Wu–Xia multi-parameter blending",
        section: "1.2.2",
        summary: "Degree-n blending functions with λ_i, μ_i (middle function with +μ_m t, MATH.md); all zero: Bernstein.",
        min_degree: wu_xia::MIN_DEGREE,
        max_degree: wu_xia::MAX_DEGREE,
        default_degree: 4,
        topology: Topology::Single,
        params: wu_xia_params,
        construction: Construction::Single(|n, g| shared(WuXia::from_params(n, g))),
    },
    FamilySpec {
        id: "liu_tan_cubic",
        name: "Liu–Tan cubic (B-spline-like)",
        section: "1.2.3",
        summary: "Three functions per segment over consecutive points, λ per segment (λ = 0: quadratic B-spline); the thesis's −2 ≤ λ ≤ 1 keeps joints G¹.",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: b_spline_like(liu_tan::SEGMENT_POINTS),
        params: liu_tan_cubic_params,
        construction: Construction::Segments(|p| shared(LiuTanCubic::new(p[0]))),
    },
    FamilySpec {
        id: "liu_tan_quartic",
        name: "Liu–Tan quartic (B-spline-like)",
        section: "1.2.3",
        summary: "Quartic form, λ per segment (middle function corrected, MATH.md); quartic(λ = 0) = cubic(λ = 1); curvature 0 at every joint.",
        min_degree: 4,
        max_degree: 4,
        default_degree: 4,
        topology: b_spline_like(liu_tan::SEGMENT_POINTS),
        params: liu_tan_quartic_params,
        construction: Construction::Segments(|p| shared(LiuTanQuartic::new(p[0]))),
    },
    FamilySpec {
        id: "xu_wang_cubic",
        name: "Xu–Wang cubic (B-spline-like)",
        section: "1.2.4",
        summary: "Four functions per segment, λ per segment (b0 = (1−λt)(1−t)²/6 corrected, MATH.md); λ = 1: uniform cubic B-spline.",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: b_spline_like(xu_wang::SEGMENT_POINTS),
        params: xu_wang_cubic_params,
        construction: Construction::Segments(|p| shared(XuWangCubic::new(p[0]))),
    },
    FamilySpec {
        id: "xu_wang_quartic",
        name: "Xu–Wang quartic (B-spline-like)",
        section: "1.2.4",
        summary: "Quartic form, λ per segment; λ = 0: uniform cubic B-spline; G² for any common λ.",
        min_degree: 4,
        max_degree: 4,
        default_degree: 4,
        topology: b_spline_like(xu_wang::SEGMENT_POINTS),
        params: xu_wang_quartic_params,
        construction: Construction::Segments(|p| shared(XuWangQuartic::new(p[0]))),
    },
    FamilySpec {
        id: "lambda_mu_g1",
        name: "λμ-B segments joined G¹",
        section: "2.2.1",
        summary: "Cubic λμ-B segments; at each joint S1′(0) = β1·S0′(1) fixes the next segment's P4 (two free points per new segment).",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: Topology::Spline {
            window: 4,
            step: 2,
            closable: false,
            default_points: 8,
        },
        params: chain_g1_params,
        construction: Construction::Curve(build::chain),
    },
    FamilySpec {
        id: "lambda_mu_g2",
        name: "λμ-B segments joined G²",
        section: "2.2.1",
        summary: "Cubic λμ-B segments; the Beta-constraints with β1, β2 (β1² in the third, MATH.md) fix P4, P5 of each next segment (one free point).",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: Topology::Spline {
            window: 4,
            step: 1,
            closable: false,
            default_points: 6,
        },
        params: chain_g2_params,
        construction: Construction::Curve(build::chain),
    },
    FamilySpec {
        id: "gamma",
        name: "Gamma-spline with λ, μ",
        section: "2.1.2",
        summary: "Piecewise λμ-B Bézier curve from a control polygon by insertion ratios: spacings Δ, shape r per joint, λ, μ per segment; C¹ in the global parameter, G² at every joint.",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: Topology::Spline {
            window: 4,
            step: 1,
            closable: true,
            default_points: 7,
        },
        params: gamma_params,
        construction: Construction::Curve(build::gamma),
    },
    FamilySpec {
        id: "beta",
        name: "Beta-spline with β1, β2, λ, μ",
        section: "2.2",
        summary: "Piecewise λμ-B Bézier curve from a control polygon with β1, β2 per joint and λ, μ per segment; G² at every joint; open or closed.",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        topology: Topology::Spline {
            window: 4,
            step: 1,
            closable: true,
            default_points: 7,
        },
        params: beta_params,
        construction: Construction::Curve(build::beta),
    },
];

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
        let e = family("gen_bernstein").unwrap().basis(11, &[]).unwrap_err();
        assert_eq!(e.code(), "degree-out-of-range");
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
