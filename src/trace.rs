//! Learning mode: a step-by-step record of what the real generator did, for teaching.
//!
//! [`trace`] runs exactly the pipeline of [`crate::mesh`] with a recorder switched on (the
//! generator calls it at a few points; without a recorder those calls are a `None` check), so the
//! steps are the generator's own decisions, not a re-enactment:
//!
//! 1. [`Step::BoundaryNodes`], one per loop: the nodes placed on its exact curves (paper §2);
//! 2. [`Step::BoundaryTriangulation`]: the constrained Delaunay triangulation of those nodes (and
//!    the density points) with the domain marked by flooding (§3 i–ii);
//! 3. [`Step::Insertion`], one per interior node: the point, the Bowyer–Watson cavity it opened
//!    and the fan that replaced it (§3 iii–vi), labelled by [`Stage`] and [`Reason`];
//! 4. [`Step::Smoothing`], one per sweep (eq. 4), then [`Step::Flips`] (Delaunay restored);
//! 5. insertions of the curved-element repair, [`Step::MidNodes`] (§4) and
//!    [`Step::Renumbering`] (§5).
//!
//! Triangles are recorded with the *slot* they occupy in the generator's triangulation, so a
//! replay (applying every step in order to an array of slots) rebuilds the generator's state
//! exactly, element order included. Vertices are numbered as in the triangulation: `0, 1, 2` are
//! the enclosing triangle's corners, then nodes in creation order. Triangulation points are in
//! *meshing coordinates*: user coordinates minus [`Trace::shift`] (the centre of the boundary's
//! bounding box); [`Step::MidNodes`] and [`Step::Renumbering`] refer to the output mesh, in user
//! coordinates.
//!
//! A Bowyer–Watson cavity is every triangle reachable from the one containing the point, without
//! crossing a boundary edge, whose circumcircle strictly contains it. One documented exception: a
//! boundary split puts its node on the exact curve, and the two triangles on the split boundary
//! edge are removed whatever their circumcircles (on a convex curve the node lies just outside
//! the inner triangle's circumcircle).
//!
//! Traces are for small meshes: past [`TRACE_MAX_NODES`] nodes [`trace`] stops with
//! [`Error::TooLarge`] (code `TOO_LARGE`), never a truncated trace.

use crate::domain::{Boundary, Domain};
use crate::error::{Error, Result};
use crate::geometry::Point;
use crate::mesh::Mesh;
use crate::options::Options;
use crate::renumber::{Method, Metrics};
use crate::triangulation::{Cavity, Triangulation};

/// Most nodes (boundary and interior, before mid-nodes) a learning-mode trace records.
pub const TRACE_MAX_NODES: u32 = 4000;

/// The generator's stages, in the paper's order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Stage {
    #[default]
    BoundaryNodes,
    BoundaryTriangulation,
    Density,
    Refinement,
    Smoothing,
    CurveRepair,
    MidNodes,
    Renumbering,
}

impl Stage {
    /// Every stage, in order.
    pub const ALL: [Stage; 8] = [
        Stage::BoundaryNodes,
        Stage::BoundaryTriangulation,
        Stage::Density,
        Stage::Refinement,
        Stage::Smoothing,
        Stage::CurveRepair,
        Stage::MidNodes,
        Stage::Renumbering,
    ];

