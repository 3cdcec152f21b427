//! Test-only curves with known invariants, shared by the analysis tests.

use std::f64::consts::TAU;

use glam::DVec3;

use super::ParamCurve3;
use crate::basis::LambdaMu;
use crate::curve::{BasisBezier, Piecewise};

/// The helix r(t) = (a cos ωt, a sin ωt, b ωt) on t ∈ [0, 1], ω = 2π·turns: a unit-speed-in-
/// angle helix, κ = a/(a²+b²), τ = b/(a²+b²), |r′| = ω√(a²+b²). Overrides `d3` exactly.
#[derive(Clone, Copy, Debug)]
pub struct Helix {
    pub a: f64,
    pub b: f64,
    pub omega: f64,
}

impl Helix {
    pub fn new(a: f64, b: f64, turns: f64) -> Self {
        Self {
            a,
            b,
            omega: TAU * turns,
        }
    }

    pub fn kappa(&self) -> f64 {
        self.a / (self.a * self.a + self.b * self.b)
    }

    pub fn tau(&self) -> f64 {
        self.b / (self.a * self.a + self.b * self.b)
    }

    pub fn speed(&self) -> f64 {
        self.omega * (self.a * self.a + self.b * self.b).sqrt()
    }
}

impl ParamCurve3 for Helix {
    fn eval(&self, t: f64, order: usize) -> DVec3 {
        let (w, a, b) = (self.omega, self.a, self.b);
        let (s, c) = (w * t).sin_cos();
        match order {
            0 => DVec3::new(a * c, a * s, b * w * t),
            1 => w * DVec3::new(-a * s, a * c, b),
            2 => w * w * DVec3::new(-a * c, -a * s, 0.0),
            _ => DVec3::ZERO,
        }
    }

    fn d3(&self, t: f64) -> Option<DVec3> {
        let (s, c) = (self.omega * t).sin_cos();
        Some(self.omega.powi(3) * DVec3::new(self.a * s, -self.a * c, 0.0))
    }
}

/// The circle of radius `r` about `centre` in the plane spanned by the orthonormal `u`, `v`:
/// c(t) = centre + r(cos ωt·u + sin ωt·v), ω = 2π·turns, on t ∈ [0, 1]. κ = 1/r, τ = 0,
/// |c′| = rω, length 2πr·turns. Overrides `d3` exactly.
#[derive(Clone, Copy, Debug)]
pub struct Circle {
    pub centre: DVec3,
    pub r: f64,
    pub u: DVec3,
    pub v: DVec3,
    pub omega: f64,
}

impl Circle {
    /// The circle in the plane with unit normal `normal` (u, v an orthonormal basis of it).
    pub fn new(centre: DVec3, r: f64, normal: DVec3, turns: f64) -> Self {
        let (u, v) = normal.normalize().any_orthonormal_pair();
        Self {
            centre,
            r,
            u,
            v,
            omega: TAU * turns,
        }
    }
}

impl ParamCurve3 for Circle {
    fn eval(&self, t: f64, order: usize) -> DVec3 {
        let (s, c) = (self.omega * t).sin_cos();
        let rw = |k: i32| self.r * self.omega.powi(k);
        match order {
            0 => self.centre + self.r * (c * self.u + s * self.v),
            1 => rw(1) * (-s * self.u + c * self.v),
            2 => rw(2) * (-c * self.u - s * self.v),
            _ => DVec3::ZERO,
        }
    }

    fn d3(&self, t: f64) -> Option<DVec3> {
        let (s, c) = (self.omega * t).sin_cos();
        Some(self.r * self.omega.powi(3) * (s * self.u - c * self.v))
    }
}

/// The same helix without the exact `d3`, so the trait's numerical default is used.
#[derive(Clone, Copy, Debug)]
pub struct NumericHelix(pub Helix);

impl ParamCurve3 for NumericHelix {
    fn eval(&self, t: f64, order: usize) -> DVec3 {
        self.0.eval(t, order)
    }
}

/// An ordinary cubic Bézier curve (the λμ-B curve with λ = μ = 0).
pub fn cubic_bezier(p: [DVec3; 4]) -> BasisBezier {
    lambda_mu(p, 0.0, 0.0)
}

/// A λμ-B segment.
pub fn lambda_mu(p: [DVec3; 4], l: f64, m: f64) -> BasisBezier {
    BasisBezier::new(LambdaMu::new(l, m), &p)
}

/// |a − b| / |b| (or |a − b| when b = 0).
pub fn rel_err(a: DVec3, b: DVec3) -> f64 {
    let d = (a - b).length();
    let s = b.length();
    if s > 0.0 {
        d / s
    } else {
        d
    }
}

/// The uniform cubic B-spline on de Boor points `d` as Bézier segments (Δ = 1): segment i
/// has b0 = (d_i + 4d_{i+1} + d_{i+2})/6, b1 = (2d_{i+1} + d_{i+2})/3,
/// b2 = (d_{i+1} + 2d_{i+2})/3, b3 = (d_{i+1} + 4d_{i+2} + d_{i+3})/6 — exactly C2.
/// `closed` wraps the de Boor points around.
pub fn uniform_bspline(d: &[DVec3], closed: bool) -> Piecewise {
    let n = d.len();
    let count = if closed { n } else { n.saturating_sub(3) };
    let at = |k: usize| d[k % n];
    let segments = (0..count)
        .map(|i| {
            let (d0, d1, d2, d3) = (at(i), at(i + 1), at(i + 2), at(i + 3));
            cubic_bezier([
                (d0 + 4.0 * d1 + d2) / 6.0,
                (2.0 * d1 + d2) / 3.0,
                (d1 + 2.0 * d2) / 3.0,
                (d1 + 4.0 * d2 + d3) / 6.0,
            ])
        })
        .collect();
    Piecewise::uniform(segments, closed)
}

/// A non-planar set of de Boor points.
pub fn space_polygon() -> Vec<DVec3> {
    vec![
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 2.0, 0.5),
        DVec3::new(3.0, 2.5, -0.5),
        DVec3::new(4.0, 0.0, 1.0),
        DVec3::new(6.0, -1.0, 2.0),
        DVec3::new(7.0, 1.5, 0.0),
        DVec3::new(8.5, 2.0, -1.0),
    ]
}
