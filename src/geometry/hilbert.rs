//! Position along a Hilbert curve, for sorting points so that neighbours in the order are
//! neighbours in the plane (the points-only Delaunay's insertion order, the mesher's spatial
//! renumbering and density queue), two levels per table step (half the dependent steps).

/// One level of the curve. The state says how the current sub-square is drawn: bit 0 set when
/// it is transposed, bit 1 when it is also reflected through its centre. From the state and the
/// cell's bits `(bx, by)` at this level: the quadrant's digit along the curve (0–3) and the
/// state of that quadrant's sub-square.
const fn one_level(state: u32, bx: u32, by: u32) -> (u32, u32) {
    let (swap, flip) = (state & 1, state >> 1);
    let (mut tx, mut ty) = if swap == 1 { (by, bx) } else { (bx, by) };
    tx ^= flip;
    ty ^= flip;
    let digit = (3 * tx) ^ ty;
    // The lower two quadrants are drawn transposed, the lower-right one also reflected.
    let (swap, flip) = if ty == 0 { (swap ^ 1, flip ^ tx) } else { (swap, flip) };
    (digit, swap | (flip << 1))
}

/// Two levels at once, indexed by `16 * state + 4 * x2 + y2` with the cell's two bits of x and
/// of y at these levels (upper level first): the two digits (bits 0–3) and the next state
/// (bits 4–5).
const TWO_LEVELS: [u8; 64] = {
    let mut table = [0u8; 64];
    let mut i = 0;
    while i < 64 {
        let (state, x2, y2) = (i as u32 / 16, (i as u32 / 4) % 4, i as u32 % 4);
        let (upper, mid) = one_level(state, x2 >> 1, y2 >> 1);
        let (lower, next) = one_level(mid, x2 & 1, y2 & 1);
        table[i] = ((upper << 2) | lower | (next << 4)) as u8;
        i += 1;
    }
    table
};

/// Position of cell (x, y) of a 2^bits × 2^bits grid (`bits` ≤ 16, x and y below 2^bits) along
/// the Hilbert curve that starts at (0, 0), first step along y.
#[inline]
pub fn hilbert_index(x: u32, y: u32, bits: u32) -> u32 {
    // An odd number of levels starts one level higher, in the transposed state: the cell lies
    // in that level's lower-left quadrant, whose digit is 0 and whose sub-square is drawn in
    // state 0, exactly where the even count starts.
    let (mut level, mut state) = if bits % 2 == 1 { (bits + 1, 1) } else { (bits, 0) };
    let mut d = 0u32;
    while level > 0 {
        level -= 2;
        let cell = (((x >> level) & 3) << 2) | ((y >> level) & 3);
        let step = u32::from(TWO_LEVELS[(16 * state + cell) as usize]);
        d = (d << 4) | (step & 15);
        state = step >> 4;
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The textbook per-level rotation (xy2d), which the table steps encode.
    fn by_rotation(mut x: u32, mut y: u32, bits: u32) -> u32 {
        let mut d = 0u32;
        let mut s = 1u32 << (bits - 1);
        while s > 0 {
            let (rx, ry) = (u32::from(x & s != 0), u32::from(y & s != 0));
            d += s * s * ((3 * rx) ^ ry);
            if ry == 0 {
                if rx == 1 {
                    x = (2 * s - 1) - (x & (2 * s - 1));
                    y = (2 * s - 1) - (y & (2 * s - 1));
                }
                std::mem::swap(&mut x, &mut y);
            }
            x &= s - 1;
            y &= s - 1;
            s >>= 1;
        }
        d
    }

    #[test]
    fn same_curve_as_the_rotation_formulation() {
        assert_eq!(hilbert_index(0, 0, 0), 0);
        for bits in 1..=7 {
            for x in 0..1u32 << bits {
                for y in 0..1u32 << bits {
                    assert_eq!(
                        hilbert_index(x, y, bits),
                        by_rotation(x, y, bits),
                        "({x}, {y}) at {bits} bits"
                    );
                }
            }
        }
        // Large grids, on a deterministic scatter of cells (corners included).
        let mut s = 0x2545_f491_4f6c_dd1du64;
        for bits in 8..=16 {
            let top = (1u32 << bits) - 1;
            for (x, y) in [(0, 0), (top, 0), (0, top), (top, top)] {
                assert_eq!(hilbert_index(x, y, bits), by_rotation(x, y, bits));
            }
            for _ in 0..20_000 {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                let (x, y) = ((s as u32) & top, ((s >> 32) as u32) & top);
                assert_eq!(hilbert_index(x, y, bits), by_rotation(x, y, bits), "({x}, {y}) at {bits} bits");
            }
        }
    }

    #[test]
    fn consecutive_cells_are_neighbours() {
        for bits in [1, 4, 5] {
            let n = 1u32 << bits;
            let mut at = vec![(0u32, 0u32); (n * n) as usize];
            for x in 0..n {
                for y in 0..n {
                    at[hilbert_index(x, y, bits) as usize] = (x, y);
                }
            }
            assert_eq!(at[0], (0, 0));
            for w in at.windows(2) {
                let (dx, dy) = (w[0].0.abs_diff(w[1].0), w[0].1.abs_diff(w[1].1));
                assert_eq!(dx + dy, 1, "{:?} then {:?} at {bits} bits", w[0], w[1]);
            }
        }
    }
}
