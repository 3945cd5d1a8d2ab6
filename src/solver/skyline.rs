//! Symmetric skyline (active-column, profile) storage and its LDLᵀ factorisation.
//!
//! Column `j` is stored from its first structurally nonzero row `first[j]` down to the
//! diagonal, contiguously, so the storage is exactly the profile
//! `Σ_j (j − first[j] + 1)` = n + envelope: a numbering with a smaller envelope needs less
//! memory and less work, which is what node renumbering buys. Only the upper triangle is held
//! (the matrix is symmetric). The factorisation is in place: afterwards column `j` holds the
//! entries `L[j][r]` of the unit lower factor above the diagonal and `D[j]` on it.

use crate::error::{Error, Result};

/// Hard cap on stored entries: 2²⁸ doubles (2 GiB), the largest single allocation wasm32 allows.
pub const MAX_ENTRIES: u64 = 1 << 28;

/// Hard cap on the factorisation work Σ_j h_j² / 2 (multiply-adds, `h_j` the column heights):
/// about a minute natively, so a badly numbered large mesh is refused instead of hanging.
pub const MAX_WORK: u64 = 1 << 36;

/// A symmetric matrix in skyline storage (see the module doc).
#[derive(Clone, Debug)]
pub struct Skyline {
    /// First stored row of every column (`first[j] <= j`).
    first: Vec<usize>,
    /// Offset of column `j`'s diagonal in `values`; column `j` occupies
    /// `diag[j] - (j - first[j]) ..= diag[j]`, row `r` at `diag[j] - (j - r)`.
    diag: Vec<usize>,
    values: Vec<f64>,
    factored: bool,
}

impl Skyline {
    /// A zero matrix of order `first.len()` whose column `j` is stored from row `first[j]`.
    ///
    /// Errors: [`Error::Internal`] if some `first[j] > j`; [`Error::TooLarge`] when the profile
    /// exceeds [`MAX_ENTRIES`] or cannot be allocated, or factoring it would exceed [`MAX_WORK`].
    pub fn new(first: &[usize]) -> Result<Skyline> {
        let mut total: u64 = 0;
        let mut work: u64 = 0;
        let mut diag = Vec::new();
        diag.try_reserve_exact(first.len()).map_err(|_| Error::TooLarge {
            requested: first.len() as u64,
            limit: MAX_ENTRIES,
            what: "skyline columns",
        })?;
        for (j, &f) in first.iter().enumerate() {
            if f > j {
                return Err(Error::Internal {
                    message: format!("skyline column {j} starts below its diagonal"),
                });
            }
            total += (j - f) as u64 + 1;
            if total > MAX_ENTRIES {
                return Err(Error::TooLarge {
                    requested: total,
                    limit: MAX_ENTRIES,
                    what: "skyline entries",
                });
            }
            diag.push(total as usize - 1);
            let h = (j - f) as u64;
            work = work.saturating_add(h * (h + 1) / 2);
        }
        if work > MAX_WORK {
            return Err(Error::TooLarge {
                requested: work,
                limit: MAX_WORK,
                what: "skyline factorisation work",
            });
        }
        let mut values = Vec::new();
        values.try_reserve_exact(total as usize).map_err(|_| Error::TooLarge {
            requested: total,
            limit: MAX_ENTRIES,
            what: "skyline memory (entries)",
        })?;
        values.resize(total as usize, 0.0);
        Ok(Skyline { first: first.to_vec(), diag, values, factored: false })
    }

    /// Order of the matrix.
    pub fn order(&self) -> usize {
        self.first.len()
    }

    /// Number of stored entries: the profile `Σ_j (j − first[j] + 1)`.
    pub fn storage_len(&self) -> usize {
        self.values.len()
    }

    /// True once [`Skyline::factor`] has succeeded.
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    fn index(&self, i: usize, j: usize) -> Option<usize> {
        let (r, c) = if i <= j { (i, j) } else { (j, i) };
        let f = *self.first.get(c)?;
        (r >= f).then(|| self.diag[c] - (c - r))
    }

