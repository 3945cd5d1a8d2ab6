//! The paper's node renumbering (§5.1), per component.
//!
//! **(1) Starting node.** i) Among the boundary nodes, take `s` of minimal degree (ties: the
//! smallest id; a component without boundary nodes uses all its nodes). ii) Build its neighbour
//! levels `N_k(s)`, `k = 1..p(s)`. iii) `CHECK(s) = N_p(s)`. iv) Take `t` in `CHECK(s)` of
//! minimal degree and build its levels and depth `p(t)`. v) While `CHECK(s)` is not empty: if
//! `p(t) > p(s)` then `s = t` (with its levels) and go to iii); else remove `t` from `CHECK(s)`
//! and go to iv). At the end `t` is the node of minimal degree in the last level `N_p(s)`.
//!
//! **(2) Numbering.** i) If `dgr(s) < dgr(t)` the two ends exchange roles. ii) `NEW(s) = 1`,
//! `N_0(s) = {s}`. iii) For `k = 0..p−1`: iii-1) take the lowest-numbered node `u` of `N_k(s)`
//! whose neighbours in `N_{k+1}(s)` are not all numbered yet; iii-2) `B = N_1(u) ∩ N_{k+1}(s)`;
//! iii-3) number the nodes of `B` in increasing degree (ties: smallest id).
//!
//! Readings chosen where the text is ambiguous, each so that every node is numbered exactly once:
//! - (1) ends with `CHECK` empty, so "`t`" there is the minimum-degree node of the final last
//!   level, as the text after the loop says.
//! - (2) i) writes the exchanged levels as `N_{p−i+1}(s) = N_i(t)`, `i = 1..p`. Taken literally
//!   that puts the new start in `N_1` as well as `N_0` and leaves the old start in no level.
//!   Both ends have the same depth (the loop ended, so `p(t) ≤ p(s)`, and `t ∈ N_p(s)` gives
//!   `p(t) ≥ p(s)`), so we read it as "number over the levels rooted at the new start", rebuilt
//!   from it: every node of `N_{k+1}` then has a neighbour in `N_k`.
//! - iii-1)..iii-3) are repeated for the next unexhausted `u` until `N_{k+1}` is numbered (the
//!   text gives one `u` per `k`, which would leave nodes unnumbered), and `B` keeps only nodes not
//!   numbered yet (a node of `N_{k+1}` can neighbour several nodes of `N_k`).
//! - Cost: the candidate loop of (1) builds one level structure per candidate, which is
//!   quadratic on a mesh whose last level is long. It stops trying candidates once its work (sum
//!   of degrees visited) passes `max(`[`WORK_FLOOR`]`, `[`WORK_FACTOR`]` × component size)`;
//!   below that the loop is exactly as written (every mesh of the paper's size), past it the
//!   remaining, higher-degree candidates are skipped. The whole method is then O(n + edges).

use super::diameter::min_degree_node;
use super::graph::{Graph, Levels};

/// Work (Σ (degree + 1) over visited nodes) the start search may always spend.
pub const WORK_FLOOR: u64 = 4_000_000;
/// Work allowed per unit of component size beyond the floor.
pub const WORK_FACTOR: u64 = 16;

/// The paper's node order, new-to-old (`order[new] = old`). `boundary[v]` says whether node `v`
/// may be the initial `s` (nodes past the end of the slice may not); `None` allows every node.
/// Ties go to the smallest `key`.
pub fn paper_order(graph: &Graph, key: &[u32], boundary: Option<&[bool]>) -> Vec<u32> {
    let n = graph.node_count();
    let comps = graph.components();
    let mut ls = Levels::new(n);
    let mut lt = Levels::new(n);
    let mut check = Vec::new();
    let mut numbered = vec![false; n];
    let mut out = Vec::with_capacity(n);
    let mut b = Vec::new();
    let mut on_boundary = Vec::new();
    for nodes in comps.iter() {
        on_boundary.clear();
        if let Some(flags) = boundary {
            on_boundary.extend(nodes.iter().copied().filter(|&v| flags.get(v as usize) == Some(&true)));
        }
        let pool = if on_boundary.is_empty() { nodes } else { &on_boundary[..] };
        let Some(s0) = min_degree_node(graph, key, pool) else { continue };
        let (s, t) = find_ends(graph, key, s0, nodes.len(), &mut ls, &mut lt, &mut check);
        // (2) i): the end of larger degree starts (exchange when dgr(s) < dgr(t)).
        let start = if graph.degree(s) < graph.degree(t) { t } else { s };
        if start != s || ls.level_of(start) != Some(0) {
            ls.build(graph, start);
        }
        number_levels(graph, key, &ls, &mut numbered, &mut out, &mut b);
    }
    out
}

/// Part (1): returns `(s, t)`; on return `ls` holds the levels of `s`.
fn find_ends(
    graph: &Graph,
    key: &[u32],
    s0: u32,
    comp_size: usize,
    ls: &mut Levels,
    lt: &mut Levels,
    check: &mut Vec<u32>,
) -> (u32, u32) {
    let mut s = s0;
    ls.build(graph, s); // ii)
    let size = ls.work();
    let budget = WORK_FLOOR.max(WORK_FACTOR.saturating_mul(size.max(comp_size as u64)));
    let mut spent = 0u64;
    'iii: loop {
        // iii) CHECK(s) = N_p(s), visited in increasing degree: iv) takes the minimum each time
        // and v) removes it.
        check.clear();
        check.extend_from_slice(ls.last());
        graph.sort_by_degree(check, key);
        for &t in check.iter() {
            if spent >= budget {
                break 'iii;
            }
            lt.build(graph, t); // iv)
            spent = spent.saturating_add(lt.work());
            if lt.depth() > ls.depth() {
                // v) p(t) > p(s): s = t, N_k(s) = N_k(t), go to iii).
                std::mem::swap(ls, lt);
                s = t;
                continue 'iii;
            }
        }
        break;
    }
    let t = min_degree_node(graph, key, ls.last()).unwrap_or(s);
    (s, t)
}

