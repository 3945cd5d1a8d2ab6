mod common;

use common::{circle, polygon};
use p2mesh::{mesh, Domain, Options};

/// A 4 × 4 plate with a circular hole of radius 1, finer on the hole.
fn plate() -> Domain {
    Domain {
        loops: vec![
            polygon(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]], 0.2, 1),
            circle([2.0, 2.0], 1.0, 0.05, 7),
        ],
        ..Default::default()
    }
}

#[test]
fn square_meshes_and_validates() {
    let d = Domain {
        loops: vec![polygon(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.1, 1)],
        ..Default::default()
    };
    let m = mesh(&d, &Options::default()).unwrap();
    m.validate().unwrap();
    eprintln!("square: {} nodes {} elements, report {:?}", m.node_count(), m.element_count(), m.report);
    assert!((m.linear_area() - 1.0).abs() < 1e-12);
}

#[test]
fn plate_with_hole() {
    let d = plate();
    let m = mesh(&d, &Options::default()).unwrap();
    m.validate().unwrap();
    eprintln!("plate: {} nodes {} elements, report {:?}", m.node_count(), m.element_count(), m.report);
    let exact = 16.0 - std::f64::consts::PI;
    assert!((m.linear_area() - exact).abs() < 0.01, "{}", m.linear_area());
}

#[test]
fn quality_bound_met_on_plate() {
    let d = plate();
    let m = mesh(&d, &Options::default().with_smooth(0)).unwrap();
    let worst = min_angle(&m);
    eprintln!("worst {worst} unresolved {}", m.report.unresolved.len());
    assert!(worst >= 25.0 - 1e-9);
}

#[test]
fn scaled_and_shifted() {
    for &s in &[1e-9, 1e-3, 1.0, 1e3, 1e9] {
        for &off in &[0.0, 1e6, -3e7] {
            let pts: Vec<[f64; 2]> = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]
                .iter()
                .map(|p| [p[0] * s + off * s, p[1] * s + off * s])
                .collect();
            let d = Domain { loops: vec![polygon(&pts, 0.1 * s, 1)], ..Default::default() };
            let m = mesh(&d, &Options::default()).unwrap_or_else(|e| panic!("s={s} off={off}: {e}"));
            m.validate().unwrap();
            let exact: f64 = (0..pts.len())
                .map(|i| {
                    let (o, a, b) = (pts[0], pts[i], pts[(i + 1) % pts.len()]);
                    0.5 * ((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
                })
                .sum();
            let rel = (m.linear_area() - exact).abs() / exact;
            assert!(rel < 1e-9, "s={s} off={off} area rel err {rel}");
            assert!(min_angle(&m) >= 25.0 - 1e-6, "s={s} off={off}: {}", min_angle(&m));
            eprintln!("s={s} off={off}: {} elems", m.element_count());
        }
    }
}

#[test]
fn comb_and_sharp_notches() {
    // A comb with narrow slots plus a 5° notch.
    let mut pts = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 3.0]];
    for k in (0..5).rev() {
        let x = 1.0 + 2.0 * k as f64;
        pts.push([x + 0.9, 3.0]);
        pts.push([x + 0.9, 1.0]);
        pts.push([x + 0.8, 1.0]);
        pts.push([x + 0.8, 3.0]);
    }
    pts.push([0.5, 3.0]);
    pts.push([0.3, 1.5]);
    pts.push([0.3 - 1.3 * (5f64.to_radians()).tan(), 3.0]);
    pts.push([0.0, 3.0]);
    let d = Domain { loops: vec![polygon(&pts, 0.3, 1)], ..Default::default() };
    let m = mesh(&d, &Options::default()).unwrap();
    m.validate().unwrap();
    eprintln!(
        "comb: {} elems, min angle {}, report {:?}",
        m.element_count(),
        min_angle(&m),
        m.report.refinement_complete
    );
}

