//! Tests of the triangulation layer on its own: random insertion stays Delaunay, walks find the
//! triangle that contains the target, constraints appear and stay.

use super::*;
use crate::geometry::in_circle;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
}

fn random_triangulation(n: usize, seed: u64) -> Triangulation {
    let mut t = Triangulation::with_super_triangle(10.0);
    let mut rng = Lcg(seed);
    let mut cav = Cavity::new();
    let mut hint = 0;
    for _ in 0..n {
        let p = [rng.next(), rng.next()];
        if let Located::In(home) = t.locate(hint, p) {
            if t.insert_with(p, &[home], &mut cav).is_some() {
                hint = cav.created[0];
            }
        }
    }
    t
}

fn assert_delaunay(t: &Triangulation) {
    for tr in 0..t.slots() as u32 {
        if !t.alive(tr) {
            continue;
        }
        let [a, b, c] = t.corners(tr);
        for i in 0..3 {
            let f = t.twin(3 * tr + i);
            if f == NONE {
                continue;
            }
            let d = t.tri[prev(f) as usize];
            assert!(!in_circle(t.p(a), t.p(b), t.p(c), t.p(d)), "edge {} of {tr} not Delaunay", 3 * tr + i);
        }
    }
}

#[test]
fn random_insertion_is_valid_and_delaunay() {
    let t = random_triangulation(2000, 7);
    t.sanity_check().unwrap();
    assert_delaunay(&t);
    let live = (0..t.slots() as u32).filter(|&x| t.alive(x)).count();
    // Euler: a triangulation of n + 3 points with a triangular hull has 2(n + 3) − 5 triangles.
    assert_eq!(live, 2 * t.pts.len() - 5);
}

#[test]
fn cocircular_grid_is_valid() {
    let mut t = Triangulation::with_super_triangle(100.0);
    let mut cav = Cavity::new();
    let mut hint = 0;
    for i in 0..20 {
        for j in 0..20 {
            let p = [i as f64, j as f64];
            let Located::In(home) = t.locate(hint, p) else { panic!("lost") };
            t.insert_with(p, &[home], &mut cav).unwrap();
            hint = cav.created[0];
        }
    }
    t.sanity_check().unwrap();
    assert_delaunay(&t);
    // Duplicates are refused without damage.
    let Located::In(home) = t.locate(hint, [3.0, 4.0]) else { panic!() };
    assert!(t.insert_with([3.0, 4.0], &[home], &mut cav).is_none());
    t.sanity_check().unwrap();
}

#[test]
fn straight_walk_ends_in_the_containing_triangle() {
    let mut t = random_triangulation(500, 3);
    let mut rng = Lcg(99);
    for _ in 0..500 {
        let from = t.any_triangle() + (rng.next() * 50.0) as u32;
        if !t.alive(from) {
            continue;
        }
        let p = [rng.next(), rng.next()];
        match t.walk(from, p, false) {
            Located::In(home) => {
                let [a, b, c] = t.corners(home);
                for (u, v) in [(a, b), (b, c), (c, a)] {
                    assert_ne!(orient(t.p(u), t.p(v), p), Orientation::Cw);
                }
            }
            other => panic!("walk to {p:?} gave {other:?}"),
        }
    }
}

#[test]
fn constraints_are_recovered_and_fixed() {
    let mut t = random_triangulation(800, 11);
    // Constrain a zig-zag of existing vertices.
    let ids: Vec<u32> = (3..t.pts.len() as u32).step_by(97).collect();
    for w in ids.windows(2) {
        let s = t.subsegs.len() as u32;
        t.subsegs.push(Subsegment { a: w[0], b: w[1], curve: 0, ta: 0.0, tb: 1.0 });
        match t.insert_constraint(w[0], w[1], s) {
            Ok(()) => {
                let e = t.find_edge(w[0], w[1]).expect("constraint edge present");
                assert_eq!(t.seg(e), s);
            }
            // A zig-zag may cross an earlier constraint; that must be reported, not forced.
            Err(ConstrainError::CrossesFixed(..)) | Err(ConstrainError::VertexOnSegment(_)) => {}
            Err(e) => panic!("{e:?}"),
        }
        t.sanity_check().unwrap();
    }
}

