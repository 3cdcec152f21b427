//! Lanes of f64: the one numeric interface the fast S³ kernels ([`super::fast_trig`],
//! [`super::bezier::SphereBezier::sample_uniform`]) are written against, so each kernel
//! exists once and runs either on one value ([`f64`], the scalar path and the native tests)
//! or on two at a time in a wasm `simd128` register (`F64x2`, when the crate is built with
//! `-C target-feature=+simd128`). Both implementations perform the same IEEE operations in
//! the same order, so a kernel gives bit-identical results lane by lane on either.

use core::ops::{Add, Div, Mul, Neg, Sub};

/// A vector of [`Lanes::LANES`] f64 values with the arithmetic the kernels need.
pub trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A per-lane truth value (a bool for one lane, a bit mask for SIMD).
    type Mask: Copy;
    /// Number of f64 values held.
    const LANES: usize;
    /// Every lane equal to `v`.
    fn splat(v: f64) -> Self;
    /// Lane `i` from `f(i)`.
    fn from_fn(f: impl Fn(usize) -> f64) -> Self;
    /// The value of lane `i` (`i < LANES`).
    fn lane(self, i: usize) -> f64;
    /// Correctly rounded square root.
    fn sqrt(self) -> Self;
    /// Lane-wise minimum (of non-NaN values).
    fn min(self, o: Self) -> Self;
    /// Lane-wise maximum (of non-NaN values).
    fn max(self, o: Self) -> Self;
    /// Round to the nearest integer, ties to even.
    fn nearest(self) -> Self;
    /// Round down to an integer.
    fn floor(self) -> Self;
    /// self < o.
    fn lt(self, o: Self) -> Self::Mask;
    /// self == o.
    fn eq(self, o: Self) -> Self::Mask;
    /// Lane-wise `m ? a : b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// Lane-wise `m ? a : 0` (one bitwise and on SIMD, where `select` takes three).
    fn keep(m: Self::Mask, a: Self) -> Self;
    /// Lane-wise or of masks.
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Lane-wise and of masks.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Whether any lane of the mask is set.
    fn any(m: Self::Mask) -> bool;
    /// The mask with no lane set.
    fn none() -> Self::Mask;
}

impl Lanes for f64 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn from_fn(f: impl Fn(usize) -> f64) -> f64 {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _i: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn min(self, o: f64) -> f64 {
        if o < self {
            o
        } else {
            self
        }
    }
    #[inline(always)]
    fn max(self, o: f64) -> f64 {
        if o > self {
            o
        } else {
            self
        }
    }
    #[inline(always)]
    fn nearest(self) -> f64 {
        self.round_ties_even()
    }
    #[inline(always)]
    fn floor(self) -> f64 {
        f64::floor(self)
    }
    #[inline(always)]
    fn lt(self, o: f64) -> bool {
        self < o
    }
    #[inline(always)]
    fn eq(self, o: f64) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: f64, b: f64) -> f64 {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn keep(m: bool, a: f64) -> f64 {
        if m {
            a
        } else {
            0.0
        }
    }
    #[inline(always)]
    fn or(a: bool, b: bool) -> bool {
        a | b
    }
    #[inline(always)]
    fn and(a: bool, b: bool) -> bool {
        a & b
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn none() -> bool {
        false
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub use simd::F64x2;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use super::Lanes;
    use core::arch::wasm32::*;
    use core::ops::{Add, Div, Mul, Neg, Sub};

    /// Two f64 lanes in one wasm `v128`.
    #[derive(Clone, Copy, Debug)]
    pub struct F64x2(pub v128);

    macro_rules! binary {
        ($tr:ident, $f:ident, $op:ident) => {
            impl $tr for F64x2 {
                type Output = F64x2;
                #[inline(always)]
                fn $f(self, o: F64x2) -> F64x2 {
                    F64x2($op(self.0, o.0))
                }
            }
        };
    }
    binary!(Add, add, f64x2_add);
    binary!(Sub, sub, f64x2_sub);
    binary!(Mul, mul, f64x2_mul);
    binary!(Div, div, f64x2_div);

    impl Neg for F64x2 {
        type Output = F64x2;
        #[inline(always)]
        fn neg(self) -> F64x2 {
            F64x2(f64x2_neg(self.0))
        }
    }

    impl Lanes for F64x2 {
        type Mask = v128;
        const LANES: usize = 2;
        #[inline(always)]
        fn splat(v: f64) -> F64x2 {
            F64x2(f64x2_splat(v))
        }
        #[inline(always)]
        fn from_fn(f: impl Fn(usize) -> f64) -> F64x2 {
            F64x2(f64x2(f(0), f(1)))
        }
        #[inline(always)]
        fn lane(self, i: usize) -> f64 {
            if i == 0 {
                f64x2_extract_lane::<0>(self.0)
            } else {
                f64x2_extract_lane::<1>(self.0)
            }
        }
        #[inline(always)]
        fn sqrt(self) -> F64x2 {
            F64x2(f64x2_sqrt(self.0))
        }
        #[inline(always)]
        fn min(self, o: F64x2) -> F64x2 {
            // pmin: o < self ? o : self, the scalar definition above.
            F64x2(f64x2_pmin(self.0, o.0))
        }
        #[inline(always)]
        fn max(self, o: F64x2) -> F64x2 {
            F64x2(f64x2_pmax(self.0, o.0))
        }
        #[inline(always)]
        fn nearest(self) -> F64x2 {
            F64x2(f64x2_nearest(self.0))
        }
        #[inline(always)]
        fn floor(self) -> F64x2 {
            F64x2(f64x2_floor(self.0))
        }
        #[inline(always)]
        fn lt(self, o: F64x2) -> v128 {
            f64x2_lt(self.0, o.0)
        }
        #[inline(always)]
        fn eq(self, o: F64x2) -> v128 {
            f64x2_eq(self.0, o.0)
        }
        #[inline(always)]
        fn select(m: v128, a: F64x2, b: F64x2) -> F64x2 {
            F64x2(v128_bitselect(a.0, b.0, m))
        }
        #[inline(always)]
        fn keep(m: v128, a: F64x2) -> F64x2 {
            F64x2(v128_and(a.0, m))
        }
        #[inline(always)]
        fn or(a: v128, b: v128) -> v128 {
            v128_or(a, b)
        }
        #[inline(always)]
        fn and(a: v128, b: v128) -> v128 {
            v128_and(a, b)
        }
        #[inline(always)]
        fn any(m: v128) -> bool {
            v128_any_true(m)
        }
        #[inline(always)]
        fn none() -> v128 {
            u64x2_splat(0)
        }
    }
}

/// `N` independent copies of lanes `L`, operated on together: the kernels are chains of
/// dependent operations (a slerp of the de Casteljau recursion waits for the level before),
/// so one chain leaves the processor waiting on latencies; `N` interleaved chains keep its
/// pipelines busy (measured: 4 chains ≈ 2.5× faster than 1, native and in V8).
#[derive(Clone, Copy, Debug)]
pub struct Chains<L, const N: usize>(pub [L; N]);

macro_rules! chains_op {
    ($tr:ident, $f:ident) => {
        impl<L: Lanes, const N: usize> $tr for Chains<L, N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Chains(core::array::from_fn(|i| self.0[i].$f(o.0[i])))
            }
        }
    };
}
chains_op!(Add, add);
chains_op!(Sub, sub);
chains_op!(Mul, mul);
chains_op!(Div, div);

