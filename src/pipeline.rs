//! The one entry point: domain → 3-node mesh → 6-node elements → renumbered result.

use crate::domain::{discretize, Domain};
use crate::error::Result;
use crate::mesh::Mesh;
use crate::mesher::Generator;
use crate::options::Options;
use crate::quadratic::make_quadratic_of_generated;
use crate::renumber::{renumber_with_orders, Method};
use crate::trace::{Recorder, Stage};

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
    run(domain, options, None).map(|(m, _)| m)
}

/// [`mesh`], with the learning-mode recorder when one is given (see [`crate::trace`]).
pub(crate) fn run(
    domain: &Domain,
    options: &Options,
    trace: Option<Box<Recorder>>,
) -> Result<(Mesh, Option<Box<Recorder>>)> {
    options.check()?;
    let boundary = discretize(domain, options.max_nodes)?;
    let mut generator =
        Generator::start(&boundary, &domain.sizes, domain.size_field.as_ref(), options, trace)?;
    // Only the curved repairs reuse the generator; otherwise the output frees it as it goes.
    let (mut m, mut trace) = if options.order == 2 {
        let m = curved(&mut generator)?;
        (m, generator.trace.take())
    } else {
        let trace = generator.trace.take();
        (generator.into_output()?, trace)
    };
    if options.renumber != Method::None {
        let (renumbered, r, node_old_to_new, element_new_to_old) =
            renumber_with_orders(&m, options.renumber)?;
        if let Some(t) = trace.as_deref_mut() {
            t.renumbering(&r, node_old_to_new, element_new_to_old);
        }
        m = renumbered;
    }
    Ok((m, trace))
}

/// The 6-node mesh: curved boundary edges whose elements fail are split and the mesh rebuilt,
/// up to [`CURVED_REPAIR_ROUNDS`] times.
fn curved(generator: &mut Generator<'_>) -> Result<Mesh> {
    let mut m = generator.output()?;
    let mut splits = 0;
    for round in 0.. {
        // In place: a mesh that must be rebuilt is made again from the generator.
        let failed = make_quadratic_of_generated(&mut m)?;
        let split = if failed.is_empty() || round >= CURVED_REPAIR_ROUNDS {
            0
        } else {
            if let Some(r) = generator.trace.as_deref_mut() {
                r.stage = Stage::CurveRepair;
            }
            generator.split_output_edges(&failed)?
        };
        if split == 0 {
            if let Some(r) = generator.trace.as_deref_mut() {
                r.sync(&generator.tri);
                r.mid_nodes(&m);
            }
            break;
        }
        splits += split;
        m = generator.output()?;
    }
    m.report.curved_splits = splits;
    Ok(m)
}
