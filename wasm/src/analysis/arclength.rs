//! Arc length s(t) = ∫_{t0}^{t} |r′(u)| du and its inverse t(s).
//!
//! *Quadrature*: adaptive 8-point Gauss–Legendre (exact for polynomials of degree 15). An
//! interval [a, b] is accepted when the rule on the two halves agrees with the rule on the
//! whole to within its share tol·(b − a)/(t1 − t0) of the absolute tolerance
//! tol = rel_tol · (estimate of L), and the halves' sum is kept — never above depth
//! [`MIN_DEPTH`], where the test can be fooled. The speed |r′| is analytic
//! except where r′ = 0 (a cusp: a kink |t − t*|), which the bisection isolates; depth is capped
//! at [`MAX_DEPTH`] and the work at [`MAX_INTERVALS`] intervals, so every input terminates
//! quickly. The tolerance never goes below the rounding level of |r′| itself (about
//! 32 ε (|r| + |r′|) per unit parameter), which no quadrature could resolve.
//!
//! *Inverse*: Newton's method on s(t) − s* (s′ = |r′|) safeguarded by bisection on a bracket,
//! each new s(t) accumulated by integrating from the previous iterate.

use super::ParamCurve3;
use crate::curve::Piecewise;

/// Deepest bisection level (intervals of 2⁻⁴⁰ of the range, about 10⁻¹²).
pub const MAX_DEPTH: u32 = 40;
/// Shallowest level at which an interval may be accepted: the range is always cut into at
/// least 2^MIN_DEPTH pieces before the halves-against-whole test is trusted. At depth 0 and 1
/// that test can be fooled: a λμ-B curve whose speed varies sharply near an end (a complex
/// zero of |r′|² close to the interval) gave the same 5·10⁻¹⁰ error for an interval and for its
/// halves, so they agreed to 7·10⁻¹² and the wrong value was kept (relative error 2.4·10⁻¹¹,
/// found by the additivity property test).
pub const MIN_DEPTH: u32 = 2;
/// Most intervals examined by one call (a guard against pathological input only: a smooth
/// segment needs a handful, a cusp about 2·40).
pub const MAX_INTERVALS: u32 = 1_000;
/// The rounding level of the speed, in units of ε·(|r| + |r′|): the absolute tolerance per
/// unit parameter never goes below it.
const NOISE_ULPS: f64 = 32.0;
/// Relative tolerance used when the requested one is not a finite positive number.
pub const DEFAULT_REL_TOL: f64 = 1e-12;

/// Gauss–Legendre nodes on [−1, 1] (positive half) and weights, 8 points.
const GL_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const GL_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

fn speed_integral<C: ParamCurve3 + ?Sized>(curve: &C, a: f64, b: f64) -> f64 {
    let (m, h) = ((a + b) / 2.0, (b - a) / 2.0);
    let mut sum = 0.0;
    for (x, w) in GL_X.iter().zip(GL_W.iter()) {
        sum += w * (curve.d1(m - h * x).length() + curve.d1(m + h * x).length());
    }
    sum * h
}

fn clean_tol(rel_tol: f64) -> f64 {
    if rel_tol.is_finite() && rel_tol > 0.0 {
        rel_tol.clamp(1e-15, 0.1)
    } else {
        DEFAULT_REL_TOL
    }
}

struct Adaptive<'a, C: ?Sized> {
    curve: &'a C,
    tol_per_unit: f64,
    budget: u32,
}

impl<C: ParamCurve3 + ?Sized> Adaptive<'_, C> {
    fn integrate(&mut self, a: f64, b: f64, whole: f64, depth: u32) -> f64 {
        let m = (a + b) / 2.0;
        let (left, right) = (
            speed_integral(self.curve, a, m),
            speed_integral(self.curve, m, b),
        );
        let halves = left + right;
        self.budget = self.budget.saturating_sub(1);
        // A NaN difference is accepted rather than refined forever.
        let diff = (halves - whole).abs();
        if diff.is_nan()
            || (diff <= self.tol_per_unit * (b - a) && depth >= MIN_DEPTH)
            || depth >= MAX_DEPTH
            || self.budget == 0
        {
            return halves;
        }
        self.integrate(a, m, left, depth + 1) + self.integrate(m, b, right, depth + 1)
    }
}

