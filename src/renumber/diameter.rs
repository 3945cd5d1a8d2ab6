//! Pseudo-peripheral nodes: the two ends of a pseudo-diameter of one component (George & Liu
//! 1979, with the shrinking and width rules of Gibbs, Poole & Stockmeyer 1976 and Reid & Scott).
//!
//! From a node of minimum degree, build its level structure; try as candidates the last-level
//! nodes of smallest degree (one per distinct degree, at most [`CANDIDATES`]). A candidate whose
//! level structure is deeper becomes the new root and the search restarts; otherwise the end is
//! the candidate of narrowest level structure (later candidates stop as soon as a level is as
//! wide as the best so far). Each round is a handful of breadth-first searches and the number of
//! restarts is capped at [`MAX_RESTARTS`], so the cost is O(size of the component).

use super::graph::{Components, Graph, Levels};

/// Candidates tried per round (nodes of the last level with distinct degrees, smallest first).
pub const CANDIDATES: usize = 5;
/// Restarts allowed (each strictly deepens the root's level structure; on meshes 1–3 happen).
pub const MAX_RESTARTS: usize = 32;

/// The node of smallest degree in `nodes` (ties: smallest `key`); `None` when empty.
pub fn min_degree_node(graph: &Graph, key: &[u32], nodes: &[u32]) -> Option<u32> {
    nodes.iter().copied().min_by_key(|&v| (graph.degree(v), key[v as usize]))
}

/// The ends `(start, end)` of a pseudo-diameter of the component of `nodes` (which must be one
/// whole component, e.g. from [`Graph::components`]); ties go to the smallest `key` (the
/// original id, see `super::local`). On return `root` holds the level structure
/// of `start`. `spare` is scratch. `start == end` for a single node; `None` for no nodes.
pub fn pseudo_diameter(
    graph: &Graph,
    key: &[u32],
    nodes: &[u32],
    root: &mut Levels,
    spare: &mut Levels,
    candidates: &mut Vec<u32>,
) -> Option<(u32, u32)> {
    let start = min_degree_node(graph, key, nodes)?;
    root.build(graph, start, u32::MAX);
    Some(pseudo_diameter_from(graph, key, start, root, spare, candidates))
}

/// [`pseudo_diameter`] once `root` holds the level structure of the component's node of
/// smallest degree, `start`.
fn pseudo_diameter_from(
    graph: &Graph,
    key: &[u32],
    mut start: u32,
    root: &mut Levels,
    spare: &mut Levels,
    candidates: &mut Vec<u32>,
) -> (u32, u32) {
    for _ in 0..=MAX_RESTARTS {
        shrink(graph, key, root.last(), candidates);
        let mut best: Option<(u32, u32)> = None; // (width, node)
        let mut deeper = false;
        for &c in candidates.iter() {
            let limit = best.map_or(u32::MAX, |b| b.0);
            if !spare.build(graph, c, limit) {
                continue;
            }
            if spare.depth() > root.depth() {
                std::mem::swap(root, spare);
                start = c;
                deeper = true;
                break;
            }
            let w = spare.width();
            if best.map_or(true, |b| w < b.0) {
                best = Some((w, c));
            }
        }
        if !deeper {
            // The first candidate is never cut short, so `best` is set unless the list is empty.
            let end = best.map(|b| b.1).or_else(|| root.last().first().copied()).unwrap_or(start);
            return (start, end);
        }
    }
    // Restart cap reached: the deepest root found, and its smallest-degree last node.
    let end = min_degree_node(graph, key, root.last()).unwrap_or(start);
    (start, end)
}

/// The components of `graph` and the pseudo-diameter ends of each (`None` only for an empty
/// component, which [`Graph::components`] never makes): what RCM and Sloan both start from, so
/// [`super::Method::Best`] computes it once for both.
pub struct ComponentEnds {
    pub components: Components,
    pub ends: Vec<Option<(u32, u32)>>,
}

impl ComponentEnds {
    /// A connected graph (a mesh, usually) needs no separate search for its components: the
    /// level structure of the node of smallest degree, which the pseudo-diameter search starts
    /// from, reaches every node, and it is the component (its nodes listed in that order). Only
    /// when it does not are the components searched and each one's ends found in turn.
    pub fn new(graph: &Graph, key: &[u32]) -> ComponentEnds {
        let n = graph.node_count();
        let mut root = Levels::new(n);
        let mut spare = Levels::new(n);
        let mut cand = Vec::new();
        // The node of smallest degree (ties: smallest key), as `min_degree_node` of all nodes.
        if let Some(start) = (0..n as u32).min_by_key(|&v| (graph.degree(v), key[v as usize])) {
            root.build(graph, start, u32::MAX);
            if root.reached() == n {
                let components =
                    Components { nodes: root.reached_nodes().to_vec(), starts: vec![0, n as u32] };
                let pair = pseudo_diameter_from(graph, key, start, &mut root, &mut spare, &mut cand);
                return ComponentEnds { components, ends: vec![Some(pair)] };
            }
        }
        let components = graph.components();
        let ends = components
            .iter()
            .map(|nodes| pseudo_diameter(graph, key, nodes, &mut root, &mut spare, &mut cand))
            .collect();
        ComponentEnds { components, ends }
    }

    /// Each component's nodes with its ends `(start, end)`, components in order.
    pub fn iter(&self) -> impl Iterator<Item = (&[u32], Option<(u32, u32)>)> + '_ {
        self.components.iter().zip(self.ends.iter().copied())
    }
}

/// The last-level nodes of smallest degree, one per distinct degree, at most [`CANDIDATES`],
/// in increasing degree (ties: smallest key).
fn shrink(graph: &Graph, key: &[u32], last: &[u32], out: &mut Vec<u32>) {
    out.clear();
    out.extend_from_slice(last);
    graph.sort_by_degree(out, key);
    out.dedup_by_key(|v| graph.degree(*v));
    out.truncate(CANDIDATES);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_ends_are_found() {
        let edges: Vec<[u32; 2]> = (0..9).map(|i| [i, i + 1]).collect();
        let g = Graph::from_edges(10, &edges).unwrap();
        let mut a = Levels::new(10);
        let mut b = Levels::new(10);
        let mut c = Vec::new();
        let nodes: Vec<u32> = (0..10).collect();
        let (s, e) = pseudo_diameter(&g, &nodes, &nodes, &mut a, &mut b, &mut c).unwrap();
        assert_eq!(a.depth(), 9);
        assert!((s == 0 && e == 9) || (s == 9 && e == 0));
    }

    #[test]
    fn grid_diameter_joins_opposite_corners() {
        // 5x4 grid with 5-point stencil: a pseudo-diameter has length 4 + 3 = 7.
        let (nx, ny) = (5u32, 4u32);
        let mut edges = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let v = j * nx + i;
                if i + 1 < nx {
                    edges.push([v, v + 1]);
                }
                if j + 1 < ny {
                    edges.push([v, v + nx]);
                }
            }
        }
        let g = Graph::from_edges((nx * ny) as usize, &edges).unwrap();
        let mut a = Levels::new(0);
        let mut b = Levels::new(0);
        let mut c = Vec::new();
        let nodes: Vec<u32> = (0..nx * ny).collect();
        let (s, e) = pseudo_diameter(&g, &nodes, &nodes, &mut a, &mut b, &mut c).unwrap();
        assert_eq!(a.depth(), 7);
        assert_eq!(a.level(0), &[s]);
        assert_eq!(a.level_of(e), Some(7));
    }
}