    /// Entry (i, j) = (j, i); zero outside the profile. After factoring, the factor's entry.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.index(i, j).map_or(0.0, |k| self.values[k])
    }

    /// Adds `v` to entries (i, j) and (j, i) (one stored entry). Errors with [`Error::Internal`]
    /// when the entry lies outside the profile or the matrix is already factored.
    pub fn add(&mut self, i: usize, j: usize, v: f64) -> Result<()> {
        if self.factored {
            return Err(Error::Internal { message: "skyline: add after factor".into() });
        }
        let k = self.index(i, j).ok_or_else(|| Error::Internal {
            message: format!("skyline: entry ({i}, {j}) is outside the profile"),
        })?;
        self.values[k] += v;
        Ok(())
    }

    /// Sets entry (i, j) = (j, i), which must lie in the profile.
    pub fn set(&mut self, i: usize, j: usize, v: f64) -> Result<()> {
        if self.factored {
            return Err(Error::Internal { message: "skyline: set after factor".into() });
        }
        let k = self.index(i, j).ok_or_else(|| Error::Internal {
            message: format!("skyline: entry ({i}, {j}) is outside the profile"),
        })?;
        self.values[k] = v;
        Ok(())
    }

    /// Factors the matrix in place as L D Lᵀ (active-column order). Errors with
    /// [`Error::Internal`] when a pivot is not positive and finite (the matrix is not symmetric
    /// positive definite, which an assembled stiffness matrix always is).
    pub fn factor(&mut self) -> Result<()> {
        if self.factored {
            return Ok(());
        }
        let n = self.order();
        for j in 0..n {
            let fj = self.first[j];
            let dj = self.diag[j];
            let col_j = dj - (j - fj); // offset of row fj in column j
                                       // g_ij = a_ij − Σ_{r} L[i][r] g_rj over the rows both columns hold, top down.
            for i in fj..j {
                let fi = self.first[i];
                let lo = fi.max(fj);
                if lo < i {
                    let di = self.diag[i];
                    let len = i - lo;
                    let a0 = di - (i - lo); // row lo in column i
                    let b0 = col_j + (lo - fj); // row lo in column j
                    let mut s = 0.0;
                    for t in 0..len {
                        s += self.values[a0 + t] * self.values[b0 + t];
                    }
                    self.values[col_j + (i - fj)] -= s;
                }
            }
            // L[j][r] = g_rj / D[r];  D[j] = a_jj − Σ L[j][r] g_rj.
            let mut d = self.values[dj];
            for r in fj..j {
                let k = col_j + (r - fj);
                let g = self.values[k];
                let l = g / self.values[self.diag[r]];
                d -= l * g;
                self.values[k] = l;
            }
            if !(d > 0.0 && d.is_finite()) {
                return Err(Error::Internal {
                    message: format!(
                        "skyline: pivot {} at column {j}, the matrix is not positive definite",
                        crate::float_text::Sci(d)
                    ),
                });
            }
            self.values[dj] = d;
        }
        self.factored = true;
        Ok(())
    }

    /// Solves A x = b in place (`b` becomes x), factoring first if needed. Errors when `b` has
    /// the wrong length or the factorisation fails.
    pub fn solve(&mut self, b: &mut [f64]) -> Result<()> {
        let n = self.order();
        if b.len() != n {
            return Err(Error::Internal {
                message: format!("skyline: right-hand side of length {} for order {n}", b.len()),
            });
        }
        self.factor()?;
        // L y = b: y_j = b_j − Σ_r L[j][r] y_r (column j above the diagonal).
        for j in 0..n {
            let fj = self.first[j];
            let c0 = self.diag[j] - (j - fj);
            let s: f64 = self.values[c0..self.diag[j]].iter().zip(&b[fj..j]).map(|(l, y)| l * y).sum();
            b[j] -= s;
        }
        for (j, x) in b.iter_mut().enumerate() {
            *x /= self.values[self.diag[j]];
        }
        // Lᵀ x = z, columns right to left.
        for j in (0..n).rev() {
            let fj = self.first[j];
            let c0 = self.diag[j] - (j - fj);
            let xj = b[j];
            for (x, l) in b[fj..j].iter_mut().zip(&self.values[c0..self.diag[j]]) {
                *x -= l * xj;
            }
        }
        Ok(())
    }
}