    /// A stable kebab-case name, e.g. `"boundary-nodes"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Stage::BoundaryNodes => "boundary-nodes",
            Stage::BoundaryTriangulation => "boundary-triangulation",
            Stage::Density => "density",
            Stage::Refinement => "refinement",
            Stage::Smoothing => "smoothing",
            Stage::CurveRepair => "curve-repair",
            Stage::MidNodes => "mid-nodes",
            Stage::Renumbering => "renumbering",
        }
    }

    /// A short title.
    pub fn title(self) -> &'static str {
        match self {
            Stage::BoundaryNodes => "Boundary nodes",
            Stage::BoundaryTriangulation => "Boundary triangulation",
            Stage::Density => "Interior nodes by density control",
            Stage::Refinement => "Delaunay refinement",
            Stage::Smoothing => "Smoothing",
            Stage::CurveRepair => "Curved-edge repair",
            Stage::MidNodes => "Mid-nodes (6-node elements)",
            Stage::Renumbering => "Renumbering",
        }
    }

    /// Where the paper describes it.
    pub fn section(self) -> &'static str {
        match self {
            Stage::BoundaryNodes => "§2",
            Stage::BoundaryTriangulation => "§3 i–ii",
            Stage::Density => "§3 iii–vi",
            Stage::Refinement => "§3 (made robust)",
            Stage::Smoothing => "§3, eq. 4",
            Stage::CurveRepair => "§4 (made robust)",
            Stage::MidNodes => "§4",
            Stage::Renumbering => "§5",
        }
    }

    /// One sentence on what happens in this stage.
    pub fn caption(self) -> &'static str {
        match self {
            Stage::BoundaryNodes => {
                "Nodes are placed along each boundary loop on its exact curves, spaced by the local density h."
            }
            Stage::BoundaryTriangulation => {
                "The boundary nodes (and density points) are Delaunay-triangulated, boundary edges are \
                 recovered, and flooding marks which triangles lie inside the domain."
            }
            Stage::Density => {
                "A candidate node at an element's circumcentre is kept if it lies in the domain and passes \
                 the space test α·d ≥ dd; its Bowyer–Watson cavity (the elements whose circumcircles \
                 contain it) is replaced by a fan around it."
            }
            Stage::Refinement => {
                "Elements below the minimum angle get their circumcentre inserted, and boundary edges \
                 it would encroach are split on their curve instead (Delaunay refinement)."
            }
            Stage::Smoothing => {
                "Each sweep moves every interior node to the area-weighted mean of its elements' \
                 centroids (eq. 4) when no element gets worse; edge flips then restore Delaunay."
            }
            Stage::CurveRepair => {
                "Boundary edges whose curved 6-node element would invert or distort are split on the \
                 curve and the mesh around them refined again."
            }
            Stage::MidNodes => {
                "Every side gets a mid-node: at the midpoint inside, on the exact curve on the boundary, \
                 making curved 6-node elements."
            }
            Stage::Renumbering => {
                "Nodes are renumbered to shrink the profile and bandwidth of the stiffness matrix, then \
                 elements are ordered by their lowest node (§5.2)."
            }
        }
    }
}

/// Why an interior node was inserted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reason {
    /// A circumcentre (or centroid) accepted by the density generator's tests.
    Density,
    /// The circumcentre of an element below the angle (or above the area) bound.
    Circumcentre,
    /// A boundary edge split at its curve's parameter midpoint.
    BoundarySplit,
}

impl Reason {
    pub fn as_str(self) -> &'static str {
        match self {
            Reason::Density => "density",
            Reason::Circumcentre => "circumcentre",
            Reason::BoundarySplit => "boundary-split",
        }
    }
}

/// A triangle of the generator's triangulation: its slot, its corners (counter-clockwise) and
/// whether it lies inside the domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tri {
    pub slot: u32,
    pub nodes: [u32; 3],
    pub inside: bool,
}

/// One step of the generator (see the module doc).
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// The nodes of boundary loop `loop_index`, in loop order, with the curve each lies on.
    BoundaryNodes { loop_index: u32, nodes: Vec<u32>, points: Vec<Point>, curves: Vec<u32> },
    /// Every vertex so far (the enclosing three first) and every live triangle, after boundary
    /// recovery and flooding. `density_points` are the interior density points among the vertices.
    BoundaryTriangulation { points: Vec<Point>, triangles: Vec<Tri>, density_points: Vec<u32> },
    /// Node `node` at `point`: the triangles of its cavity (as they were) and of the new fan.
    Insertion { stage: Stage, reason: Reason, node: u32, point: Point, cavity: Vec<Tri>, fan: Vec<Tri> },
    /// Smoothing sweep `sweep` (from 0): the nodes it moved and where to.
    Smoothing { sweep: u32, moved: Vec<(u32, Point)> },
    /// Triangles replaced by edge flips (after smoothing).
    Flips { stage: Stage, removed: Vec<Tri>, added: Vec<Tri> },
    /// The 6-node mesh in the generator's numbering; `boundary_mid_nodes` lie on the curves.
    MidNodes { mesh: Mesh, boundary_mid_nodes: Vec<u32> },
    /// Node `v` becomes `node_old_to_new[v]`; new element `e` is old element
    /// `element_new_to_old[e]`; profile metrics before and after.
    Renumbering {
        method: Method,
        node_old_to_new: Vec<u32>,
        element_new_to_old: Vec<u32>,
        before: Metrics,
        after: Metrics,
    },
}

