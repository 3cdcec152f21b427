//! The arena on flat arrays (the library API's `s3Arena`): keyframes as flat scalar-first
//! wxyz, method ids comma-separated with their parameters concatenated, and one flat f64
//! result.
//!
//! *Result layout* (K keyframes, M methods, N samples, J_i interior breaks of method i):
//!
//! ```text
//! [K, M, N, times (K), aligned keyframes (4K, wxyz), sample times (N),
//!  then per method: [interpolates (0/1), class (0..4: none, C0, G1, C1, C2), max|ω|, max|ω̇|,
//!                    energy, energy interior, energy of the jumps, turning, spread,
//!                    max angle to the reference (−1 without), J,
//!                    J × [t, gap, tangent angle (−1 undefined), |Δω|, |Δω̇|, class],
//!                    N × q (wxyz), N × |ω|, N × |ω̇|]]
//! ```

use super::run::run;
use super::{Alignment, MethodSpec, Times, METHODS};
use crate::error::CurveError;
use crate::sphere::quat::{to_wxyz, unit_points_from_wxyz};

/// Values per method before its joints.
pub const ROW_HEAD: usize = 11;
/// Values per joint.
pub const JOINT_VALUES: usize = 6;

/// The methods of comma-separated `ids` (spaces ignored) with `params` concatenated in
/// their order (counts as [`METHODS`]). Errors: [`CurveError::UnknownFamily`],
/// [`CurveError::WrongLength`] (parameter count).
pub fn methods_of(ids: &str, params: &[f64]) -> Result<Vec<MethodSpec>, CurveError> {
    let mut at = 0;
    let mut out = Vec::new();
    for id in ids.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let n = METHODS
            .iter()
            .find(|(i, _)| *i == id)
            .ok_or(CurveError::UnknownFamily { id: id.to_owned() })?
            .1;
        let p = params.get(at..at + n).ok_or(CurveError::WrongLength {
            what: "arena method parameters (all methods', concatenated)",
            expected: at + n,
            given: params.len(),
        })?;
        out.push(MethodSpec::from_id(id, p)?);
        at += n;
    }
    if at != params.len() {
        return Err(CurveError::WrongLength {
            what: "arena method parameters (all methods', concatenated)",
            expected: at,
            given: params.len(),
        });
    }
    Ok(out)
}

/// The arena run on flat input, as the module doc lays out; `reference` < 0 for none.
#[allow(clippy::too_many_arguments)]
pub fn arena(
    points: &[f64],
    times: &str,
    given_times: &[f64],
    alignment: &str,
    ids: &str,
    params: &[f64],
    count: u32,
    reference: i32,
) -> Result<Vec<f64>, CurveError> {
    let keys = unit_points_from_wxyz(points, "arena keyframes")?;
    let times = Times::from_id(times, given_times)?;
    let alignment = Alignment::from_id(alignment)?;
    let methods = methods_of(ids, params)?;
    let reference = usize::try_from(reference).ok();
    let r = run(
        &keys,
        &times,
        alignment,
        &methods,
        count as usize,
        reference,
    )?;
    let (k, n) = (r.track.keys().len(), r.ts.len());
    let mut out = Vec::with_capacity(3 + 5 * k + n + r.methods.len() * (ROW_HEAD + 6 * n));
    out.extend([k as f64, r.methods.len() as f64, n as f64]);
    out.extend_from_slice(r.track.times());
    out.extend(r.track.keys().iter().flat_map(|q| to_wxyz(*q)));
    out.extend_from_slice(&r.ts);
    for m in &r.methods {
        let x = &m.metrics;
        out.extend([
            f64::from(u8::from(x.interpolates)),
            f64::from(x.class.code()),
            x.max_omega,
            x.max_omega_dot,
            x.energy,
            x.energy_interior,
            x.energy_jumps,
            x.turning,
            x.spread,
            x.max_angle_to_reference,
            x.joints.len() as f64,
        ]);
        for j in &x.joints {
            out.extend([
                j.t,
                j.gap,
                j.tangent_angle,
                j.omega_jump,
                j.omega_dot_jump,
                f64::from(j.class.code()),
            ]);
        }
        out.extend(m.samples.q.iter().flat_map(|q| to_wxyz(*q)));
        out.extend_from_slice(&m.samples.omega);
        out.extend_from_slice(&m.samples.omega_dot);
    }
    if let Some(index) = out.iter().position(|v| !v.is_finite()) {
        // A construction that overflowed (never seen): say so rather than return NaN.
        return Err(CurveError::NotFinite {
            what: "arena result (a method's construction overflowed)",
            index,
        });
    }
    Ok(out)
}
