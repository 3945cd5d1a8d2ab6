//! The generator: domain → graded, quality 3-node mesh (paper §3, made robust).
//!
//! Stages, each in its own file: [`build`] (boundary nodes + constrained Delaunay triangulation),
//! [`density`] (interior nodes by the location, space and shape tests), [`refine`] (Delaunay
//! refinement to the angle and area bounds), [`smooth`] (eq. 4 with Delaunay flips), [`output`]
//! (compaction into a [`Mesh`]). Coordinates are translated to the centre of the boundary's
//! bounding box while meshing so that shapes far from the origin keep their precision.

mod build;
mod density;
mod output;
mod refine;
mod reorder;
mod smooth;

use crate::domain::{Boundary, SizeGrid, SizePoint};
use crate::error::{Error, Result};
use crate::geometry::{math, Point};
use crate::mesh::{Mesh, Report, NONE};
use crate::options::Options;
use crate::trace::{Recorder, Stage};
use crate::triangulation::{Cavity, Triangulation, MAX_VERTICES};

/// Meshes an already discretised boundary (see [`crate::domain::discretize`]) with 3-node
/// elements.
pub fn generate(
    boundary: &Boundary,
    sizes: &[SizePoint],
    size_field: Option<&SizeGrid>,
    options: &Options,
) -> Result<Mesh> {
    Generator::start(boundary, sizes, size_field, options, None)?.into_output()
}

impl<'a> Generator<'a> {
    /// Runs the stages up to smoothing; [`Generator::output`] then gives the mesh. `trace`
    /// records the steps for learning mode.
    pub(crate) fn start(
        boundary: &'a Boundary,
        sizes: &[SizePoint],
        size_field: Option<&'a SizeGrid>,
        options: &'a Options,
        trace: Option<Box<Recorder>>,
    ) -> Result<Generator<'a>> {
        options.check()?;
        let total: usize = boundary.loops.iter().map(|l| l.len()).sum();
        if total < 3 {
            return Err(Error::InvalidDomain { message: "the boundary has fewer than three nodes".into() });
        }
        if total as u64 >= node_cap(options) {
            return Err(Error::TooLarge { requested: total as u64, limit: node_cap(options), what: "nodes" });
        }
        // The density points are inserted before the node cap is next checked: together with the
        // boundary they must stay within the triangulation's limit.
        let seeded = total as u64 + sizes.len() as u64;
        if seeded >= MAX_NODES {
            return Err(Error::TooLarge {
                requested: seeded,
                limit: MAX_NODES,
                what: "nodes (boundary and density points)",
            });
        }
        // Translate to the bounding-box centre.
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for n in boundary.loops.iter().flatten() {
            for k in 0..2 {
                lo[k] = lo[k].min(n.point[k]);
                hi[k] = hi[k].max(n.point[k]);
            }
        }
        let shift = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        let radius = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        if !(radius > 0.0 && radius.is_finite()) {
            return Err(Error::InvalidDomain { message: "the boundary encloses no area".into() });
        }
        if radius < 1e-40 {
            // Below this the exact predicates' products underflow.
            return Err(Error::OutOfRange { value: radius });
        }
        let mut g = Generator {
            tri: build::enclosing(radius),
            h: vec![f64::INFINITY; 3],
            vcurve: vec![NONE; 3],
            vt: vec![0.0; 3],
            sharp: vec![false; 3],
            unit: 2f64.powi(math::log2(radius).floor() as i32),
            min_edge: 1024.0 * f64::EPSILON * (shift[0].abs().max(shift[1].abs()) + radius),
            shift,
            curves: &boundary.curves,
            markers: &boundary.markers,
            size_field,
            options,
            report: Report { refinement_complete: true, ..Report::default() },
            node_estimate: 0.0,
            cav: Cavity::new(),
            sort_buffers: [Vec::new(), Vec::new()],
            output_edges: Vec::new(),
            trace,
        };
        g.build(boundary, sizes)?;
        g.check_stage("boundary triangulation")?;
        g.record_stage(Stage::Density);
        g.check_budget_estimate()?;
        let built = g.tri.pts.len();
        let tile_wise = g.density()?;
        g.check_stage("density insertion")?;
        // Density insertion tile by tile leaves the arrays in runs of one tile each (within a
        // tile in the order of its generations, see `density`). Refinement, one smoothing sweep
        // and the output lose less to that order than this renumbering costs; a caller's later
        // passes over the mesh pay for it (bench/PROFILE.md, tenth and fourteenth rounds; the
        // change, measured, is bench/patches/reorder-after-tiles.patch). The recorder names
        // triangles by slot, so a traced run is never renumbered (traces are capped far below
        // the size from which renumbering pays; see `reorder`).
        if !tile_wise && g.trace.is_none() {
            g.reorder(built)?;
            g.check_stage("spatial renumbering")?;
        }
        g.record_stage(Stage::Refinement);
        g.refine()?;
        g.check_stage("refinement")?;
        g.record_stage(Stage::Smoothing);
        g.smooth();
        g.check_stage("smoothing")?;
        g.record_stage(Stage::Smoothing);
        Ok(g)
    }
}

