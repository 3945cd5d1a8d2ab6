//! `f64` as text, with exactly the characters of the standard `{}` and `{:e}` formats, from the
//! shortest round-trip digits of [`zmij`] (the formatter `serde_json` uses).
//!
//! Why not `{}` itself: core's float `Display` brings its whole formatting engine (Grisu with a
//! Dragon4 fallback, for both the shortest and the fixed-precision forms, ~20 KB of wasm), while
//! the digits are the same (shortest, then closest to the exact value) and zmij is already linked.
//! Only the layout is ours: `{}` writes every digit without an exponent (`0.00015`,
//! `1500000000000000000000`), `{:e}` one digit before the point (`1.5e-4`, `1.5e21`, `0e0`);
//! both write `NaN`, `inf`, `-inf` and keep the sign of `-0`. Width and precision flags are ignored:
//! p2mesh writes these with neither.

use std::fmt;

/// `x` as `{}` writes it.
#[derive(Clone, Copy)]
pub(crate) struct Plain(pub f64);

/// `x` as `{:e}` writes it.
#[derive(Clone, Copy)]
pub(crate) struct Sci(pub f64);

/// The shortest digits of a finite `|x|` as `{}` has them: `digits` without leading or trailing
/// zeros (empty for zero) and `point`, the position of the decimal point, so that
/// `|x| = 0.digits × 10^point`.
struct Decimal<'a> {
    digits: &'a [u8],
    point: i32,
}

/// Reads zmij's text of `|x|` (`1.5e-7`, `1e+16`, `0.00015`, `1500.0`) into `buf`, and settles
/// ties as core does: when `|x|` lies exactly halfway between two shortest candidates, zmij
/// takes the even one and core the larger, so zmij's lower choice is moved up by one unit.
fn decimal<'b>(x: f64, text: &[u8], buf: &'b mut [u8; 32]) -> Decimal<'b> {
    let (mantissa, exponent) = match text.iter().position(|&c| c == b'e') {
        Some(i) => (&text[..i], &text[i + 1..]),
        None => (text, &b""[..]),
    };
    let mut exp: i32 = 0;
    let (negative, exp_digits) = match exponent.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, exponent),
    };
    for &c in exp_digits {
        exp = 10 * exp + i32::from(c - b'0');
    }
    if negative {
        exp = -exp;
    }
    let mut len = 0;
    let mut point = None;
    for &c in mantissa {
        if c == b'.' {
            point = Some(len as i32);
        } else if len > 0 || c != b'0' {
            buf[len] = c;
            len += 1;
        } else if point.is_some() {
            // A leading zero after the point ("0.00015"): one more place to the right.
            exp -= 1;
        }
    }
    let mut point = point.unwrap_or(len as i32) + exp;
    while len > 0 && buf[len - 1] == b'0' {
        len -= 1;
    }
    if len > 0 && above_by_half_a_unit(x, &buf[..len], point) {
        // Round the digits up by one unit in the last place.
        let mut i = len;
        loop {
            if i == 0 {
                buf[0] = b'1';
                len = 1;
                point += 1;
                break;
            }
            i -= 1;
            if buf[i] == b'9' {
                buf[i] = b'0';
            } else {
                buf[i] += 1;
                break;
            }
        }
        while len > 0 && buf[len - 1] == b'0' {
            len -= 1;
        }
    }
    Decimal { digits: &buf[..len], point }
}

/// Whether `|x|` is exactly `0.digits5 × 10^point`, i.e. halfway above `digits`. That value is
/// `c · 10^p` with `c = 10 · digits + 5` odd and `p = point − len − 1`, which is `m · 2^p` with
/// `m = c · 5^p` (or `c / 5^−p`) odd: so `|x| = m · 2^e` with `m` odd needs `e = p`, rare.
fn above_by_half_a_unit(x: f64, digits: &[u8], point: i32) -> bool {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    let (mut m, mut e) =
        if biased == 0 { (fraction, -1074) } else { (fraction | (1u64 << 52), biased - 1075) };
    if m == 0 {
        return false;
    }
    let shift = m.trailing_zeros();
    m >>= shift;
    e += shift as i32;
    let p = point - digits.len() as i32 - 1;
    if e != p {
        return false;
    }
    let c = digits.iter().fold(0u64, |c, &d| 10 * c + u64::from(d - b'0')) * 10 + 5;
    let five_pow = 5u64.checked_pow(p.unsigned_abs());
    if p >= 0 {
        five_pow.and_then(|f| f.checked_mul(c)) == Some(m)
    } else {
        five_pow.and_then(|f| f.checked_mul(m)) == Some(c)
    }
}

/// Writes the sign and returns zmij's digits of `|x|`, or writes `NaN` / `inf` and returns None.
fn start<'b>(
    f: &mut fmt::Formatter<'_>,
    x: f64,
    zmij: &'b mut zmij::Buffer,
) -> Result<Option<&'b [u8]>, fmt::Error> {
    if x.is_nan() {
        f.write_str("NaN")?;
        return Ok(None);
    }
    if x.is_sign_negative() {
        f.write_str("-")?;
    }
    if x.is_infinite() {
        f.write_str("inf")?;
        return Ok(None);
    }
    Ok(Some(zmij.format_finite(x.abs()).as_bytes()))
}

