//! Saint-Venant torsion on structured meshes against the exact torsional constants
//! (REFERENCES.md "Torsion"), with the convergence rates P1 ~ h², P2 on the exact circle ~ h⁴,
//! P2 with straight boundary edges ~ h².
#![allow(clippy::needless_range_loop)]

mod fem_meshes;

use fem_meshes::{disk, rectangle, renumber, slope, sweep_order, triangle};
use p2mesh::solver::{torsion, TorsionResult};
use p2mesh::{to_quadratic, Mesh};
use std::f64::consts::PI;

const DISK_J: f64 = PI / 2.0;
const SQUARE_J: f64 = 0.14057701496;
const RECT_2X1_J: f64 = 0.45736335;

/// Torsion after a sweep renumbering, so the P2 mid-nodes (appended last) do not blow up the
/// profile.
fn solve(mesh: &Mesh) -> (Mesh, TorsionResult) {
    let m = renumber(mesh, &sweep_order(mesh));
    let t = torsion(&m).expect("torsion solves");
    (m, t)
}

fn p2(m: Mesh) -> Mesh {
    to_quadratic(&m).expect("6-node mesh")
}

/// Signed errors J_h − J on the disk for h = 1/5, 1/10, 1/20.
fn disk_errors(order: u8, exact: bool) -> (Vec<f64>, Vec<f64>) {
    let mut h = Vec::new();
    let mut err = Vec::new();
    for n in [5u32, 10, 20] {
        let m = disk(n, exact);
        let m = if order == 2 { p2(m) } else { m };
        h.push(1.0 / n as f64);
        err.push(solve(&m).1.j - DISK_J);
    }
    (h, err)
}

fn abs(v: &[f64]) -> Vec<f64> {
    v.iter().map(|e| e.abs()).collect()
}

#[test]
fn disk_p1_error_falls_like_h2() {
    let (h, err) = disk_errors(1, true);
    let s = slope(&h, &abs(&err));
    assert!((1.8..2.3).contains(&s), "P1 slope {s}, errors {err:?}");
    // The inscribed polygon and the Galerkin energy bound both put J_h below J.
    assert!(err.iter().all(|&e| e < 0.0), "{err:?}");
    for (h, e) in h.iter().zip(&err) {
        assert!(e.abs() < 1.5 * h * h, "h {h}: error {e}");
    }
}

#[test]
fn disk_p2_on_the_circle_falls_like_h4() {
    let (h, err) = disk_errors(2, true);
    let s = slope(&h, &abs(&err));
    assert!(s > 3.5, "P2 curved slope {s}, errors {err:?}");
    assert!(err[1].abs() < 1e-6, "h = 0.1: error {}", err[1]);
    assert!(err[2].abs() < 1e-7, "h = 0.05: error {} (reference: about 5e-8)", err[2]);
}

#[test]
fn disk_p2_with_straight_boundary_edges_is_no_better_than_h2() {
    let (h, err) = disk_errors(2, false);
    let s = slope(&h, &abs(&err));
    assert!((1.5..2.6).contains(&s), "P2 straight slope {s}, errors {err:?}");
    let (_, p1) = disk_errors(1, true);
    // The polygonal domain costs O(h²) whatever the element order: same order as P1.
    assert!(err[2].abs() > 0.2 * p1[2].abs(), "{err:?} vs P1 {p1:?}");
    assert!(err.iter().all(|&e| e < 0.0), "{err:?}");
}

#[test]
fn disk_p2_stress_function_is_the_exact_paraboloid() {
    // φ = (1 − r²)/2 is quadratic: on the exact circle P2 is limited only by the geometry.
    let nodal_error = |n: u32| {
        let (m, t) = solve(&p2(disk(n, true)));
        let worst = (0..m.node_count())
            .map(|v| {
                let p = m.point(v as u32);
                (t.phi[v] - 0.5 * (1.0 - p[0] * p[0] - p[1] * p[1])).abs()
            })
            .fold(0.0, f64::max);
        (worst, t)
    };
    let (e5, _) = nodal_error(5);
    let (e10, t) = nodal_error(10);
    let (e20, _) = nodal_error(20);
    let s = slope(&[0.2, 0.1, 0.05], &[e5, e10, e20]);
    assert!(s > 2.7, "nodal error slope {s}: {e5:e} {e10:e} {e20:e}");
    assert!(e10 < 1e-4, "max nodal error {e10} at h = 0.1");
    // |∇φ| = r: the peak shear stress is R = 1, on the boundary.
    assert!((t.max_stress - 1.0).abs() < 1e-3, "max stress {}", t.max_stress);
    let (_, t1) = solve(&disk(10, true));
    assert!((t1.max_stress - 1.0).abs() < 0.1 && t1.max_stress < 1.0, "P1 max stress {}", t1.max_stress);
}

