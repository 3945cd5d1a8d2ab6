//! Properties of [`super::delaunay`]: validity, the exact empty-circle property, degenerate input.

use super::*;
use crate::geometry::{in_circle, orient, Orientation};

/// Seeded xorshift, uniform in [0, 1).
struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random(n: usize, seed: u64) -> Vec<f64> {
    let mut r = Rng(seed);
    (0..2 * n).map(|_| r.f()).collect()
}

fn grid(nx: usize, ny: usize) -> Vec<f64> {
    let mut c = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            c.extend_from_slice(&[i as f64, j as f64]);
        }
    }
    c
}

fn p(c: &[f64], i: u32) -> Point {
    [c[2 * i as usize], c[2 * i as usize + 1]]
}

/// Checks everything a valid Delaunay triangulation of `c` must satisfy; returns the triangle count.
fn check(c: &[f64], d: &Delaunay) -> usize {
    let (t, h, hull) = (&d.triangles, &d.halfedges, &d.hull);
    let n = c.len() / 2;
    assert_eq!(t.len() % 3, 0);
    assert_eq!(t.len(), h.len());
    assert!(t.iter().all(|&v| (v as usize) < n));
    // Distinct points and which id of each is the first.
    let mut ids: Vec<u32> = (0..n as u32).collect();
    ids.sort_by(|&a, &b| p(c, a).partial_cmp(&p(c, b)).unwrap().then(a.cmp(&b)));
    let mut first = vec![false; n];
    for (k, &i) in ids.iter().enumerate() {
        first[i as usize] = k == 0 || p(c, ids[k - 1]) != p(c, i);
    }
    let distinct = first.iter().filter(|&&f| f).count();
    for tri in t.chunks_exact(3) {
        assert_eq!(orient(p(c, tri[0]), p(c, tri[1]), p(c, tri[2])), Orientation::Ccw, "{tri:?}");
    }
    let next = |e: usize| if e % 3 == 2 { e - 2 } else { e + 1 };
    let mut open = 0;
    for e in 0..t.len() {
        if h[e] == NONE {
            open += 1;
            continue;
        }
        let f = h[e] as usize;
        assert_eq!(h[f] as usize, e, "halfedges not symmetric at {e}");
        assert_eq!((t[e], t[next(e)]), (t[next(f)], t[f]), "twin {e} ↔ {f} joins other points");
        // Empty circle, exactly: the apex across is not strictly inside.
        let apex = t[next(next(f))];
        let (a, b, q) = (t[e], t[next(e)], t[next(next(e))]);
        assert!(!in_circle(p(c, a), p(c, b), p(c, q), p(c, apex)), "edge {e} is not Delaunay");
    }
    if t.is_empty() {
        return 0;
    }
    // Every distinct point is used (its first occurrence), no duplicate is.
    let mut used = vec![false; n];
    t.iter().for_each(|&v| used[v as usize] = true);
    assert_eq!(used, first, "used vertices are not the first occurrences of the distinct points");
    // Hull: exactly the open halfedges, in CCW order, convex, every point on its inner side.
    assert_eq!(open, hull.len());
    let m = hull.len();
    let mut hull_edges: Vec<(u32, u32)> =
        (0..t.len()).filter(|&e| h[e] == NONE).map(|e| (t[e], t[next(e)])).collect();
    hull_edges.sort_unstable();
    for i in 0..m {
        let (a, b, q) = (hull[i], hull[(i + 1) % m], hull[(i + 2) % m]);
        assert!(hull_edges.binary_search(&(a, b)).is_ok(), "hull edge {a}→{b} is not open");
        assert_ne!(orient(p(c, a), p(c, b), p(c, q)), Orientation::Cw, "hull not convex at {b}");
    }
    if n <= 3000 {
        for i in 0..m {
            let (a, b) = (hull[i], hull[(i + 1) % m]);
            for v in 0..n as u32 {
                assert_ne!(orient(p(c, a), p(c, b), p(c, v)), Orientation::Cw, "point {v} outside hull");
            }
        }
    }
    // Euler: a triangulation of v points with k on the hull has 2v - 2 - k triangles.
    assert_eq!(t.len() / 3, 2 * distinct - 2 - m);
    t.len() / 3
}

#[test]
fn random_points_are_valid_and_delaunay() {
    for (n, seed) in [(3, 1), (4, 2), (10, 3), (100, 4), (1000, 5), (20_000, 6)] {
        let c = random(n, seed);
        check(&c, &delaunay(&c).unwrap());
    }
}

#[test]
fn cocircular_grids() {
    for (nx, ny) in [(2, 2), (3, 3), (10, 10), (50, 7), (1, 5), (64, 64)] {
        let c = grid(nx, ny);
        let d = delaunay(&c).unwrap();
        let k = check(&c, &d);
        // A grid of squares: two triangles per cell, every grid point on the hull is kept.
        assert_eq!(k, 2 * (nx - 1) * (ny - 1));
    }
    // Points on a circle (all cocircular) plus the centre.
    let mut c = vec![0.0, 0.0];
    for (x, y) in
        [(5.0, 0.0), (3.0, 4.0), (0.0, 5.0), (-3.0, 4.0), (-5.0, 0.0), (-4.0, -3.0), (0.0, -5.0), (4.0, -3.0)]
    {
        c.extend_from_slice(&[x, y]);
    }
    check(&c, &delaunay(&c).unwrap());
    check(&c[2..], &delaunay(&c[2..]).unwrap());
}

