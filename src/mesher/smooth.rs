//! Paper eq. (4): area-weighted barycentric smoothing, then Delaunay restored by edge flips.
//!
//! Each sweep visits the interior nodes in order and moves node p to Σ aᵢ·cᵢ / Σ aᵢ, the
//! centroids cᵢ of the elements around it weighted by their areas aᵢ. A move is kept only if every
//! element around p stays strictly counter-clockwise (exact test) and the worst quality Q among
//! them does not drop. Boundary nodes stay where they are.

use super::density::quality;
use super::Generator;
use crate::geometry::{area2, orient, Orientation, Point};
use crate::triangulation::next;

impl Generator<'_> {
    pub(super) fn smooth(&mut self) {
        let sweeps = self.options.smooth;
        let mut ring: Vec<u32> = Vec::new();
        let n = self.tri.pts.len() as u32;
        for _ in 0..sweeps {
            let mut moved = 0u32;
            for v in 3..n {
                if self.vcurve[v as usize] != crate::mesh::NONE {
                    continue;
                }
                if !self.tri.ring(v, &mut ring) {
                    continue;
                }
                if ring.iter().any(|&e| !self.tri.inside[(e / 3) as usize]) {
                    continue;
                }
                // Area-weighted centroid of the surrounding elements.
                let p = self.tri.p(v);
                let (mut sx, mut sy, mut sa) = (0.0, 0.0, 0.0);
                let mut worst = f64::INFINITY;
                for &e in &ring {
                    let b = self.tri.p(self.tri.tri[next(e) as usize]);
                    let c = self.tri.p(self.tri.tri[next(next(e)) as usize]);
                    let a = 0.5 * area2(p, b, c);
                    sx += a * (p[0] + b[0] + c[0]) / 3.0;
                    sy += a * (p[1] + b[1] + c[1]) / 3.0;
                    sa += a;
                    worst = worst.min(quality(p, b, c));
                }
                if !(sa > 0.0) {
                    continue;
                }
                let target: Point = [sx / sa, sy / sa];
                if !(target[0].is_finite() && target[1].is_finite()) || target == p {
                    continue;
                }
                let mut ok = true;
                let mut new_worst = f64::INFINITY;
                for &e in &ring {
                    let b = self.tri.p(self.tri.tri[next(e) as usize]);
                    let c = self.tri.p(self.tri.tri[next(next(e)) as usize]);
                    if orient(target, b, c) != Orientation::Ccw {
                        ok = false;
                        break;
                    }
                    // Never into the lens between a boundary edge and its curve.
                    let opposite = next(e);
                    if self.tri.seg[opposite as usize] != crate::mesh::NONE
                        && self.inside_diametral(opposite, target)
                    {
                        ok = false;
                        break;
                    }
                    new_worst = new_worst.min(quality(target, b, c));
                }
                if ok && new_worst >= worst {
                    self.tri.pts[v as usize] = target;
                    moved += 1;
                }
            }
            self.report.smoothing_sweeps += 1;
            self.report.smoothing_moves += moved;
            if moved == 0 {
                break;
            }
        }
        if sweeps > 0 {
            let mut stack: Vec<u32> = (0..self.tri.tri.len() as u32)
                .filter(|&e| self.tri.alive(e / 3) && self.tri.inside[(e / 3) as usize])
                .collect();
            self.report.smoothing_flips += self.tri.legalize(&mut stack);
        }
    }
}
