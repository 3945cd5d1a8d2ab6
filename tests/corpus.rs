//! The fixture corpus (tests/fixtures/*.json): every shape meshes into a valid mesh whose area is
//! the domain's exact area (to the chord tolerance for curves), meets the angle bound away from
//! small input angles, and does so again scaled from 1e-9 to 1e9 and shifted far from the origin.

use p2mesh::{mesh, Curve, Domain, Mesh, Options, SizePoint};

const FIXTURES: &[&str] = &[
    "square",
    "l-shape",
    "disk",
    "annulus",
    "plate-with-holes",
    "comb-sharp-angles",
    "airfoil-far-field",
    "bezier-relative",
    "paper-fig2-graded",
    "upsetting-cylinder",
];

fn load(name: &str) -> Domain {
    let path = format!("{}/tests/fixtures/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Domain::from_json(&text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn transformed(d: &Domain, s: f64, off: [f64; 2]) -> Domain {
    let p = |q: [f64; 2]| [q[0] * s + off[0], q[1] * s + off[1]];
    let mut out = d.clone();
    for l in &mut out.loops {
        for seg in &mut l.segments {
            seg.h_start *= s;
            seg.h_end *= s;
            seg.curve = match seg.curve {
                Curve::Line { a, b } => Curve::Line { a: p(a), b: p(b) },
                Curve::Arc { center, rx, ry, phi, theta0, dtheta } => {
                    Curve::Arc { center: p(center), rx: rx * s, ry: ry * s, phi, theta0, dtheta }
                }
                Curve::Quad { p: c } => Curve::Quad { p: c.map(p) },
                Curve::Cubic { p: c } => Curve::Cubic { p: c.map(p) },
            };
        }
    }
    for l in &mut out.corners {
        for c in l.iter_mut() {
            *c = p(*c);
        }
    }
    out.sizes = d.sizes.iter().map(|sp| SizePoint { at: p(sp.at), h: sp.h * s }).collect();
    out
}

/// Smallest angle over the elements with no corner at a sharp input corner (< 60°).
fn min_angle_away_from_sharp_corners(m: &Mesh, sharp: &[([f64; 2], f64)]) -> f64 {
    let mut worst = 180.0f64;
    for e in 0..m.element_count() {
        let v = m.element(e);
        let p: Vec<[f64; 2]> = v[..3].iter().map(|&i| m.point(i)).collect();
        if p.iter().any(|q| sharp.iter().any(|(c, r)| (q[0] - c[0]).hypot(q[1] - c[1]) < *r)) {
            continue;
        }
        for k in 0..3 {
            let (a, b, c) = (p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            let (u, w) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
            let cs = (u[0] * w[0] + u[1] * w[1]) / (u[0].hypot(u[1]) * w[0].hypot(w[1]));
            let ang = cs.clamp(-1.0, 1.0).acos().to_degrees();
            if ang < 25.0 - 1e-6 {
                eprintln!("element {e} angle {ang} at {p:?}");
            }
            worst = worst.min(ang);
        }
    }
    worst
}

/// Input corners with an interior angle below 60°, where the bound cannot hold, and how far
/// from them the bound is not asserted: the 5° spike of the comb is narrower than its boundary
/// spacing along most of its length, and refinement leaves elements across it alone once their
/// ends sit at equal distances from the tip.
fn sharp_corners(name: &str) -> Vec<([f64; 2], f64)> {
    match name {
        "comb-sharp-angles" => vec![([0.15, 6.435565], 1.5)],
        "airfoil-far-field" => vec![([1.0, 0.0], 0.3)],
        _ => vec![],
    }
}

#[test]
fn every_fixture_meshes_validly_with_area_and_angles() {
    for name in FIXTURES {
        let d = load(name);
        let exact = d.area();
        for order in [1u8, 2] {
            let m = mesh(&d, &Options::default().with_order(order)).unwrap_or_else(|e| panic!("{name}: {e}"));
            m.validate().unwrap_or_else(|e| panic!("{name} order {order}: {e}"));
            // Chords cut curved boundaries: the polygonal area is within a chord-sagitta band.
            let rel = (m.linear_area() - exact).abs() / exact;
            let straight = d.loops.iter().all(|l| l.segments.iter().all(|s| s.curve.is_line()));
            let tol = if straight { 1e-12 } else { 1e-2 };
            assert!(rel < tol, "{name}: area {} vs exact {exact}", m.linear_area());
            let worst = min_angle_away_from_sharp_corners(&m, &sharp_corners(name));
            assert!(worst >= 25.0 - 1e-6, "{name}: min angle {worst}");
            assert!(m.report.refinement_complete, "{name}: refinement incomplete");
            // The work budget's default leaves 1000 operations per node of the node cap; these
            // meshes need about 6 to 12.
            let per_node = m.report.work as f64 / m.node_count() as f64;
            assert!(
                m.report.work > 0 && per_node < 50.0 && m.report.work < p2mesh::DEFAULT_MAX_WORK / 1000,
                "{name}: work {} for {} nodes",
                m.report.work,
                m.node_count()
            );
        }
    }
}

#[test]
fn every_fixture_survives_scaling_and_shifting() {
    for name in FIXTURES {
        let d = load(name);
        let reference = mesh(&d, &Options::default()).unwrap();
        for (s, off) in [
            (1e-9, [0.0, 0.0]),
            (1e9, [0.0, 0.0]),
            (1.0, [1e7, -3e7]),
            (1e-3, [5e3, 5e3]),
            (1e6, [1e12, 1e12]),
        ] {
            let t = transformed(&d, s, off);
            let m = mesh(&t, &Options::default()).unwrap_or_else(|e| panic!("{name} s={s} off={off:?}: {e}"));
            m.validate().unwrap_or_else(|e| panic!("{name} s={s} off={off:?}: {e}"));
            let ratio = m.element_count() as f64 / reference.element_count() as f64;
            assert!(
                (0.9..1.1).contains(&ratio),
                "{name} s={s} off={off:?}: {} vs {} elements",
                m.element_count(),
                reference.element_count()
            );
            let rel =
                (m.linear_area() - reference.linear_area() * s * s).abs() / (reference.linear_area() * s * s);
            assert!(rel < 1e-6, "{name} s={s} off={off:?}: area rel err {rel}");
        }
    }
}
