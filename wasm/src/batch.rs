//! Evaluation of one curve at caller-given t through buffers that live in wasm memory: the
//! state of the zero-copy batch evaluators of issue 12 (`js::batch::R3Batch`,
//! `js::s3batch::S3Batch`) and of the uniform Algorithm-1 sampler (`js::uniform`), written
//! once for R³ and S³. The caller writes the points and parameters into [`Batch::points`] /
//! [`Batch::params`], sets the curve (validated and built once), reserves and writes t
//! ([`Batch::reserve_ts`]), evaluates, and reads [`Batch::out`]. Nothing is allocated per
//! evaluation once the buffers have their size; they grow only for a larger count.
//!
//! The values come from the curves' own batch kernels: [`BasisBezier::values_at`] (R³, any
//! registry family) and [`S3Curve::values_at`] (Algorithm 1 of 3.1.2, the G¹ spline of 3.2,
//! the cumulative curve of 3.4).

use crate::basis::MAX_FUNCTIONS;
use crate::curve::batch::{check_order, check_ts};
use crate::curve::BasisBezier;
use crate::error::CurveError;
use crate::registry::bezier_curve;
use crate::sphere::batch::check_uniform_samples;
use crate::sphere::bezier::{SphereBezier, MAX_DEGREE};
use crate::sphere::curve::S3Curve;
use crate::sphere::kinds::Kind;

/// Capacity of the R³ batch's parameter input (f64): four per function of the largest basis.
pub const MAX_R3_PARAMS: usize = 4 * MAX_FUNCTIONS;

/// The input and output buffers of one batch evaluator, and its curve.
pub struct Batch<C> {
    /// The control or data points (xyz or wxyz per point).
    pub points: Vec<f64>,
    /// The flat shape parameters.
    pub params: Vec<f64>,
    /// The parameter values t (reserved by [`Batch::reserve_ts`]).
    pub ts: Vec<f64>,
    /// The values written by the last evaluation.
    pub out: Vec<f64>,
    curve: Option<C>,
}

/// `buf[..len]`, or a [`CurveError::CountOutOfRange`] naming `what` (the capacity `max`).
fn first<'a>(
    buf: &'a [f64],
    len: usize,
    what: &'static str,
    value: usize,
    max: usize,
) -> Result<&'a [f64], CurveError> {
    buf.get(..len).ok_or(CurveError::CountOutOfRange {
        what,
        value: value as i64,
        min: 0,
        max,
    })
}

impl<C> Batch<C> {
    /// Empty buffers of `points` and `params` values (zero), no curve.
    pub fn new(points: Vec<f64>, params: usize) -> Self {
        Batch {
            points,
            params: vec![0.0; params],
            ts: Vec::new(),
            out: Vec::new(),
            curve: None,
        }
    }

    /// Room for `count` parameter values t (grown, never shrunk).
    pub fn reserve_ts(&mut self, count: usize) -> &[f64] {
        if self.ts.len() < count {
            self.ts.resize(count, 0.0);
        }
        &self.ts
    }

    /// Evaluates the curve at the first `count` t, `stride` values per t into the output
    /// (grown to fit): `check` validates the t, `eval` writes the values. Errors: no curve
    /// set, more t than reserved, and those of `check` and `eval`. Returns the values written.
    fn evaluate(
        &mut self,
        count: usize,
        stride: usize,
        check: impl FnOnce(&C, &[f64]) -> Result<(), CurveError>,
        eval: impl FnOnce(&C, &[f64], &mut [f64]) -> Result<(), CurveError>,
    ) -> Result<usize, CurveError> {
        let c = self.curve.as_ref().ok_or(CurveError::CountOutOfRange {
            what: "curves set (call setCurve first)",
            value: 0,
            min: 1,
            max: 1,
        })?;
        let ts = self.ts.get(..count).ok_or(CurveError::WrongLength {
            what: "parameter values t (reserve them with tsPtr first)",
            expected: self.ts.len(),
            given: count,
        })?;
        check(c, ts)?;
        if self.out.len() < stride * count {
            self.out.resize(stride * count, 0.0);
        }
        eval(c, ts, &mut self.out[..stride * count])?;
        Ok(stride * count)
    }
}

