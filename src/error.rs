//! The one error type of p2mesh.
//!
//! Every variant names what was wrong and where (loop, segment, byte offset or coordinate), its
//! `Display` text is a sentence a calculator can show to its user, and [`Error::code`] gives the
//! stable upper-case code that the JavaScript binding puts on its `Error` objects.

use crate::float_text::{Plain, Sci};
use std::fmt;

/// What went wrong. Ids are zero-based: `loop_index` counts the entries of `boundary`,
/// `segment` the segments of that loop in path order.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// Path data that does not parse. `offset` is the byte offset in the path string.
    InvalidPath { loop_index: usize, offset: usize, message: String },
    /// The domain object has the wrong shape (missing `boundary`, wrong type, …).
    InvalidDomain { message: String },
    /// An object key that p2mesh does not know (misspelt option or domain key).
    UnknownOption { key: String },
    /// An option with a value outside its allowed range.
    BadOption { name: String, message: String },
    /// A coordinate that is NaN or infinite.
    NonFinite { loop_index: usize, segment: usize },
    /// A coordinate outside the range where the exact predicates keep their guarantees.
    OutOfRange { value: f64 },
    /// A loop with fewer than one non-degenerate segment or that encloses no area.
    DegenerateLoop { loop_index: usize },
    /// A segment of zero length.
    ZeroLength { loop_index: usize, segment: usize },
    /// Two boundary pieces cross or touch (the same loop when `loop_a == loop_b`).
    SelfIntersection { loop_a: usize, loop_b: usize, at: [f64; 2] },
    /// A spacing `h` that is not a finite positive number, or a spacing list of the wrong length.
    BadSpacing { message: String },
    /// The request would exceed a configured or hard limit (node cap, memory).
    TooLarge { requested: u64, limit: u64, what: &'static str },
    /// The generator did more than [`crate::Options::max_work`] units of work (walk steps,
    /// cavity triangles, flips): a deterministic stop, the same natively and in wasm.
    WorkBudget { used: u64, limit: u64 },
    /// Elements near `at` would be too small for the precision of coordinates that far from the
    /// origin (a few hundred units in the last place); the mesh is refused rather than returned
    /// with flattened elements.
    PrecisionLoss { at: [f64; 2] },
    /// A mesh file (MSH, …) that cannot be read.
    InvalidMesh { line: usize, message: String },
    /// A violated invariant of p2mesh itself; always a bug, reported instead of panicking.
    Internal { message: String },
}

impl Error {
    /// The stable machine-readable code of this error (the JS `Error.code`).
    pub fn code(&self) -> &'static str {
        match self {
            Error::InvalidPath { .. } => "INVALID_PATH",
            Error::InvalidDomain { .. } => "INVALID_DOMAIN",
            Error::UnknownOption { .. } => "UNKNOWN_OPTION",
            Error::BadOption { .. } => "BAD_OPTION",
            Error::NonFinite { .. } => "NON_FINITE",
            Error::OutOfRange { .. } => "OUT_OF_RANGE",
            Error::DegenerateLoop { .. } => "DEGENERATE_LOOP",
            Error::ZeroLength { .. } => "ZERO_LENGTH",
            Error::SelfIntersection { .. } => "SELF_INTERSECTION",
            Error::BadSpacing { .. } => "BAD_SPACING",
            Error::TooLarge { .. } => "TOO_LARGE",
            Error::WorkBudget { .. } => "WORK_BUDGET",
            Error::PrecisionLoss { .. } => "PRECISION_LOSS",
            Error::InvalidMesh { .. } => "INVALID_MESH",
            Error::Internal { .. } => "INTERNAL",
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidPath { loop_index, offset, message } => {
                write!(f, "boundary {loop_index}: invalid path data at character {offset}: {message}")
            }
            Error::InvalidDomain { message } => write!(f, "invalid domain: {message}"),
            Error::UnknownOption { key } => write!(f, "unknown key \"{key}\""),
            Error::BadOption { name, message } => write!(f, "option {name}: {message}"),
            Error::NonFinite { loop_index, segment } => {
                write!(f, "boundary {loop_index}, segment {segment}: coordinate is not a finite number")
            }
            Error::OutOfRange { value } => write!(
                f,
                "coordinate {} is outside the supported range (magnitudes 1e-40 to 1e60 after centring)",
                Sci(*value)
            ),
            Error::DegenerateLoop { loop_index } => {
                write!(f, "boundary {loop_index} encloses no area (too few or collapsed segments)")
            }
            Error::ZeroLength { loop_index, segment } => {
                write!(f, "boundary {loop_index}, segment {segment} has zero length")
            }
            Error::SelfIntersection { loop_a, loop_b, at } => {
                if loop_a == loop_b {
                    write!(
                        f,
                        "boundary {loop_a} crosses or touches itself near ({}, {})",
                        Plain(at[0]),
                        Plain(at[1])
                    )
                } else {
                    write!(
                        f,
                        "boundaries {loop_a} and {loop_b} cross or touch near ({}, {})",
                        Plain(at[0]),
                        Plain(at[1])
                    )
                }
            }
            Error::BadSpacing { message } => write!(f, "bad spacing: {message}"),
            Error::TooLarge { requested, limit, what } => {
                write!(f, "too large: {what} would need {requested}, the limit is {limit}")
            }
            Error::WorkBudget { used, limit } => write!(
                f,
                "the mesh needs more work than allowed ({used} operations, the limit is {limit}); \
                 raise maxWork or use a coarser spacing"
            ),
            Error::PrecisionLoss { at } => write!(
                f,
                "elements near ({}, {}) would be too small for the precision of coordinates this far from \
                 the origin; move the shape nearer the origin or use a coarser spacing",
                Plain(at[0]),
                Plain(at[1])
            ),
            Error::InvalidMesh { line, message } => write!(f, "mesh file, line {line}: {message}"),
            Error::Internal { message } => write!(f, "internal error (please report): {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// Shorthand used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;
