//! Cache-friendly relabelling before renumbering.
//!
//! A mesh whose node order is close to random in space (a caller's, or an old generator's) makes
//! every step of a breadth-first search or of Sloan's front update a cache miss on a large mesh.
//! When the graph is large and most of its neighbours sit far apart in memory, the methods run on a copy relabelled in the
//! breadth-first order of [`Graph::components`] (one pass of random access instead of one per
//! search) and their orders are mapped back. Ties inside the methods are broken by the original
//! id (`key`), so the result is the same whether or not the copy is made.

use std::borrow::Cow;

use super::graph::Graph;

/// Below this many nodes the whole graph stays in cache: never relabel.
pub const MIN_NODES: usize = 1 << 15;
/// Neighbours more than this many ids apart count as far.
pub const MAX_SPAN: u32 = 1024;
/// Relabel when more than this share of the edges is far. A space-filling order (the
/// generator's Hilbert order) has a few far edges across the curve's folds, which can make the
/// mean span large while nearly every access hits the cache; an unordered mesh has nearly all.
pub const MAX_FAR_SHARE: f64 = 0.5;

/// The graph the methods run on, with `key[v]` = original id of node `v` (empty when the graph
/// is not relabelled: the identity, see `super::graph::key_of`).
pub struct Local<'a> {
    pub graph: Cow<'a, Graph>,
    pub key: Vec<u32>,
    relabelled: bool,
}

impl<'a> Local<'a> {
    pub fn new(graph: &'a Graph) -> Local<'a> {
        let n = graph.node_count();
        if n < MIN_NODES || graph.far_share(MAX_SPAN) <= MAX_FAR_SHARE {
            return Local { graph: Cow::Borrowed(graph), key: Vec::new(), relabelled: false };
        }
        let key = graph.components().nodes; // new-to-old, a permutation of all nodes
        let mut old_to_new = vec![0u32; n];
        for (new, &old) in key.iter().enumerate() {
            old_to_new[old as usize] = new as u32;
        }
        let local = graph.relabel(&key, &old_to_new);
        Local { graph: Cow::Owned(local), key, relabelled: true }
    }

    /// Per-node flags in local labels (missing entries are false).
    pub fn flags(&self, flags: &[bool]) -> Vec<bool> {
        let flag = |old: u32| flags.get(old as usize) == Some(&true);
        match self.relabelled {
            true => self.key.iter().map(|&old| flag(old)).collect(),
            false => (0..self.graph.node_count() as u32).map(flag).collect(),
        }
    }

    /// An order of local labels as an order of original ids.
    pub fn to_original(&self, mut order: Vec<u32>) -> Vec<u32> {
        if self.relabelled {
            for v in order.iter_mut() {
                *v = self.key[*v as usize];
            }
        }
        order
    }
}
