//! Property tests of the generator, seeded so every run sees the same cases:
//! - legal domains by construction (star-shaped polygons with straight, circular and Bézier holes,
//!   random graded spacings and options) must mesh: `Mesh::validate` passes, the area is the
//!   polygons' (exactly, for straight sides) or the curves' (to the chordal error), the node cap
//!   holds; the only acceptable error is `TOO_LARGE`;
//! - arbitrary polygons on a small grid (crossing, touching, repeated vertices) give such a mesh
//!   or a typed error that is not `INTERNAL`.
//!
//! A panic anywhere is caught and reported with the case that caused it. Case counts are kept
//! small so the suite stays well under a minute; `PROPTEST_CASES` raises them.
#![cfg(not(target_arch = "wasm32"))]

use p2mesh::{mesh, Curve, Domain, Loop, Mesh, Options, Segment};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::f64::consts::{PI, TAU};
use std::panic::{catch_unwind, AssertUnwindSafe};

const MAX_NODES: u32 = 20_000;

fn seg(curve: Curve, marker: i32, h_start: f64, h_end: f64) -> Segment {
    Segment::new(curve, marker, h_start, h_end)
}

fn runner(default_cases: u32, seed: u8) -> TestRunner {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default_cases);
    let config = Config { cases, failure_persistence: None, max_shrink_iters: 200, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]))
}

/// Shoelace area about the first vertex.
fn shoelace(p: &[[f64; 2]]) -> f64 {
    let o = p[0];
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            0.5 * ((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
        })
        .sum()
}

/// A closed polygon loop with spacing graded from `h0` at each vertex to `h1` at the next.
fn polygon(pts: &[[f64; 2]], h0: f64, h1: f64, marker: i32) -> Loop {
    let n = pts.len();
    Loop {
        segments: (0..n)
            .map(|i| seg(Curve::Line { a: pts[i], b: pts[(i + 1) % n] }, marker, h0, h1))
            .collect(),
    }
}

/// A star-shaped polygon around `c`: angular gaps with weights in [1, 2] (so no gap exceeds
/// 120° for 5 or more vertices) and radii in [r_min, r_max].
fn star(c: [f64; 2], gaps: &[f64], radii: &[f64], phase: f64) -> Vec<[f64; 2]> {
    let total: f64 = gaps.iter().sum();
    let mut th = phase;
    gaps.iter()
        .zip(radii)
        .map(|(g, r)| {
            let p = [c[0] + r * th.cos(), c[1] + r * th.sin()];
            th += TAU * g / total;
            p
        })
        .collect()
}

/// One hole in a slot: its loop and its exact area.
#[derive(Clone, Debug)]
enum Hole {
    Polygon {
        gaps: Vec<f64>,
        radii: Vec<f64>,
    },
    Circle {
        r: f64,
        split: f64,
    },
    /// Four quadratic Béziers through the points of a diamond, control points at the corners of
    /// the square around it, the square rotated by `phi`.
    Blob {
        r: f64,
        phi: f64,
    },
}

/// Hole centres: pairwise 0.2 apart, within 0.12 of the origin, so holes of radius ≤ 0.08 stay
/// apart and inside the disk of radius 0.25 that every outer star contains.
const SLOTS: [[f64; 2]; 3] = [[-0.1, -0.03], [0.1, -0.03], [0.0, 0.12]];

