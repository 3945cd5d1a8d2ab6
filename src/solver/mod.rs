//! A small finite element solver that shows the meshes are ready for analysis: a skyline
//! (profile) LDLᵀ solver, Poisson assembly on P1 and isoparametric P2 elements, and Saint-Venant
//! torsion with exact reference values to converge to.

mod poisson;
mod skyline;
mod torsion;

pub use poisson::{poisson, PoissonSolution};
pub use skyline::{Skyline, MAX_ENTRIES, MAX_WORK};
pub use torsion::{torsion, TorsionResult};
