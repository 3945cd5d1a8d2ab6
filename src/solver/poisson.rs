//! −Δu = f with u = 0 on the boundary, on P1 (3-node) or isoparametric P2 (6-node) elements.
//!
//! One unknown per node, numbered as the nodes: the skyline profile is the profile of the mesh's
//! node graph (two nodes coupled when they share an element), so
//! [`PoissonSolution::profile_storage`] = n + envelope of the node numbering. Boundary nodes
//! (`node_markers != 0` or listed in `boundary_edges`) and nodes no element uses are fixed at 0:
//! their rows and columns are the identity. Element integrals use the 6-point Gauss rule on the
//! triangle (exact for degree 4), through the quadratic geometry map on 6-node elements, so
//! curved boundary elements are integrated on their curved shape.

use super::skyline::Skyline;
use crate::error::{Error, Result};
use crate::geometry::Point;
use crate::mesh::Mesh;
use crate::quadratic::check_input;

/// The discrete solution and what the solve cost.
#[derive(Clone, Debug, PartialEq)]
pub struct PoissonSolution {
    /// Nodal values, one per node.
    pub u: Vec<f64>,
    /// Stored skyline entries (the profile of the node numbering).
    pub profile_storage: usize,
}

/// The 6-point rule (Strang & Fix / Dunavant degree 4): barycentric points and weights summing
/// to 1 (multiply by the reference area 1/2).
pub(crate) fn gauss6() -> [([f64; 3], f64); 6] {
    const A: f64 = 0.445_948_490_915_964_9;
    const WA: f64 = 0.223_381_589_678_011_5;
    const B: f64 = 0.091_576_213_509_770_74;
    const WB: f64 = 0.109_951_743_655_321_87;
    let (a1, b1) = (1.0 - 2.0 * A, 1.0 - 2.0 * B);
    [
        ([a1, A, A], WA),
        ([A, a1, A], WA),
        ([A, A, a1], WA),
        ([b1, B, B], WB),
        ([B, b1, B], WB),
        ([B, B, b1], WB),
    ]
}

/// Shape functions and their reference derivatives (∂/∂ξ, ∂/∂η with λ1 = ξ, λ2 = η) at the
/// barycentric point `l`, for `k` = 3 or 6 nodes. Returns the number of functions filled.
pub(crate) fn shape(k: usize, l: [f64; 3], n: &mut [f64; 6], dn: &mut [[f64; 2]; 6]) -> usize {
    const DL: [[f64; 2]; 3] = [[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]];
    if k == 3 {
        n[..3].copy_from_slice(&l);
        dn[..3].copy_from_slice(&DL);
        return 3;
    }
    for i in 0..3 {
        n[i] = l[i] * (2.0 * l[i] - 1.0);
        let s = 4.0 * l[i] - 1.0;
        dn[i] = [s * DL[i][0], s * DL[i][1]];
        let j = (i + 1) % 3;
        n[3 + i] = 4.0 * l[i] * l[j];
        dn[3 + i] = [4.0 * (l[i] * DL[j][0] + l[j] * DL[i][0]), 4.0 * (l[i] * DL[j][1] + l[j] * DL[i][1])];
    }
    6
}

/// The geometry map at one point: det J and the physical gradients of the shape functions.
/// Errors when the Jacobian is not positive (a folded or inverted element).
pub(crate) fn physical_gradients(
    p: &[Point],
    dn: &[[f64; 2]; 6],
    grad: &mut [[f64; 2]; 6],
    element: usize,
) -> Result<f64> {
    let mut j = [[0.0; 2]; 2]; // j[r][c] = ∂x_r / ∂ξ_c
    for (a, q) in p.iter().enumerate() {
        for r in 0..2 {
            for c in 0..2 {
                j[r][c] += q[r] * dn[a][c];
            }
        }
    }
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if !(det > 0.0 && det.is_finite()) {
        return Err(Error::InvalidMesh {
            line: 0,
            message: format!(
                "element {element} has a non-positive Jacobian ({}) inside",
                crate::float_text::Sci(det)
            ),
        });
    }
    // ∇N = J⁻ᵀ ∇_ξ N.
    for a in 0..p.len() {
        let (gx, gy) = (dn[a][0], dn[a][1]);
        grad[a] = [(j[1][1] * gx - j[1][0] * gy) / det, (-j[0][1] * gx + j[0][0] * gy) / det];
    }
    Ok(det)
}

