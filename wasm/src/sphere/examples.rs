//! The data of the thesis's numerical examples (3.3), scalar-first (w, x, y, z).
//!
//! The thesis sets the fourth component (z) of every control point to 0 ("这里取控制顶点的第四维
//! 分量为0") so that the curves can be drawn in R³ by dropping it (the "w=0 projection",
//! [`super::projection::Projection::DropFourth`]).
//!
//! Points are stored as printed; where the thesis writes a vector divided by its length
//! (e.g. (12,3,1,0)/√154) we store the vector, and normalisation on entry divides by exactly
//! that length. Examples 2 and 3 are rounded to three decimals (norms 0.9993–1.0007).
//!
//! Text and captions disagree for Example 1 B and Example 2 B (MATH.md): both are given.
//! Example 3 lists no parameter values ("A, B, C 三段曲线采用不同的参数"); the sets given here are
//! ours, chosen inside the range box to show the effect, and labelled as such.

use crate::text::NumFmt;

/// One named parameter set (λ1, λ2, λ3) of an example.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSet {
    /// Label as in the thesis (A, B, C, D), with the source where text and caption differ.
    pub name: &'static str,
    /// (λ1, λ2, λ3).
    pub lambdas: [f64; 3],
}

/// Example 1 (Figure 1(a), no self-intersection): P0 = (12,3,1,0)/√154, P1 = (4,2,4,0)/6,
/// P2 = (−1,1,1,0)/√3, P3 = (−2,5,1,0)/√30.
pub const EXAMPLE1_POINTS: [[f64; 4]; 4] = [
    [12.0, 3.0, 1.0, 0.0],
    [4.0, 2.0, 4.0, 0.0],
    [-1.0, 1.0, 1.0, 0.0],
    [-2.0, 5.0, 1.0, 0.0],
];

/// Example 1, curve A.
pub const EXAMPLE1_A: ParamSet = ParamSet {
    name: "A",
    lambdas: [-2.8, -2.6, -2.6],
};
/// Example 1, curve B as in the text: (−1, 2, 1.6) (λ3 outside [−3, 1]).
pub const EXAMPLE1_B_TEXT: ParamSet = ParamSet {
    name: "B (text)",
    lambdas: [-1.0, 2.0, 1.6],
};
/// Example 1, curve B as in the caption of Figure 1(a): (−1.2, −1, 6) (λ3 outside [−3, 1]).
pub const EXAMPLE1_B_CAPTION: ParamSet = ParamSet {
    name: "B (caption)",
    lambdas: [-1.2, -1.0, 6.0],
};
/// Example 1, curve C: all zero.
pub const EXAMPLE1_C: ParamSet = ParamSet {
    name: "C",
    lambdas: [0.0, 0.0, 0.0],
};
/// Example 1, curve D: (0.96, 0, 1.2) (λ3 outside [−3, 1]).
pub const EXAMPLE1_D: ParamSet = ParamSet {
    name: "D",
    lambdas: [0.96, 0.0, 1.2],
};
/// All parameter sets of Example 1.
pub const EXAMPLE1_SETS: [ParamSet; 5] = [
    EXAMPLE1_A,
    EXAMPLE1_B_TEXT,
    EXAMPLE1_B_CAPTION,
    EXAMPLE1_C,
    EXAMPLE1_D,
];

/// Example 2 (Figure 1(b), self-intersecting control polygon), rounded to 3 decimals.
pub const EXAMPLE2_POINTS: [[f64; 4]; 4] = [
    [-0.333, 0.667, 0.667, 0.0],
    [-0.836, 0.443, 0.325, 0.0],
    [-0.542, -0.302, 0.785, 0.0],
    [-0.302, 0.905, 0.302, 0.0],
];

/// Example 2, curve A.
pub const EXAMPLE2_A: ParamSet = ParamSet {
    name: "A",
    lambdas: [-2.9, -2.9, -2.9],
};
/// Example 2, curve B as in the text: (1, −2, 1).
pub const EXAMPLE2_B_TEXT: ParamSet = ParamSet {
    name: "B (text)",
    lambdas: [1.0, -2.0, 1.0],
};
/// Example 2, curve B as in the caption of Figure 1(b): (1, −2, −1).
pub const EXAMPLE2_B_CAPTION: ParamSet = ParamSet {
    name: "B (caption)",
    lambdas: [1.0, -2.0, -1.0],
};
/// Example 2, curve C: all zero.
pub const EXAMPLE2_C: ParamSet = ParamSet {
    name: "C",
    lambdas: [0.0, 0.0, 0.0],
};
/// Example 2, curve D: (1.8, 0.9, 1.2) (λ1, λ3 outside [−3, 1]).
pub const EXAMPLE2_D: ParamSet = ParamSet {
    name: "D",
    lambdas: [1.8, 0.9, 1.2],
};
/// All parameter sets of Example 2.
pub const EXAMPLE2_SETS: [ParamSet; 5] = [
    EXAMPLE2_A,
    EXAMPLE2_B_TEXT,
    EXAMPLE2_B_CAPTION,
    EXAMPLE2_C,
    EXAMPLE2_D,
];

