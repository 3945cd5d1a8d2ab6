//! The paper's element numbering for frontal solvers (§5.2) and the front it produces.
//!
//! Numbering: for `I = 1..NX` in the new node order, every element containing node `I` that has
//! no number yet gets the next one (elements of one node in increasing old id), so the element
//! order follows the node order and nodes leave the front early.
//!
//! Front: after assembling the element at position `k`, the front is the set of nodes that
//! appear in elements at positions `≤ k` and also in some element at a position `> k` (the
//! variables a frontal solver must keep). We report its maximum and its RMS over the `NEL`
//! positions.

use super::graph::Incidence;

/// The element order, new-to-old (`order[new] = old element`), following `node_new_to_old`.
/// Never fails: ids of nodes the node order does not list (or out of its range) are numbered
/// last, in old order, so the result is always a permutation of the elements. A trailing
/// partial element is ignored; `nodes_per_element = 0` gives no elements.
pub fn element_order(elements: &[u32], nodes_per_element: usize, node_new_to_old: &[u32]) -> Vec<u32> {
    if nodes_per_element == 0 {
        return Vec::new();
    }
    let ne = elements.len() / nodes_per_element;
    let elements = &elements[..ne * nodes_per_element];
    let incidence = Incidence::new(elements, nodes_per_element, node_new_to_old.len());
    order_from_incidence(&incidence, ne, node_new_to_old)
}

/// [`element_order`] from a node → element incidence of the `ne` elements (its node count is the
/// length of `node_new_to_old`).
pub(crate) fn order_from_incidence(incidence: &Incidence, ne: usize, node_new_to_old: &[u32]) -> Vec<u32> {
    let n = incidence.node_count();
    let mut numbered = vec![false; ne];
    let mut out = Vec::with_capacity(ne);
    for &node in node_new_to_old {
        let node = node as usize;
        if node >= n {
            continue;
        }
        for &e in incidence.of(node) {
            if !numbered[e as usize] {
                numbered[e as usize] = true;
                out.push(e);
            }
        }
    }
    if out.len() < ne {
        for (e, done) in numbered.iter().enumerate() {
            if !done {
                out.push(e as u32);
            }
        }
    }
    out
}

/// Size of the frontal-solver front.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Front {
    /// Largest front over the element positions.
    pub max: u64,
    /// RMS of the front over the element positions.
    pub rms: f64,
}

/// The front of assembling the elements in the order `element_new_to_old` (an invalid
/// permutation: out-of-range entries are skipped, repeats count at their first position). Node
/// ids `≥ n_nodes` are ignored.
pub fn element_front(
    elements: &[u32],
    nodes_per_element: usize,
    n_nodes: usize,
    element_new_to_old: &[u32],
) -> Front {
    if nodes_per_element == 0 {
        return Front::default();
    }
    let ne = elements.len() / nodes_per_element;
    let mut done = vec![false; ne];
    let in_order = element_new_to_old.iter().filter_map(|&e| {
        let e = e as usize;
        if e >= ne || done[e] {
            return None;
        }
        done[e] = true;
        Some(&elements[e * nodes_per_element..(e + 1) * nodes_per_element])
    });
    front_of(n_nodes, in_order)
}

/// [`element_front`] of the elements in their stored order (no order array to check).
pub(crate) fn front_in_stored_order(elements: &[u32], nodes_per_element: usize, n_nodes: usize) -> Front {
    if nodes_per_element == 0 {
        return Front::default();
    }
    front_of(n_nodes, elements.chunks_exact(nodes_per_element))
}

/// The front of assembling `elements` (node id slices) in the order given.
fn front_of<'a>(n_nodes: usize, elements: impl Iterator<Item = &'a [u32]>) -> Front {
    // Positions fit in u32 (element ids do); half the memory of usize tables.
    const UNSEEN: u32 = u32::MAX;
    let mut first = vec![UNSEEN; n_nodes];
    let mut last = vec![0u32; n_nodes];
    let mut k = 0u32;
    for ids in elements {
        for &v in ids {
            if let Some(f) = first.get_mut(v as usize) {
                if *f == UNSEEN {
                    *f = k;
                }
                last[v as usize] = k;
            }
        }
        k += 1;
    }
    let positions = k as usize;
    if positions == 0 {
        return Front::default();
    }
    // A node is in the front after positions first..last-1: +1 at first, −1 at last. The
    // partial sums are exact counts, so `u32` wrapping arithmetic is exact.
    let mut delta = vec![0u32; positions + 1];
    for (f, l) in first.iter().zip(&last) {
        if *f != UNSEEN && f < l {
            delta[*f as usize] = delta[*f as usize].wrapping_add(1);
            delta[*l as usize] = delta[*l as usize].wrapping_sub(1);
        }
    }
    let (mut cur, mut max, mut sum_sq) = (0u32, 0u32, 0f64);
    for &d in &delta[..positions] {
        cur = cur.wrapping_add(d);
        max = max.max(cur);
        sum_sq += (cur as f64) * (cur as f64);
    }
    Front { max: max as u64, rms: (sum_sq / positions as f64).sqrt() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strip_of_triangles() {
        // Strip 0-1-2-3-4-5 with triangles (0,1,2) (1,3,2) (2,3,4) (3,5,4), given backwards.
        let elements = [3, 5, 4, 2, 3, 4, 1, 3, 2, 0, 1, 2];
        let order = element_order(&elements, 3, &[0, 1, 2, 3, 4, 5]);
        assert_eq!(order, vec![3, 2, 1, 0]);
        let f = element_front(&elements, 3, 6, &order);
        // Fronts after each element: {1,2}, {2,3}, {3,4}, {} → max 2.
        assert_eq!(f.max, 2);
        assert!((f.rms - (12.0f64 / 4.0).sqrt()).abs() < 1e-12);
        // Unlisted nodes: the order is still a permutation.
        let mut o = element_order(&elements, 3, &[5]);
        assert_eq!(o[0], 0);
        o.sort();
        assert_eq!(o, vec![0, 1, 2, 3]);
    }
}
