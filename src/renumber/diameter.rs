//! Pseudo-peripheral nodes: the two ends of a pseudo-diameter of one component (George & Liu
//! 1979, FNROOT).
//!
//! From a node of minimum degree, build its level structure and take the node of smallest
//! degree in its last level as the candidate. If the candidate's level structure is deeper, it
//! becomes the root and the search goes on from it; otherwise the candidate is the end. Each
//! round is one breadth-first search, and the rounds strictly deepen the root (on meshes one
//! or two happen; they are capped at [`MAX_RESTARTS`]), so the cost is O(size of the
//! component). The end's level structure is kept, so it comes with the ends: Sloan's
//! distances, and for RCM (built in Cuthill–McKee order) the numbering itself.
//!
//! Gibbs, Poole & Stockmeyer and Reid & Scott try several last-level nodes (one per distinct
//! degree) and keep the narrowest structure. Measured here on 54 generated meshes (3- and
//! 6-node, 183 to 97 000 nodes), five such candidates gave RCM and Sloan envelopes 0.15 % smaller
//! on average (from 0.4 % larger to 2.1 % smaller) at the price of most of a third search on a
//! large mesh (0.7 of one on the square of 10^6 nodes, ~15 % of the RCM call): not worth it.

use super::graph::{key_of, Components, Graph, Levels};

/// Restarts allowed (each strictly deepens the root's level structure; on meshes 1–3 happen).
pub const MAX_RESTARTS: usize = 32;

/// The node of smallest degree in `nodes` (ties: smallest `key`); `None` when empty.
pub fn min_degree_node(graph: &Graph, key: &[u32], nodes: &[u32]) -> Option<u32> {
    nodes.iter().copied().min_by_key(|&v| (graph.degree(v), key_of(key, v)))
}

/// The level structures a pseudo-diameter search works in: the current root's and the
/// candidate's (on return the end's). Reused from component to component.
pub struct Search {
    pub root: Levels,
    /// After a search: the level structure of its end (in Cuthill–McKee order if `ordered`).
    pub end: Levels,
    /// Whether candidates are built in Cuthill–McKee order.
    ordered: bool,
}

impl Search {
    /// Workspaces for graphs of up to `n` nodes; `ordered`: build the candidates in
    /// Cuthill–McKee order (what RCM numbers from the end), which costs a degree sort per node
    /// and gives the same levels, so the end's structure is its numbering.
    pub fn new(n: usize, ordered: bool) -> Search {
        Search { root: Levels::new(n), end: Levels::new(n), ordered }
    }

    /// The ends `(start, end)` of a pseudo-diameter of the component of `nodes` (which must be
    /// one whole component, e.g. from [`Graph::components`]); ties go to the smallest `key` (the
    /// original id, see `super::local`). On return `root` holds the level structure of `start`
    /// and `end` that of the end. `start == end` for a single node; `None` for no nodes.
    pub fn pseudo_diameter(&mut self, graph: &Graph, key: &[u32], nodes: &[u32]) -> Option<(u32, u32)> {
        let start = min_degree_node(graph, key, nodes)?;
        self.root.build(graph, start);
        Some(self.pseudo_diameter_from(graph, key, start))
    }

    /// [`Search::pseudo_diameter`] once `root` holds the level structure of the component's
    /// node of smallest degree, `start`.
    fn pseudo_diameter_from(&mut self, graph: &Graph, key: &[u32], mut start: u32) -> (u32, u32) {
        let mut restarts = 0;
        loop {
            // The last level of a built structure is never empty (it holds the root at least).
            let c = min_degree_node(graph, key, self.root.last()).unwrap_or(start);
            if self.ordered {
                self.end.build_ordered(graph, c, key);
            } else {
                self.end.build(graph, c);
            }
            // At the restart cap the candidate is the end even though it is deeper.
            if self.end.depth() <= self.root.depth() || restarts == MAX_RESTARTS {
                return (start, c);
            }
            std::mem::swap(&mut self.root, &mut self.end);
            start = c;
            restarts += 1;
        }
    }
}

