//! Reverse Cuthill–McKee (Cuthill & McKee 1969; George 1971; George & Liu 1981).
//!
//! Per component: find a pseudo-diameter ([`super::diameter`]), number breadth-first from its
//! end node (the last candidate, as George & Liu's FNROOT returns it), taking the unnumbered
//! neighbours of each node in increasing degree (ties: smallest id), then reverse the
//! component's numbers. The numbering is the end's level structure built in that order, so when
//! the search built the end's structure that way it is taken as it is (no pass of its own).
//! Reversal never increases the envelope (Liu & Sherman 1976) and on 2D meshes usually lowers it
//! by a few per cent. Components follow each other in order of their smallest id.
//! O(n + edges + Σ d log d).

use super::diameter::ComponentEnds;
use super::graph::{Graph, Levels};

/// The Cuthill–McKee order of every component (forward when `reverse` is false), as
/// new-to-old: `order[new] = old`. Ties go to the smallest `key`.
#[cfg(test)]
pub fn cuthill_mckee(graph: &Graph, key: &[u32], reverse: bool) -> Vec<u32> {
    cuthill_mckee_with(graph, key, ComponentEnds::with_cuthill_mckee(graph, key), reverse)
}

/// The Cuthill–McKee order of every component (forward when `reverse` is false), new-to-old,
/// from the components and pseudo-diameter ends of `graph` with `key`: the numbering `ends`
/// carries ([`ComponentEnds::with_cuthill_mckee`]), or else one breadth-first pass per
/// component from its end in Cuthill–McKee order ([`Levels::build_ordered`]). Ties go to the
/// smallest `key`.
pub fn cuthill_mckee_with(graph: &Graph, key: &[u32], ends: ComponentEnds, reverse: bool) -> Vec<u32> {
    let n = graph.node_count();
    let mut order = ends.cuthill_mckee;
    if order.len() != n {
        order.clear();
        let mut levels = Levels::new(n);
        for (_, pair) in ends.components.iter().zip(&ends.ends) {
            if let Some((_start, end)) = *pair {
                levels.build_ordered(graph, end, key);
                order.extend_from_slice(levels.reached_nodes());
            }
        }
    }
    if reverse {
        for c in ends.components.starts.windows(2) {
            order[c[0] as usize..c[1] as usize].reverse();
        }
    }
    order
}

/// The reverse Cuthill–McKee order, new-to-old.
#[cfg(test)]
pub fn rcm(graph: &Graph, key: &[u32]) -> Vec<u32> {
    cuthill_mckee(graph, key, true)
}

/// The reverse Cuthill–McKee order, new-to-old, from the components and ends (and, when it
/// carries one, the forward numbering) of `ends`.
pub fn rcm_with(graph: &Graph, key: &[u32], ends: ComponentEnds) -> Vec<u32> {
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

    /// Cuthill–McKee from `end`, written plainly: a queue, each node's unnumbered neighbours
    /// sorted by (degree, id).
    fn plain_cuthill_mckee(g: &Graph, end: u32, placed: &mut [bool]) -> Vec<u32> {
        let mut out = vec![end];
        placed[end as usize] = true;
        let mut head = 0;
        while head < out.len() {
            let mut new: Vec<u32> =
                g.neighbors(out[head]).iter().copied().filter(|&w| !placed[w as usize]).collect();
            new.sort_by_key(|&w| (g.degree(w), w));
            for &w in &new {
                placed[w as usize] = true;
            }
            out.extend(new);
            head += 1;
        }
        out
    }

    #[test]
    fn numbering_kept_from_the_search_is_the_numbering_from_the_end() {
        for seed in 0..40u64 {
            let g = mesh_like(seed, 3 + (seed % 17) as u32, 2 + (seed % 11) as u32, 2 + seed % 9);
            let id: Vec<u32> = (0..g.node_count() as u32).collect();
            let with = ComponentEnds::with_cuthill_mckee(&g, &id);
            let plain = ComponentEnds::new(&g, &id);
            assert_eq!(with.ends, plain.ends, "seed {seed}");
            assert_eq!(with.cuthill_mckee.len(), g.node_count(), "seed {seed}");
            let mut placed = vec![false; g.node_count()];
            let mut expected = Vec::new();
            for (_, pair) in plain.iter() {
                expected.extend(plain_cuthill_mckee(&g, pair.unwrap().1, &mut placed));
            }
            assert_eq!(with.cuthill_mckee, expected, "seed {seed}");
            // Without the kept numbering, one pass per component gives the same.
            assert_eq!(cuthill_mckee_with(&g, &id, plain, false), expected, "seed {seed}");
        }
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
