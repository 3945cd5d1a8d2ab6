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

use super::diameter::pseudo_diameter;
use super::graph::{Graph, Levels};

/// Weight of the front increment.
pub const W1: i64 = 2;
/// Weight of the distance to the end node.
pub const W2: i64 = 1;

const INACTIVE: u8 = 0;
const PREACTIVE: u8 = 1;
const ACTIVE: u8 = 2;
const POSTACTIVE: u8 = 3;
const OUT: u32 = u32::MAX;

/// Sloan's order, new-to-old (`order[new] = old`).
pub fn sloan_order(graph: &Graph) -> Vec<u32> {
    let n = graph.node_count();
    let comps = graph.components();
    let mut root = Levels::new(n);
    let mut spare = Levels::new(n);
    let mut cand = Vec::new();
    let mut status = vec![INACTIVE; n];
    let mut heap = Heap { items: Vec::new(), pos: vec![OUT; n], prio: vec![0; n] };
    let mut out = Vec::with_capacity(n);
    for nodes in comps.iter() {
        let Some((s, e)) = pseudo_diameter(graph, nodes, &mut root, &mut spare, &mut cand) else {
            continue;
        };
        // Distances to e.
        root.build(graph, e, u32::MAX);
        for &v in nodes {
            let dist = root.level_of(v).unwrap_or(0) as i64;
            heap.prio[v as usize] = W2 * dist - W1 * (graph.degree(v) as i64 + 1);
        }
        number_component(graph, s, &mut status, &mut heap, &mut out);
    }
    out
}

fn number_component(graph: &Graph, s: u32, status: &mut [u8], heap: &mut Heap, out: &mut Vec<u32>) {
    status[s as usize] = PREACTIVE;
    heap.push(s);
    while let Some(i) = heap.pop() {
        let iu = i as usize;
        if status[iu] == PREACTIVE {
            // Step 7: i leaves the increment of each neighbour; inactive neighbours become
            // preactive.
            for &j in graph.neighbors(i) {
                let ju = j as usize;
                heap.raise(j, W1);
                if status[ju] == INACTIVE {
                    status[ju] = PREACTIVE;
                    heap.push(j);
                }
            }
        }
        // Step 8.
        status[iu] = POSTACTIVE;
        out.push(i);
        // Step 9: preactive neighbours join the front.
        for &j in graph.neighbors(i) {
            let ju = j as usize;
            if status[ju] != PREACTIVE {
                continue;
            }
            status[ju] = ACTIVE;
            heap.raise(j, W1);
            for &k in graph.neighbors(j) {
                let ku = k as usize;
                if status[ku] != POSTACTIVE {
                    heap.raise(k, W1);
                }
                if status[ku] == INACTIVE {
                    status[ku] = PREACTIVE;
                    heap.push(k);
                }
            }
        }
    }
}

/// Max-heap of node ids keyed by `(prio[v], smaller id first)`, with positions for raising keys.
struct Heap {
    items: Vec<u32>,
    pos: Vec<u32>,
    prio: Vec<i64>,
}

impl Heap {
    #[inline]
    fn above(&self, a: u32, b: u32) -> bool {
        let (pa, pb) = (self.prio[a as usize], self.prio[b as usize]);
        pa > pb || (pa == pb && a < b)
    }

    fn push(&mut self, v: u32) {
        if self.pos[v as usize] != OUT {
            return;
        }
        self.items.push(v);
        self.pos[v as usize] = (self.items.len() - 1) as u32;
        self.sift_up(self.items.len() - 1);
    }

    /// Adds `by` (≥ 0) to the priority of `v`, restoring the heap when `v` is in it.
    #[inline]
    fn raise(&mut self, v: u32, by: i64) {
        let vu = v as usize;
        self.prio[vu] = self.prio[vu].saturating_add(by);
        let p = self.pos[vu];
        if p != OUT {
            self.sift_up(p as usize);
        }
    }

    fn pop(&mut self) -> Option<u32> {
        let top = *self.items.first()?;
        let last = self.items.pop()?;
        self.pos[top as usize] = OUT;
        if !self.items.is_empty() {
            self.items[0] = last;
            self.pos[last as usize] = 0;
            self.sift_down(0);
        }
        Some(top)
    }

    fn sift_up(&mut self, mut i: usize) {
        let v = self.items[i];
        while i > 0 {
            let parent = (i - 1) / 2;
            let p = self.items[parent];
            if !self.above(v, p) {
                break;
            }
            self.items[i] = p;
            self.pos[p as usize] = i as u32;
            i = parent;
        }
        self.items[i] = v;
        self.pos[v as usize] = i as u32;
    }

    fn sift_down(&mut self, mut i: usize) {
        let v = self.items[i];
        let len = self.items.len();
        loop {
            let l = 2 * i + 1;
            if l >= len {
                break;
            }
            let r = l + 1;
            let c = if r < len && self.above(self.items[r], self.items[l]) { r } else { l };
            let cv = self.items[c];
            if !self.above(cv, v) {
                break;
            }
            self.items[i] = cv;
            self.pos[cv as usize] = i as u32;
            i = c;
        }
        self.items[i] = v;
        self.pos[v as usize] = i as u32;
    }
}
