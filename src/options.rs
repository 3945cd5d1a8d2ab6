//! The options of the whole pipeline, as data with documented defaults.

use crate::error::{Error, Result};
use crate::renumber::Method;

/// The default [`Options::max_work`]: 1000 operations per node of the default node cap.
pub const DEFAULT_MAX_WORK: u64 = 10_000_000_000;

/// The node cap of the wasm build for 3-node meshes when `maxNodes` is not given, so that a
/// mesh stays inside wasm32's 4 GiB and a larger request is a `TOO_LARGE` error rather than a
/// trapped instance: at this cap the heap peaks near 1.6 GiB natively (about 430 bytes per node,
/// measured by `tests/limits_memory.rs`; see the README's limits).
pub const WASM_DEFAULT_MAX_NODES: u32 = 4_000_000;

/// The same for 6-node meshes (the cap counts corner nodes; there are about four times as many
/// nodes in all): about 930 bytes per corner node, so the heap peaks near 2.6 GiB at this cap.
pub const WASM_DEFAULT_MAX_NODES_ORDER2: u32 = 3_000_000;

/// Meshing options. Every field has a documented default ([`Options::default`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Minimum angle bound in degrees for Delaunay refinement. Default 25; 0 disables
    /// refinement; at most 34. Termination is guaranteed up to about 28.6° away from input
    /// angles below 60° (Ruppert / Shewchuk); up to 34° it works in practice, and the node budget
    /// stops it otherwise.
    pub min_angle: f64,
    /// Optional upper bound on element area. Default `None`.
    pub max_area: Option<f64>,
    /// Space-test factor α of the paper's eq. (3). Default √2.
    pub alpha: f64,
    /// Smoothing sweeps (eq. 4). Default 3.
    pub smooth: u32,
    /// Let boundary nodes slide along their curve while smoothing. Default false.
    pub smooth_boundary: bool,
    /// Cap on the number of nodes (a request that would pass it is an error). Default 10 million.
    pub max_nodes: u32,
    /// Cap on the generator's work, counted in operations (walk steps, cavity triangles, edge
    /// flips), not time: wasm has no clock and the count is deterministic. Passing it is a
    /// [`crate::Error::WorkBudget`] error. Default [`DEFAULT_MAX_WORK`], far above what any mesh
    /// under the default node cap needs (about 20–40 per node).
    pub max_work: u64,
    /// Element order: 1 for 3-node, 2 for 6-node elements with boundary mid-nodes on the exact
    /// curves. Default 1.
    pub order: u8,
    /// Node renumbering applied to the result. Default [`Method::Best`]: the smallest profile of
    /// the paper's method, reverse Cuthill–McKee and Sloan.
    pub renumber: Method,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            min_angle: 25.0,
            max_area: None,
            alpha: std::f64::consts::SQRT_2,
            smooth: 3,
            smooth_boundary: false,
            max_nodes: 10_000_000,
            max_work: DEFAULT_MAX_WORK,
            order: 1,
            renumber: Method::Best,
        }
    }
}

impl Options {
    /// Sets [`Options::min_angle`].
    pub fn with_min_angle(mut self, degrees: f64) -> Self {
        self.min_angle = degrees;
        self
    }
    /// Sets [`Options::max_area`].
    pub fn with_max_area(mut self, area: Option<f64>) -> Self {
        self.max_area = area;
        self
    }
    /// Sets [`Options::alpha`].
    pub fn with_alpha(mut self, alpha: f64) -> Self {
        self.alpha = alpha;
        self
    }
    /// Sets [`Options::smooth`].
    pub fn with_smooth(mut self, sweeps: u32) -> Self {
        self.smooth = sweeps;
        self
    }
    /// Sets [`Options::order`].
    pub fn with_order(mut self, order: u8) -> Self {
        self.order = order;
        self
    }
    /// Sets [`Options::renumber`].
    pub fn with_renumber(mut self, method: Method) -> Self {
        self.renumber = method;
        self
    }
    /// Sets [`Options::max_nodes`].
    pub fn with_max_nodes(mut self, cap: u32) -> Self {
        self.max_nodes = cap;
        self
    }

    /// Sets [`Options::max_work`].
    pub fn with_max_work(mut self, operations: u64) -> Self {
        self.max_work = operations;
        self
    }

    /// Checks every field's range.
    pub fn check(&self) -> Result<()> {
        let bad =
            |name: &str, message: &str| Err(Error::BadOption { name: name.into(), message: message.into() });
        if !(self.min_angle >= 0.0 && self.min_angle <= 34.0) {
            return bad("minAngle", "must be between 0 and 34 degrees");
        }
        if let Some(a) = self.max_area {
            if !(a > 0.0 && a.is_finite()) {
                return bad("maxArea", "must be a positive number");
            }
        }
        if !(self.alpha >= 1.0 && self.alpha <= 4.0) {
            return bad("alpha", "must be between 1 and 4");
        }
        if self.smooth > 1000 {
            return bad("smooth", "at most 1000 sweeps");
        }
        if self.order != 1 && self.order != 2 {
            return bad("order", "must be 1 (3-node) or 2 (6-node)");
        }
        if self.max_nodes < 3 {
            return bad("maxNodes", "must be at least 3");
        }
        Ok(())
    }
}