/// The most nodes a mesh may have, whatever [`Options::max_nodes`] says: the triangulation's
/// halfedge ids must leave bit 31 free for its fixed flag ([`MAX_VERTICES`], the three enclosing
/// vertices included).
const MAX_NODES: u64 = MAX_VERTICES as u64 - 3;

/// The node cap in force: [`Options::max_nodes`], at most [`MAX_NODES`].
fn node_cap(options: &Options) -> u64 {
    (options.max_nodes as u64).min(MAX_NODES)
}

/// The state shared by the stages.
pub(crate) struct Generator<'a> {
    pub tri: Triangulation,
    /// Target spacing per vertex (the paper's density value d(j)).
    pub h: Vec<f64>,
    /// Per vertex: the curve it lies on (NONE inside) and its parameter there.
    pub vcurve: Vec<u32>,
    pub vt: Vec<f64>,
    /// Per vertex: an input corner whose interior angle is below 60°.
    pub sharp: Vec<bool>,
    /// A power of two near the domain's size: the radii of the concentric shells on which
    /// segments at sharp corners are split are this unit times powers of two.
    pub unit: f64,
    /// Shortest edge refinement may create: about a thousand units in the last place of the
    /// user's coordinates, so that elements survive the translation back.
    pub min_edge: f64,
    /// Subtracted from user coordinates while meshing.
    pub shift: Point,
    pub curves: &'a [crate::domain::Curve],
    pub markers: &'a [i32],
    pub size_field: Option<&'a SizeGrid>,
    pub options: &'a Options,
    pub report: Report,
    /// The node count the spacing implies (estimated before density insertion).
    pub node_estimate: f64,
    pub cav: Cavity,
    /// Sort keys and their radix scratch, shared by density insertion's generation sorts and the
    /// spatial renumbering, which frees them when it runs (fresh arrays would cost their pages
    /// again).
    pub sort_buffers: [Vec<u64>; 2],
    /// Per boundary edge of the last output: its halfedge.
    pub output_edges: Vec<u32>,
    /// Learning mode's recorder (None: nothing is recorded).
    pub trace: Option<Box<Recorder>>,
}