#[test]
fn square_rectangle_and_triangle_converge_to_the_exact_constants() {
    let tri_j = 3f64.sqrt() / 80.0;
    type Build<'a> = &'a dyn Fn(u32) -> Mesh;
    let cases: [(&str, f64, Build); 4] = [
        ("square", SQUARE_J, &|n| rectangle(1.0, 1.0, n, n, false)),
        ("square of side 3", SQUARE_J * 81.0, &|n| rectangle(3.0, 3.0, n, n, true)),
        ("rectangle 2×1", RECT_2X1_J, &|n| rectangle(2.0, 1.0, 2 * n, n, true)),
        ("equilateral triangle", tri_j, &|n| triangle(1.0, n)),
    ];
    for (name, exact, build) in cases {
        let h = [0.25, 0.125, 0.0625];
        let mut e1 = Vec::new();
        let mut e2 = Vec::new();
        for n in [4, 8, 16] {
            e1.push((solve(&build(n)).1.j - exact) / exact);
            e2.push((solve(&p2(build(n))).1.j - exact) / exact);
        }
        // Straight boundaries: both are Galerkin approximations of the same problem, from below.
        assert!(e1.iter().chain(&e2).all(|&e| e < 0.0), "{name}: {e1:?} {e2:?}");
        let s1 = slope(&h, &abs(&e1));
        let s2 = slope(&h, &abs(&e2));
        assert!((1.8..2.3).contains(&s1), "{name}: P1 slope {s1}, {e1:?}");
        // Right-angle corners (r² log r) keep P2 a little under h⁴.
        assert!(s2 > 3.3, "{name}: P2 slope {s2}, {e2:?}");
        assert!(e1[2].abs() < 2e-2, "{name}: P1 relative error {}", e1[2]);
        assert!(e2[2].abs() < 1e-4, "{name}: P2 relative error {}", e2[2]);
    }
}

#[test]
fn square_and_rectangle_peak_stress_match_the_classical_tables() {
    // Timoshenko & Goodier: τ_max = k Gθ b (b the short side), k = 0.675 (square), 0.930 (2×1).
    let (_, sq) = solve(&p2(rectangle(1.0, 1.0, 16, 16, false)));
    assert!((sq.max_stress - 0.675).abs() < 0.005, "square {}", sq.max_stress);
    let (_, re) = solve(&p2(rectangle(2.0, 1.0, 32, 16, false)));
    assert!((re.max_stress - 0.930).abs() < 0.005, "rectangle {}", re.max_stress);
}

/// n + envelope of the node graph (two nodes coupled when they share an element), computed
/// here from scratch.
fn profile_of(m: &Mesh) -> usize {
    let n = m.node_count();
    let mut first: Vec<usize> = (0..n).collect();
    let k = m.nodes_per_element();
    for e in 0..m.element_count() {
        let ids = &m.elements[k * e..k * e + k];
        for &a in ids {
            for &b in ids {
                first[a as usize] = first[a as usize].min(b as usize);
            }
        }
    }
    (0..n).map(|i| i - first[i] + 1).sum()
}

#[test]
fn renumbering_changes_the_storage_not_the_answer() {
    let raw = p2(disk(10, true));
    let n = raw.node_count();
    let good = renumber(&raw, &sweep_order(&raw));
    let reversed = renumber(&good, &(0..n as u32).rev().collect::<Vec<_>>());
    // A scattered order: a multiplicative permutation (gcd(7919, n) = 1).
    assert_eq!(n % 7919, n);
    let scattered = renumber(&good, &(0..n).map(|i| ((i * 7919) % n) as u32).collect::<Vec<_>>());
    let runs: Vec<(&str, TorsionResult, usize)> =
        [("to_quadratic", &raw), ("sweep", &good), ("reversed", &reversed), ("scattered", &scattered)]
            .iter()
            .map(|(name, m)| (*name, torsion(m).unwrap(), profile_of(m)))
            .collect();
    let j0 = runs[1].1.j;
    for (name, t, prof) in &runs {
        assert!((t.j - j0).abs() < 1e-12, "{name}: J {} vs {j0}", t.j);
        assert_eq!(t.profile_storage, *prof, "{name}: storage is the profile");
    }
    let storage: Vec<usize> = runs.iter().map(|r| r.1.profile_storage).collect();
    assert!(storage[0] > 2 * storage[1], "mid-nodes numbered last cost storage: {storage:?}");
    assert!(storage[3] > 5 * storage[1], "a scattered order costs storage: {storage:?}");
    assert_ne!(storage[1], storage[2], "{storage:?}");
}

#[test]
fn bad_meshes_are_errors_not_panics() {
    let code = |m: &Mesh| torsion(m).unwrap_err().code();
    assert_eq!(code(&Mesh::default()), "INVALID_MESH");
    assert_eq!(code(&Mesh { order: 1, ..Default::default() }), "INVALID_MESH", "no elements");
    let mut m = disk(3, true);
    m.elements.swap(3, 4); // clockwise
    assert_eq!(code(&m), "INVALID_MESH");
    let mut m = disk(3, true);
    m.coords[4] = f64::NAN;
    assert_eq!(code(&m), "INVALID_MESH");
    let mut m = disk(3, true);
    m.node_markers.pop();
    assert_eq!(code(&m), "INVALID_MESH");
    // A 6-node element folded by a mid-node dragged across the opposite corner.
    let mut m = p2(disk(3, true));
    let v = m.element(0).to_vec();
    let (a, c) = (m.point(v[0]), m.point(v[2]));
    let k = v[4] as usize; // mid-node of side 1-2, pushed beyond corner 0
    m.coords[2 * k] = 2.0 * a[0] - c[0];
    m.coords[2 * k + 1] = 2.0 * a[1] - c[1];
    assert_eq!(code(&m), "INVALID_MESH");
    // Every node on the boundary: φ = 0, J = 0, not an error.
    let one = rectangle(1.0, 1.0, 1, 1, false);
    let t = torsion(&one).unwrap();
    assert_eq!((t.j, t.max_stress), (0.0, 0.0));
    assert_eq!(t.phi, vec![0.0; 4]);
}