/// Arc length ∫_{t0}^{t1} |r′(t)| dt (negative if t1 < t0), to a relative accuracy of about
/// `rel_tol` (clamped to [10⁻¹⁵, 0.1]; [`DEFAULT_REL_TOL`] if not a finite positive number).
/// Non-finite bounds give NaN; a constant curve gives 0.
pub fn arclength<C: ParamCurve3 + ?Sized>(curve: &C, t0: f64, t1: f64, rel_tol: f64) -> f64 {
    if !(t0.is_finite() && t1.is_finite()) {
        return f64::NAN;
    }
    if t0 == t1 {
        return 0.0;
    }
    let (a, b, sign) = if t0 < t1 {
        (t0, t1, 1.0)
    } else {
        (t1, t0, -1.0)
    };
    let whole = speed_integral(curve, a, b);
    let chord = (curve.point(b) - curve.point(a)).length();
    let scale = whole.max(chord) / (b - a);
    // |r′| = |Σ P_i b_i′| carries rounding of about ε Σ|P_i||b_i′|, which no quadrature can
    // resolve: do not refine below it (a collapsed curve would otherwise refine its noise).
    let noise = NOISE_ULPS * f64::EPSILON * (curve.point((a + b) / 2.0).length() + scale);
    let mut q = Adaptive {
        curve,
        tol_per_unit: (clean_tol(rel_tol) * scale).max(noise),
        budget: MAX_INTERVALS,
    };
    sign * q.integrate(a, b, whole, 0)
}

/// Total arc length of a piecewise curve, Σ_i ∫_0^1 |S_i′(t)| dt (arc length does not depend
/// on the parametrization, so the knot spans do not enter).
pub fn piecewise_arclength(curve: &Piecewise, rel_tol: f64) -> f64 {
    curve
        .segments
        .iter()
        .map(|s| arclength(s, 0.0, 1.0, rel_tol))
        .sum()
}

/// The parameter t ∈ [0, 1] with ∫_0^t |r′| = `s`; `s` is clamped to [0, L] (NaN reads as
/// 0), so the result is always in [0, 1]. Accurate to |s(t) − s| ≤ rel_tol · L.
pub fn param_at_arclength<C: ParamCurve3 + ?Sized>(curve: &C, s: f64, rel_tol: f64) -> f64 {
    let length = arclength(curve, 0.0, 1.0, rel_tol);
    solve_in_bracket(curve, (0.0, 0.0), (1.0, length), s, rel_tol)
}