impl Step {
    /// The stage this step belongs to.
    pub fn stage(&self) -> Stage {
        match self {
            Step::BoundaryNodes { .. } => Stage::BoundaryNodes,
            Step::BoundaryTriangulation { .. } => Stage::BoundaryTriangulation,
            Step::Insertion { stage, .. } | Step::Flips { stage, .. } => *stage,
            Step::Smoothing { .. } => Stage::Smoothing,
            Step::MidNodes { .. } => Stage::MidNodes,
            Step::Renumbering { .. } => Stage::Renumbering,
        }
    }
}

/// The record of one run of the generator.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    /// User coordinates = meshing coordinates + shift.
    pub shift: Point,
    pub steps: Vec<Step>,
    /// The mesh the traced run produced (the same as [`crate::mesh`]'s).
    pub mesh: Mesh,
}

/// Meshes `domain` like [`crate::mesh`] (the result is the same, byte for byte) and returns the
/// record of every step. Errors: those of [`crate::mesh`], and [`Error::TooLarge`] past
/// [`TRACE_MAX_NODES`] nodes.
pub fn trace(domain: &Domain, options: &Options) -> Result<Trace> {
    let (mesh, recorder) = crate::pipeline::run(domain, options, Some(Box::new(Recorder::default())))?;
    let mut trace =
        recorder.map(|r| r.trace).ok_or(Error::Internal { message: "the trace recorder was lost".into() })?;
    trace.mesh = mesh;
    Ok(trace)
}

/// What the generator calls while it works (see `Generator::trace`). It keeps a mirror of the
/// triangulation's slots and points, so that each step records only what changed.
#[derive(Default)]
pub(crate) struct Recorder {
    /// The stage that insertions are labelled with.
    pub stage: Stage,
    trace: Trace,
    slots: Vec<Option<Tri>>,
    points: Vec<Point>,
}

fn too_many(n: usize) -> Error {
    Error::TooLarge {
        requested: n as u64,
        limit: TRACE_MAX_NODES as u64,
        what: "nodes in a learning-mode trace",
    }
}

fn tri_of(tri: &Triangulation, t: u32) -> Option<Tri> {
    tri.alive(t).then(|| Tri { slot: t, nodes: tri.corners(t), inside: tri.inside[t as usize] })
}

impl Recorder {
    /// The boundary nodes are in (not yet connected by constraints).
    pub fn boundary_nodes(
        &mut self,
        shift: Point,
        loops: &[Vec<u32>],
        boundary: &Boundary,
        tri: &Triangulation,
    ) -> Result<()> {
        let total: usize = loops.iter().map(|l| l.len()).sum();
        if total > TRACE_MAX_NODES as usize {
            return Err(too_many(total));
        }
        self.trace.shift = shift;
        for (li, ids) in loops.iter().enumerate() {
            self.trace.steps.push(Step::BoundaryNodes {
                loop_index: li as u32,
                nodes: ids.clone(),
                points: ids.iter().map(|&v| tri.p(v)).collect(),
                curves: boundary.loops[li].iter().map(|n| n.curve).collect(),
            });
        }
        Ok(())
    }

    /// The boundary triangulation is complete (constraints recovered, domain flooded, density
    /// points in).
    pub fn boundary_triangulation(&mut self, tri: &Triangulation) {
        let mut on_boundary = vec![false; tri.pts.len()];
        for s in &self.trace.steps {
            if let Step::BoundaryNodes { nodes, .. } = s {
                nodes.iter().for_each(|&v| on_boundary[v as usize] = true);
            }
        }
        self.points = tri.pts.clone();
        self.slots = (0..tri.slots() as u32).map(|t| tri_of(tri, t)).collect();
        self.trace.steps.push(Step::BoundaryTriangulation {
            points: self.points.clone(),
            triangles: self.slots.iter().flatten().copied().collect(),
            density_points: (3..tri.pts.len() as u32).filter(|&v| !on_boundary[v as usize]).collect(),
        });
    }

