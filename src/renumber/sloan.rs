//! Sloan's profile and wavefront reduction (Sloan 1986, 1989; weights as in Kumfert & Pothen
//! 1997).
//!
//! Per component, with `s`, `e` the ends of a pseudo-diameter ([`super::diameter`]) and
//! `dist(v)` the distance from `v` to `e`: every node is *inactive*, *preactive* (next to the
//! front), *active* (in the front: unnumbered, next to a numbered node) or *postactive*
//! (numbered). The next node is the preactive or active node of greatest priority
//!
//! `P(v) = W2 · dist(v) − W1 · incr(v)`, `W1 = 2`, `W2 = 1`,
//!
//! where `incr(v)` is how much the front would grow if `v` were numbered next (initially
//! `degree + 1`); ties go to the smallest id. Numbering a node updates `incr` of the nodes
//! around it incrementally (Sloan's steps 7–9), so the method is O(edges · log n) with an
//! indexed binary heap of the preactive and active nodes.

use super::diameter::ComponentEnds;
use super::graph::{key_of, Graph, Levels};

/// Weight of the front increment.
pub const W1: i64 = 2;
/// Weight of the distance to the end node.
pub const W2: i64 = 1;

const INACTIVE: u8 = 0;
const PREACTIVE: u8 = 1;
const ACTIVE: u8 = 2;
const POSTACTIVE: u8 = 3;
const OUT: u32 = u32::MAX;

/// Sloan's order, new-to-old (`order[new] = old`). Ties go to the smallest `key`.
#[cfg(test)]
pub fn sloan_order(graph: &Graph, key: &[u32]) -> Vec<u32> {
    sloan_order_with(graph, key, &ComponentEnds::new(graph, key))
}

/// Sloan's order, new-to-old, from the components and pseudo-diameter ends of `graph` with
/// `key`. Ties go to the smallest `key`.
pub fn sloan_order_with(graph: &Graph, key: &[u32], ends: &ComponentEnds) -> Vec<u32> {
    let n = graph.node_count();
    let mut root = Levels::new(0);
    let mut heap =
        Heap { items: Vec::new(), node: vec![NodeState { prio: 0, pos: OUT, status: INACTIVE }; n] };
    let mut out = Vec::with_capacity(n);
    for (nodes, pair) in ends.iter() {
        let Some((s, e)) = pair else { continue };
        // Distances to e (the search's level structure of e when the graph is connected), and
        // the initial priorities.
        let levels = match &ends.end_levels {
            Some(levels) => levels,
            None => {
                root.build(graph, e);
                &root
            }
        };
        for &v in nodes {
            let dist = levels.level_of(v).unwrap_or(0) as i64;
            heap.node[v as usize].prio = W2 * dist - W1 * (graph.degree(v) as i64 + 1);
        }
        number_component(graph, key, s, &mut heap, &mut out);
    }
    out
}

fn number_component(graph: &Graph, key: &[u32], s: u32, heap: &mut Heap, out: &mut Vec<u32>) {
    heap.node[s as usize].status = PREACTIVE;
    heap.push(s, key_of(key, s));
    while let Some(i) = heap.pop() {
        let iu = i as usize;
        if heap.node[iu].status == PREACTIVE {
            // Step 7: i leaves the increment of each neighbour; inactive neighbours become
            // preactive.
            for &j in graph.neighbors(i) {
                heap.raise(j, W1);
                let st = &mut heap.node[j as usize].status;
                if *st == INACTIVE {
                    *st = PREACTIVE;
                    heap.push(j, key_of(key, j));
                }
            }
        }
        // Step 8.
        heap.node[iu].status = POSTACTIVE;
        out.push(i);
        // Step 9: preactive neighbours join the front.
        for &j in graph.neighbors(i) {
            let ju = j as usize;
            if heap.node[ju].status != PREACTIVE {
                continue;
            }
            heap.node[ju].status = ACTIVE;
            heap.raise(j, W1);
            for &k in graph.neighbors(j) {
                match heap.node[k as usize].status {
                    POSTACTIVE => {}
                    INACTIVE => {
                        heap.raise(k, W1);
                        heap.node[k as usize].status = PREACTIVE;
                        heap.push(k, key_of(key, k));
                    }
                    _ => heap.raise(k, W1),
                }
            }
        }
    }
}

/// Per node: the priority (kept here while the node is outside the heap), its heap slot
/// ([`OUT`] when outside) and its status.
#[derive(Clone, Copy)]
struct NodeState {
    prio: i64,
    pos: u32,
    status: u8,
}

