//! # shape-splines — the computational core of Shape Splines
//!
//! Curves with *shape parameters* after the master's thesis in `shared/thesis` (chapter and
//! section numbers below are the thesis's), corrected where `shared/spec/MATH.md` says so.
//! Everything is computed in `f64`; only the display buffers of [`js::Sampler`] are `f32`.
//!
//! ## Module map
//! - [`basis`] — blending functions, one file per family (1.1, 1.2.1–1.2.4, 3.1.1), each
//!   supplying its Bernstein coefficients to the one evaluator of [`basis::form`].
//! - [`curve`] — the curve trait [`curve::ParamCurve3`] (point, derivatives, curvature,
//!   torsion) and the curves built on a basis: the Bézier curve of any basis, degree
//!   elevation, joined λμ-B segments, Gamma- and Beta-splines, piecewise curves.
//! - [`sphere`] — curves on S³ (chapter 3): quaternion algebra, slerp, Algorithm 1 of any
//!   degree, the G¹ interpolating spline, the cumulative-basis curve, projections to R³.
//! - [`analysis`] — written once against [`curve::ParamCurve3`] (it depends on [`curve`],
//!   never the reverse): Frenet and rotation-minimizing frames, arc length, per-joint
//!   continuity, sampling.
//! - [`registry`] — the table of curve families and their parameters (names, ranges,
//!   defaults, thesis sections) from which validation, the UI panel and the URL schema come.
//! - `batch` — the buffers of evaluation at caller-given t in wasm memory, R³ and S³ (the
//!   library build only, cargo feature `api`).
//! - [`display`] — f64 → f32 for the viewer's display buffers (saturating; no zero-length
//!   segment), shared by R³ and S³.
//! - [`error`] — typed errors; nothing in the core panics on user input.
//! - [`text`] — how numbers are written into messages and JSON (no float formatting in wasm).
//! - [`js`] — the thin wasm-bindgen facade: validation, typed errors, typed arrays.
//!
//! The pure modules know nothing of JavaScript; only [`js`] imports `wasm_bindgen`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analysis;
pub mod basis;
#[cfg(feature = "api")]
pub mod batch;
pub mod curve;
pub mod display;
pub mod error;
pub mod js;
pub mod registry;
pub mod sphere;
pub mod text;

/// The global allocator in wasm: Talc instead of dlmalloc, 1–2 KiB gzip less code
/// (docs/PERFORMANCE.md, payload); it grows wasm memory on demand like dlmalloc.
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
