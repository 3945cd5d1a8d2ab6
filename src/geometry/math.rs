//! Elementary functions with the same bits on every platform.
//!
//! `f64::sin`, `atan2`, `hypot`, `ln`, `exp_m1`, … call the platform's C library: glibc natively, a
//! different port in WebAssembly. Their last bits differ now and then, and a node of an arc one
//! ulp apart can change the mesh, so the same domain gave different meshes natively and in wasm.
//! Everything that reaches a mesh goes through here instead: the pure-Rust `libm`
//! implementations, identical on every target. Only correctly rounded IEEE operations (`+ − × ÷`,
//! `sqrt`) are used directly elsewhere.

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `cos x`.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// The angle of `(x, y)` in `(−π, π]`: `y.atan2(x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `√(x² + y²)` without undue overflow or underflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// `eˣ − 1`, accurate near 0.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// The natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// The base-2 logarithm.
#[inline]
pub fn log2(x: f64) -> f64 {
    libm::log2(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_platform_to_an_ulp_or_two() {
        // The point of the module is bit equality across targets, which one target cannot show;
        // here: the functions are the ones named (close to the platform's, exact where exact).
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0);
        let mut x = -7.0;
        while x < 7.0 {
            let (s, c) = sin_cos(x);
            assert!(close(s, x.sin()) && close(c, x.cos()) && c == cos(x), "{x}");
            assert!(close(atan2(x, 1.5), x.atan2(1.5)) && close(atan2(-1.5, x), (-1.5f64).atan2(x)));
            assert!(close(hypot(x, 2.5), x.hypot(2.5)));
            assert!(close(exp_m1(x / 7.0), (x / 7.0).exp_m1()));
            if x > 0.0 {
                assert!(close(ln(x), x.ln()) && close(log2(x), x.log2()));
            }
            x += 0.0137;
        }
        assert_eq!((sin_cos(0.0), cos(0.0), atan2(0.0, 1.0), hypot(3.0, 4.0)), ((0.0, 1.0), 1.0, 0.0, 5.0));
        assert_eq!((ln(1.0), log2(1024.0), log2(0.125)), (0.0, 10.0, -3.0));
        assert_eq!(atan2(1.0, -1.0), 3.0 * std::f64::consts::FRAC_PI_4);
    }
}
