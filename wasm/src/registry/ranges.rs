//! The two ranges of every R³ shape parameter, stated in one place (S³ kinds: see
//! `sphere::kinds`, the S³ half's own statement of its box and hard range).
//!
//! A parameter's *non-negativity box* `[min, max]` is where its basis is non-negative on
//! [0, 1] (sharp, MATH.md "chapter 1 bases"): values there are silent, and the curve stays in
//! the convex hull of its polygon. Its *hard range* `[hard_min, hard_max]` is where values are
//! accepted at all; between the two a value gets a warning, beyond the hard range (or not
//! finite) it is an error naming the parameter, its value and the hard range.
//!
//! **The rule**: the hard range is the box widened by [`HARD_WIDTHS`] (one) box width on each
//! side, `[min − w, max + w]`, w = max − min ([`widened`]) — wide enough for the thesis's own
//! figures (figure 2-6 plots λ = 3 outside [−3, 1]). **One override** and one class without a
//! box:
//!
//! | parameter | families | box `[min, max]` | hard range | rule |
//! | --- | --- | --- | --- | --- |
//! | λ, μ | `lambda_mu` (1.1) | [−3, 1] | [−7, 5] | widened |
//! | λ_i, i = 1..n | `gen_bernstein` (3.1.1) | [−C(n,i), C(n,i−1)] for i ≤ ⌈n/2⌉, [−C(n,i−1), C(n,i)] beyond ([`gen_bernstein::range`]) | box ± w | widened |
//! | λ | `wu_b`, `wu_u` (1.2.1) | [−4, 1] ([`wu::SHARP_RANGE`]; type b: not λ ∈ R as printed) | [−9, 6] | widened |
//! | λ_i, μ_i | `wu_xia` (1.2.2) | [−(n+1−i), i] ([`wu_xia::param_range`]) | box ± w | widened |
//! | λ per segment | `liu_tan_cubic` / `_quartic` (1.2.3) | [−6, 1] / [−7 − 2√10, 1] ([`liu_tan`]) | box ± w | widened |
//! | λ per segment | `xu_wang_cubic` / `_quartic` (1.2.4) | [−12.234…, 1] / [−16.272…, 1] ([`xu_wang`]) | box ± w | widened |
//! | λ, μ per segment | `lambda_mu_g1`, `lambda_mu_g2`, `gamma`, `beta` (2.1.2, 2.2) | [−3, 1] | [−3, 5] | **override** ([`SPLINE_LAMBDA_MU_HARD`]) |
//! | β1 per joint | `lambda_mu_g1`, `lambda_mu_g2`, `beta` | none | [0.05, 10] | its range |
//! | β2 per joint | `lambda_mu_g2`, `beta` | none | [−40, 40] | its range |
//! | Δ per segment, r per joint | `gamma` (2.1.2) | none | [0.05, 10] | its range |
//!
//! The override: in a spline, λ = −3 (or μ = −3) makes a segment's end tangent vanish, so the
//! joints degenerate — below it the tangent reverses; the upper end stays the widened 5
//! (figures 2-6 to 2-9 use 3). The quantities without a box (β1, β2, Δ, r) have no
//! non-negativity meaning: their range is their hard range and they never warn.
//!
//! Every parameter of [`super::FAMILIES`] is built by the functions below, and a test checks
//! each one against this table.

use super::{ParamSpec, Scope};
#[cfg(doc)]
use crate::basis::{gen_bernstein, liu_tan, wu, wu_xia, xu_wang};

/// How many box widths the hard range extends the box on each side (R³).
pub const HARD_WIDTHS: f64 = 1.0;

/// The hard range of λ, μ of a λμ-B segment in a spline (the one override; module doc).
pub const SPLINE_LAMBDA_MU_HARD: (f64, f64) = (-3.0, 5.0);

/// The hard range of a parameter with box [min, max]: [min − w, max + w], w =
/// [`HARD_WIDTHS`]·(max − min).
pub fn widened(min: f64, max: f64) -> (f64, f64) {
    let w = HARD_WIDTHS * (max - min);
    (min - w, max + w)
}