/// A heap entry: the priority lives in the entry while the node is queued, so sifting reads
/// only the heap array.
#[derive(Clone, Copy)]
struct Item {
    prio: i64,
    key: u32,
    node: u32,
}

impl Item {
    /// Greater priority first, then the smaller key.
    #[inline]
    fn above(&self, other: &Item) -> bool {
        self.prio > other.prio || (self.prio == other.prio && self.key < other.key)
    }
}

/// Max-heap of the preactive and active nodes with positions for raising priorities.
struct Heap {
    items: Vec<Item>,
    node: Vec<NodeState>,
}

impl Heap {
    fn push(&mut self, v: u32, key: u32) {
        let st = self.node[v as usize];
        if st.pos != OUT {
            return;
        }
        self.items.push(Item { prio: st.prio, key, node: v });
        self.sift_up(self.items.len() - 1);
    }

    /// Adds `by` (≥ 0) to the priority of `v`.
    #[inline]
    fn raise(&mut self, v: u32, by: i64) {
        let st = &mut self.node[v as usize];
        if st.pos == OUT {
            st.prio = st.prio.saturating_add(by);
        } else {
            let p = st.pos as usize;
            self.items[p].prio = self.items[p].prio.saturating_add(by);
            self.sift_up(p);
        }
    }

    fn pop(&mut self) -> Option<u32> {
        let top = *self.items.first()?;
        let last = self.items.pop()?;
        let st = &mut self.node[top.node as usize];
        st.pos = OUT;
        st.prio = top.prio;
        if !self.items.is_empty() {
            self.items[0] = last;
            self.sift_down(0);
        }
        Some(top.node)
    }

    fn sift_up(&mut self, mut i: usize) {
        let it = self.items[i];
        while i > 0 {
            let parent = (i - 1) / 2;
            let p = self.items[parent];
            if !it.above(&p) {
                break;
            }
            self.items[i] = p;
            self.node[p.node as usize].pos = i as u32;
            i = parent;
        }
        self.items[i] = it;
        self.node[it.node as usize].pos = i as u32;
    }

    fn sift_down(&mut self, mut i: usize) {
        let it = self.items[i];
        let len = self.items.len();
        loop {
            let l = 2 * i + 1;
            if l >= len {
                break;
            }
            let r = l + 1;
            let c = if r < len && self.items[r].above(&self.items[l]) { r } else { l };
            let ci = self.items[c];
            if !ci.above(&it) {
                break;
            }
            self.items[i] = ci;
            self.node[ci.node as usize].pos = i as u32;
            i = c;
        }
        self.items[i] = it;
        self.node[it.node as usize].pos = i as u32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_is_numbered_end_to_end() {
        let edges: Vec<[u32; 2]> = (0..7).map(|i| [i, i + 1]).collect();
        let g = Graph::from_edges(8, &edges).unwrap();
        let key: Vec<u32> = (0..8).collect();
        assert_eq!(sloan_order(&g, &key), key);
    }

    #[test]
    fn heap_pops_by_priority_then_key_after_raises() {
        let n = 200u32;
        let mut state = 9u64;
        let mut rnd = move |m: u64| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 33) % m
        };
        let mut heap =
            Heap { items: Vec::new(), node: vec![NodeState { prio: 0, pos: OUT, status: 0 }; n as usize] };
        let mut truth: Vec<i64> = (0..n).map(|_| rnd(50) as i64).collect();
        for v in 0..n {
            heap.node[v as usize].prio = truth[v as usize];
        }
        // Raise some before insertion, insert in a scrambled order, raise some inside.
        for _ in 0..300 {
            let v = rnd(n as u64) as u32;
            let by = rnd(4) as i64;
            heap.raise(v, by);
            truth[v as usize] += by;
            if rnd(3) == 0 {
                heap.push(v, n - 1 - v);
            }
        }
        for v in 0..n {
            heap.push(v, n - 1 - v); // a second push of a queued node is ignored
        }
        for _ in 0..300 {
            let v = rnd(n as u64) as u32;
            heap.raise(v, 3);
            truth[v as usize] += 3;
        }
        let mut expected: Vec<u32> = (0..n).collect();
        expected.sort_by_key(|&v| (std::cmp::Reverse(truth[v as usize]), n - 1 - v));
        let popped: Vec<u32> = std::iter::from_fn(|| heap.pop()).collect();
        assert_eq!(popped, expected);
    }
}