    /// Vertex `v` was just committed through `cav`.
    pub fn insertion(&mut self, tri: &Triangulation, cav: &Cavity, v: u32, on_curve: bool) -> Result<()> {
        if tri.pts.len() - 3 > TRACE_MAX_NODES as usize {
            return Err(too_many(tri.pts.len() - 3));
        }
        let lost = || Error::Internal { message: "trace: a cavity triangle was not recorded".into() };
        let mut cavity = Vec::with_capacity(cav.triangles.len());
        for &t in &cav.triangles {
            cavity.push(self.slots.get_mut(t as usize).and_then(Option::take).ok_or_else(lost)?);
        }
        let mut fan = Vec::with_capacity(cav.created.len());
        for &t in &cav.created {
            let new = tri_of(tri, t).ok_or_else(lost)?;
            if self.slots.len() <= t as usize {
                self.slots.resize(t as usize + 1, None);
            }
            self.slots[t as usize] = Some(new);
            fan.push(new);
        }
        let point = tri.p(v);
        self.points.resize(v as usize + 1, point);
        self.points[v as usize] = point;
        let reason = if on_curve {
            Reason::BoundarySplit
        } else if self.stage == Stage::Density {
            Reason::Density
        } else {
            Reason::Circumcentre
        };
        self.trace.steps.push(Step::Insertion { stage: self.stage, reason, node: v, point, cavity, fan });
        Ok(())
    }

    /// Smoothing sweep `sweep` is done.
    pub fn sweep(&mut self, tri: &Triangulation, sweep: u32) {
        let mut moved = Vec::new();
        for (v, (&p, q)) in tri.pts.iter().zip(self.points.iter_mut()).enumerate() {
            if p != *q {
                *q = p;
                moved.push((v as u32, p));
            }
        }
        self.trace.steps.push(Step::Smoothing { sweep, moved });
    }

    /// Records whatever changed in the triangulation since the last step as flips.
    pub fn sync(&mut self, tri: &Triangulation) {
        let n = tri.slots().max(self.slots.len());
        self.slots.resize(n, None);
        let (mut removed, mut added) = (Vec::new(), Vec::new());
        for (t, mirror) in self.slots.iter_mut().enumerate() {
            let now = if t < tri.slots() { tri_of(tri, t as u32) } else { None };
            if *mirror != now {
                removed.extend(*mirror);
                added.extend(now);
                *mirror = now;
            }
        }
        if !removed.is_empty() || !added.is_empty() {
            self.trace.steps.push(Step::Flips { stage: self.stage, removed, added });
        }
    }

    /// The 6-node elements were made.
    pub fn mid_nodes(&mut self, mesh: &Mesh) {
        let ne = mesh.element_count();
        let mut boundary_mid_nodes = Vec::new();
        for e in 0..ne {
            for i in 0..3 {
                if mesh.neighbors.get(3 * e + i) == Some(&crate::mesh::NONE) {
                    boundary_mid_nodes.push(mesh.elements[6 * e + 3 + i]);
                }
            }
        }
        boundary_mid_nodes.sort_unstable();
        self.trace.steps.push(Step::MidNodes { mesh: mesh.clone(), boundary_mid_nodes });
    }

    /// The mesh was renumbered.
    pub fn renumbering(
        &mut self,
        r: &crate::renumber::Renumbering,
        node_old_to_new: Vec<u32>,
        element_new_to_old: Vec<u32>,
    ) {
        self.trace.steps.push(Step::Renumbering {
            method: r.method,
            node_old_to_new,
            element_new_to_old,
            before: r.before,
            after: r.after,
        });
    }
}

/// The state after some steps of a trace, for drawing.
#[derive(Clone, Debug, Default)]
pub struct Replay {
    /// Triangulation points (meshing coordinates).
    pub points: Vec<Point>,
    /// The triangulation's slots.
    pub slots: Vec<Option<Tri>>,
    /// The output mesh once [`Stage::MidNodes`] or [`Stage::Renumbering`] is reached (user
    /// coordinates).
    pub mesh: Option<Mesh>,
}

impl Replay {
    /// The 3-node mesh the generator outputs from this state: the inside triangles in slot
    /// order, their nodes in creation order (user coordinates).
    pub fn output(&self, shift: Point) -> Mesh {
        let mut used = vec![u32::MAX; self.points.len()];
        let inside: Vec<&Tri> = self.slots.iter().flatten().filter(|t| t.inside).collect();
        for t in &inside {
            t.nodes.iter().for_each(|&v| used[v as usize] = 0);
        }
        let mut coords = Vec::new();
        let mut n = 0;
        for (v, id) in used.iter_mut().enumerate() {
            if *id == 0 {
                *id = n;
                n += 1;
                coords.push(self.points[v][0] + shift[0]);
                coords.push(self.points[v][1] + shift[1]);
            }
        }
        let elements = inside.iter().flat_map(|t| t.nodes.map(|v| used[v as usize])).collect();
        Mesh { coords, order: 1, elements, ..Mesh::default() }
    }
}

