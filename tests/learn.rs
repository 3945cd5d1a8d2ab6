//! Learning mode: the trace is the real generator's record. Replayed on its own it rebuilds the
//! mesh of `p2mesh::mesh` bit for bit; every cavity is a Bowyer–Watson cavity (checked with
//! exact predicates independent of the crate's); stages come in the paper's order; tracing does
//! not change the mesh.

use std::collections::{BTreeMap, BTreeSet};

use p2mesh::{Domain, Method, Options, Reason, Stage, Step, Trace, Tri};
use robust::{incircle, orient2d, Coord};

fn domain(text: &str) -> Domain {
    Domain::from_json(text).unwrap()
}

/// Small domains covering straight and curved boundaries, holes and density points.
fn cases() -> Vec<(&'static str, Domain, Options)> {
    let o = Options::default();
    vec![
        (
            "l-shape p1 paper",
            domain(r#"{ "boundary": ["M 0 0 H 2 V 1 H 1 V 2 H 0 Z"], "h": 0.25 }"#),
            o.clone().with_renumber(Method::Paper),
        ),
        (
            "annulus p2 rcm",
            domain(
                r#"{ "boundary": ["M 2 0 A 2 2 0 1 1 -2 0 A 2 2 0 1 1 2 0 Z", "M 1 0 A 1 1 0 1 0 -1 0 A 1 1 0 1 0 1 0 Z"], "h": 0.3 }"#,
            ),
            o.clone().with_order(2).with_renumber(Method::Rcm),
        ),
        (
            "graded rectangle with a density point, p2 none",
            domain(
                r#"{ "boundary": [{ "path": "M 0 0 L 4 0 L 4 2 L 0 2 Z", "h": [0.06, 0.5, 0.5, 0.2] }], "sizes": [{ "at": [1, 1], "h": 0.1 }] }"#,
            ),
            o.clone().with_order(2).with_renumber(Method::None),
        ),
        (
            "plate with a hole, no smoothing, sloan",
            domain(
                r#"{ "boundary": ["M 0 0 H 3 V 2 H 0 Z", "M 2 1 A 0.5 0.5 0 1 0 1 1 A 0.5 0.5 0 1 0 2 1 Z"], "h": 0.2 }"#,
            ),
            o.clone().with_smooth(0).with_renumber(Method::Sloan),
        ),
        (
            "sharp wedge, curved, smoothing boundary",
            domain(r#"{ "boundary": ["M 0 0 L 3 0 Q 2 0.6 0.2 0.45 Z"], "h": 0.15 }"#),
            Options { smooth_boundary: true, smooth: 5, ..o.clone() }.with_order(2),
        ),
    ]
}

fn c(p: [f64; 2]) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// A triangle as a key that ignores the rotation of its corners.
fn key(nodes: [u32; 3]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&i| nodes[i]).unwrap();
    [nodes[k], nodes[(k + 1) % 3], nodes[(k + 2) % 3]]
}

/// The generator's state rebuilt from the steps by this test's own replay: points and slots.
struct State {
    points: Vec<[f64; 2]>,
    slots: BTreeMap<u32, Tri>,
}

impl State {
    fn remove(&mut self, t: &Tri) {
        assert_eq!(
            self.slots.remove(&t.slot).as_ref(),
            Some(t),
            "removed triangle {t:?} is not in the state"
        );
    }
    fn add(&mut self, t: &Tri) {
        assert!(self.slots.insert(t.slot, *t).is_none(), "slot {} filled twice", t.slot);
    }
}

/// Replays `trace`, checking every insertion's cavity on the way, and returns the final
/// coordinates and elements.
fn replay_and_check(name: &str, trace: &Trace) -> (Vec<f64>, Vec<u32>) {
    let mut s = State { points: Vec::new(), slots: BTreeMap::new() };
    let mut out: Option<(Vec<f64>, Vec<u32>, usize)> = None; // coords, elements, nodes per element
    let mut cavities = 0;
    for (i, step) in trace.steps.iter().enumerate() {
        match step {
            Step::BoundaryNodes { nodes, points, .. } => assert_eq!(nodes.len(), points.len()),
            Step::BoundaryTriangulation { points, triangles, .. } => {
                s.points = points.clone();
                triangles.iter().for_each(|t| s.add(t));
            }
            Step::Insertion { node, point, cavity, fan, reason, .. } => {
                assert_eq!(*node as usize, s.points.len(), "{name} step {i}: node ids in creation order");
                check_cavity(name, i, &s, *node, *point, cavity, fan, *reason);
                cavities += 1;
                s.points.push(*point);
                cavity.iter().for_each(|t| s.remove(t));
                fan.iter().for_each(|t| s.add(t));
            }
            Step::Smoothing { moved, .. } => {
                for &(v, p) in moved {
                    assert!(v >= 3 && (v as usize) < s.points.len());
                    s.points[v as usize] = p;
                }
            }
            Step::Flips { removed, added, .. } => {
                assert_eq!(removed.len(), added.len(), "flips keep the triangle count");
                removed.iter().for_each(|t| s.remove(t));
                added.iter().for_each(|t| s.add(t));
            }
            Step::MidNodes { mesh, boundary_mid_nodes } => {
                // The corners are the replayed 3-node mesh, unchanged.
                let (coords, elements) = output(&s, trace.shift);
                assert_eq!(
                    bits(&mesh.coords[..coords.len()]),
                    bits(&coords),
                    "{name}: mid-node mesh corners"
                );
                let corners: Vec<u32> = mesh.elements.chunks(6).flat_map(|e| e[..3].to_vec()).collect();
                assert_eq!(corners, elements, "{name}: mid-node mesh elements");
                assert_eq!(boundary_mid_nodes.len(), mesh.boundary_markers.len());
                out = Some((mesh.coords.clone(), mesh.elements.clone(), 6));
            }
            Step::Renumbering { node_old_to_new, element_new_to_old, .. } => {
                let (coords, elements, k) = out.take().unwrap_or_else(|| {
                    let (c, e) = output(&s, trace.shift);
                    (c, e, 3)
                });
                let n = coords.len() / 2;
                let mut new_coords = vec![f64::NAN; 2 * n];
                let mut seen = vec![false; n];
                for (old, &new) in node_old_to_new.iter().enumerate() {
                    assert!(!std::mem::replace(&mut seen[new as usize], true), "{name}: not a permutation");
                    new_coords[2 * new as usize] = coords[2 * old];
                    new_coords[2 * new as usize + 1] = coords[2 * old + 1];
                }
                let new_elements = element_new_to_old
                    .iter()
                    .flat_map(|&e| {
                        elements[k * e as usize..k * e as usize + k]
                            .iter()
                            .map(|&v| node_old_to_new[v as usize])
                    })
                    .collect();
                out = Some((new_coords, new_elements, k));
            }
        }
    }
    assert!(cavities > 0, "{name}: no insertions");
    match out {
        Some((coords, elements, _)) => (coords, elements),
        None => output(&s, trace.shift),
    }
}

/// The 3-node output of a state: inside triangles in slot order, used nodes in creation order.
fn output(s: &State, shift: [f64; 2]) -> (Vec<f64>, Vec<u32>) {
    let inside: Vec<&Tri> = s.slots.values().filter(|t| t.inside).collect();
    let used: BTreeSet<u32> = inside.iter().flat_map(|t| t.nodes).collect();
    let id: BTreeMap<u32, u32> = used.iter().enumerate().map(|(i, &v)| (v, i as u32)).collect();
    let coords = used
        .iter()
        .flat_map(|&v| [s.points[v as usize][0] + shift[0], s.points[v as usize][1] + shift[1]])
        .collect();
    (coords, inside.iter().flat_map(|t| t.nodes.map(|v| id[&v])).collect())
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// A valid Bowyer–Watson cavity of `p`: its triangles are in the state; each one's circumcircle
/// strictly contains p (except the two on the edge a boundary split divides); it is connected;
/// its boundary is star-shaped from p (every boundary edge turns counter-clockwise around p);
/// the fan is exactly (a, b, node) for each boundary edge a→b.
#[allow(clippy::too_many_arguments)]
fn check_cavity(
    name: &str,
    i: usize,
    s: &State,
    node: u32,
    p: [f64; 2],
    cavity: &[Tri],
    fan: &[Tri],
    reason: Reason,
) {
    let at = |v: u32| s.points[v as usize];
    assert!(!cavity.is_empty(), "{name} step {i}: empty cavity");
    for t in cavity {
        assert_eq!(s.slots.get(&t.slot), Some(t), "{name} step {i}: cavity triangle not in the state");
    }
    // Directed edges of the cavity; an edge whose reverse is also there is interior.
    let edges: BTreeSet<(u32, u32)> =
        cavity.iter().flat_map(|t| (0..3).map(move |k| (t.nodes[k], t.nodes[(k + 1) % 3]))).collect();
    let boundary: Vec<(u32, u32)> =
        edges.iter().copied().filter(|&(a, b)| !edges.contains(&(b, a))).collect();
    let mut exceptions = 0;
    for t in cavity {
        let [a, b, cc] = t.nodes.map(at);
        if incircle(c(a), c(b), c(cc), c(p)) > 0.0 {
            continue;
        }
        // Documented exception: a boundary split removes both triangles on the split edge,
        // which divides the domain from the outside (or a hole): the triangle must share a side
        // with a cavity triangle on the other side of the boundary.
        assert_eq!(
            reason,
            Reason::BoundarySplit,
            "{name} step {i}: triangle {t:?} does not contain the point"
        );
        let on_split = cavity.iter().any(|u| {
            u.inside != t.inside
                && (0..3).any(|k| {
                    let (a, b) = (t.nodes[k], t.nodes[(k + 1) % 3]);
                    (0..3).any(|j| (u.nodes[j], u.nodes[(j + 1) % 3]) == (b, a))
                })
        });
        assert!(on_split, "{name} step {i}: split triangle {t:?} is not on the split edge");
        exceptions += 1;
    }
    assert!(exceptions <= 2, "{name} step {i}: {exceptions} triangles without the point");
    // Connected through shared sides.
    let mut reached = BTreeSet::from([cavity[0].slot]);
    let mut stack = vec![cavity[0]];
    while let Some(t) = stack.pop() {
        for u in cavity {
            let shares = (0..3).any(|k| {
                let (a, b) = (t.nodes[k], t.nodes[(k + 1) % 3]);
                (0..3).any(|j| (u.nodes[j], u.nodes[(j + 1) % 3]) == (b, a))
            });
            if shares && reached.insert(u.slot) {
                stack.push(*u);
            }
        }
    }
    assert_eq!(reached.len(), cavity.len(), "{name} step {i}: cavity not connected");
    // A disk: two more boundary edges than triangles, and star-shaped from p.
    assert_eq!(boundary.len(), cavity.len() + 2, "{name} step {i}: cavity is not a disk");
    for &(a, b) in &boundary {
        assert!(
            orient2d(c(at(a)), c(at(b)), c(p)) > 0.0,
            "{name} step {i}: boundary edge {a}-{b} does not see p"
        );
    }
    let want: BTreeSet<[u32; 3]> = boundary.iter().map(|&(a, b)| key([a, b, node])).collect();
    let got: BTreeSet<[u32; 3]> = fan.iter().map(|t| key(t.nodes)).collect();
    assert_eq!(got, want, "{name} step {i}: the fan is not the cavity boundary joined to the node");
    assert_eq!(fan.len(), want.len());
}

#[test]
fn replaying_the_trace_rebuilds_the_mesh_bit_for_bit() {
    for (name, d, o) in cases() {
        let trace = p2mesh::trace(&d, &o).unwrap();
        let mesh = p2mesh::mesh(&d, &o).unwrap();
        let (coords, elements) = replay_and_check(name, &trace);
        assert_eq!(bits(&coords), bits(&mesh.coords), "{name}: coordinates");
        assert_eq!(elements, mesh.elements, "{name}: elements");
        // The crate's own replay (used for drawing) agrees.
        let own = trace.replay_mesh().unwrap();
        assert_eq!(bits(&own.coords), bits(&mesh.coords), "{name}: crate replay coordinates");
        assert_eq!(own.elements, mesh.elements, "{name}: crate replay elements");
    }
}

#[test]
fn tracing_does_not_change_the_mesh() {
    for (name, d, o) in cases() {
        let trace = p2mesh::trace(&d, &o).unwrap();
        assert_eq!(trace.mesh, p2mesh::mesh(&d, &o).unwrap(), "{name}");
        trace.mesh.validate().unwrap();
    }
}

#[test]
fn stages_come_in_the_papers_order_and_match_the_report() {
    for (name, d, o) in cases() {
        let trace = p2mesh::trace(&d, &o).unwrap();
        let stages: Vec<Stage> = trace.steps.iter().map(Step::stage).collect();
        assert!(stages.windows(2).all(|w| w[0] <= w[1]), "{name}: stages out of order");
        let count = |f: &dyn Fn(&Step) -> bool| trace.steps.iter().filter(|s| f(s)).count();
        let loops = d.loops.len();
        assert_eq!(count(&|s| matches!(s, Step::BoundaryNodes { .. })), loops, "{name}");
        assert_eq!(count(&|s| matches!(s, Step::BoundaryTriangulation { .. })), 1, "{name}");
        let r = &trace.mesh.report;
        assert_eq!(
            count(&|s| matches!(s, Step::Insertion { stage: Stage::Density, .. })),
            r.density_nodes as usize
        );
        assert_eq!(
            count(&|s| matches!(s, Step::Insertion { stage: Stage::Refinement | Stage::CurveRepair, .. })),
            r.refinement_nodes as usize,
            "{name}"
        );
        assert_eq!(count(&|s| matches!(s, Step::Smoothing { .. })), r.smoothing_sweeps as usize, "{name}");
        // Every change of the triangulation is a recorded insertion, except the smoothing flips.
        assert!(trace
            .steps
            .iter()
            .all(|s| !matches!(s, Step::Flips { stage, .. } if *stage != Stage::Smoothing)));
        assert_eq!(count(&|s| matches!(s, Step::Flips { .. })) > 0, r.smoothing_flips > 0, "{name}");
        assert_eq!(count(&|s| matches!(s, Step::MidNodes { .. })), usize::from(o.order == 2), "{name}");
        assert_eq!(
            count(&|s| matches!(s, Step::Renumbering { .. })),
            usize::from(o.renumber != Method::None)
        );
        // Boundary splits are on curves, density nodes are not.
        for s in &trace.steps {
            if let Step::Insertion { stage, reason, .. } = s {
                assert_eq!(*stage == Stage::Density, *reason == Reason::Density, "{name}");
            }
        }
        assert!(count(&|s| matches!(s, Step::Insertion { reason: Reason::Density, .. })) > 0, "{name}");
    }
}

#[test]
fn renumbering_step_reports_the_renumberings_metrics() {
    let d = domain(r#"{ "boundary": ["M 0 0 H 3 V 1 H 0 Z"], "h": 0.2 }"#);
    let o = Options::default().with_renumber(Method::Paper);
    let trace = p2mesh::trace(&d, &o).unwrap();
    let plain = p2mesh::mesh(&d, &Options { renumber: Method::None, ..o.clone() }).unwrap();
    let (_, expected) = p2mesh::renumber(&plain, Method::Paper).unwrap();
    let Some(Step::Renumbering { before, after, method, .. }) = trace.steps.last() else {
        panic!("no renumbering")
    };
    assert_eq!((*before, *after, *method), (expected.before, expected.after, Method::Paper));
    assert!(after.total_profile < before.total_profile);
}

#[test]
fn a_mesh_past_the_trace_limit_is_a_typed_error() {
    let d = domain(r#"{ "boundary": ["M 0 0 H 1 V 1 H 0 Z"], "h": 0.01 }"#);
    let e = p2mesh::trace(&d, &Options::default()).unwrap_err();
    assert_eq!(e.code(), "TOO_LARGE", "{e}");
    assert!(p2mesh::mesh(&d, &Options::default()).unwrap().node_count() > p2mesh::TRACE_MAX_NODES as usize);
    // Many boundary nodes are refused before any interior work.
    let d = domain(r#"{ "boundary": ["M 0 0 H 100 V 1 H 0 Z"], "h": 0.02 }"#);
    assert_eq!(p2mesh::trace(&d, &Options::default()).unwrap_err().code(), "TOO_LARGE");
}

#[test]
fn every_stage_draws_and_consecutive_steps_differ() {
    let (_, d, o) = cases().swap_remove(1);
    let trace = p2mesh::trace(&d, &o).unwrap();
    let (w, h) = (160, 120);
    let draw = |i: usize| p2mesh::render_step(&trace, i, w, h, 1.0, false).unwrap();
    for stage in Stage::ALL {
        let Some(i) = trace.first_step_of(stage) else {
            // Refinement and the curve repair only run when some element needs them.
            assert!(matches!(stage, Stage::Refinement | Stage::CurveRepair), "{stage:?} is missing");
            continue;
        };
        let img = draw(i);
        assert_eq!(img.len(), (w * h * 4) as usize);
        let ink = img.chunks(4).filter(|p| p[..3] != [255, 255, 255]).count();
        assert!(ink > (w * h / 20) as usize, "{stage:?}: only {ink} pixels drawn");
        if i + 1 < trace.steps.len() {
            assert_ne!(img, draw(i + 1), "{stage:?}: step {i} and the next look the same");
        }
    }
    // Focused on a cavity, an insertion fills more of the view with the cavity's colour.
    let orange = |img: &[u8]| {
        img.chunks(4).filter(|p| p[0] > 220 && p[0] as i32 - p[2] as i32 > 60 && p[1] > 140).count()
    };
    let i = trace.steps.iter().rposition(|s| matches!(s, Step::Insertion { .. })).unwrap();
    let focused = p2mesh::render_step(&trace, i, w, h, 1.0, true).unwrap();
    assert!(orange(&focused) > 4 * orange(&draw(i)).max(1), "focus zooms in on the cavity");
    let e = p2mesh::render_step(&trace, trace.steps.len(), w, h, 1.0, false).unwrap_err();
    assert_eq!(e.code(), "BAD_OPTION");
}