/// Fixed nodes: on the boundary (marker or boundary edge) or used by no element.
pub(crate) fn fixed_nodes(mesh: &Mesh) -> Vec<bool> {
    let n = mesh.node_count();
    let mut used = vec![false; n];
    for &v in &mesh.elements {
        used[v as usize] = true;
    }
    let mut fixed: Vec<bool> = (0..n).map(|i| mesh.node_markers[i] != 0 || !used[i]).collect();
    for &v in &mesh.boundary_edges {
        fixed[v as usize] = true;
    }
    fixed
}

/// First row of every skyline column: the smallest node id sharing an element with the node.
pub(crate) fn profile(mesh: &Mesh) -> Vec<usize> {
    let mut first: Vec<usize> = (0..mesh.node_count()).collect();
    for v in mesh.elements.chunks_exact(mesh.nodes_per_element()) {
        let m = v.iter().copied().min().unwrap_or(0) as usize;
        for &a in v {
            let f = &mut first[a as usize];
            *f = (*f).min(m);
        }
    }
    first
}

/// Checks that `mesh` can be solved on: valid, with at least one element.
pub(crate) fn check_solvable(mesh: &Mesh) -> Result<()> {
    check_input(mesh)?;
    if mesh.element_count() == 0 {
        return Err(Error::InvalidMesh { line: 0, message: "the mesh has no elements".into() });
    }
    Ok(())
}

/// Solves −Δu = f, u = 0 on the boundary (see the module doc). Errors: [`Error::InvalidMesh`]
/// for an empty or invalid mesh or a folded curved element, [`Error::TooLarge`] when the skyline
/// does not fit.
pub fn poisson(mesh: &Mesh, f: &dyn Fn(Point) -> f64) -> Result<PoissonSolution> {
    check_solvable(mesh)?;
    let n = mesh.node_count();
    let k = mesh.nodes_per_element();
    let fixed = fixed_nodes(mesh);
    let mut a = Skyline::new(&profile(mesh))?;
    let mut rhs = vec![0.0; n];
    let rule = gauss6();
    let (mut sn, mut dn, mut grad) = ([0.0; 6], [[0.0; 2]; 6], [[0.0; 2]; 6]);
    for e in 0..mesh.element_count() {
        let ids = mesh.element(e);
        let p: Vec<Point> = ids.iter().map(|&v| mesh.point(v)).collect();
        let mut ke = [[0.0; 6]; 6];
        let mut fe = [0.0; 6];
        for &(l, w) in &rule {
            shape(k, l, &mut sn, &mut dn);
            let det = physical_gradients(&p, &dn, &mut grad, e)?;
            let dw = 0.5 * w * det;
            let mut x = [0.0; 2];
            for b in 0..k {
                x[0] += sn[b] * p[b][0];
                x[1] += sn[b] * p[b][1];
            }
            let fx = f(x);
            for r in 0..k {
                fe[r] += dw * fx * sn[r];
                for c in r..k {
                    ke[r][c] += dw * (grad[r][0] * grad[c][0] + grad[r][1] * grad[c][1]);
                }
            }
        }
        for r in 0..k {
            let gr = ids[r] as usize;
            if fixed[gr] {
                continue;
            }
            rhs[gr] += fe[r];
            for c in r..k {
                let gc = ids[c] as usize;
                if !fixed[gc] {
                    a.add(gr, gc, ke[r][c])?;
                }
            }
        }
    }
    for i in 0..n {
        if fixed[i] {
            a.set(i, i, 1.0)?;
            rhs[i] = 0.0;
        }
    }
    let profile_storage = a.storage_len();
    a.solve(&mut rhs)?;
    Ok(PoissonSolution { u: rhs, profile_storage })
}
