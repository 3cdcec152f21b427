//! Warnings for valid shape parameters outside their non-negativity box ([`super::kinds`]):
//! there Algorithm 1's slerp weights w_i (3.1.2) leave [0, 1] and extrapolate along the great
//! circle (MATH.md), or the λμ-B basis of the cumulative curve (3.4) is no longer ≥ 0.

use super::kinds::{param_label, param_range, Kind, Layout, ParamBox};
use crate::basis::GenBernstein;
use crate::text::NumFmt;

fn outside_box(kind: Kind, count: usize, k: usize, v: f64) -> bool {
    let r = param_range(kind, count, k);
    v < r.min || v > r.max
}

/// The number of (valid) parameters outside their non-negativity box.
pub fn warning_count(kind: Kind, count: usize, params: &[f64]) -> usize {
    params
        .iter()
        .enumerate()
        .filter(|(k, v)| outside_box(kind, count, *k, **v))
        .count()
}

/// A (valid) parameter outside its non-negativity box: what the warning says.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamWarning {
    /// The parameter's label ([`param_label`]).
    pub label: String,
    /// Its value.
    pub value: f64,
    /// The box where the basis is non-negative.
    pub min: f64,
    /// Upper end of the box.
    pub max: f64,
    /// For Algorithm 1 (Bézier and spline segments): the slerp weight w_i the parameter moves
    /// out of [0, 1] (its index i and value, rounded to 6 decimals).
    pub weight: Option<(usize, f64)>,
}

/// The parameters outside their non-negativity box, with what the warnings say of them; for
/// per-segment lists one entry per run of consecutive segments with the same value and
/// weight (`segments 0–4 λ2`).
pub fn warning_fields(kind: Kind, count: usize, params: &[f64]) -> Vec<ParamWarning> {
    let per = kind.shape(count).1.max(1);
    let one = |k: usize| -> Option<ParamWarning> {
        let v = params[k];
        if !outside_box(kind, count, k, v) {
            return None;
        }
        let r = param_range(kind, count, k);
        let weight = match kind.spec().param_box {
            ParamBox::GenBernstein => {
                let (i, base) = (k % per + 1, k - k % per);
                let w = GenBernstein::new(per, &params[base..base + per]).weight(i);
                Some((i, (w * 1e6).round() / 1e6))
            }
            ParamBox::LambdaMu => None,
        };
        Some(ParamWarning {
            label: param_label(kind, count, k),
            value: v,
            min: r.min,
            max: r.max,
            weight,
        })
    };
    if !matches!(kind.spec().layout, Layout::PerSegment(_)) {
        return (0..params.len()).filter_map(one).collect();
    }
    let segments = params.len() / per;
    let mut out = Vec::new();
    for p in 0..per {
        let mut j = 0;
        while j < segments {
            let Some(mut w) = one(per * j + p) else {
                j += 1;
                continue;
            };
            let mut end = j;
            while end + 1 < segments
                && one(per * (end + 1) + p)
                    .is_some_and(|x| x.value == w.value && x.weight == w.weight)
            {
                end += 1;
            }
            if end > j {
                w.label = format!("segments {j}–{end} {}", kind.list_label(p));
            }
            out.push(w);
            j = end + 1;
        }
    }
    out
}

/// One message per parameter outside its non-negativity box (what happens there), numbers
/// written by `num`.
pub fn warnings(kind: Kind, count: usize, params: &[f64], num: NumFmt) -> Vec<String> {
    warning_fields(kind, count, params)
        .into_iter()
        .map(|w| {
            let head = format!(
                "{} = {} is outside [{}, {}]",
                w.label,
                num(w.value),
                num(w.min),
                num(w.max)
            );
            match w.weight {
                Some((i, wi)) => format!(
                    "{head}: its slerp weight w{i} = {} leaves [0, 1], so Algorithm 1 \
                     extrapolates along the great circle",
                    num(wi)
                ),
                None => format!(
                    "{head}, where the λμ-B basis (and so the cumulative basis) is non-negative"
                ),
            }
        })
        .collect()
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::examples::*;
    use crate::text::rust_num;

    #[test]
    fn thesis_sets_outside_the_box_are_warned_about() {
        assert_eq!(warning_count(Kind::Bezier, 4, &EXAMPLE1_D.lambdas), 1);
        let msg = warnings(Kind::Bezier, 4, &EXAMPLE1_B_CAPTION.lambdas, rust_num);
        assert_eq!(msg.len(), 1);
        assert!(
            msg[0].starts_with("λ3 = 6 is outside [-3, 1]: its slerp weight w3 = -1.25"),
            "{}",
            msg[0]
        );
        let c = warnings(Kind::Cumulative, 4, &[2.0, 0.0], rust_num);
        assert_eq!(c.len(), 1);
        assert!(c[0].starts_with("λ = 2 is outside [-3, 1], where the λμ-B basis"));
    }

    #[test]
    fn spline_warnings_name_runs_of_segments_once() {
        let mut params = [0.0, 5.0, 0.0].repeat(5);
        let w = warning_fields(Kind::Spline, 6, &params);
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].label, "segments 0–4 λ2");
        assert_eq!(warning_count(Kind::Spline, 6, &params), 5);
        params[3 * 2 + 1] = 4.0; // segment 2 differs: three runs
        let labels: Vec<String> = warning_fields(Kind::Spline, 6, &params)
            .into_iter()
            .map(|w| w.label)
            .collect();
        assert_eq!(
            labels,
            ["segments 0–1 λ2", "segment 2 λ2", "segments 3–4 λ2"]
        );
        let text = warnings(Kind::Spline, 6, &params, rust_num);
        assert!(
            text[0].starts_with("segments 0–1 λ2 = 5 is outside [-3, 3]: its slerp weight w2"),
            "{}",
            text[0]
        );
    }
}