impl<L: Lanes, const N: usize> Neg for Chains<L, N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Chains(self.0.map(|v| -v))
    }
}

impl<L: Lanes, const N: usize> Lanes for Chains<L, N> {
    type Mask = [L::Mask; N];
    const LANES: usize = N * L::LANES;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Chains([L::splat(v); N])
    }
    #[inline(always)]
    fn from_fn(f: impl Fn(usize) -> f64) -> Self {
        Chains(core::array::from_fn(|i| {
            L::from_fn(|l| f(i * L::LANES + l))
        }))
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i / L::LANES].lane(i % L::LANES)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Chains(self.0.map(L::sqrt))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Chains(core::array::from_fn(|i| self.0[i].min(o.0[i])))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Chains(core::array::from_fn(|i| self.0[i].max(o.0[i])))
    }
    #[inline(always)]
    fn nearest(self) -> Self {
        Chains(self.0.map(L::nearest))
    }
    #[inline(always)]
    fn floor(self) -> Self {
        Chains(self.0.map(L::floor))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self::Mask {
        core::array::from_fn(|i| self.0[i].lt(o.0[i]))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self::Mask {
        core::array::from_fn(|i| self.0[i].eq(o.0[i]))
    }
    #[inline(always)]
    fn select(m: Self::Mask, a: Self, b: Self) -> Self {
        Chains(core::array::from_fn(|i| L::select(m[i], a.0[i], b.0[i])))
    }
    #[inline(always)]
    fn keep(m: Self::Mask, a: Self) -> Self {
        Chains(core::array::from_fn(|i| L::keep(m[i], a.0[i])))
    }
    #[inline(always)]
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        core::array::from_fn(|i| L::or(a[i], b[i]))
    }
    #[inline(always)]
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        core::array::from_fn(|i| L::and(a[i], b[i]))
    }
    #[inline(always)]
    fn any(m: Self::Mask) -> bool {
        m.iter().any(|&v| L::any(v))
    }
    #[inline(always)]
    fn none() -> Self::Mask {
        [L::none(); N]
    }
}

/// One SIMD register of lanes: `F64x2` with `simd128`, else one [`f64`].
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub type Register = F64x2;
/// One SIMD register of lanes: `F64x2` with `simd128`, else one [`f64`].
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
pub type Register = f64;

/// The lanes the sampling loops use: [`CHAINS`] interleaved [`Register`]s.
pub type Wide = Chains<Register, CHAINS>;

/// Independent chains per step of the sampling loops.
pub const CHAINS: usize = 4;