/// The t in [lo.0, hi.0] with s(t) = `target`, given s at both ends of the bracket (s
/// measured from any fixed origin). `target` outside [lo.1, hi.1] is clamped; NaN reads as
/// lo.1. Used by [`param_at_arclength`] and, with a moving lower end, by the arc-length
/// sampler.
pub(crate) fn solve_in_bracket<C: ParamCurve3 + ?Sized>(
    curve: &C,
    lo: (f64, f64),
    hi: (f64, f64),
    target: f64,
    rel_tol: f64,
) -> f64 {
    let rel_tol = clean_tol(rel_tol);
    let (mut lo, mut hi) = (lo, hi);
    let span = hi.1 - lo.1;
    if target.is_nan() || target <= lo.1 || span.is_nan() || span <= 0.0 {
        return lo.0;
    }
    if target >= hi.1 {
        return hi.0;
    }
    let abs_tol = rel_tol * span.max(hi.1.abs());
    // Start from the linear interpolant; s is accumulated from the previous iterate.
    let (mut t, mut st) = lo;
    let mut next = lo.0 + (hi.0 - lo.0) * (target - lo.1) / span;
    for _ in 0..200 {
        let snew = st + arclength(curve, t, next, rel_tol);
        t = next;
        st = snew;
        let f = st - target;
        if f.is_nan() || f.abs() <= abs_tol {
            return t;
        }
        if f < 0.0 {
            lo = (t, st);
        } else {
            hi = (t, st);
        }
        if hi.0 - lo.0 <= 4.0 * f64::EPSILON * hi.0.abs().max(1.0) {
            return t;
        }
        let speed = curve.d1(t).length();
        let newton = t - f / speed;
        next = if speed > 0.0 && newton > lo.0 && newton < hi.0 {
            newton
        } else {
            (lo.0 + hi.0) / 2.0
        };
    }
    t
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::analysis::test_curves::{cubic_bezier, lambda_mu, uniform_bspline, Helix};
    use glam::DVec3;
    use proptest::prelude::*;

    /// Length of the polyline through r(j/n), j = 0..=n.
    fn polyline_length<C: ParamCurve3 + ?Sized>(curve: &C, n: usize) -> f64 {
        let mut prev: Option<DVec3> = None;
        let mut len = 0.0;
        for j in 0..=n {
            let p = curve.point(j as f64 / n as f64);
            if let Some(q) = prev {
                len += (p - q).length();
            }
            prev = Some(p);
        }
        len
    }

    #[test]
    fn gauss_legendre_rule_is_exact_to_degree_15() {
        // ∫_0^1 x^k dx = 1/(k+1) through a curve whose speed is x^k: r(t) = (t^{k+1}/(k+1), 0, 0).
        struct Power(i32);
        impl ParamCurve3 for Power {
            fn eval(&self, t: f64, order: usize) -> DVec3 {
                let k = self.0 as f64;
                match order {
                    0 => DVec3::X * t.powi(self.0 + 1) / (k + 1.0),
                    1 => DVec3::X * t.powi(self.0),
                    _ => DVec3::X * k * t.powi(self.0 - 1),
                }
            }
        }
        for k in [0, 1, 7, 14, 15] {
            let i = speed_integral(&Power(k), 0.0, 1.0);
            assert!((i - 1.0 / (k as f64 + 1.0)).abs() < 1e-15, "k = {k}: {i}");
        }
        assert!((speed_integral(&Power(16), 0.0, 1.0) - 1.0 / 17.0).abs() > 1e-12);
    }

    #[test]
    fn straight_line_with_non_uniform_speed() {
        // Collinear, increasing control points: the curve runs monotonically from 0 to X, so
        // L = 1 and the arc length from the start is the x coordinate.
        let c = cubic_bezier([DVec3::ZERO, DVec3::X * 0.05, DVec3::X * 0.2, DVec3::X]);
        assert!((arclength(&c, 0.0, 1.0, 1e-13) - 1.0).abs() < 1e-13);
        assert!((arclength(&c, 1.0, 0.0, 1e-13) + 1.0).abs() < 1e-13);
        for j in 0..=20 {
            let s = j as f64 / 20.0;
            let t = param_at_arclength(&c, s, 1e-13);
            assert!(
                (c.point(t).x - s).abs() < 1e-12,
                "s {s}: x {}",
                c.point(t).x
            );
        }
    }

    #[test]
    fn line_that_turns_back_has_cusps_in_speed() {
        // x(t) on control values 0, 2, −1, 1: x′ = 3(10t² − 10t + 2) vanishes at
        // t = 1/2 ± √5/10; L = total variation of x.
        let c = cubic_bezier([DVec3::ZERO, DVec3::X * 2.0, DVec3::X * -1.0, DVec3::X]);
        let r = 5f64.sqrt() / 10.0;
        let x = |t: f64| c.point(t).x;
        let (a, b) = (0.5 - r, 0.5 + r);
        let exact = (x(a) - x(0.0)).abs() + (x(b) - x(a)).abs() + (x(1.0) - x(b)).abs();
        let l = arclength(&c, 0.0, 1.0, 1e-12);
        assert!((l - exact).abs() < 1e-11 * exact, "{l} vs {exact}");
    }

    #[test]
    fn helix_length() {
        let h = Helix::new(1.3, 0.4, 2.0);
        for (t0, t1) in [(0.0, 1.0), (0.2, 0.75), (0.9, 0.1)] {
            let l = arclength(&h, t0, t1, 1e-13);
            let exact = h.speed() * (t1 - t0);
            assert!((l - exact).abs() < 1e-12 * exact.abs(), "{l} vs {exact}");
        }
    }

    #[test]
    fn agrees_with_a_fine_polyline() {
        let c = lambda_mu(
            [
                DVec3::ZERO,
                DVec3::new(1.0, 3.0, 1.0),
                DVec3::new(3.0, -2.0, 2.0),
                DVec3::new(4.0, 1.0, -1.0),
            ],
            -1.5,
            0.7,
        );
        let l = arclength(&c, 0.0, 1.0, 1e-13);
        let poly = polyline_length(&c, 200_000);
        // A chord is never longer than its arc; the polyline converges like O(h²).
        assert!(poly <= l);
        assert!((l - poly) / l < 1e-9, "{l} vs {poly}");
    }

    #[test]
    fn piecewise_length_is_sum_of_segments() {
        let pw = uniform_bspline(&crate::analysis::test_curves::space_polygon(), false);
        let total = piecewise_arclength(&pw, 1e-12);
        let poly: f64 = pw
            .segments
            .iter()
            .map(|s| polyline_length(s, 100_000))
            .sum();
        assert!(poly <= total && (total - poly) / total < 1e-9);
    }

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        #[test]
        fn inverse_round_trip(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, u in 0.0..=1.0f64) {
            let c = lambda_mu(p, l, m);
            let total = arclength(&c, 0.0, 1.0, 1e-12);
            let s = u * total;
            let t = param_at_arclength(&c, s, 1e-12);
            prop_assert!((0.0..=1.0).contains(&t));
            let back = arclength(&c, 0.0, t, 1e-12);
            prop_assert!((back - s).abs() <= 1e-10 * total.max(1e-300), "{back} vs {s}");
        }

        #[test]
        fn additive_over_intervals(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, t in 0.0..=1.0f64) {
            let c = lambda_mu(p, l, m);
            let total = arclength(&c, 0.0, 1.0, 1e-12);
            let parts = arclength(&c, 0.0, t, 1e-12) + arclength(&c, t, 1.0, 1e-12);
            prop_assert!((total - parts).abs() <= 1e-11 * total.max(1e-300));
        }
    }

    /// The input on which the halves-against-whole test was fooled at depth 1 (see
    /// [`MIN_DEPTH`]): the length of [t, 1] was off by 2.4·10⁻¹¹ of the total.
    #[test]
    fn accurate_where_an_interval_and_its_halves_agree_by_chance() {
        let p = [
            DVec3::new(-9.94574239492236, 8.846961964792664, 1.5878189248133359),
            DVec3::new(-7.235760032432985, 4.696294060546677, 5.935161454632136),
            DVec3::new(0.9857337346579742, -1.6315047999710808, -7.5770379506167105),
            DVec3::new(0.8260039521010076, -3.825589036752601, -9.435908991208084),
        ];
        let c = lambda_mu(p, 0.47301022619886335, -0.8048662357691027);
        let t = 0.3337212016491818;
        // Reference: 8-point Gauss–Legendre on 20 000 equal pieces.
        let reference = |a: f64, b: f64| -> f64 {
            let n = 20_000;
            let x = |i: usize| a + (b - a) * i as f64 / n as f64;
            (0..n).map(|i| speed_integral(&c, x(i), x(i + 1))).sum()
        };
        let total = reference(0.0, 1.0);
        for (a, b) in [(0.0, 1.0), (0.0, t), (t, 1.0)] {
            let e = (arclength(&c, a, b, 1e-12) - reference(a, b)).abs() / total;
            assert!(e < 1e-13, "[{a}, {b}]: relative error {e:e}");
        }
    }

    #[test]
    fn degenerate_input() {
        // A point: |r′| = |Σ P b_i′| is rounding only (the b_i′ sum to 0 up to ulps).
        let dot = cubic_bezier([DVec3::ONE; 4]);
        assert!(arclength(&dot, 0.0, 1.0, 1e-12) < 1e-14);
        assert!((0.0..=1.0).contains(&param_at_arclength(&dot, 0.5, 1e-12)));
        let origin = cubic_bezier([DVec3::ZERO; 4]);
        assert_eq!(arclength(&origin, 0.0, 1.0, 1e-12), 0.0);
        assert_eq!(param_at_arclength(&origin, 0.5, 1e-12), 0.0);
        let c = cubic_bezier([DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z]);
        assert!(arclength(&c, f64::NAN, 1.0, 1e-12).is_nan());
        assert!(arclength(&c, 0.0, 1.0, f64::NAN).is_finite());
        assert_eq!(param_at_arclength(&c, f64::NAN, 1e-12), 0.0);
        assert_eq!(param_at_arclength(&c, -1.0, 1e-12), 0.0);
        assert_eq!(param_at_arclength(&c, 1e9, 1e-12), 1.0);
        let bad = cubic_bezier([DVec3::ZERO, DVec3::X * f64::NAN, DVec3::Y, DVec3::Z]);
        let t = param_at_arclength(&bad, 0.5, 1e-12);
        assert!((0.0..=1.0).contains(&t));
    }
}
