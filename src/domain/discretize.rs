//! TEMPORARY stand-in (replaced by the domain work): uniform-in-t sampling.
use super::{Curve, Domain};
use crate::error::Result;
use crate::geometry::{dist, Point};

pub struct BoundaryNode {
    pub point: Point,
    pub curve: u32,
    pub t: f64,
    pub h: f64,
}
pub struct Boundary {
    pub curves: Vec<Curve>,
    pub markers: Vec<i32>,
    pub loops: Vec<Vec<BoundaryNode>>,
}

pub fn discretize(domain: &Domain, _max_nodes: u32) -> Result<Boundary> {
    let mut b = Boundary { curves: vec![], markers: vec![], loops: vec![] };
    for l in &domain.loops {
        let mut nodes = vec![];
        for s in &l.segments {
            let c = b.curves.len() as u32;
            b.curves.push(s.curve);
            b.markers.push(s.marker);
            let len = dist(s.curve.start(), s.curve.end()).max(1e-300);
            let n = ((len / s.h_start).round() as usize).max(if s.curve.is_line() { 1 } else { 8 });
            for k in 0..n {
                let t = k as f64 / n as f64;
                let point = if k == 0 { s.curve.start() } else { s.curve.point(t) };
                nodes.push(BoundaryNode { point, curve: c, t, h: s.h_start });
            }
        }
        b.loops.push(nodes);
    }
    Ok(b)
}
