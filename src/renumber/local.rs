//! Cache-friendly relabelling before renumbering.
//!
//! A generator's node order is close to random in space, so on a large mesh every step of a
//! breadth-first search or of Sloan's front update is a cache miss. When the graph is large and
//! its neighbours sit far apart in memory, the methods run on a copy relabelled in the
//! breadth-first order of [`Graph::components`] (one pass of random access instead of one per
//! search) and their orders are mapped back. Ties inside the methods are broken by the original
//! id (`key`), so the result is the same whether or not the copy is made.

use std::borrow::Cow;

use super::graph::Graph;

/// Below this many nodes the whole graph stays in cache: never relabel.
pub const MIN_NODES: usize = 1 << 15;
/// Relabel when the mean `|u − v|` over the edges passes this.
pub const MAX_SPAN: f64 = 1024.0;

/// The graph the methods run on, with `key[v]` = original id of node `v`.
pub struct Local<'a> {
    pub graph: Cow<'a, Graph>,
    pub key: Vec<u32>,
    relabelled: bool,
}

impl<'a> Local<'a> {
    pub fn new(graph: &'a Graph) -> Local<'a> {
        let n = graph.node_count();
        if n < MIN_NODES || graph.mean_span() <= MAX_SPAN {
            return Local { graph: Cow::Borrowed(graph), key: (0..n as u32).collect(), relabelled: false };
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
        self.key.iter().map(|&old| flags.get(old as usize) == Some(&true)).collect()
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