/// Part (2) ii)–iii): numbers the component of `levels` level by level.
fn number_levels(
    graph: &Graph,
    key: &[u32],
    levels: &Levels,
    numbered: &mut [bool],
    out: &mut Vec<u32>,
    b: &mut Vec<u32>,
) {
    let root = match levels.level(0).first() {
        Some(&r) => r,
        None => return,
    };
    if numbered[root as usize] {
        return;
    }
    numbered[root as usize] = true;
    out.push(root); // ii) NEW(s) = 1
    let mut level_k = out.len() - 1; // N_k in new-number order is out[level_k..level_end]
    for k in 0..levels.depth() {
        let level_end = out.len();
        let next = (k + 1) as u32;
        for idx in level_k..level_end {
            // iii-1) u: the lowest-numbered node of N_k, in turn.
            let u = out[idx];
            // iii-2) B = N_1(u) ∩ N_{k+1}(s), not numbered yet.
            b.clear();
            b.extend(
                graph
                    .neighbors(u)
                    .iter()
                    .copied()
                    .filter(|&w| !numbered[w as usize] && levels.level_of(w) == Some(next)),
            );
            // iii-3) in increasing degree.
            graph.sort_by_degree(b, key);
            for &w in b.iter() {
                numbered[w as usize] = true;
                out.push(w);
            }
        }
        // Rooted levels: every node of N_{k+1} has a neighbour in N_k, so none is left. Kept as
        // a guard so that the order stays a permutation whatever the levels.
        let expected = levels.level(k + 1).len();
        if out.len() - level_end < expected {
            b.clear();
            b.extend(levels.level(k + 1).iter().copied().filter(|&w| !numbered[w as usize]));
            graph.sort_by_degree(b, key);
            for &w in b.iter() {
                numbered[w as usize] = true;
                out.push(w);
            }
        }
        level_k = level_end;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids(n: usize) -> Vec<u32> {
        (0..n as u32).collect()
    }

    #[test]
    fn path_is_numbered_from_its_first_end() {
        // s = 0 (degree 1, smallest id), N_3(0) = {3}, p(3) = 3 is not deeper, t = 3; equal
        // degrees: no exchange.
        let g = Graph::from_edges(4, &[[0, 1], [1, 2], [2, 3]]).unwrap();
        assert_eq!(paper_order(&g, &ids(4), None), vec![0, 1, 2, 3]);
    }

    #[test]
    fn ends_exchange_when_the_far_end_has_larger_degree() {
        // Path a-b-c-d-e (0..4) with f (5) joined to d and e. From s = a: levels a | b | c | d |
        // {e, f}; p(e) = p(f) = 4, so t = e (degree 2, tie with f broken by id). dgr(a) = 1 <
        // dgr(e) = 2: start from e. Levels of e: e | {d, f} | c | b | a; B for e is {f (2),
        // d (3)} in increasing degree; then c from d, b, a.
        let g = Graph::from_edges(6, &[[0, 1], [1, 2], [2, 3], [3, 4], [3, 5], [4, 5]]).unwrap();
        let expected = vec![4, 5, 3, 2, 1, 0];
        assert_eq!(paper_order(&g, &ids(6), None), expected);
        // Starting on the boundary {c}: N_2(c) = {a, e, f}; a (degree 1) is tried first and is
        // deeper (4 > 2), so s = a and the rest is as above.
        let boundary = [false, false, true, false, false, false];
        assert_eq!(paper_order(&g, &ids(6), Some(&boundary)), expected);
    }

    #[test]
    fn numbering_is_level_by_level_in_parent_then_degree_order() {
        // A 7 × 5 triangle grid with scattered ids: along the paper's order, the distance from
        // the first node never decreases; inside a level the lowest-numbered parent (neighbour
        // in the previous level) never decreases; for one parent, degrees never decrease.
        let (nx, ny) = (7u32, 5u32);
        let label = |v: u32| (v * 17) % (nx * ny); // 17 is prime to 35: a permutation
        let mut elements = Vec::new();
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                let v = j * nx + i;
                let (a, b, c, d) = (label(v), label(v + 1), label(v + nx + 1), label(v + nx));
                elements.extend([a, b, c, a, c, d]);
            }
        }
        let n = (nx * ny) as usize;
        let g = Graph::from_elements(&elements, 3, n).unwrap();
        let order = paper_order(&g, &ids(n), None);
        let mut pos = vec![0usize; n];
        for (i, &v) in order.iter().enumerate() {
            pos[v as usize] = i;
        }
        let mut lv = Levels::new(n);
        lv.build(&g, order[0]);
        let dist = |v: u32| lv.level_of(v).unwrap();
        let parent = |v: u32| {
            g.neighbors(v).iter().filter(|&&u| dist(u) + 1 == dist(v)).map(|&u| pos[u as usize]).min()
        };
        for w in order.windows(2) {
            let (a, b) = (w[0], w[1]);
            assert!(dist(a) <= dist(b));
            if dist(a) == dist(b) {
                assert!(parent(a) <= parent(b));
                if parent(a) == parent(b) {
                    assert!(g.degree(a) <= g.degree(b));
                }
            }
        }
    }
}
