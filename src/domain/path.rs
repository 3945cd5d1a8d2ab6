//! SVG path data (`M L H V C S Q T A Z`, absolute and relative) → closed loops of exact curves.
//!
//! Coordinates are taken as written, in p2mesh's y-up frame: sweep-flag 1 (positive angle
//! direction) therefore runs counter-clockwise. Every subpath is one closed loop: it must end
//! with `Z` or come back exactly to its start point. Segments of zero length (a repeated point,
//! a Bézier whose control points all coincide, an arc whose end points coincide, which SVG says
//! to omit) are dropped, but keep their place in the "as written" numbering that per-vertex
//! spacing and per-segment marker lists refer to.

use super::Curve;
use crate::error::{Error, Result};
use crate::geometry::{math, Point};

/// One kept segment of a parsed path.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PathSegment {
    pub curve: Curve,
    /// The exact start vertex (for arcs, the written point, not the evaluated `point(0)`).
    pub start: Point,
    /// Index of this segment among all segments as written in the path string (dropped
    /// zero-length ones and `Z`'s closing line, when it has length, included).
    pub index: usize,
}

/// One closed subpath.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Subpath {
    pub segments: Vec<PathSegment>,
    /// The written indices of this subpath are `first .. first + count`.
    pub first: usize,
    pub count: usize,
}

/// All subpaths of one path string, and how many segments it has as written.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ParsedPath {
    pub subpaths: Vec<Subpath>,
    pub written: usize,
}

struct Parser<'a> {
    s: &'a [u8],
    pos: usize,
    loop_index: usize,
}

impl<'a> Parser<'a> {
    fn err(&self, offset: usize, message: impl Into<String>) -> Error {
        Error::InvalidPath { loop_index: self.loop_index, offset, message: message.into() }
    }

