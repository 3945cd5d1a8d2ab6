//! The one entry point: domain → 3-node mesh → 6-node elements → renumbered result.

use crate::domain::{discretize, Domain};
use crate::error::Result;
use crate::mesh::Mesh;
use crate::mesher::Generator;
use crate::options::Options;
use crate::quadratic::to_quadratic_of_generated;
use crate::renumber::{renumber, Method};

/// Rounds of "split the boundary edges whose curved elements failed, then rebuild" before the
/// remaining ones keep straight sides.
const CURVED_REPAIR_ROUNDS: usize = 4;

/// Meshes `domain`: boundary nodes on the exact curves, the paper's density-controlled generator,
/// Delaunay refinement, smoothing, then (for `order == 2`) 6-node elements whose boundary
/// mid-nodes lie on the curves, and finally node and element renumbering.
///
/// Where a curved mid-node would invert or badly distort its element, the boundary edge is split
/// (refining near the curve) and the mesh rebuilt; what could still not be curved is reported in
/// [`crate::Report::curved_repairs`].
pub fn mesh(domain: &Domain, options: &Options) -> Result<Mesh> {
    options.check()?;
    let boundary = discretize(domain, options.max_nodes)?;
    let generator = Generator::start(&boundary, &domain.sizes, domain.size_field.as_ref(), options)?;
    // Only the curved repairs reuse the generator; otherwise the output frees it as it goes.
    let mut m = if options.order == 2 { curved(generator)? } else { generator.into_output()? };
    if options.renumber != Method::None {
        m = renumber(&m, options.renumber)?.0;
    }
    Ok(m)
}

/// The 6-node mesh: curved boundary edges whose elements fail are split and the mesh rebuilt,
/// up to [`CURVED_REPAIR_ROUNDS`] times.
fn curved(mut generator: Generator<'_>) -> Result<Mesh> {
    let mut m = generator.output()?;
    let mut splits = 0;
    for round in 0.. {
        let (q, failed) = to_quadratic_of_generated(&m)?;
        let split = if failed.is_empty() || round >= CURVED_REPAIR_ROUNDS {
            0
        } else {
            generator.split_output_edges(&failed)?
        };
        if split == 0 {
            m = q;
            break;
        }
        splits += split;
        m = generator.output()?;
    }
    m.report.curved_splits = splits;
    Ok(m)
}
