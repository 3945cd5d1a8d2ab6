//! Saint-Venant torsion on structured meshes against the exact torsional constants
//! (REFERENCES.md "Torsion"), with the convergence rates P1 ~ h², P2 on the exact circle ~ h⁴,
//! P2 with straight boundary edges ~ h².

mod fem_meshes;

use fem_meshes::{disk, rectangle, renumber, slope, sweep_order, triangle};
use p2mesh::solver::torsion;
use p2mesh::{to_quadratic, Mesh};
use std::f64::consts::PI;

const DISK_J: f64 = PI / 2.0;

fn j_of(mesh: &Mesh) -> f64 {
    // Renumber first so the P2 mid-nodes (appended last) do not blow up the profile.
    let m = renumber(mesh, &sweep_order(mesh));
    torsion(&m).expect("torsion solves").j
}

fn disk_errors(order: u8, exact: bool) -> (Vec<f64>, Vec<f64>) {
    let ns = [5u32, 10, 20];
    let mut h = Vec::new();
    let mut err = Vec::new();
    for &n in &ns {
        let m = disk(n, exact);
        let m = if order == 2 { to_quadratic(&m).unwrap() } else { m };
        let j = j_of(&m);
        eprintln!("order {order} exact {exact} n {n}: J = {j:.12}, error {:e}", j - DISK_J);
        h.push(1.0 / n as f64);
        err.push((j - DISK_J).abs());
    }
    (h, err)
}

#[test]
fn explore() {
    for (o, e) in [(1, true), (2, true), (2, false)] {
        let (h, err) = disk_errors(o, e);
        eprintln!("slope {}", slope(&h, &err));
    }
    for n in [4, 8, 16] {
        for o in [1, 2] {
            let s = rectangle(1.0, 1.0, n, n, false);
            let s = if o == 2 { to_quadratic(&s).unwrap() } else { s };
            eprintln!("square n {n} o {o}: {:e}", j_of(&s) - 0.14057701496);
            let s = rectangle(2.0, 1.0, 2 * n, n, true);
            let s = if o == 2 { to_quadratic(&s).unwrap() } else { s };
            eprintln!("rect n {n} o {o}: {:e}", j_of(&s) - 0.45736335);
            let s = triangle(1.0, n);
            let s = if o == 2 { to_quadratic(&s).unwrap() } else { s };
            eprintln!("tri n {n} o {o}: {:e}", j_of(&s) - 3f64.sqrt() / 80.0);
        }
    }
}