impl Batch<BasisBezier> {
    /// Validates and builds the curve of `family`, `degree` on the first `points` control
    /// points and the first `params` parameters ([`bezier_curve`]); returns `points`. A
    /// refused curve is not kept.
    pub fn set_r3(
        &mut self,
        family: &str,
        degree: i32,
        params: usize,
        points: usize,
    ) -> Result<usize, CurveError> {
        self.curve = None;
        let (cap, pcap) = (self.points.len() / 3, self.params.len());
        let control = first(&self.points, 3 * points, "control points", points, cap)?;
        let p = first(&self.params, params, "shape parameters", params, pcap)?;
        self.curve = Some(bezier_curve(family, degree, p, control)?);
        Ok(points)
    }

    /// Points (`order` 0) or derivatives (1, 2) at the first `count` t ∈ [0, 1] (xyz per t).
    pub fn evaluate_r3(&mut self, order: u32, count: usize) -> Result<usize, CurveError> {
        let check = |_: &BasisBezier, ts: &[f64]| check_order(order).and_then(|_| check_ts(ts));
        self.evaluate(count, 3, check, |c, ts, out| {
            c.values_at(ts, order as usize, out);
            Ok(())
        })
    }
}

impl Batch<S3Curve> {
    /// Validates and builds the curve of `kind` on the first `count` points and the first
    /// `params` parameters, tangent scale `s` for a spline ([`S3Curve::from_flat`]).
    pub fn set_s3(
        &mut self,
        kind: &str,
        count: usize,
        params: usize,
        s: f64,
    ) -> Result<(), CurveError> {
        self.curve = None;
        let kind = Kind::from_id(kind)?;
        let p = first(
            &self.params,
            params,
            "shape parameters",
            params,
            self.params.len(),
        )?;
        self.curve = Some(S3Curve::from_buffer(kind, &self.points, count, p, s)?);
        Ok(())
    }

    /// Points (0), first (1) or second (2, cumulative only) derivatives at the first `count`
    /// t (wxyz per t; [`S3Curve::values_at`]).
    pub fn evaluate_s3(&mut self, order: u32, count: usize) -> Result<usize, CurveError> {
        self.evaluate(
            count,
            4,
            |c, ts| c.check_ts(ts),
            |c, ts, out| c.values_at(ts, order, out),
        )
    }
}