#[test]
fn duplicates_are_skipped() {
    let mut c = grid(8, 8);
    let copy = c.clone();
    c.extend_from_slice(&copy);
    c.extend_from_slice(&random(200, 9).iter().map(|v| (v * 7.0).round()).collect::<Vec<_>>());
    let d = delaunay(&c).unwrap();
    assert_eq!(check(&c, &d), 2 * 7 * 7);
    let mut r = random(300, 10);
    let r2 = r.clone();
    r.extend_from_slice(&r2);
    check(&r, &delaunay(&r).unwrap());
}

#[test]
fn collinear_input_gives_a_hull_and_no_triangles() {
    // y = 2x + 1 at exactly representable points, shuffled, with a duplicate.
    let xs = [3.0, -1.0, 0.5, 7.0, 2.0, 0.5, -4.0];
    let c: Vec<f64> = xs.iter().flat_map(|&x| [x, 2.0 * x + 1.0]).collect();
    let d = delaunay(&c).unwrap();
    assert!(d.triangles.is_empty() && d.halfedges.is_empty());
    assert_eq!(d.hull, vec![6, 1, 2, 4, 0, 3]);
    assert_eq!(delaunay(&[1.0, 1.0, 1.0, 1.0]).unwrap().hull, vec![0]);
    assert_eq!(delaunay(&[]).unwrap(), Delaunay::default());
    // Collinear points plus one off the line: a fan, all kept.
    let mut c2 = c.clone();
    c2.extend_from_slice(&[0.0, 10.0]);
    assert_eq!(check(&c2, &delaunay(&c2).unwrap()), 5);
}

#[test]
fn rescaled_inputs_stay_valid() {
    let base = [random(500, 11), grid(12, 9)];
    for c in &base {
        for s in [1e-9, 1e-3, 1.0, 1e3, 1e9] {
            for off in [0.0, 1.0, -1e4] {
                let c2: Vec<f64> = c.iter().map(|v| v * s + off).collect();
                check(&c2, &delaunay(&c2).unwrap());
            }
        }
    }
}

#[test]
fn same_input_same_output() {
    let c = random(5000, 12);
    assert_eq!(delaunay(&c).unwrap(), delaunay(&c).unwrap());
}

#[test]
fn bad_input_is_an_error() {
    assert_eq!(delaunay(&[0.0, 0.0, 1.0]).unwrap_err().code(), "INVALID_DOMAIN");
    let e = delaunay(&[0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0]).unwrap_err();
    assert_eq!(e, Error::NonFinite { loop_index: 0, segment: 2 });
    assert_eq!(delaunay(&[0.0, f64::INFINITY]).unwrap_err().code(), "NON_FINITE");
    assert_eq!(delaunay(&[0.0, 0.0, 1e70, 1.0, 0.0, 1.0]).unwrap_err().code(), "OUT_OF_RANGE");
}

#[test]
fn static_bounds_decide_like_the_exact_predicates() {
    // Points of a box of side `s` at offset `o`, many of them nearly collinear or cocircular
    // (snapped to a coarse lattice and nudged by a few ulps), at scales from underflow-prone to
    // the largest accepted coordinates: the box-wide filter must never disagree with the exact
    // predicates, and must hand the undecided tests on (the lattice has exact zeros).
    let mut r = Rng(99);
    for (s, o) in [(1e-170, 0.0), (1e-9, 3.0), (1.0, 0.0), (1.0, -1e4), (1e9, 0.0), (1e60, -1e60)] {
        let bounds = StaticBounds::of_side(s);
        let mut pt = || {
            let mut q = [(r.f() * 8.0).floor() / 8.0, (r.f() * 8.0).floor() / 8.0];
            if r.f() < 0.5 {
                q[0] = f64::from_bits(q[0].to_bits() + (r.f() * 4.0) as u64);
            }
            [q[0] * s + o, q[1] * s + o]
        };
        for _ in 0..20_000 {
            let (a, b, c, d) = (pt(), pt(), pt(), pt());
            let exact = orient(a, b, c);
            let fast = bounds.orient(a, b, c);
            assert_eq!(fast > 0.0, exact == Orientation::Ccw, "{a:?} {b:?} {c:?}");
            assert_eq!(fast < 0.0, exact == Orientation::Cw, "{a:?} {b:?} {c:?}");
            if exact == Orientation::Ccw {
                assert_eq!(bounds.in_circle(a, b, c, d), in_circle(a, b, c, d), "{a:?} {b:?} {c:?} {d:?}");
            }
        }
    }
    assert_eq!(StaticBounds::of_side(1e-170).in_circle, f64::INFINITY);
}