#[test]
fn permuting_vertices_and_slots_keeps_the_triangulation() {
    let mut t = random_triangulation(1500, 5);
    // Free slots in the middle, a fixed edge and its subsegment.
    let Located::In(home) = t.locate(0, [0.5, 0.5]) else { panic!("lost") };
    let mut cav = Cavity::new();
    t.insert_with([0.5, 0.5], &[home], &mut cav).unwrap();
    let (a, b) = (10, 700);
    t.subsegs.push(Subsegment { a, b, curve: 0, ta: 0.0, tb: 1.0 });
    t.insert_constraint(a, b, 0).unwrap();
    let corners = |t: &Triangulation| {
        let mut v: Vec<[u64; 6]> = (0..t.slots() as u32)
            .filter(|&x| t.alive(x))
            .map(|x| {
                let mut c = t.corners(x).map(|v| t.p(v));
                c.sort_by(|p, q| p.partial_cmp(q).unwrap());
                [c[0][0], c[0][1], c[1][0], c[1][1], c[2][0], c[2][1]].map(f64::to_bits)
            })
            .collect();
        v.sort_unstable();
        v
    };
    let before = corners(&t);
    let n = t.pts.len() as u32;
    // Reverse the real vertices; take the live slots backwards.
    let new_vertex: Vec<u32> = (0..n).map(|v| if v < 3 { v } else { n + 2 - v }).collect();
    let old_slot: Vec<u32> = (0..t.slots() as u32).rev().filter(|&x| t.alive(x)).collect();
    let live = old_slot.len();
    let slots = IdMap { new: inverse(&old_slot, t.slots()), old: old_slot };
    let vertices = IdMap { old: inverse(&new_vertex, n as usize), new: new_vertex };
    t.permute(&vertices, &slots);
    let new_vertex = vertices.new;
    t.sanity_check().unwrap();
    assert_eq!(t.slots(), live);
    assert_eq!(corners(&t), before);
    let s = t.subsegs[0];
    assert_eq!((s.a, s.b), (new_vertex[a as usize], new_vertex[b as usize]));
    let e = t.find_edge(s.a, s.b).expect("the fixed edge survives");
    assert_eq!(t.seg(e), 0);
    // Insertion still works on the renumbered arrays, whose fan slots were reset rather than
    // permuted: every later cavity is still the exact one.
    let Located::In(home) = t.locate(0, [0.25, 0.75]) else { panic!("lost") };
    t.insert_with([0.25, 0.75], &[home], &mut cav).unwrap();
    t.sanity_check().unwrap();
    let mut rng = Lcg(11);
    let count = t.pts.len();
    for _ in 0..400 {
        let p = [rng.next(), rng.next()];
        let Located::In(home) = t.locate(0, p) else { panic!("lost") };
        let v = t.insert_with(p, &[home], &mut cav).expect("a point inside a triangle opens a valid cavity");
        assert_eq!(t.fan_edge_to(v, t.tri[3 * cav.created[0] as usize]), Some(3 * cav.created[0] + 2));
    }
    assert_eq!(t.pts.len(), count + 400);
    t.sanity_check().unwrap();
    // No vertex lost: Euler's count for a triangular hull.
    let live = (0..t.slots() as u32).filter(|&x| t.alive(x)).count();
    assert_eq!(live, 2 * t.pts.len() - 5);
}

