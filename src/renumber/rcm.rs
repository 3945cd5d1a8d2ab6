//! Reverse Cuthill–McKee (Cuthill & McKee 1969; George 1971; George & Liu 1981).
//!
//! Per component: find a pseudo-diameter ([`super::diameter`]), number breadth-first from its
//! end node (the last candidate, as George & Liu's FNROOT returns it), taking the unnumbered neighbours of each node in increasing degree (ties: smallest
//! id), then reverse the component's numbers. Reversal never increases the envelope (Liu &
//! Sherman 1976) and on 2D meshes usually lowers it by a few per cent. Components follow each
//! other in order of their smallest id. O(n + edges + Σ d log d).

use super::diameter::ComponentEnds;
use super::graph::Graph;

/// Numbers `start`'s component in Cuthill–McKee order (forward) into `out[len..]` and returns
/// the new `len`. `placed` marks numbered nodes (updated); `out` must have a slot more than the
/// nodes numbered in all: every neighbour is written one slot past the numbered nodes and kept
/// only if it was not yet placed (no branch on that), then each node's new neighbours are put in
/// increasing degree (ties: smallest key).
fn cuthill_mckee_from(
    graph: &Graph,
    key: &[u32],
    start: u32,
    placed: &mut [bool],
    out: &mut [u32],
    len: usize,
) -> usize {
    let Some(p) = placed.get_mut(start as usize) else { return len };
    if *p {
        return len;
    }
    *p = true;
    let mut head = len;
    out[len] = start;
    let mut len = len + 1;
    while head < len {
        let u = out[head];
        head += 1;
        let first = len;
        for &w in graph.neighbors(u) {
            let seen = &mut placed[w as usize];
            out[len] = w;
            len += !*seen as usize;
            *seen = true;
        }
        // Mostly 0, 1 or 2 new neighbours: the pair is one comparison of packed keys.
        match len - first {
            0 | 1 => {}
            2 => {
                if graph.degree_rank(out[first + 1], key) < graph.degree_rank(out[first], key) {
                    out.swap(first, first + 1);
                }
            }
            _ => graph.sort_by_degree(&mut out[first..len], key),
        }
    }
    len
}

/// The Cuthill–McKee order of every component (forward when `reverse` is false), as
/// new-to-old: `order[new] = old`. Ties go to the smallest `key`.
#[cfg(test)]
pub fn cuthill_mckee(graph: &Graph, key: &[u32], reverse: bool) -> Vec<u32> {
    cuthill_mckee_with(graph, key, &ComponentEnds::new(graph, key), reverse)
}

/// The Cuthill–McKee order of every component (forward when `reverse` is false), new-to-old,
/// from the components and pseudo-diameter ends of `graph` with `key`. Ties go to the smallest
/// `key`.
pub fn cuthill_mckee_with(graph: &Graph, key: &[u32], ends: &ComponentEnds, reverse: bool) -> Vec<u32> {
    let n = graph.node_count();
    let mut placed = vec![false; n];
    let mut out = vec![0u32; n + 1];
    let mut len = 0;
    for (_, pair) in ends.iter() {
        let Some((_start, end)) = pair else { continue };
        let first = len;
        len = cuthill_mckee_from(graph, key, end, &mut placed, &mut out, len);
        if reverse {
            out[first..len].reverse();
        }
    }
    out.truncate(len);
    out
}

/// The reverse Cuthill–McKee order, new-to-old.
#[cfg(test)]
pub fn rcm(graph: &Graph, key: &[u32]) -> Vec<u32> {
    cuthill_mckee(graph, key, true)
}

/// The reverse Cuthill–McKee order, new-to-old, from precomputed components and ends.
pub fn rcm_with(graph: &Graph, key: &[u32], ends: &ComponentEnds) -> Vec<u32> {
    cuthill_mckee_with(graph, key, ends, true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::renumber::metrics::metrics;

    /// A mesh-like graph: an `nx × ny` grid of cells, each split along a random diagonal, about
    /// one cell in `hole` removed (holes, sometimes several components), nodes relabelled.
    fn mesh_like(seed: u64, nx: u32, ny: u32, hole: u64) -> Graph {
        let mut state = seed;
        let mut next = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            state >> 33
        };
        let n = (nx + 1) * (ny + 1);
        let mut label: Vec<u32> = (0..n).collect();
        for i in (1..n as usize).rev() {
            label.swap(i, (next() % (i as u64 + 1)) as usize);
        }
        let id = |i: u32, j: u32| label[(j * (nx + 1) + i) as usize];
        let mut elements = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                if next() % hole == 0 {
                    continue;
                }
                let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                if next() % 2 == 0 {
                    elements.extend([a, b, c, a, c, d]);
                } else {
                    elements.extend([a, b, d, b, c, d]);
                }
            }
        }
        Graph::from_elements(&elements, 3, n as usize).unwrap()
    }

    #[test]
    fn reversing_never_increases_the_envelope() {
        let mut strictly = 0;
        for seed in 0..40u64 {
            let g = mesh_like(seed, 4 + (seed % 13) as u32, 3 + (seed % 7) as u32, 3 + seed % 9);
            let id: Vec<u32> = (0..g.node_count() as u32).collect();
            let forward = metrics(&g, &cuthill_mckee(&g, &id, false));
            let reverse = metrics(&g, &cuthill_mckee(&g, &id, true));
            assert!(reverse.envelope <= forward.envelope, "seed {seed}: {reverse:?} > {forward:?}");
            assert_eq!(reverse.half_bandwidth, forward.half_bandwidth, "seed {seed}");
            strictly += (reverse.envelope < forward.envelope) as u32;
        }
        // The saving is real on most of them, not a tie by construction.
        assert!(strictly >= 20, "only {strictly} of 40 improved");
    }
}
