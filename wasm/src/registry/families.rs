//! The table of curve families: one entry per family — its id, names, thesis section,
//! degrees, topology, its shape parameters (built by [`super::ranges`]'s rules) and its
//! [`Construction`] (the constructor of its basis, or the builder of its curve). A new family
//! is one entry here and its parameter function (README, "Adding a family").

use crate::basis::gen_bernstein::{self, MAX_DEGREE};
use crate::basis::{liu_tan, wu, wu_xia, xu_wang};
use crate::basis::{
    shared, GenBernstein, LambdaMu, LiuTanCubic, LiuTanQuartic, WuB, WuU, WuXia, XuWangCubic,
    XuWangQuartic,
};

use super::ranges::{self, beta1, beta2, segment_lambda_mu};
use super::{build, Construction, FamilySpec, ParamSpec, Scope, Topology};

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
    vec![l, m, ranges::delta(), ranges::ratio()]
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