#[test]
fn fixed_flags_stop_walks_and_cavities_and_follow_a_split() {
    let mut t = random_triangulation(600, 3);
    let (a, b) = (5, 400);
    t.subsegs.push(Subsegment { a, b, curve: 0, ta: 0.0, tb: 1.0 });
    t.insert_constraint(a, b, 0).unwrap();
    let fixed = |t: &Triangulation| -> Vec<u32> {
        (0..t.tri.len() as u32).filter(|&e| t.alive(e / 3) && t.is_fixed(e)).collect()
    };
    let e = t.find_edge(a, b).unwrap();
    let f = t.twin(e);
    assert_eq!(fixed(&t), [e.min(f), e.max(f)]);
    assert_eq!((t.seg(e), t.seg(f), t.seg(next(e))), (0, 0, NONE));
    // Just across the edge's midpoint, seen from the triangle on its left (that of a→b).
    let (pa, pb) = (t.p(a), t.p(b));
    let mid = [0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])];
    let right = [1e-7 * (pb[1] - pa[1]), 1e-7 * (pa[0] - pb[0])];
    let beyond = [mid[0] + right[0], mid[1] + right[1]];
    assert_eq!(t.walk(e / 3, beyond, false), Located::Blocked(e));
    assert_eq!(t.walk(e / 3, beyond, true), Located::In(f / 3));
    // A cavity on one side never takes the other side's triangle, though its circumcircle
    // contains the point.
    let before = [mid[0] - right[0], mid[1] - right[1]];
    let [x, y, z] = t.corners(f / 3);
    assert!(in_circle(t.p(x), t.p(y), t.p(z), before));
    let mut cav = Cavity::new();
    assert!(t.open_cavity(before, &[e / 3], NONE, &mut cav));
    assert!(!cav.triangles.contains(&(f / 3)) && cav.boundary.contains(&e));
    let v = t.push_point(before);
    t.commit_cavity(v, &mut cav);
    t.sanity_check().unwrap();
    let e = t.find_edge(a, b).expect("the fixed edge stays");
    assert_eq!((fixed(&t).len(), t.seg(e)), (2, 0));
    // Splitting it: the cavity crosses the one edge it may, and the halves are fixed anew.
    let f = t.twin(e);
    assert!(t.open_cavity(mid, &[e / 3, f / 3], e, &mut cav));
    let m = t.push_point(mid);
    t.commit_cavity(m, &mut cav);
    assert!(fixed(&t).is_empty());
    t.subsegs.push(Subsegment { a: m, b, curve: 0, ta: 0.5, tb: 1.0 });
    for (w, s) in [(a, 0), (b, 1)] {
        let h = t.fan_edge_to(m, w).unwrap();
        t.fix(h, s);
        assert_eq!((t.seg(h), t.seg(t.twin(h)), t.is_fixed(t.twin(h))), (s, s, true));
    }
    assert_eq!(fixed(&t).len(), 4);
    t.sanity_check().unwrap();
}

#[test]
fn non_delaunay_edges_near_are_the_unfixed_inner_edges_of_quads_with_a_marked_vertex_that_fail_incircle() {
    let mut t = random_triangulation(600, 3);
    // A few fixed edges, the triangles of every third slot inside.
    for v in (10..t.pts.len() as u32).step_by(53) {
        let e = t.vert_edge[v as usize];
        if t.twin(e) != NONE {
            let s = t.subsegs.len() as u32;
            t.subsegs.push(Subsegment { a: v, b: t.tri[next(e) as usize], curve: 0, ta: 0.0, tb: 1.0 });
            t.fix(e, s);
        }
    }
    for (i, inside) in t.inside.iter_mut().enumerate() {
        *inside = i % 3 != 0;
    }
    // Every fifth vertex moved a third of the way to a neighbour, as a smoothing move would,
    // so that some edges around it stop being Delaunay; every seventh marked.
    for v in (3..t.pts.len() as u32).step_by(5) {
        let w = t.tri[next(t.vert_edge[v as usize]) as usize];
        let (p, q) = (t.pts[v as usize], t.pts[w as usize]);
        t.pts[v as usize] = [p[0] + (q[0] - p[0]) / 3.0, p[1] + (q[1] - p[1]) / 3.0];
    }
    let marked: Vec<bool> = (0..t.pts.len()).map(|v| v % 7 == 0 || v % 5 == 3).collect();
    let mut got = Vec::new();
    t.non_delaunay_edges_near(&marked, &mut got);
    // The same edges, in the same order, by the accessors one halfedge at a time.
    let (mut expected, mut candidates) = (Vec::new(), 0);
    for tr in 0..t.slots() as u32 {
        if !t.alive(tr) || !t.inside[tr as usize] {
            continue;
        }
        let [a, b, c] = t.corners(tr);
        let own = [a, b, c].iter().any(|&v| marked[v as usize]);
        for e in 3 * tr..3 * tr + 3 {
            let f = t.twin(e);
            if f != NONE && e < f && !t.is_fixed(e) && (own || marked[t.tri[prev(f) as usize] as usize]) {
                candidates += 1;
                if in_circle(t.p(a), t.p(b), t.p(c), t.p(t.tri[prev(f) as usize])) {
                    expected.push(e);
                }
            }
        }
    }
    assert!(expected.len() > 20 && expected.len() < candidates, "{} of {candidates}", expected.len());
    assert!((0..t.slots() as u32 * 3).any(|e| t.is_fixed(e)));
    assert_eq!(got, expected);
}
