//! The thin wasm-bindgen facade: the only module that knows JavaScript.
//!
//! It validates every input through the [`crate::registry`], turns a [`crate::error::CurveError`]
//! into a JS `Error` carrying `code`, `param`, `value`, `min`, `max` (see [`error`]), and hands
//! back typed arrays. [`api`] holds the stateless functions of the documented JS API;
//! [`sampler::Sampler`] is the allocation-free path the viewer uses: inputs and outputs live
//! in buffers inside wasm memory that JS reads and writes through typed-array views.

pub mod api;
pub mod error;
pub mod sampler;
pub mod sphere;
pub mod uniform;

pub use sampler::Sampler;