/// √3, for P5 of Example 3 (`f64::sqrt` is not `const`).
const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// Example 3 (Figure 2): six data points for spline interpolation (3.2.2). P2 = (0, 2, −1, 0)/√5
/// and P5 = (−√3, 1, −1, 0)/√5 (printed as (−√(3/5), 1/√5, −1/√5, 0)); the rest rounded.
pub const EXAMPLE3_POINTS: [[f64; 4]; 6] = [
    [0.953, 0.095, 0.286, 0.0],
    [0.632, 0.632, 0.447, 0.0],
    [0.0, 2.0, -1.0, 0.0],
    [-0.635, 0.629, 0.449, 0.0],
    [-0.880, 0.176, -0.440, 0.0],
    [-SQRT_3, 1.0, -1.0, 0.0],
];

/// Example 3, spline A — *our* choice (the thesis gives no values): all zero, the
/// Shoemake-type special case the thesis mentions.
pub const EXAMPLE3_A: [[f64; 3]; 5] = [[0.0; 3]; 5];
/// Example 3, spline B — our choice: every segment pulled towards its polygon (λ = 1, 3, 1).
pub const EXAMPLE3_B: [[f64; 3]; 5] = [[1.0, 3.0, 1.0]; 5];
/// Example 3, spline C — our choice: different parameters on every segment.
pub const EXAMPLE3_C: [[f64; 3]; 5] = [
    [-2.0, -1.0, 0.5],
    [0.5, 2.0, -1.5],
    [1.0, -3.0, 1.0],
    [-1.0, 0.0, -2.5],
    [0.8, 1.5, 0.2],
];

#[inline(never)]
fn json_quats(out: &mut String, points: &[[f64; 4]], num: NumFmt) {
    out.push('[');
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        json_list(out, p, num);
    }
    out.push(']');
}

#[inline(never)]
fn json_list(out: &mut String, v: &[f64], num: NumFmt) {
    out.push('[');
    for (i, x) in v.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str(&num(*x));
    }
    out.push(']');
}

/// The data of the thesis's examples 1–3 (3.3) as JSON, scalar-first and *as printed* (not
/// normalised): `{"example1": {"points": [[w,x,y,z],…], "sets": [{"name": "A", "lambdas":
/// [λ1,λ2,λ3]}, …]}, "example2": …, "example3": {"points": …, "sets": [{"name": "A",
/// "segments": [[λ1,λ2,λ3], …]}, …]}}` (both readings of 1 B and 2 B; Example 3's sets are
/// ours, the thesis gives none), numbers written by `num`.
pub fn to_json(num: NumFmt) -> String {
    let mut s = String::from("{");
    for (key, points, sets) in [
        ("example1", &EXAMPLE1_POINTS, &EXAMPLE1_SETS),
        ("example2", &EXAMPLE2_POINTS, &EXAMPLE2_SETS),
    ] {
        for part in ["\"", key, "\":{\"points\":"] {
            s.push_str(part);
        }
        json_quats(&mut s, points, num);
        s.push_str(",\"sets\":[");
        for (i, set) in sets.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            for part in ["{\"name\":\"", set.name, "\",\"lambdas\":"] {
                s.push_str(part);
            }
            json_list(&mut s, &set.lambdas, num);
            s.push('}');
        }
        s.push_str("]},");
    }
    s.push_str("\"example3\":{\"points\":");
    json_quats(&mut s, &EXAMPLE3_POINTS, num);
    s.push_str(",\"sets\":[");
    for (i, (name, segs)) in [("A", &EXAMPLE3_A), ("B", &EXAMPLE3_B), ("C", &EXAMPLE3_C)]
        .into_iter()
        .enumerate()
    {
        if i > 0 {
            s.push(',');
        }
        for part in ["{\"name\":\"", name, "\",\"segments\":["] {
            s.push_str(part);
        }
        for (k, l) in segs.iter().enumerate() {
            if k > 0 {
                s.push(',');
            }
            json_list(&mut s, l, num);
        }
        s.push_str("]}");
    }
    s.push_str("]}}");
    s
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn the_json_holds_the_printed_data() {
        let j = to_json(crate::text::rust_num);
        assert!(
            j.starts_with("{\"example1\":{\"points\":[[12,3,1,0],[4,2,4,0],[-1,1,1,0],[-2,5,1,0]]")
        );
        assert!(j.contains("{\"name\":\"B (caption)\",\"lambdas\":[-1.2,-1,6]}"));
        assert!(j.contains("{\"name\":\"B (text)\",\"lambdas\":[1,-2,1]}"));
        assert!(j.contains("[-1.7320508075688772,1,-1,0]"));
        assert!(j.ends_with("[0.8,1.5,0.2]]}]}}"));
    }
}