#[test]
fn random_polygons() {
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64) / ((1u64 << 53) as f64)
    };
    for case in 0..200 {
        let n = 3 + (rnd() * 20.0) as usize;
        // star-shaped polygon: sorted angles, random radii
        // Angles jittered around an even spread: every gap below π, so the star is simple.
        let angs: Vec<f64> =
            (0..n).map(|k| (k as f64 + 0.9 * rnd()) * std::f64::consts::TAU / n as f64).collect();
        let pts: Vec<[f64; 2]> = angs
            .iter()
            .map(|&a| {
                let r = 0.2 + rnd();
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let h = 0.02 + rnd() * 0.3;
        let d = Domain { loops: vec![polygon(&pts, h, 1)], ..Default::default() };
        match mesh(&d, &Options::default()) {
            Ok(m) => m.validate().unwrap_or_else(|e| panic!("case {case}: {e}")),
            Err(e) => panic!("case {case}: error {e} {pts:?} h={h}"),
        }
    }
}

fn square(h: f64) -> Domain {
    Domain {
        loops: vec![polygon(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], h, 1)],
        ..Default::default()
    }
}

#[test]
fn halving_h_about_quadruples_the_element_count() {
    for h in [0.1, 0.05, 0.02] {
        let a = mesh(&square(h), &Options::default()).unwrap().element_count() as f64;
        let b = mesh(&square(h / 2.0), &Options::default()).unwrap().element_count() as f64;
        let r = b / a;
        assert!((3.0..=5.0).contains(&r), "h={h}: ratio {r}");
    }
}

#[test]
fn meshes_large_enough_to_be_renumbered_stay_valid() {
    // Above 2^15 triangle slots the generator renumbers nodes and slots spatially after density
    // insertion (debug builds check the triangulation after that stage too).
    for order in [1, 2] {
        let m = mesh(&square(0.008), &Options { order, ..Options::default() }).unwrap();
        m.validate().unwrap();
        assert!(m.element_count() > 40_000, "{} elements", m.element_count());
        let area: f64 = (0..m.element_count())
            .map(|e| {
                let v = m.element(e);
                let (a, b, c) = (m.point(v[0]), m.point(v[1]), m.point(v[2]));
                0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
            })
            .sum();
        assert!((area - 1.0).abs() < 1e-9, "area {area}");
        assert!(min_angle(&m) >= 25.0 - 1e-9, "min angle {}", min_angle(&m));
    }
}

#[test]
fn report_lists_exactly_the_elements_left_below_the_angle_bound() {
    // A 8.5° wedge: the elements in its tip cannot reach 25°. Without smoothing the output is
    // refinement's own triangulation, so the report's list must match the mesh.
    let d = Domain {
        loops: vec![polygon(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.15]], 0.02, 1)],
        ..Default::default()
    };
    let m = mesh(&d, &Options::default().with_smooth(0).with_renumber(p2mesh::Method::None)).unwrap();
    let left = &m.report.unresolved;
    assert!(!left.is_empty() && left.len() < 1000, "{} unresolved", left.len());
    let near = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).abs() + (p[1] - q[1]).abs() < 1e-12;
    let mut listed = 0;
    for e in 0..m.element_count() {
        let v = m.element(e);
        let (a, b, c) = (m.point(v[0]), m.point(v[1]), m.point(v[2]));
        let angle = p2mesh::triangle_angles(a, b, c).into_iter().fold(f64::INFINITY, f64::min);
        let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let is_listed = left.iter().any(|&p| near(p, centroid));
        if angle < 25.0 - 1e-6 {
            assert!(is_listed, "element {e} ({angle}°) not reported");
        }
        if is_listed {
            assert!(angle < 25.0 + 1e-6, "element {e} ({angle}°) reported");
            listed += 1;
        }
    }
    assert_eq!(listed, left.len());
}

