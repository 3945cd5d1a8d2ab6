//! Position along a Hilbert curve, for sorting points so that neighbours in the order are
//! neighbours in the plane (the points-only Delaunay's insertion order, the mesher's spatial
//! renumbering and density queue), four levels per table step (a quarter of the dependent steps).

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

/// Four levels at once, indexed by `256 * state + 16 * x4 + y4` with the cell's four bits of x
/// and of y at these levels (upper level first): the four digits (bits 0–7) and the next state
/// (bits 8–9). 2 KiB, so it stays in the L1 cache.
const FOUR_LEVELS: [u16; 1024] = {
    let mut table = [0u16; 1024];
    let mut i = 0;
    while i < 1024 {
        let (mut state, x4, y4) = (i as u32 / 256, (i as u32 / 16) % 16, i as u32 % 16);
        let mut digits = 0u32;
        let mut level = 4;
        while level > 0 {
            level -= 1;
            let (digit, next) = one_level(state, (x4 >> level) & 1, (y4 >> level) & 1);
            digits = (digits << 2) | digit;
            state = next;
        }
        table[i] = (digits | (state << 8)) as u16;
        i += 1;
    }
    table
};

/// Position of cell (x, y) of a 2^bits × 2^bits grid (`bits` ≤ 16, x and y below 2^bits) along
/// the Hilbert curve that starts at (0, 0), first step along y.
#[inline]
pub fn hilbert_index(x: u32, y: u32, bits: u32) -> u32 {
    // The levels are taken four at a time from the first multiple of four at or above `bits`.
    // The cell lies in the lower-left quadrant of every level above `bits` (digit 0), and each
    // such level toggles the state between 0 and 1, so an odd number of them starts in the
    // transposed state 1 and reaches the top real level in state 0, as an even number does.
    let mut level = (bits + 3) & !3;
    let mut state = (level - bits) % 2;
    let mut d = 0u32;
    while level > 0 {
        level -= 4;
        let cell = (((x >> level) & 15) << 4) | ((y >> level) & 15);
        let step = u32::from(FOUR_LEVELS[(256 * state + cell) as usize]);
        d = (d << 8) | (step & 255);
        state = step >> 8;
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