fn hole_loop(hole: &Hole, c: [f64; 2], h: f64, marker: i32) -> (Loop, f64, bool) {
    match hole {
        Hole::Polygon { gaps, radii } => {
            let p = star(c, gaps, radii, 0.3);
            let a = shoelace(&p).abs();
            (polygon(&p, h, h, marker), a, true)
        }
        Hole::Circle { r, split } => {
            let arc = |th0: f64, dth: f64| {
                seg(
                    Curve::Arc { center: c, rx: *r, ry: *r, phi: 0.0, theta0: th0, dtheta: dth },
                    marker,
                    h,
                    h,
                )
            };
            (
                Loop { segments: vec![arc(0.0, split * TAU), arc(split * TAU, (1.0 - split) * TAU)] },
                PI * r * r,
                false,
            )
        }
        Hole::Blob { r, phi } => {
            let at = |k: f64, s: f64| {
                let th = phi + k * PI / 4.0;
                [c[0] + s * r * th.cos(), c[1] + s * r * th.sin()]
            };
            let corner = |k: usize| at(2.0 * (k % 4) as f64, 1.0);
            let segments = (0..4)
                .map(|k| {
                    let p = [corner(k), at(2.0 * k as f64 + 1.0, 2f64.sqrt()), corner(k + 1)];
                    seg(Curve::Quad { p }, marker, h, h)
                })
                .collect();
            // Each piece: the triangle (centre, p0, p2) of area r²/2 plus 2/3 of the triangle
            // (p0, p1, p2), also r²/2; four pieces make 10 r² / 3.
            let area = 10.0 / 3.0 * r * r;
            (Loop { segments }, area, false)
        }
    }
}

#[derive(Clone, Debug)]
struct Legal {
    gaps: Vec<f64>,
    radii: Vec<f64>,
    phase: f64,
    holes: Vec<Option<Hole>>,
    h_outer: (f64, f64),
    h_holes: f64,
    min_angle: f64,
    smooth: u32,
}

fn hole_strategy() -> impl Strategy<Value = Option<Hole>> {
    prop_oneof![
        2 => Just(None),
        2 => (5usize..=9).prop_flat_map(|n| {
            (proptest::collection::vec(1.0..2.0f64, n), proptest::collection::vec(0.04..0.08f64, n))
                .prop_map(|(gaps, radii)| Some(Hole::Polygon { gaps, radii }))
        }),
        1 => (0.02..0.08f64, 0.1..0.9f64).prop_map(|(r, split)| Some(Hole::Circle { r, split })),
        1 => (0.02..0.055f64, 0.0..TAU).prop_map(|(r, phi)| Some(Hole::Blob { r, phi })),
    ]
}

fn legal_strategy() -> impl Strategy<Value = Legal> {
    (5usize..=16)
        .prop_flat_map(|n| {
            (
                proptest::collection::vec(1.0..2.0f64, n),
                proptest::collection::vec(0.5..1.0f64, n),
                0.0..TAU,
                proptest::collection::vec(hole_strategy(), 3),
                (-3.5..-1.2f64, -3.5..-1.2f64),
                -4.0..-2.5f64,
                prop_oneof![Just(0.0), 5.0..33.0f64],
                0u32..4,
            )
        })
        .prop_map(|(gaps, radii, phase, holes, (a, b), hh, min_angle, smooth)| Legal {
            gaps,
            radii,
            phase,
            holes,
            h_outer: (a.exp(), b.exp()),
            h_holes: hh.exp(),
            min_angle,
            smooth,
        })
}

/// Runs `f` and turns a panic into a test failure that names the case.
fn no_panic<T>(what: &dyn std::fmt::Debug, f: impl FnOnce() -> T) -> Result<T, TestCaseError> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|e| {
        let msg = e
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        TestCaseError::fail(format!("panic: {msg}\ncase: {what:?}"))
    })
}

fn check_mesh(m: &Mesh, options: &Options) -> Result<(), TestCaseError> {
    m.validate().map_err(|e| TestCaseError::fail(format!("validate: {e}")))?;
    prop_assert!(m.node_count() <= options.max_nodes as usize, "{} nodes", m.node_count());
    prop_assert!(m.element_count() > 0);
    Ok(())
}