#[test]
fn edges_near_a_density_point_follow_its_spacing() {
    let mut d = square(0.1);
    d.sizes.push(p2mesh::SizePoint { at: [0.5, 0.5], h: 0.01 });
    let m = mesh(&d, &Options::default()).unwrap();
    m.validate().unwrap();
    // Edges with an end within h of the density point.
    let mut lens = vec![];
    for e in 0..m.element_count() {
        let v = m.element(e);
        for k in 0..3 {
            let (a, b) = (m.point(v[k]), m.point(v[(k + 1) % 3]));
            let near = |p: [f64; 2]| ((p[0] - 0.5).powi(2) + (p[1] - 0.5).powi(2)).sqrt() <= 0.01;
            if near(a) || near(b) {
                lens.push(((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt());
            }
        }
    }
    assert!(lens.len() >= 6, "only {} edges near the point", lens.len());
    let mean = lens.iter().sum::<f64>() / lens.len() as f64;
    eprintln!("{lens:?}");
    assert!(mean > 0.01 / 1.5 && mean < 0.01 * 1.5, "mean edge near the density point {mean}");
}

#[test]
fn identical_input_gives_identical_bytes() {
    let d = plate();
    let a = mesh(&d, &Options::default()).unwrap();
    let b = mesh(&d, &Options::default()).unwrap();
    let bits = |m: &p2mesh::Mesh| m.coords.iter().map(|c| c.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a.elements, b.elements);
    assert_eq!(a.neighbors, b.neighbors);
}

/// Smallest angle of the mesh in degrees.
fn min_angle(m: &p2mesh::Mesh) -> f64 {
    p2mesh::quality_stats(m).min_angle
}

#[test]
fn density_insertion_tile_by_tile_leaves_no_seams() {
    // Past 32 768 expected nodes of a uniform spacing, density insertion refines the domain tile
    // by tile (square tiles along a Hilbert curve; here 4 × 4 of them, so their sides lie on the
    // 16 × 16 cells' lines below). A seam would show as cells whose edges are shorter or longer
    // than the others', or that hold more or fewer nodes.
    let h = 0.005;
    let m = mesh(&square(h), &Options::default().with_renumber(p2mesh::Method::None)).unwrap();
    assert_eq!(m.report.density_tiles, 16);
    m.validate().unwrap();
    assert!((m.linear_area() - 1.0).abs() < 1e-9, "area {}", m.linear_area());
    assert!(min_angle(&m) >= 25.0 - 1e-9, "min angle {}", min_angle(&m));
    const CELLS: usize = 16;
    let cell = |p: [f64; 2]| {
        let k = |x: f64| ((x * CELLS as f64) as usize).min(CELLS - 1);
        k(p[0]) * CELLS + k(p[1])
    };
    let (mut length, mut edges, mut nodes) =
        (vec![0.0; CELLS * CELLS], vec![0u32; CELLS * CELLS], vec![0u32; CELLS * CELLS]);
    for e in 0..m.element_count() {
        let v = m.element(e);
        for k in 0..3 {
            let (a, b) = (m.point(v[k]), m.point(v[(k + 1) % 3]));
            let c = cell([0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]);
            length[c] += ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
            edges[c] += 1;
        }
    }
    for n in 0..m.node_count() {
        nodes[cell(m.point(n as u32))] += 1;
    }
    // (The outer ring of cells holds the boundary's edges, of the boundary's own spacing.)
    let interior: Vec<usize> = (0..CELLS * CELLS)
        .filter(|c| (1..CELLS - 1).contains(&(c / CELLS)) && (1..CELLS - 1).contains(&(c % CELLS)))
        .collect();
    let mean_edge = interior.iter().map(|&c| length[c]).sum::<f64>()
        / interior.iter().map(|&c| edges[c] as f64).sum::<f64>();
    let mean_nodes = interior.iter().map(|&c| nodes[c] as f64).sum::<f64>() / interior.len() as f64;
    let (mut worst_length, mut worst_nodes) = (0.0f64, 0.0f64);
    for &c in &interior {
        worst_length = worst_length.max((length[c] / edges[c] as f64 / mean_edge - 1.0).abs());
        worst_nodes = worst_nodes.max((nodes[c] as f64 / mean_nodes - 1.0).abs());
    }
    // (The generator's edges average about 0.93 h. Without tiles the worst interior cells are
    // 3 % and 7 % off.)
    assert!((mean_edge / h - 0.93).abs() < 0.03, "mean edge {mean_edge}");
    assert!(worst_length < 0.06, "a cell's mean edge is {worst_length:.3} off the mean");
    assert!(worst_nodes < 0.12, "a cell's node count is {worst_nodes:.3} off the mean");
}

#[test]
fn graded_and_small_meshes_are_refined_as_one_domain() {
    // A density point makes the spacing vary: the spacing new nodes inherit would then depend on
    // the order of the tiles, so the whole domain goes generation by generation.
    let mut d = square(0.005);
    d.sizes.push(p2mesh::SizePoint { at: [0.5, 0.5], h: 0.002 });
    let m = mesh(&d, &Options::default().with_renumber(p2mesh::Method::None)).unwrap();
    m.validate().unwrap();
    assert!(m.node_count() > 40_000, "{} nodes", m.node_count());
    assert_eq!(m.report.density_tiles, 0);
    // Too small for tiles to pay.
    assert_eq!(mesh(&square(0.01), &Options::default()).unwrap().report.density_tiles, 0);
}