/// The components of `graph` and the pseudo-diameter ends of each (`None` only for an empty
/// component, which [`Graph::components`] never makes): what RCM and Sloan both start from, so
/// [`super::Method::Best`] computes it once for both.
pub struct ComponentEnds {
    pub components: Components,
    pub ends: Vec<Option<(u32, u32)>>,
    /// With [`ComponentEnds::with_cuthill_mckee`]: each component's forward Cuthill–McKee
    /// numbering from its end, components in order (empty otherwise).
    pub cuthill_mckee: Vec<u32>,
    /// For a connected graph, the level structure of the end (what Sloan's distances are).
    pub end_levels: Option<Levels>,
}

impl ComponentEnds {
    /// A connected graph (a mesh, usually) needs no separate search for its components: the
    /// level structure of the node of smallest degree, which the pseudo-diameter search starts
    /// from, reaches every node, and it is the component (its nodes listed in that order). Only
    /// when it does not are the components searched and each one's ends found in turn.
    pub fn new(graph: &Graph, key: &[u32]) -> ComponentEnds {
        ComponentEnds::search(graph, key, false, true)
    }

    /// [`ComponentEnds::new`] with the forward Cuthill–McKee numbering of every component from
    /// its end (what RCM reverses): the search builds its candidates in that order, so the
    /// end's level structure is the numbering, a breadth-first pass fewer than numbering after
    /// the search. The ends are those of [`ComponentEnds::new`].
    pub fn with_cuthill_mckee(graph: &Graph, key: &[u32]) -> ComponentEnds {
        ComponentEnds::search(graph, key, true, false)
    }

    /// [`ComponentEnds::with_cuthill_mckee`] that also keeps the end's level structure of a
    /// connected graph for Sloan ([`super::Method::Best`] runs both).
    pub fn for_rcm_and_sloan(graph: &Graph, key: &[u32]) -> ComponentEnds {
        ComponentEnds::search(graph, key, true, true)
    }

    fn search(graph: &Graph, key: &[u32], ordered: bool, keep_levels: bool) -> ComponentEnds {
        let n = graph.node_count();
        let mut search = Search::new(n, ordered);
        // The node of smallest degree (ties: smallest key), as `min_degree_node` of all nodes.
        if let Some(start) = (0..n as u32).min_by_key(|&v| (graph.degree(v), key_of(key, v))) {
            search.root.build(graph, start);
            if search.root.reached() == n {
                let components =
                    Components { nodes: search.root.reached_nodes().to_vec(), starts: vec![0, n as u32] };
                let pair = search.pseudo_diameter_from(graph, key, start);
                // The numbering is the end's structure itself, taken over when only RCM needs it.
                let (cuthill_mckee, end_levels) = match (ordered, keep_levels) {
                    (true, false) => (search.end.into_reached_nodes(), None),
                    (true, true) => (search.end.reached_nodes().to_vec(), Some(search.end)),
                    (false, _) => (Vec::new(), Some(search.end)),
                };
                return ComponentEnds { components, ends: vec![Some(pair)], cuthill_mckee, end_levels };
            }
        }
        let mut numbering = Vec::with_capacity(if ordered { n } else { 0 });
        let components = graph.components();
        let ends = components
            .iter()
            .map(|nodes| {
                let pair = search.pseudo_diameter(graph, key, nodes)?;
                if ordered {
                    numbering.extend_from_slice(search.end.reached_nodes());
                }
                Some(pair)
            })
            .collect();
        ComponentEnds { components, ends, cuthill_mckee: numbering, end_levels: None }
    }

    /// Each component's nodes with its ends `(start, end)`, components in order.
    pub fn iter(&self) -> impl Iterator<Item = (&[u32], Option<(u32, u32)>)> + '_ {
        self.components.iter().zip(self.ends.iter().copied())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_ends_are_found() {
        let edges: Vec<[u32; 2]> = (0..9).map(|i| [i, i + 1]).collect();
        let g = Graph::from_edges(10, &edges).unwrap();
        let mut search = Search::new(10, false);
        let nodes: Vec<u32> = (0..10).collect();
        let (s, e) = search.pseudo_diameter(&g, &nodes, &nodes).unwrap();
        assert_eq!(search.root.depth(), 9);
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
        let mut search = Search::new(0, false);
        let nodes: Vec<u32> = (0..nx * ny).collect();
        let (s, e) = search.pseudo_diameter(&g, &nodes, &nodes).unwrap();
        assert_eq!(search.root.depth(), 7);
        assert_eq!(search.root.level(0), &[s]);
        assert_eq!(search.root.level_of(e), Some(7));
    }
}
