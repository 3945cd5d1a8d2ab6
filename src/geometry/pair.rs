//! [`Pair`]: two `f64` lanes that take the same operations, for arithmetic done twice on two
//! inputs (smoothing's "before" and "after" of a node move, x and y of a point).
//!
//! In WebAssembly with `simd128` a pair is one `v128` and each operation one `f64x2`
//! instruction (LLVM's vectoriser pairs almost none of this code for wasm by itself); elsewhere
//! it is `[f64; 2]`, lane by lane, which LLVM pairs into SSE2 natively as before. Every
//! operation is the correctly rounded IEEE one per lane (no fused multiply-add, no relaxed SIMD),
//! so lane `i` has exactly the bits the scalar code gives: the mesh stays the same on every
//! target.

use super::Point;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod lanes {
    use core::arch::wasm32::*;

    pub type Lanes = v128;

    #[inline(always)]
    pub fn new(a: f64, b: f64) -> v128 {
        f64x2(a, b)
    }
    #[inline(always)]
    pub fn splat(x: f64) -> v128 {
        f64x2_splat(x)
    }
    #[inline(always)]
    pub fn get(v: v128) -> [f64; 2] {
        [f64x2_extract_lane::<0>(v), f64x2_extract_lane::<1>(v)]
    }
    #[inline(always)]
    pub fn add(a: v128, b: v128) -> v128 {
        f64x2_add(a, b)
    }
    #[inline(always)]
    pub fn sub(a: v128, b: v128) -> v128 {
        f64x2_sub(a, b)
    }
    #[inline(always)]
    pub fn mul(a: v128, b: v128) -> v128 {
        f64x2_mul(a, b)
    }
    #[inline(always)]
    pub fn div(a: v128, b: v128) -> v128 {
        f64x2_div(a, b)
    }
    #[inline(always)]
    pub fn sqrt(a: v128) -> v128 {
        f64x2_sqrt(a)
    }
    /// `b < a ? b : a` per lane (`f64x2.pmin`).
    #[inline(always)]
    pub fn min(a: v128, b: v128) -> v128 {
        f64x2_pmin(a, b)
    }
    /// `a < b ? b : a` per lane (`f64x2.pmax`).
    #[inline(always)]
    pub fn max(a: v128, b: v128) -> v128 {
        f64x2_pmax(a, b)
    }
    /// The lanes whose value is finite, the others `+0` (all bits clear).
    #[inline(always)]
    pub fn finite_or_zero(a: v128) -> v128 {
        v128_and(a, f64x2_lt(f64x2_abs(a), f64x2_splat(f64::INFINITY)))
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
mod lanes {
    pub type Lanes = [f64; 2];

    #[inline(always)]
    pub fn new(a: f64, b: f64) -> Lanes {
        [a, b]
    }
    #[inline(always)]
    pub fn splat(x: f64) -> Lanes {
        [x, x]
    }
    #[inline(always)]
    pub fn get(v: Lanes) -> [f64; 2] {
        v
    }
    #[inline(always)]
    pub fn add(a: Lanes, b: Lanes) -> Lanes {
        [a[0] + b[0], a[1] + b[1]]
    }
    #[inline(always)]
    pub fn sub(a: Lanes, b: Lanes) -> Lanes {
        [a[0] - b[0], a[1] - b[1]]
    }
    #[inline(always)]
    pub fn mul(a: Lanes, b: Lanes) -> Lanes {
        [a[0] * b[0], a[1] * b[1]]
    }
    #[inline(always)]
    pub fn div(a: Lanes, b: Lanes) -> Lanes {
        [a[0] / b[0], a[1] / b[1]]
    }
    #[inline(always)]
    pub fn sqrt(a: Lanes) -> Lanes {
        [a[0].sqrt(), a[1].sqrt()]
    }
    #[inline(always)]
    pub fn min(a: Lanes, b: Lanes) -> Lanes {
        [super::super::min(a[0], b[0]), super::super::min(a[1], b[1])]
    }
    #[inline(always)]
    pub fn max(a: Lanes, b: Lanes) -> Lanes {
        [super::super::max(a[0], b[0]), super::super::max(a[1], b[1])]
    }
    #[inline(always)]
    pub fn finite_or_zero(a: Lanes) -> Lanes {
        let f = |x: f64| if x.is_finite() { x } else { 0.0 };
        [f(a[0]), f(a[1])]
    }
}

/// Two `f64` lanes, `[lo, hi]`; see the module doc.
#[derive(Clone, Copy, Debug)]
pub struct Pair(lanes::Lanes);

impl Pair {
    /// The pair `[lo, hi]`.
    #[inline(always)]
    pub fn new(lo: f64, hi: f64) -> Pair {
        Pair(lanes::new(lo, hi))
    }

    /// `x` in both lanes.
    #[inline(always)]
    pub fn splat(x: f64) -> Pair {
        Pair(lanes::splat(x))
    }

    /// The point `[x, y]` as a pair.
    #[inline(always)]
    pub fn point(p: Point) -> Pair {
        Pair::new(p[0], p[1])
    }

    /// Both lanes, `[lo, hi]`.
    #[inline(always)]
    pub fn lanes(self) -> [f64; 2] {
        lanes::get(self.0)
    }

    /// `√x` per lane.
    #[inline(always)]
    pub fn sqrt(self) -> Pair {
        Pair(lanes::sqrt(self.0))
    }

    /// [`super::min`] per lane: `other` where it is smaller, else `self` (a NaN in `other` is
    /// ignored). For lengths (never NaN or `−0`) this is also [`super::min_length`].
    #[inline(always)]
    pub fn min(self, other: Pair) -> Pair {
        Pair(lanes::min(self.0, other.0))
    }

    /// [`super::max`] per lane: `other` where it is larger, else `self`; see [`Pair::min`].
    #[inline(always)]
    pub fn max(self, other: Pair) -> Pair {
        Pair(lanes::max(self.0, other.0))
    }

    /// Each lane that is finite, and `+0` for an infinite or NaN one.
    #[inline(always)]
    pub fn finite_or_zero(self) -> Pair {
        Pair(lanes::finite_or_zero(self.0))
    }
}

impl Default for Pair {
    fn default() -> Pair {
        Pair::splat(0.0)
    }
}

/// The arithmetic operators, each the lane operation of the same name.
macro_rules! lanewise {
    ($($trait:ident $method:ident),*) => {$(
        impl core::ops::$trait for Pair {
            type Output = Pair;
            #[inline(always)]
            fn $method(self, other: Pair) -> Pair {
                Pair(lanes::$method(self.0, other.0))
            }
        }
    )*};
}

lanewise!(Add add, Sub sub, Mul mul, Div div);

impl core::ops::AddAssign for Pair {
    #[inline(always)]
    fn add_assign(&mut self, other: Pair) {
        *self = *self + other;
    }
}

/// Natively these check the `[f64; 2]` lanes; the `v128` ones run in Node with
/// `CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner cargo test --profile ci
/// --target wasm32-unknown-unknown --lib pair` (and `--lib smooth` for `shape`), the
/// `wasm-unit` step of scripts/test.sh.
#[cfg(test)]
mod tests {
    use super::super::{max, min, min_length};
    use super::*;

    /// Lengths: the values smoothing compares (`+0`, ties, subnormal, huge, `+∞`).
    const LENGTHS: [f64; 9] = [0.0, 5e-324, 1e-300, 0.5, 1.0, 1.0, 3.0, 1e300, f64::INFINITY];

    fn values() -> Vec<f64> {
        let mut v: Vec<f64> = LENGTHS.iter().flat_map(|&x| [x, -x]).collect();
        v.extend([0.1, -0.7, 2.0 / 3.0, 1e-10, f64::MAX, f64::MIN_POSITIVE, f64::NAN]);
        v
    }

    /// Bit equality, except that any NaN equals any NaN: a NaN's sign and payload are not
    /// specified in WebAssembly (scalar or SIMD), and no NaN reaches a mesh.
    fn same(pair: Pair, expected: [f64; 2], what: &str) {
        let got = pair.lanes();
        let bits = |v: [f64; 2]| v.map(|x| if x.is_nan() { f64::NAN.to_bits() } else { x.to_bits() });
        assert_eq!(bits(got), bits(expected), "{what}: {got:?} vs {expected:?}");
    }

    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    #[cfg_attr(not(target_arch = "wasm32"), test)]
    fn each_lane_has_the_bits_of_the_scalar_operation() {
        let xs = values();
        for &a in &xs {
            for &b in &xs {
                // The same operands swapped in the other lane: both lanes are checked.
                let (p, q) = (Pair::new(a, b), Pair::new(b, a));
                same(p, [a, b], "new");
                same(Pair::splat(a), [a, a], "splat");
                same(Pair::point([a, b]), [a, b], "point");
                same(p + q, [a + b, b + a], "add");
                same(p - q, [a - b, b - a], "sub");
                same(p * q, [a * b, b * a], "mul");
                same(p / q, [a / b, b / a], "div");
                same(p.sqrt(), [a.sqrt(), b.sqrt()], "sqrt");
                let mut s = p;
                s += q;
                same(s, [a + b, b + a], "add_assign");
                let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
                same(p.finite_or_zero(), [finite(a), finite(b)], "finite_or_zero");
                if !a.is_nan() && !b.is_nan() {
                    same(p.min(q), [min(a, b), min(b, a)], "min");
                    same(p.max(q), [max(a, b), max(b, a)], "max");
                }
            }
            // A NaN second operand is ignored, as by the scalar min and max.
            if !a.is_nan() {
                let nan = Pair::splat(f64::NAN);
                same(Pair::splat(a).min(nan), [a, a], "min NaN");
                same(Pair::splat(a).max(nan), [a, a], "max NaN");
            }
        }
    }

    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    #[cfg_attr(not(target_arch = "wasm32"), test)]
    fn min_and_max_of_lengths_are_the_integer_comparisons_of_their_bits() {
        // Ties (1.0 twice) and +0 included: the same bits as `min_length` and as the integer
        // comparisons wasm used for lengths before pairs.
        let int_min = |a: f64, b: f64| f64::from_bits(a.to_bits().min(b.to_bits()));
        let int_max = |a: f64, b: f64| f64::from_bits(a.to_bits().max(b.to_bits()));
        for &a in &LENGTHS {
            for &b in &LENGTHS {
                let (p, q) = (Pair::new(a, b), Pair::new(b, a));
                same(p.min(q), [min_length(a, b), min_length(b, a)], "min_length");
                same(p.min(q), [int_min(a, b), int_min(b, a)], "integer min");
                same(p.max(q), [int_max(a, b), int_max(b, a)], "integer max");
            }
        }
    }

    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    #[cfg_attr(not(target_arch = "wasm32"), test)]
    fn running_extremes_skip_nan_like_the_scalar_folds() {
        let xs = [2.0, f64::NAN, -1.0, 0.0, -0.0, f64::INFINITY];
        let (mut lo, mut hi) = (Pair::splat(f64::INFINITY), Pair::splat(f64::NEG_INFINITY));
        let (mut slo, mut shi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &x in &xs {
            lo = lo.min(Pair::new(x, -x));
            hi = hi.max(Pair::new(x, -x));
            slo = min(slo, x);
            shi = max(shi, x);
        }
        assert_eq!(lo.lanes()[0].to_bits(), slo.to_bits());
        assert_eq!(hi.lanes()[0].to_bits(), shi.to_bits());
        assert_eq!(lo.lanes(), [-1.0, f64::NEG_INFINITY]);
        assert_eq!(hi.lanes(), [f64::INFINITY, 1.0]);
    }
}
