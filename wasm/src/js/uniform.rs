//! [`S3UniformSampler`]: Algorithm 1 sampled at uniform t straight into wasm memory — the
//! zero-copy form of `s3SampleBezier` (issue 6). JS writes the control points and λ through
//! `Float64Array` views of [`S3UniformSampler::points_ptr`] and
//! [`S3UniformSampler::params_ptr`], calls [`S3UniformSampler::sample`], and reads the wxyz
//! samples through a view of [`S3UniformSampler::out_ptr`]. The output buffer is reused: it
//! grows (and its pointer may change, as may every view when wasm memory grows) only when a
//! call asks for more samples than any before. The sampling is the core's
//! [`Batch::sample_uniform`].

use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::basis::gen_bernstein::MAX_DEGREE;
use crate::batch::Batch;
/// Kept at its old path.
pub use crate::sphere::batch::MAX_UNIFORM_SAMPLES;
use crate::sphere::bezier::SphereBezier;

/// Samples a spherical Bézier curve of Algorithm 1 into a reused buffer in wasm memory.
#[wasm_bindgen]
pub struct S3UniformSampler(Batch<SphereBezier>);

wrapper!(S3UniformSampler(Batch<SphereBezier>));

#[wasm_bindgen]
impl S3UniformSampler {
    /// A sampler with identity control points and λ = 0.
    #[wasm_bindgen(constructor)]
    pub fn new() -> S3UniformSampler {
        let mut points = vec![0.0; 4 * (MAX_DEGREE + 1)];
        for c in points.chunks_exact_mut(4) {
            c[0] = 1.0;
        }
        S3UniformSampler(Batch::new(points, MAX_DEGREE))
    }

    /// Samples the degree-`degree` curve (the first degree + 1 points, the first `degree`
    /// parameters) at t_i = i/(samples − 1) into the output buffer; returns the number of f64
    /// written (4 per sample). Errors: degree outside 1..=10, samples outside 2..=10⁶, the
    /// curve's own (zero or non-finite points, λ out of range, antipodal neighbours). The
    /// values agree with `s3Evaluate` to 1e-13.
    pub fn sample(&mut self, degree: u32, samples: u32) -> Result<usize, JsValue> {
        self.0.sample_uniform(degree, samples).map_err(to_js)
    }
}

buffer_views!(S3UniformSampler {
    "Pointer to the control points: 4·11 f64, wxyz per point (normalised when read)."
    points: f64 => points_ptr pointsPtr;
    "Pointer to λ1..λ10 (10 f64)."
    params: f64 => params_ptr paramsPtr;
    "Pointer to the output (wxyz per sample), valid until the next call of `sample`."
    out: f64 => out_ptr outPtr;
});
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::examples::{EXAMPLE1_A, EXAMPLE1_POINTS};
    use crate::sphere::quat::unit_points_from_wxyz;

    #[test]
    fn samples_into_the_reused_buffer_and_reports_bad_input() {
        let mut s = S3UniformSampler::new();
        let pts = EXAMPLE1_POINTS;
        for (i, p) in pts.iter().enumerate() {
            s.0.points[4 * i..4 * i + 4].copy_from_slice(p);
        }
        s.0.params[..3].copy_from_slice(&EXAMPLE1_A.lambdas);
        assert_eq!(s.0.sample_uniform(3, 1000).unwrap(), 4000);
        let ptr = s.0.out.as_ptr();
        assert_eq!(s.0.sample_uniform(3, 500).unwrap(), 2000);
        assert_eq!(s.0.out.as_ptr(), ptr, "a smaller request reuses the buffer");
        let c = SphereBezier::new(
            &unit_points_from_wxyz(&s.points[..16], "p").unwrap(),
            &s.0.params[..3],
        )
        .unwrap();
        for i in [0, 1, 250, 499] {
            let q = c.point(i as f64 / 499.0).unwrap();
            let o = &s.0.out[4 * i..4 * i + 4];
            let e =
                (o[0] - q.w).abs() + (o[1] - q.x).abs() + (o[2] - q.y).abs() + (o[3] - q.z).abs();
            assert!(e < 1e-13, "sample {i}: {e}");
        }
        assert!(s.0.sample_uniform(0, 10).is_err());
        assert!(s.0.sample_uniform(3, 1).is_err());
        s.0.params[0] = f64::NAN;
        assert!(s.0.sample_uniform(3, 10).is_err());
        // Beyond the hard range: refused as by every other entry point.
        s.0.params[0] = 99.0;
        let e = s.0.sample_uniform(3, 10).unwrap_err();
        assert_eq!(e.code(), "param-out-of-range", "{e}");
        s.0.params[0] = 0.0;
        s.0.points[4..8].copy_from_slice(&[0.0; 4]);
        assert!(s.0.sample_uniform(3, 10).is_err());
    }
}