impl Batch<SphereBezier> {
    /// Algorithm 1 of degree `degree` (the first degree + 1 points, the first `degree`
    /// parameters of the buffers) at t_i = i/(samples − 1) into the output (grown to fit,
    /// never shrunk; [`SphereBezier::sample_uniform_into`]); returns the number of f64 written
    /// (4 per sample). Errors: the degree outside 1..=10, the sample count, the curve's own.
    pub fn sample_uniform(&mut self, degree: u32, samples: u32) -> Result<usize, CurveError> {
        let n = degree as usize;
        if !(1..=MAX_DEGREE).contains(&n) {
            return Err(CurveError::CountOutOfRange {
                what: "degree",
                value: degree as i64,
                min: 1,
                max: MAX_DEGREE,
            });
        }
        let len = 4 * check_uniform_samples(samples)?;
        let curve = SphereBezier::from_flat(&self.points[..4 * (n + 1)], &self.params[..n])?;
        if self.out.len() < len {
            self.out.resize(len, 0.0);
        }
        curve.sample_uniform_into(&mut self.out[..len])?;
        Ok(len)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::curve::ParamCurve3;
    use crate::registry::bezier_curve as curve;
    use crate::sphere::examples::{EXAMPLE1_A, EXAMPLE1_POINTS};
    use crate::sphere::quat::unit_points_from_wxyz;

    #[test]
    fn evaluates_in_place_like_the_general_path_and_reports_bad_input() {
        let mut b: Batch<BasisBezier> = Batch::new(vec![0.0; 3 * MAX_FUNCTIONS], MAX_R3_PARAMS);
        let p = [
            -3.0, -1.0, 0.2, -2.0, 2.0, 1.5, 2.0, 2.4, -1.5, 3.0, -1.0, 1.0,
        ];
        b.points[..12].copy_from_slice(&p);
        b.params[..2].copy_from_slice(&[1.0, -2.0]);
        assert!(b.evaluate_r3(0, 0).is_err(), "no curve yet");
        assert_eq!(b.set_r3("lambda_mu", 3, 2, 4).unwrap(), 4);
        b.reserve_ts(101);
        for (i, t) in b.ts.iter_mut().enumerate() {
            *t = i as f64 / 100.0;
        }
        let c = curve("lambda_mu", 3, &[1.0, -2.0], &p).unwrap();
        for order in 0..=2u32 {
            assert_eq!(b.evaluate_r3(order, 101).unwrap(), 303);
            for i in 0..101 {
                let e = c.eval(i as f64 / 100.0, order as usize);
                let o = &b.out[3 * i..3 * i + 3];
                let d = (o[0] - e.x)
                    .abs()
                    .max((o[1] - e.y).abs())
                    .max((o[2] - e.z).abs());
                assert!(d < 1e-13 * (1.0 + e.length()), "order {order}, t {i}: {d}");
            }
        }
        assert!(b.evaluate_r3(0, 102).is_err(), "more t than reserved");
        assert_eq!(
            b.evaluate_r3(3, 10).unwrap_err().code(),
            "count-out-of-range"
        );
        b.ts[5] = 1.5;
        assert_eq!(
            b.evaluate_r3(0, 10).unwrap_err().code(),
            "param-out-of-range"
        );
        b.ts[5] = f64::NAN;
        assert_eq!(b.evaluate_r3(0, 10).unwrap_err().code(), "not-finite");
        b.params[0] = 99.0;
        assert_eq!(
            b.set_r3("lambda_mu", 3, 2, 4).unwrap_err().code(),
            "param-out-of-range"
        );
        assert!(b.evaluate_r3(0, 1).is_err(), "a refused curve is not kept");
        assert!(b.set_r3("nope", 3, 2, 4).is_err());
        assert!(b.set_r3("lambda_mu", 3, MAX_R3_PARAMS + 1, 4).is_err());
        b.params[0] = 1.0;
        assert_eq!(
            b.set_r3("lambda_mu", 3, 1, 4).unwrap_err().code(),
            "wrong-length"
        );
        assert_eq!(
            b.set_r3("lambda_mu", 3, 2, 3).unwrap_err().code(),
            "wrong-length"
        );
        assert!(b.set_r3("lambda_mu", 3, 2, MAX_FUNCTIONS + 1).is_err());
    }

    #[test]
    fn samples_into_the_reused_buffer_and_reports_bad_input() {
        let mut points = vec![0.0; 4 * (MAX_DEGREE + 1)];
        for c in points.chunks_exact_mut(4) {
            c[0] = 1.0;
        }
        let mut s: Batch<SphereBezier> = Batch::new(points, MAX_DEGREE);
        let pts = EXAMPLE1_POINTS;
        for (i, p) in pts.iter().enumerate() {
            s.points[4 * i..4 * i + 4].copy_from_slice(p);
        }
        s.params[..3].copy_from_slice(&EXAMPLE1_A.lambdas);
        assert_eq!(s.sample_uniform(3, 1000).unwrap(), 4000);
        let ptr = s.out.as_ptr();
        assert_eq!(s.sample_uniform(3, 500).unwrap(), 2000);
        assert_eq!(s.out.as_ptr(), ptr, "a smaller request reuses the buffer");
        let c = SphereBezier::new(
            &unit_points_from_wxyz(&s.points[..16], "p").unwrap(),
            &s.params[..3],
        )
        .unwrap();
        for i in [0, 1, 250, 499] {
            let q = c.point(i as f64 / 499.0).unwrap();
            let o = &s.out[4 * i..4 * i + 4];
            let e =
                (o[0] - q.w).abs() + (o[1] - q.x).abs() + (o[2] - q.y).abs() + (o[3] - q.z).abs();
            assert!(e < 1e-13, "sample {i}: {e}");
        }
        assert!(s.sample_uniform(0, 10).is_err());
        assert!(s.sample_uniform(3, 1).is_err());
        s.params[0] = f64::NAN;
        assert!(s.sample_uniform(3, 10).is_err());
        // Beyond the hard range: refused as by every other entry point.
        s.params[0] = 99.0;
        let e = s.sample_uniform(3, 10).unwrap_err();
        assert_eq!(e.code(), "param-out-of-range", "{e}");
        s.params[0] = 0.0;
        s.points[4..8].copy_from_slice(&[0.0; 4]);
        assert!(s.sample_uniform(3, 10).is_err());
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[path = "batch_s3_tests.rs"]
mod s3_tests;