fn zeros(f: &mut fmt::Formatter<'_>, n: i32) -> fmt::Result {
    (0..n).try_for_each(|_| f.write_str("0"))
}

fn digits(f: &mut fmt::Formatter<'_>, d: &[u8]) -> fmt::Result {
    // The digits are ASCII, so any split of them is valid UTF-8.
    f.write_str(std::str::from_utf8(d).map_err(|_| fmt::Error)?)
}

impl fmt::Display for Plain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut zmij = zmij::Buffer::new();
        let Some(text) = start(f, self.0, &mut zmij)? else { return Ok(()) };
        let mut buf = [0u8; 32];
        let Decimal { digits: d, point } = decimal(self.0, text, &mut buf);
        let n = d.len() as i32;
        if d.is_empty() {
            f.write_str("0")
        } else if point <= 0 {
            f.write_str("0.")?;
            zeros(f, -point)?;
            digits(f, d)
        } else if point < n {
            digits(f, &d[..point as usize])?;
            f.write_str(".")?;
            digits(f, &d[point as usize..])
        } else {
            digits(f, d)?;
            zeros(f, point - n)
        }
    }
}

impl fmt::Display for Sci {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut zmij = zmij::Buffer::new();
        let Some(text) = start(f, self.0, &mut zmij)? else { return Ok(()) };
        let mut buf = [0u8; 32];
        let Decimal { digits: d, point } = decimal(self.0, text, &mut buf);
        if d.is_empty() {
            return f.write_str("0e0");
        }
        digits(f, &d[..1])?;
        if d.len() > 1 {
            f.write_str(".")?;
            digits(f, &d[1..])?;
        }
        write!(f, "e{}", point - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same_as_std(x: f64) {
        assert_eq!(Plain(x).to_string(), format!("{x}"), "{{}} of {:#x}", x.to_bits());
        assert_eq!(Sci(x).to_string(), format!("{x:e}"), "{{:e}} of {:#x}", x.to_bits());
    }

    #[test]
    fn special_values_and_layouts() {
        let xs = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            10.0,
            0.1,
            0.5,
            -2.5,
            1.0 / 3.0,
            1e-5,
            1.5e-7,
            1e15,
            1e16,
            1.5e16,
            1e21,
            1e22,
            123456789012345680000.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            f64::EPSILON,
            5e-324,
            -5e-324,
            f64::NAN,
            -f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            std::f64::consts::PI * 1e-9,
        ];
        xs.into_iter().for_each(same_as_std);
        assert_eq!(Plain(1.5e-4).to_string(), "0.00015");
        assert_eq!(Sci(1.5e21).to_string(), "1.5e21");
        // Halfway ties, where zmij alone would take the even digit: 2^-25 = 2.98023223876953125e-8.
        assert_eq!(Plain(2f64.powi(-25)).to_string(), "0.000000029802322387695313");
        // (Exactly representable: the spacing of f64 there is 0.25.)
        #[allow(clippy::excessive_precision)]
        let quarter = 1690060720831323.25;
        assert_eq!(Plain(quarter).to_string(), "1690060720831323.3");
        assert_eq!(Sci(-2f64.powi(-25)).to_string(), "-2.9802322387695313e-8");
    }

    /// Every power of ten and of two, their neighbours (where shortest digits are hardest), and
    /// integers near 2^53.
    #[test]
    fn powers_and_their_neighbours() {
        let mut xs = Vec::new();
        for e in -324..=308 {
            xs.push(format!("1e{e}").parse::<f64>().unwrap());
        }
        for e in -1074..=1023 {
            xs.push(2f64.powi(e));
        }
        for i in 0..1000u64 {
            xs.push(((1u64 << 53) - 500 + i) as f64);
        }
        for x in xs {
            for bits in [x.to_bits().wrapping_sub(1), x.to_bits(), x.to_bits() + 1] {
                let y = f64::from_bits(bits);
                same_as_std(y);
                same_as_std(-y);
            }
        }
    }

    /// Random bit patterns (every exponent alike), random values of mesh-like magnitudes, and\n    /// random short binary fractions.
    #[test]
    fn random_values() {
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for _ in 0..300_000 {
            same_as_std(f64::from_bits(next()));
            let r = (next() >> 11) as f64 / (1u64 << 53) as f64;
            same_as_std(100.0 * r - 50.0);
            same_as_std(r * 1e-3);
            // Few significant bits at a random scale: short exact expansions, where the
            // halfway ties between two shortest candidates are.
            let m = (next() >> 40) | 1;
            same_as_std(m as f64 * 2f64.powi((next() % 160) as i32 - 100));
        }
    }
}
