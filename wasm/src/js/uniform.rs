//! `S3UniformSampler`: Algorithm 1 sampled at uniform t straight into wasm memory — the
//! zero-copy form of `s3SampleBezier` (issue 6). JS writes the control points and λ through
//! `Float64Array` views of `S3UniformSampler::points_ptr` and
//! `S3UniformSampler::params_ptr`, calls `S3UniformSampler::sample`, and reads the wxyz
//! samples through a view of `S3UniformSampler::out_ptr`. The output buffer is reused: it
//! grows (and its pointer may change, as may every view when wasm memory grows) only when a
//! call asks for more samples than any before. The sampling is the core's
//! `Batch::sample_uniform`.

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