    fn skip_separators(&mut self) {
        while let Some(&c) = self.s.get(self.pos) {
            if c == b',' || c == b' ' || c == b'\t' || c == b'\n' || c == b'\r' || c == 0x0c {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }

    fn at_number(&mut self) -> bool {
        self.skip_separators();
        matches!(self.peek(), Some(b'0'..=b'9' | b'.' | b'+' | b'-'))
    }

    fn digits(&mut self) -> usize {
        let start = self.pos;
        while matches!(self.peek(), Some(b'0'..=b'9')) {
            self.pos += 1;
        }
        self.pos - start
    }

    /// An SVG number: `[+-]? (digits ('.' digits?)? | '.' digits) ([eE] [+-]? digits)?`.
    fn number(&mut self) -> Result<f64> {
        self.skip_separators();
        let start = self.pos;
        if matches!(self.peek(), Some(b'+' | b'-')) {
            self.pos += 1;
        }
        let mut n = self.digits();
        if self.peek() == Some(b'.') {
            self.pos += 1;
            n += self.digits();
        }
        if n == 0 {
            return Err(self.err(start, "expected a number"));
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            let save = self.pos;
            self.pos += 1;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.pos += 1;
            }
            if self.digits() == 0 {
                self.pos = save;
                return Err(self.err(save, "exponent without digits"));
            }
        }
        let text =
            std::str::from_utf8(&self.s[start..self.pos]).map_err(|_| self.err(start, "bad number"))?;
        text.parse::<f64>().map_err(|_| self.err(start, "bad number"))
    }

    fn point(&mut self) -> Result<Point> {
        Ok([self.number()?, self.number()?])
    }

    /// An arc flag: a single `0` or `1` (may be packed with what follows, as in `11`).
    fn flag(&mut self) -> Result<bool> {
        self.skip_separators();
        match self.peek() {
            Some(b'0') => {
                self.pos += 1;
                Ok(false)
            }
            Some(b'1') => {
                self.pos += 1;
                Ok(true)
            }
            _ => Err(self.err(self.pos, "expected an arc flag 0 or 1")),
        }
    }
}

/// The SVG endpoint → centre conversion (SVG 1.1, appendix F.6.5 and F.6.6): out-of-range radii
/// are scaled up, a zero radius gives a straight line. `None` when the end points coincide
/// (SVG omits such an arc).
pub(crate) fn arc_from_endpoints(
    p1: Point,
    rx: f64,
    ry: f64,
    rotation_deg: f64,
    large: bool,
    sweep: bool,
    p2: Point,
) -> Option<Curve> {
    if p1 == p2 {
        return None;
    }
    let (mut rx, mut ry) = (rx.abs(), ry.abs());
    if rx == 0.0 || ry == 0.0 {
        return Some(Curve::Line { a: p1, b: p2 });
    }
    let phi = (rotation_deg % 360.0).to_radians();
    let (sp, cp) = math::sin_cos(phi);
    let hx = 0.5 * (p1[0] - p2[0]);
    let hy = 0.5 * (p1[1] - p2[1]);
    let x1 = cp * hx + sp * hy;
    let y1 = -sp * hx + cp * hy;
    // Work with coordinates divided by the radii: the ellipse becomes the unit circle.
    let (ux, uy) = (x1 / rx, y1 / ry);
    let lambda = ux * ux + uy * uy;
    let (mut cx1, mut cy1) = (0.0, 0.0);
    if lambda >= 1.0 {
        // The radii are too small (or just fit): scale them up, centre at the chord midpoint.
        let k = lambda.sqrt();
        rx *= k;
        ry *= k;
    } else {
        // Unit-circle centre offset: (c' / r) = ± sqrt(1/λ − 1) · (uy, −ux).
        let mut f = (1.0 / lambda - 1.0).max(0.0).sqrt();
        if large == sweep {
            f = -f;
        }
        cx1 = f * uy * rx;
        cy1 = -f * ux * ry;
    }
    let cx = cp * cx1 - sp * cy1 + 0.5 * (p1[0] + p2[0]);
    let cy = sp * cx1 + cp * cy1 + 0.5 * (p1[1] + p2[1]);
    // Start and end directions on the unit circle.
    let (vx0, vy0) = ((x1 - cx1) / rx, (y1 - cy1) / ry);
    let (vx1, vy1) = ((-x1 - cx1) / rx, (-y1 - cy1) / ry);
    let theta0 = math::atan2(vy0, vx0);
    let mut dtheta = math::atan2(vx0 * vy1 - vy0 * vx1, vx0 * vx1 + vy0 * vy1);
    let two_pi = 2.0 * std::f64::consts::PI;
    if !sweep && dtheta > 0.0 {
        dtheta -= two_pi;
    } else if sweep && dtheta < 0.0 {
        dtheta += two_pi;
    }
    Some(Curve::Arc { center: [cx, cy], rx, ry, phi, theta0, dtheta })
}

fn zero_length(c: &Curve) -> bool {
    match *c {
        Curve::Line { a, b } => a == b,
        Curve::Quad { p } => p[0] == p[1] && p[1] == p[2],
        Curve::Cubic { p } => p[0] == p[1] && p[1] == p[2] && p[2] == p[3],
        Curve::Arc { .. } => false,
    }
}

/// Parses path data `d` (the `loop_index`-th boundary entry, for error messages).
pub(crate) fn parse_path(d: &str, loop_index: usize) -> Result<ParsedPath> {
    let mut p = Parser { s: d.as_bytes(), pos: 0, loop_index };
    let mut subpaths = Vec::new();
    let mut written = 0usize;
    // The subpath being drawn: start vertex, offset of its M, segments, first written index.
    let mut current: Option<(Point, usize, Vec<PathSegment>, usize)> = None;
    let mut cur: Point = [0.0, 0.0];
    let mut prev_cmd: Option<u8> = None;
    // Reflection state for S and T: the last cubic / quadratic control point, when the previous
    // command was a C/S or a Q/T.
    let mut last_cubic: Option<Point> = None;
    let mut last_quad: Option<Point> = None;

    // Ends the current subpath. `closed` = by Z.
    fn finish(
        p: &Parser,
        current: &mut Option<(Point, usize, Vec<PathSegment>, usize)>,
        subpaths: &mut Vec<Subpath>,
        written: usize,
        cur: Point,
        end_offset: usize,
    ) -> Result<()> {
        if let Some((start, m_off, segments, first)) = current.take() {
            if written == first {
                return Ok(()); // a lone moveto draws nothing
            }
            if cur != start {
                return Err(p.err(
                    end_offset,
                    format!("the subpath starting at character {m_off} is not closed: end it with Z"),
                ));
            }
            subpaths.push(Subpath { segments, first, count: written - first });
        }
        Ok(())
    }

    loop {
        p.skip_separators();
        let Some(c) = p.peek() else { break };
        let offset = p.pos;
        let cmd = if c.is_ascii_alphabetic() {
            p.pos += 1;
            c
        } else if p.at_number() {
            match prev_cmd {
                None => return Err(p.err(offset, "path data must start with M")),
                Some(b'Z' | b'z') => return Err(p.err(offset, "a number cannot follow Z")),
                Some(b'M') => b'L',
                Some(b'm') => b'l',
                Some(x) => x,
            }
        } else {
            return Err(p.err(offset, format!("unexpected character '{}'", char::from(c))));
        };
        if prev_cmd.is_none() && !matches!(cmd, b'M' | b'm') {
            return Err(p.err(offset, "path data must start with M"));
        }
        let rel = cmd.is_ascii_lowercase();
        let base = if rel { cur } else { [0.0, 0.0] };
        let abs = |q: Point| if rel { [base[0] + q[0], base[1] + q[1]] } else { q };
        let mut next_cubic = None;
        let mut next_quad = None;
        let curve: Option<(Curve, Point)> = match cmd.to_ascii_uppercase() {
            b'M' => {
                let q = abs(p.point()?);
                finish(&p, &mut current, &mut subpaths, written, cur, offset)?;
                cur = q;
                current = Some((q, offset, Vec::new(), written));
                None
            }
            b'Z' => {
                let (start, m_off) = match &current {
                    Some((s, o, _, _)) => (*s, *o),
                    None => return Err(p.err(offset, "Z without a subpath")),
                };
                let close = if cur != start { Some(Curve::Line { a: cur, b: start }) } else { None };
                if let Some(c) = close {
                    if let Some((_, _, segs, _)) = current.as_mut() {
                        segs.push(PathSegment { curve: c, start: cur, index: written });
                    }
                    written += 1;
                }
                cur = start;
                finish(&p, &mut current, &mut subpaths, written, cur, offset)?;
                // Drawing on without M starts a new subpath at the same point.
                current = Some((start, m_off, Vec::new(), written));
                None
            }
            b'L' => {
                let e = abs(p.point()?);
                Some((Curve::Line { a: cur, b: e }, e))
            }
            b'H' => {
                let x = p.number()?;
                let e = [if rel { cur[0] + x } else { x }, cur[1]];
                Some((Curve::Line { a: cur, b: e }, e))
            }
            b'V' => {
                let y = p.number()?;
                let e = [cur[0], if rel { cur[1] + y } else { y }];
                Some((Curve::Line { a: cur, b: e }, e))
            }
            b'C' => {
                let c1 = abs(p.point()?);
                let c2 = abs(p.point()?);
                let e = abs(p.point()?);
                next_cubic = Some(c2);
                Some((Curve::Cubic { p: [cur, c1, c2, e] }, e))
            }
            b'S' => {
                let c1 = match last_cubic {
                    Some(k) => [2.0 * cur[0] - k[0], 2.0 * cur[1] - k[1]],
                    None => cur,
                };
                let c2 = abs(p.point()?);
                let e = abs(p.point()?);
                next_cubic = Some(c2);
                Some((Curve::Cubic { p: [cur, c1, c2, e] }, e))
            }
            b'Q' => {
                let c1 = abs(p.point()?);
                let e = abs(p.point()?);
                next_quad = Some(c1);
                Some((Curve::Quad { p: [cur, c1, e] }, e))
            }
            b'T' => {
                let c1 = match last_quad {
                    Some(k) => [2.0 * cur[0] - k[0], 2.0 * cur[1] - k[1]],
                    None => cur,
                };
                let e = abs(p.point()?);
                next_quad = Some(c1);
                Some((Curve::Quad { p: [cur, c1, e] }, e))
            }
            b'A' => {
                let rx = p.number()?;
                let ry = p.number()?;
                let rot = p.number()?;
                let large = p.flag()?;
                let sweep = p.flag()?;
                let e = abs(p.point()?);
                // Identical end points: SVG omits the arc; it is a zero-length segment here.
                let c = arc_from_endpoints(cur, rx, ry, rot, large, sweep, e)
                    .unwrap_or(Curve::Line { a: cur, b: e });
                Some((c, e))
            }
            _ => return Err(p.err(offset, format!("unknown path command '{}'", char::from(cmd)))),
        };
        if let Some((c, end)) = curve {
            let Some((_, _, segs, _)) = current.as_mut() else {
                return Err(p.err(offset, "drawing command without a subpath"));
            };
            if !zero_length(&c) {
                segs.push(PathSegment { curve: c, start: cur, index: written });
            }
            written += 1;
            cur = end;
        }
        last_cubic = next_cubic;
        last_quad = next_quad;
        prev_cmd = Some(cmd);
    }
    if prev_cmd.is_none() {
        return Err(p.err(0, "empty path data"));
    }
    let end = p.pos;
    finish(&p, &mut current, &mut subpaths, written, cur, end)?;
    Ok(ParsedPath { subpaths, written })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn loops(d: &str) -> Vec<Vec<Curve>> {
        parse_path(d, 0)
            .unwrap()
            .subpaths
            .into_iter()
            .map(|s| s.segments.into_iter().map(|g| g.curve).collect())
            .collect()
    }

    #[test]
    fn numbers_in_compact_forms() {
        let l = loops("M-.5.5L1e-3-2e+1,3.,4 .5-.5z");
        let c = &l[0];
        assert_eq!(c[0], Curve::Line { a: [-0.5, 0.5], b: [1e-3, -20.0] });
        assert_eq!(c[1], Curve::Line { a: [1e-3, -20.0], b: [3.0, 4.0] });
        assert_eq!(c[2], Curve::Line { a: [3.0, 4.0], b: [0.5, -0.5] });
        assert_eq!(c[3], Curve::Line { a: [0.5, -0.5], b: [-0.5, 0.5] });
    }

    #[test]
    fn relative_commands_match_absolute() {
        let pairs = [
            ("M1 1 L3 1 L3 2 Z", "m1 1 l2 0 l0 1 z"),
            ("M1 1 H3 V2 H1 Z", "m1 1 h2 v1 h-2 z"),
            ("M1 1 L2 1 3 2 Z", "m1 1 l1 0 1 1 z"),
            ("M0 0 C1 0 2 1 2 2 S1 4 0 4 Z", "m0 0 c1 0 2 1 2 2 s-1 2 -2 2 z"),
            ("M0 0 Q1 0 2 1 T2 4 Z", "m0 0 q1 0 2 1 t0 3 z"),
            ("M0 0 A1 1 0 0 1 2 0 Z", "m0 0 a1 1 0 0 1 2 0 z"),
            ("M0 0 L1 0 L1 1 Z M3 3 L4 3 L4 4 Z", "m0 0 l1 0 l0 1 z m3 3 l1 0 l0 1 z"),
        ];
        for (a, r) in pairs {
            assert_eq!(loops(a), loops(r), "{a} vs {r}");
        }
    }

    #[test]
    fn smooth_commands_reflect_the_previous_control_point() {
        let l = loops("M0 0 C1 0 2 1 2 2 S1 4 0 4 Z");
        assert_eq!(l[0][1], Curve::Cubic { p: [[2.0, 2.0], [2.0, 3.0], [1.0, 4.0], [0.0, 4.0]] });
        let l = loops("M0 0 Q1 0 2 1 T2 4 Z");
        assert_eq!(l[0][1], Curve::Quad { p: [[2.0, 1.0], [3.0, 2.0], [2.0, 4.0]] });
        // Without a preceding C/Q the first control point is the current point.
        let l = loops("M0 0 L1 0 S2 1 1 1 T0 1 Z");
        assert_eq!(l[0][1], Curve::Cubic { p: [[1.0, 0.0], [1.0, 0.0], [2.0, 1.0], [1.0, 1.0]] });
        assert_eq!(l[0][2], Curve::Quad { p: [[1.0, 1.0], [1.0, 1.0], [0.0, 1.0]] });
    }

    #[test]
    fn semicircle_centre_and_sweep() {
        // From (0,0) to (2,0) with radius 1: centre (1,0) whatever the flags; sweep 1 is CCW
        // (y up), so it passes below the chord.
        let Some(Curve::Arc { center, rx, ry, dtheta, theta0, .. }) =
            arc_from_endpoints([0.0, 0.0], 1.0, 1.0, 0.0, false, true, [2.0, 0.0])
        else {
            panic!()
        };
        assert!((center[0] - 1.0).abs() < 1e-15 && center[1].abs() < 1e-15);
        assert_eq!((rx, ry), (1.0, 1.0));
        assert!((dtheta - PI).abs() < 1e-15);
        assert!((theta0.abs() - PI).abs() < 1e-15);
        let c = arc_from_endpoints([0.0, 0.0], 1.0, 1.0, 0.0, false, true, [2.0, 0.0]).unwrap();
        assert!((c.point(0.5)[1] + 1.0).abs() < 1e-15);
        let c = arc_from_endpoints([0.0, 0.0], 1.0, 1.0, 0.0, false, false, [2.0, 0.0]).unwrap();
        assert!((c.point(0.5)[1] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn arc_centres_for_each_flag_pair() {
        // Radius 2 from (0,0) to (2,0): centres (1, ±√3). Hand computation: the centre lies on
        // x = 1 at distance 2 from both ends.
        let s3 = 3f64.sqrt();
        for (large, sweep, cy, sweep_len) in [
            (false, true, s3, PI / 3.0),
            (true, false, s3, -5.0 * PI / 3.0),
            (false, false, -s3, -PI / 3.0),
            (true, true, -s3, 5.0 * PI / 3.0),
        ] {
            let Some(Curve::Arc { center, dtheta, .. }) =
                arc_from_endpoints([0.0, 0.0], 2.0, 2.0, 0.0, large, sweep, [2.0, 0.0])
            else {
                panic!()
            };
            assert!((center[0] - 1.0).abs() < 1e-15, "{large} {sweep}");
            assert!((center[1] - cy).abs() < 1e-15, "{large} {sweep} {center:?}");
            assert!((dtheta - sweep_len).abs() < 1e-14, "{large} {sweep} {dtheta}");
        }
    }

    #[test]
    fn rotated_ellipse_and_scaled_radii() {
        // Rotated 90°: rx runs along y. From (0,0) to (0,4) with rx=2, ry=1: centre (0,2).
        let c = arc_from_endpoints([0.0, 0.0], 2.0, 1.0, 90.0, false, true, [0.0, 4.0]).unwrap();
        let Curve::Arc { center, .. } = c else { panic!() };
        assert!(center[0].abs() < 1e-15 && (center[1] - 2.0).abs() < 1e-15);
        // Radii too small are scaled up to a half circle through the midpoint.
        let c = arc_from_endpoints([0.0, 0.0], 0.1, 0.1, 0.0, false, true, [4.0, 0.0]).unwrap();
        let Curve::Arc { center, rx, ry, .. } = c else { panic!() };
        assert!((center[0] - 2.0).abs() < 1e-15 && center[1].abs() < 1e-15);
        assert!((rx - 2.0).abs() < 1e-15 && (ry - 2.0).abs() < 1e-15);
        // Every arc ends on its endpoints.
        for (rx, ry, rot) in [(3.0, 1.0, 30.0), (1.0, 5.0, -170.0), (0.5, 0.2, 400.0)] {
            for (large, sweep) in [(false, false), (false, true), (true, false), (true, true)] {
                let c = arc_from_endpoints([1.0, 2.0], rx, ry, rot, large, sweep, [3.0, -1.0]).unwrap();
                let (a, b) = (c.point(0.0), c.point(1.0));
                assert!((a[0] - 1.0).abs() < 1e-13 && (a[1] - 2.0).abs() < 1e-13, "{a:?}");
                assert!((b[0] - 3.0).abs() < 1e-13 && (b[1] + 1.0).abs() < 1e-13, "{b:?}");
            }
        }
        // Zero radius: a straight line.
        let c = arc_from_endpoints([0.0, 0.0], 0.0, 1.0, 0.0, false, true, [1.0, 1.0]).unwrap();
        assert_eq!(c, Curve::Line { a: [0.0, 0.0], b: [1.0, 1.0] });
    }

    #[test]
    fn packed_flags() {
        assert_eq!(loops("M0 0A1 1 0 11 2 0Z"), loops("M0 0 A1,1,0,1,1,2,0 Z"));
        assert_eq!(loops("M0 0a1 1 0 012 0z"), loops("M0 0 A1 1 0 0 1 2 0 Z"));
    }

    #[test]
    fn arc_end_vertex_is_the_written_point() {
        let p = parse_path("M1 0 A1 1 0 0 1 -1 0 A1 1 0 0 1 1 0 Z", 0).unwrap();
        let s = &p.subpaths[0].segments;
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].start, [-1.0, 0.0]);
        assert_eq!(p.written, 2);
    }

    #[test]
    fn closing_rules() {
        // Ending on the start point closes without Z; Z on the start point adds no segment.
        assert_eq!(loops("M0 0 L1 0 L0 1 L0 0"), loops("M0 0 L1 0 L0 1 Z"));
        let p = parse_path("M0 0 L1 0 L0 1 L0 0 Z", 0).unwrap();
        assert_eq!((p.written, p.subpaths[0].segments.len()), (3, 3));
        // Drawing after Z without M starts at the previous start.
        let l = loops("M0 0 L1 0 L0 1 Z L-1 0 L0 -1 Z");
        assert_eq!(l.len(), 2);
        assert_eq!(l[1][0], Curve::Line { a: [0.0, 0.0], b: [-1.0, 0.0] });
        // Open subpath: error at its end.
        match parse_path("M0 0 L1 0 L1 1 M5 5 L6 5 L6 6 Z", 3) {
            Err(Error::InvalidPath { loop_index: 3, offset: 15, .. }) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn zero_length_repeats_are_dropped_but_counted() {
        let p = parse_path("M0 0 L0 0 L1 0 L1 0 C1 0 1 0 1 0 L0 1 Z", 0).unwrap();
        let s = &p.subpaths[0].segments;
        assert_eq!(s.iter().map(|g| g.index).collect::<Vec<_>>(), vec![1, 4, 5]);
        assert_eq!(p.written, 6);
    }

    #[test]
    fn syntax_errors_have_offsets() {
        for (d, off) in [
            ("L0 0", 0),
            ("M0 0 L1 X", 8),
            ("M0 0 L1 0 L 1 1 Z 5", 18),
            ("M0 0 A1 1 0 2 0 1 1 Z", 12),
            ("M0 0 L1e 0", 7),
            ("", 0),
            ("M0 0 K", 5),
        ] {
            match parse_path(d, 0) {
                Err(Error::InvalidPath { offset, .. }) => assert_eq!(offset, off, "{d}"),
                other => panic!("{d}: {other:?}"),
            }
        }
    }
}