#[test]
fn legal_domains_mesh_validly_with_their_area() {
    let mut runner = runner(40, 7);
    let result = runner.run(&legal_strategy(), |case| {
        let outer = star([0.0, 0.0], &case.gaps, &case.radii, case.phase);
        let mut exact = shoelace(&outer).abs();
        let mut curved_area = 0.0;
        let mut loops = vec![polygon(&outer, case.h_outer.0, case.h_outer.1, 1)];
        for (k, hole) in case.holes.iter().enumerate() {
            let Some(hole) = hole else { continue };
            let (l, a, straight) = hole_loop(hole, SLOTS[k], case.h_holes, 2 + k as i32);
            loops.push(l);
            exact -= a;
            if !straight {
                curved_area += a;
            }
        }
        let domain = Domain { loops, ..Default::default() };
        let options = Options::default()
            .with_min_angle(case.min_angle)
            .with_smooth(case.smooth)
            .with_max_nodes(MAX_NODES);
        let r = no_panic(&case, || mesh(&domain, &options))?;
        match r {
            Ok(m) => {
                check_mesh(&m, &options)?;
                // Chords cut inside the convex curved holes: the mesh is larger, by at most 15 % of
                // their area (8 chords to a circle leave 10 % out), never smaller.
                let got = m.linear_area();
                let tol = 1e-12 + 1e-9 * exact;
                prop_assert!(
                    got >= exact - tol && got <= exact + 0.15 * curved_area + tol,
                    "area {got}, exact {exact} (curved holes {curved_area})"
                );
                let q = no_panic(&case, || p2mesh::to_quadratic(&m))?;
                if let Ok(q) = q {
                    q.validate().map_err(|e| TestCaseError::fail(format!("6-node: {e}")))?;
                }
            }
            Err(e) => prop_assert_eq!(e.code(), "TOO_LARGE", "{}", e),
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// Arbitrary polygons on a 9 × 9 grid, scaled and shifted: crossings, touching loops, repeated
/// and collinear vertices are frequent.
#[test]
fn arbitrary_grid_polygons_mesh_or_fail_typed() {
    let strategy = (
        proptest::collection::vec(proptest::collection::vec((0u8..9, 0u8..9), 3..9), 1..4),
        prop_oneof![Just(1.0), Just(1e-6), Just(1e8)],
        prop_oneof![Just(0.0), Just(1e9)],
        -2.5..0.5f64,
        prop_oneof![Just(0.0), Just(20.0), Just(30.0)],
    );
    let mut runner = runner(120, 11);
    let result = runner.run(&strategy, |(polys, scale, offset, lh, min_angle)| {
        let pts: Vec<Vec<[f64; 2]>> = polys
            .iter()
            .map(|p| {
                p.iter().map(|&(x, y)| [(x as f64 + offset) * scale, (y as f64 + offset) * scale]).collect()
            })
            .collect();
        let h = lh.exp() * scale;
        let domain =
            Domain { loops: pts.iter().map(|p| polygon(p, h, h, 1)).collect(), ..Default::default() };
        let options = Options::default().with_min_angle(min_angle).with_max_nodes(MAX_NODES);
        let case = (&pts, h, min_angle);
        match no_panic(&case, || mesh(&domain, &options))? {
            Ok(m) => {
                check_mesh(&m, &options)?;
                // Accepted loops do not cross, so even–odd nesting of first vertices is exact.
                let mut exact = 0.0;
                for (i, p) in pts.iter().enumerate() {
                    let depth = pts.iter().enumerate().filter(|&(j, q)| j != i && inside(q, p[0])).count();
                    let a = shoelace(p).abs();
                    exact += if depth % 2 == 0 { a } else { -a };
                }
                let got = m.linear_area();
                prop_assert!(
                    (got - exact).abs() <= 1e-9 * 81.0 * scale * scale,
                    "area {got}, polygons {exact}"
                );
            }
            Err(e) => prop_assert_ne!(e.code(), "INTERNAL", "{}", e),
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

fn inside(poly: &[[f64; 2]], q: [f64; 2]) -> bool {
    let mut c = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a[1] > q[1]) != (b[1] > q[1]) && q[0] < a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) {
            c = !c;
        }
    }
    c
}