impl ParamSpec {
    /// A global parameter with non-negativity box [min, max], the hard range [`widened`],
    /// default 0.
    pub fn new(key: String, label: String, min: f64, max: f64) -> Self {
        let (hard_min, hard_max) = widened(min, max);
        Self {
            key,
            label,
            min,
            max,
            hard_min,
            hard_max,
            default: 0.0,
            scope: Scope::Global,
            stated: None,
        }
    }

    fn with_hard(mut self, (hard_min, hard_max): (f64, f64)) -> Self {
        self.hard_min = hard_min;
        self.hard_max = hard_max;
        self
    }
}

/// λ, μ of a λμ-B segment in a spline: box [−3, 1], hard range [`SPLINE_LAMBDA_MU_HARD`].
pub fn segment_lambda_mu() -> [ParamSpec; 2] {
    [("lambda", "λ"), ("mu", "μ")].map(|(key, label)| {
        ParamSpec::new(key.into(), label.into(), -3.0, 1.0)
            .scoped(Scope::Segment)
            .with_hard(SPLINE_LAMBDA_MU_HARD)
    })
}

/// A quantity without a non-negativity box: its range [lo, hi] is its hard range.
fn free(key: &str, label: &str, scope: Scope, lo: f64, hi: f64, default: f64) -> ParamSpec {
    ParamSpec::new(key.into(), label.into(), lo, hi)
        .scoped(scope)
        .with_hard((lo, hi))
        .with_default(default)
}

/// β1 at a joint (the tangent ratio S1′(0) = β1·S0′(1), 2.2): [0.05, 10], default 1.
pub fn beta1() -> ParamSpec {
    free("beta1", "β1", Scope::Joint, 0.05, 10.0, 1.0)
}

/// β2 at a joint (the curvature term of the Beta-constraints, 2.2): [−40, 40], default 0.
pub fn beta2() -> ParamSpec {
    free("beta2", "β2", Scope::Joint, -40.0, 40.0, 0.0)
}

/// Δ of a Gamma-spline segment (its knot spacing, 2.1.2): [0.05, 10], default 1.
pub fn delta() -> ParamSpec {
    free("delta", "Δ", Scope::Segment, 0.05, 10.0, 1.0)
}

/// r at a Gamma-spline joint (the insertion ratio, 2.1.2): [0.05, 10], default 1.
pub fn ratio() -> ParamSpec {
    free("r", "r", Scope::Joint, 0.05, 10.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::super::{Topology, FAMILIES};
    use super::*;

    /// Every parameter of every family at every degree follows the table of the module doc:
    /// widened by one width, or the spline λ, μ override, or a box-free quantity — and the
    /// exceptions are exactly the table's.
    #[test]
    fn every_parameter_follows_the_table() {
        for f in FAMILIES {
            // λμ-B segments in a spline: the families whose segments read 4 points each and
            // carry λ, μ per segment (the spline constructions of chapter 2).
            let lambda_mu_spline = matches!(f.topology, Topology::Spline { window: 4, .. })
                && f.scoped(f.default_degree, Scope::Segment)
                    .iter()
                    .any(|p| p.key == "mu");
            for n in f.min_degree..=f.max_degree {
                for p in f.params(n) {
                    let hard = (p.hard_min, p.hard_max);
                    let at = format!("{} n={n} {}", f.id, p.key);
                    assert!(
                        p.min < p.max && p.min <= p.default && p.default <= p.max,
                        "{at}"
                    );
                    match p.key.as_str() {
                        "beta1" | "beta2" | "delta" | "r" => {
                            assert_eq!(hard, (p.min, p.max), "{at}: no box, range = hard range")
                        }
                        "lambda" | "mu" if lambda_mu_spline => {
                            assert_eq!((p.min, p.max), (-3.0, 1.0), "{at}");
                            assert_eq!(hard, SPLINE_LAMBDA_MU_HARD, "{at}: the override");
                        }
                        _ => assert_eq!(hard, widened(p.min, p.max), "{at}: widened"),
                    }
                }
            }
        }
        assert_eq!(widened(-3.0, 1.0), (-7.0, 5.0));
        assert_eq!(widened(-4.0, 1.0), (-9.0, 6.0));
    }
}
