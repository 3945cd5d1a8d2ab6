//! Saint-Venant torsion of a prismatic bar through Prandtl's stress function:
//! −Δφ = 2 in Ω, φ = 0 on ∂Ω; torsional constant J = 2 ∫_Ω φ dA; shear stress |τ| = Gθ |∇φ|.
//! Multiply-connected sections would need a constant φ on each hole; here every boundary is
//! held at 0 (solid sections).

use super::poisson::{gauss6, physical_gradients, poisson, shape};
use crate::error::Result;
use crate::geometry::{math, Point};
use crate::mesh::Mesh;

/// What [`torsion`] computes.
#[derive(Clone, Debug, PartialEq)]
pub struct TorsionResult {
    /// Torsional constant J = 2 ∫ φ dA (per unit shear modulus and twist rate).
    pub j: f64,
    /// Nodal values of the stress function.
    pub phi: Vec<f64>,
    /// Largest |∇φ| over the element nodes (corners and mid-nodes): the peak shear stress per
    /// unit Gθ.
    pub max_stress: f64,
    /// Stored skyline entries of the solve (n + envelope of the node numbering).
    pub profile_storage: usize,
}

/// Solves the torsion problem on a 3-node or 6-node mesh. Errors as [`poisson`].
pub fn torsion(mesh: &Mesh) -> Result<TorsionResult> {
    let sol = poisson(mesh, &|_| 2.0)?;
    let k = mesh.nodes_per_element();
    let (mut sn, mut dn, mut grad) = ([0.0; 6], [[0.0; 2]; 6], [[0.0; 2]; 6]);
    let mut integral = 0.0;
    let mut max_stress: f64 = 0.0;
    // Node positions on the reference triangle, barycentric, in element node order.
    let nodes: [[f64; 3]; 6] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.5, 0.5, 0.0],
        [0.0, 0.5, 0.5],
        [0.5, 0.0, 0.5],
    ];
    for e in 0..mesh.element_count() {
        let ids = mesh.element(e);
        let p: Vec<Point> = ids.iter().map(|&v| mesh.point(v)).collect();
        for &(l, w) in &gauss6() {
            shape(k, l, &mut sn, &mut dn);
            let det = physical_gradients(&p, &dn, &mut grad, e)?;
            let phi: f64 = (0..k).map(|a| sn[a] * sol.u[ids[a] as usize]).sum();
            integral += 0.5 * w * det * phi;
        }
        for &l in &nodes[..k] {
            shape(k, l, &mut sn, &mut dn);
            physical_gradients(&p, &dn, &mut grad, e)?;
            let mut g = [0.0; 2];
            for a in 0..k {
                g[0] += grad[a][0] * sol.u[ids[a] as usize];
                g[1] += grad[a][1] * sol.u[ids[a] as usize];
            }
            max_stress = max_stress.max(math::hypot(g[0], g[1]));
        }
    }
    Ok(TorsionResult { j: 2.0 * integral, phi: sol.u, max_stress, profile_storage: sol.profile_storage })
}