impl Generator<'_> {
    /// Number of real (non-enclosing) vertices.
    pub fn node_count(&self) -> usize {
        self.tri.pts.len() - 3
    }

    /// The target spacing at `p` interpolated linearly over triangle `t` (paper eq. 2), capped by
    /// the size field.
    pub fn spacing_at(&self, t: u32, p: Point) -> f64 {
        let [a, b, c] = self.tri.corners(t);
        let (pa, pb, pc) = (self.tri.p(a), self.tri.p(b), self.tri.p(c));
        let area = crate::geometry::area2(pa, pb, pc);
        let mut w = [
            crate::geometry::area2(pb, pc, p) / area,
            crate::geometry::area2(pc, pa, p) / area,
            crate::geometry::area2(pa, pb, p) / area,
        ];
        for x in w.iter_mut() {
            if !(*x > 0.0) {
                *x = 0.0;
            }
        }
        let sum = w[0] + w[1] + w[2];
        let hs = [self.h[a as usize], self.h[b as usize], self.h[c as usize]];
        let mut h = if sum > 0.0 {
            (w[0] * hs[0] + w[1] * hs[1] + w[2] * hs[2]) / sum
        } else {
            hs.iter().copied().fold(f64::INFINITY, f64::min)
        };
        if !h.is_finite() {
            h = hs.iter().copied().filter(|x| x.is_finite()).fold(f64::INFINITY, f64::min);
        }
        if let Some(field) = self.size_field {
            if let Some(f) = field.h_at([p[0] + self.shift[0], p[1] + self.shift[1]]) {
                if f > 0.0 && f < h {
                    h = f;
                }
            }
        }
        h
    }

    /// For learning mode: records what changed since the last step (the boundary triangulation
    /// the first time), then labels what follows with `next`.
    fn record_stage(&mut self, next: Stage) {
        if let Some(r) = self.trace.as_deref_mut() {
            if r.stage == Stage::BoundaryNodes {
                r.boundary_triangulation(&self.tri);
            } else {
                r.sync(&self.tri);
            }
            r.stage = next;
        }
    }

    /// In debug builds (tests, fuzzing), checks the triangulation's invariants after a stage.
    fn check_stage(&mut self, stage: &str) -> Result<()> {
        self.check_work()?;
        if cfg!(debug_assertions) {
            self.tri
                .sanity_check()
                .map_err(|m| Error::Internal { message: format!("after {stage}: {m}") })?;
        }
        Ok(())
    }

    /// Fails once the work counted by the triangulation passes [`Options::max_work`].
    fn check_work(&mut self) -> Result<()> {
        self.report.work = self.tri.work;
        if self.tri.work > self.options.max_work {
            return Err(Error::WorkBudget { used: self.tri.work, limit: self.options.max_work });
        }
        Ok(())
    }

    /// Refuses requests whose estimated node count exceeds the cap, before doing the work:
    /// about area / (0.75 h²) nodes per triangle of the boundary triangulation, h capped by the
    /// area bound (an equilateral element of side h covers 0.433 h², there are two elements per
    /// node, and the generator's edges average about 0.93 h).
    fn check_budget_estimate(&mut self) -> Result<()> {
        let mut estimate = self.node_count() as f64;
        for t in 0..self.tri.slots() as u32 {
            if !self.tri.alive(t) || !self.tri.inside[t as usize] {
                continue;
            }
            let [a, b, c] = self.tri.corners(t);
            let area = 0.5 * crate::geometry::area2(self.tri.p(a), self.tri.p(b), self.tri.p(c));
            let p = [
                (self.tri.p(a)[0] + self.tri.p(b)[0] + self.tri.p(c)[0]) / 3.0,
                (self.tri.p(a)[1] + self.tri.p(b)[1] + self.tri.p(c)[1]) / 3.0,
            ];
            // An area bound caps the element size like a spacing of √(maxArea / 0.433).
            let h = self.spacing_at(t, p);
            let h2 = self.options.max_area.map_or(h * h, |a| (h * h).min(a / 0.433));
            if h2 > 0.0 && h2.is_finite() {
                estimate += area / (0.75 * h2);
            }
        }
        let cap = node_cap(self.options) as f64;
        self.node_estimate = estimate;
        if !(estimate <= cap) {
            return Err(Error::TooLarge {
                requested: if estimate.is_finite() { estimate as u64 } else { u64::MAX },
                limit: node_cap(self.options),
                what: "nodes (estimated from the spacing)",
            });
        }
        // Reserve the arrays up front: running out of memory is an error, not a trap.
        let extra = (1.2 * estimate) as usize + 64;
        self.tri
            .try_reserve(extra)
            .and_then(|()| self.h.try_reserve(extra))
            .and_then(|()| self.vcurve.try_reserve(extra))
            .and_then(|()| self.vt.try_reserve(extra))
            .and_then(|()| self.sharp.try_reserve(extra))
            .map_err(|_| Error::TooLarge {
                requested: extra as u64,
                limit: self.node_count() as u64,
                what: "memory for the triangulation (nodes)",
            })?;
        Ok(())
    }

    /// Inserts a vertex through the current cavity and records its data.
    pub fn commit(&mut self, p: Point, h: f64, curve: u32, t: f64) -> Result<u32> {
        self.check_work()?;
        if self.node_count() as u64 + 1 >= node_cap(self.options) {
            return Err(Error::TooLarge {
                requested: self.node_count() as u64 + 1,
                limit: node_cap(self.options),
                what: "nodes",
            });
        }
        let v = self.tri.push_point(p);
        self.tri.commit_cavity(v, &mut self.cav);
        if let Some(r) = self.trace.as_deref_mut() {
            r.insertion(&self.tri, &self.cav, v, curve != NONE)?;
        }
        if self.h.len() == v as usize {
            self.h.push(h);
            self.vcurve.push(curve);
            self.vt.push(t);
            self.sharp.push(false);
        } else {
            self.grow_vertex_arrays();
            self.h[v as usize] = h;
            self.vcurve[v as usize] = curve;
            self.vt[v as usize] = t;
        }
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{mesh, Domain};

    #[test]
    fn the_node_cap_keeps_halfedge_ids_below_the_fixed_flag() {
        assert_eq!(node_cap(&Options::default()), 10_000_000);
        assert_eq!(node_cap(&Options::default().with_max_nodes(u32::MAX)), MAX_NODES);
        // Fewer than two triangle slots per vertex (the enclosing three included), three
        // halfedges each: all ids stay below bit 31.
        const _: () = assert!(3 * 2 * (MAX_NODES + 3) <= 1 << 31);
        // A request beyond it is refused, whatever `max_nodes` allows.
        let d = Domain::from_json(r#"{ "boundary": ["M0 0 L1 0 L1 1 L0 1 Z"], "h": 1e-5 }"#).unwrap();
        match mesh(&d, &Options::default().with_max_nodes(u32::MAX)) {
            Err(Error::TooLarge { limit, requested, .. }) => {
                assert_eq!(limit, MAX_NODES);
                assert!(requested > MAX_NODES);
            }
            other => panic!("{:?}", other.map(|m| m.elements.len())),
        }
    }

    /// The output of a generator kept (for curved repairs) and of one given up (which frees its
    /// per-vertex arrays on the way) are the same mesh as the public one, here on a plate with a
    /// hole large enough to have been renumbered.
    #[test]
    fn the_kept_and_the_given_up_generator_give_the_same_output() {
        let d = Domain::from_json(
            r#"{ "boundary": ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], "h": 0.025 }"#,
        )
        .unwrap();
        let options = Options { renumber: crate::Method::None, ..Options::default() };
        let boundary = crate::domain::discretize(&d, options.max_nodes).unwrap();
        let mut g = Generator::start(&boundary, &d.sizes, d.size_field.as_ref(), &options, None).unwrap();
        assert!(g.tri.slots() >= reorder::REORDER_FROM);
        let kept = g.output().unwrap();
        let given_up = g.into_output().unwrap();
        given_up.validate().unwrap();
        assert_eq!(given_up, kept);
        assert_eq!(given_up, mesh(&d, &options).unwrap());
    }

    /// The kept generator's mesh has the room its 6-node arrays need: the conversion in place
    /// moves none of them (curves, holes, a sharp corner; with and without refinement of the
    /// curved sides).
    #[test]
    fn the_kept_generators_mesh_becomes_six_node_without_moving() {
        for json in [
            r#"{ "boundary": ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], "h": 0.1 }"#,
            r#"{ "boundary": ["M0 0 L3 0 L0.1 0.4 Z", "M1 0.1 L1.2 0.1 L1.1 0.15 Z"], "h": 0.03 }"#,
            r#"{ "boundary": ["M0 0 C1 2 3 -2 4 0 L4 1 L0 1 Z"], "h": 0.2 }"#,
        ] {
            let d = Domain::from_json(json).unwrap();
            let options = Options { order: 2, ..Options::default() };
            let boundary = crate::domain::discretize(&d, options.max_nodes).unwrap();
            let mut g = Generator::start(&boundary, &d.sizes, d.size_field.as_ref(), &options, None).unwrap();
            let mut m = g.output().unwrap();
            let at = (m.coords.as_ptr(), m.elements.as_ptr(), m.node_markers.as_ptr());
            crate::quadratic::make_quadratic_of_generated(&mut m).unwrap();
            assert_eq!((m.coords.as_ptr(), m.elements.as_ptr(), m.node_markers.as_ptr()), at, "{json}");
            m.validate().unwrap();
        }
    }
}