impl Trace {
    /// Replays the first `count` steps. Errors ([`Error::Internal`]) when a step does not fit the
    /// state it is applied to (a triangle removed that is not there, a slot filled twice).
    pub fn replay(&self, count: usize) -> Result<Replay> {
        let bad = |m: &str| Error::Internal { message: format!("trace replay: {m}") };
        let mut r = Replay::default();
        let put = |slots: &mut Vec<Option<Tri>>, t: &Tri| -> Result<()> {
            let s = t.slot as usize;
            if slots.len() <= s {
                slots.resize(s + 1, None);
            }
            if slots[s].is_some() {
                return Err(bad("a slot is filled twice"));
            }
            slots[s] = Some(*t);
            Ok(())
        };
        let remove = |slots: &mut Vec<Option<Tri>>, t: &Tri| -> Result<()> {
            match slots.get_mut(t.slot as usize) {
                Some(x) if *x == Some(*t) => {
                    *x = None;
                    Ok(())
                }
                _ => Err(bad("a removed triangle is not in the triangulation")),
            }
        };
        for step in self.steps.iter().take(count) {
            match step {
                Step::BoundaryNodes { .. } => {}
                Step::BoundaryTriangulation { points, triangles, .. } => {
                    r.points = points.clone();
                    r.slots.clear();
                    for t in triangles {
                        put(&mut r.slots, t)?;
                    }
                }
                Step::Insertion { node, point, cavity, fan, .. } => {
                    if *node as usize != r.points.len() {
                        return Err(bad("nodes are not inserted in creation order"));
                    }
                    r.points.push(*point);
                    for t in cavity {
                        remove(&mut r.slots, t)?;
                    }
                    for t in fan {
                        put(&mut r.slots, t)?;
                    }
                }
                Step::Smoothing { moved, .. } => {
                    for &(v, p) in moved {
                        *r.points.get_mut(v as usize).ok_or_else(|| bad("a moved node does not exist"))? = p;
                    }
                }
                Step::Flips { removed, added, .. } => {
                    for t in removed {
                        remove(&mut r.slots, t)?;
                    }
                    for t in added {
                        put(&mut r.slots, t)?;
                    }
                }
                Step::MidNodes { mesh, .. } => r.mesh = Some(mesh.clone()),
                Step::Renumbering { node_old_to_new, element_new_to_old, .. } => {
                    let before = r.mesh.take().unwrap_or_else(|| r.output(self.shift));
                    r.mesh = Some(apply_renumbering(&before, node_old_to_new, element_new_to_old)?);
                }
            }
        }
        Ok(r)
    }

    /// The final mesh's coordinates and elements, rebuilt from the steps alone.
    pub fn replay_mesh(&self) -> Result<Mesh> {
        let r = self.replay(self.steps.len())?;
        Ok(match r.mesh {
            Some(m) => m,
            None => r.output(self.shift),
        })
    }

    /// The index of the first step of `stage`, if any.
    pub fn first_step_of(&self, stage: Stage) -> Option<usize> {
        self.steps.iter().position(|s| s.stage() == stage)
    }
}

/// Coordinates and elements of `mesh` renumbered (the other arrays are dropped).
fn apply_renumbering(mesh: &Mesh, node_old_to_new: &[u32], element_new_to_old: &[u32]) -> Result<Mesh> {
    let bad = || Error::Internal { message: "trace replay: renumbering does not fit the mesh".into() };
    let n = mesh.node_count();
    let k = mesh.nodes_per_element();
    if node_old_to_new.len() != n || element_new_to_old.len() != mesh.element_count() {
        return Err(bad());
    }
    let mut coords = vec![0.0; 2 * n];
    for (old, &new) in node_old_to_new.iter().enumerate() {
        let new = new as usize;
        if new >= n {
            return Err(bad());
        }
        coords[2 * new..2 * new + 2].copy_from_slice(&mesh.coords[2 * old..2 * old + 2]);
    }
    let mut elements = Vec::with_capacity(mesh.elements.len());
    for &old in element_new_to_old {
        let e = mesh.elements.get(k * old as usize..k * old as usize + k).ok_or_else(bad)?;
        elements.extend(e.iter().map(|&v| node_old_to_new[v as usize]));
    }
    Ok(Mesh { coords, order: mesh.order, elements, ..Mesh::default() })
}
