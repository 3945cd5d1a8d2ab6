//! Node and element renumbering: exact profile anchors (REFERENCES.md), a brute-force metrics
//! cross-check, permutation and mesh-consistency properties, and reductions on shuffled
//! structured triangle grids.

use std::collections::BTreeMap;

use p2mesh::renumber::{dof_metrics, element_front, element_order, metrics, node_order, Graph};
use p2mesh::{renumber, Mesh, Method, Metrics, NONE};

// ---------------------------------------------------------------- seeded randomness

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // splitmix64
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i as u64 + 1) as usize;
            v.swap(i, j);
        }
    }
    fn permutation(&mut self, n: usize) -> Vec<u32> {
        let mut p: Vec<u32> = (0..n as u32).collect();
        self.shuffle(&mut p);
        p
    }
}

// ---------------------------------------------------------------- brute force

/// Adjacency lists straight from an edge list (no use of `Graph`).
fn lists(n: usize, edges: &[[u32; 2]]) -> Vec<Vec<u32>> {
    let mut adj = vec![Vec::new(); n];
    for &[a, b] in edges {
        if a != b {
            if !adj[a as usize].contains(&b) {
                adj[a as usize].push(b);
            }
            if !adj[b as usize].contains(&a) {
                adj[b as usize].push(a);
            }
        }
    }
    adj
}

/// Metrics by the definitions: f_i scanned per row, wf_i = 1 + |adj(S_i) \ S_i| by sets.
fn brute(adj: &[Vec<u32>], new_to_old: &[u32]) -> Metrics {
    let n = adj.len();
    if n == 0 {
        return Metrics::default();
    }
    let mut pos = vec![0usize; n];
    for (i, &v) in new_to_old.iter().enumerate() {
        pos[v as usize] = i;
    }
    let (mut b, mut e) = (0u64, 0u64);
    for (i, &v) in new_to_old.iter().enumerate().take(n) {
        let v = v as usize;
        let f = adj[v].iter().map(|&u| pos[u as usize]).chain([i]).min().unwrap();
        b = b.max((i - f) as u64);
        e += (i - f) as u64;
    }
    let mut in_s = vec![false; n];
    let (mut max_wf, mut sum_sq) = (0u64, 0f64);
    for i in 0..n {
        in_s[new_to_old[i] as usize] = true;
        let mut outside = vec![false; n];
        for (v, adjv) in adj.iter().enumerate() {
            if in_s[v] {
                for &u in adjv {
                    if !in_s[u as usize] {
                        outside[u as usize] = true;
                    }
                }
            }
        }
        let wf = 1 + outside.iter().filter(|&&x| x).count() as u64;
        max_wf = max_wf.max(wf);
        sum_sq += (wf * wf) as f64;
    }
    Metrics {
        half_bandwidth: b,
        envelope: e,
        total_profile: e + n as u64,
        average_profile: (e + n as u64) as f64 / n as f64,
        max_wavefront: max_wf,
        rms_wavefront: (sum_sq / n as f64).sqrt(),
    }
}

fn assert_same(a: &Metrics, b: &Metrics) {
    assert_eq!(a.half_bandwidth, b.half_bandwidth);
    assert_eq!(a.envelope, b.envelope);
    assert_eq!(a.total_profile, b.total_profile);
    assert_eq!(a.max_wavefront, b.max_wavefront);
    assert!((a.average_profile - b.average_profile).abs() < 1e-9 * (1.0 + b.average_profile));
    assert!((a.rms_wavefront - b.rms_wavefront).abs() < 1e-9 * (1.0 + b.rms_wavefront));
}

fn is_permutation(order: &[u32], n: usize) -> bool {
    let mut s = order.to_vec();
    s.sort_unstable();
    s == (0..n as u32).collect::<Vec<_>>()
}

fn identity(n: usize) -> Vec<u32> {
    (0..n as u32).collect()
}

fn random_graph(rng: &mut Rng, n: usize, m: usize) -> (Graph, Vec<[u32; 2]>) {
    let edges: Vec<[u32; 2]> =
        (0..m).map(|_| [rng.below(n as u64) as u32, rng.below(n as u64) as u32]).collect();
    (Graph::from_edges(n, &edges).unwrap(), edges)
}

fn element_edges(elements: &[u32], k: usize) -> Vec<[u32; 2]> {
    let mut edges = Vec::new();
    for el in elements.chunks_exact(k) {
        for a in 0..k {
            for b in a + 1..k {
                edges.push([el[a], el[b]]);
            }
        }
    }
    edges
}

// ---------------------------------------------------------------- structured meshes

/// A structured triangle mesh of `nx × ny` corner nodes on the unit spacing grid, each cell split
/// along a diagonal (alternating when `alternate`), with node labels and element order shuffled
/// by `rng` (identity when `None`). `order` 2 adds a mid-node per edge (also shuffled).
fn grid_mesh(nx: usize, ny: usize, order: u8, alternate: bool, rng: Option<&mut Rng>) -> Mesh {
    let mut tris: Vec<[usize; 3]> = Vec::new();
    let id = |i: usize, j: usize| j * nx + i;
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if alternate && (i + j) % 2 == 1 {
                tris.push([a, b, d]);
                tris.push([b, c, d]);
            } else {
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            }
        }
    }
    let mut pts: Vec<[f64; 2]> = (0..nx * ny).map(|v| [(v % nx) as f64, (v / nx) as f64]).collect();
    // Mid-nodes, one per undirected edge, in order of first use.
    let mut elements: Vec<Vec<usize>> = tris.iter().map(|t| t.to_vec()).collect();
    if order == 2 {
        let mut mid: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        for el in elements.iter_mut() {
            let t = [el[0], el[1], el[2]];
            for s in 0..3 {
                let (a, b) = (t[s], t[(s + 1) % 3]);
                let key = (a.min(b), a.max(b));
                let m = *mid.entry(key).or_insert_with(|| {
                    pts.push([(pts[a][0] + pts[b][0]) / 2.0, (pts[a][1] + pts[b][1]) / 2.0]);
                    pts.len() - 1
                });
                el.push(m);
            }
        }
    }
    let n = pts.len();
    let (label, elements) = match rng {
        Some(r) => {
            let label = r.permutation(n);
            let mut els = elements;
            r.shuffle(&mut els);
            (label, els)
        }
        None => (identity(n), elements),
    };
    let mut coords = vec![0.0; 2 * n];
    for (old, p) in pts.iter().enumerate() {
        let l = label[old] as usize;
        coords[2 * l] = p[0];
        coords[2 * l + 1] = p[1];
    }
    let elements: Vec<u32> = elements.iter().flat_map(|el| el.iter().map(|&v| label[v])).collect();
    assemble(coords, order, elements)
}

/// Neighbours, boundary edges and markers of a mesh from its coordinates and elements.
fn assemble(coords: Vec<f64>, order: u8, elements: Vec<u32>) -> Mesh {
    let k = if order == 2 { 6 } else { 3 };
    let ne = elements.len() / k;
    let n = coords.len() / 2;
    let mut side: BTreeMap<(u32, u32), (usize, usize)> = BTreeMap::new();
    for e in 0..ne {
        for i in 0..3 {
            side.insert((elements[k * e + i], elements[k * e + (i + 1) % 3]), (e, i));
        }
    }
    let mut neighbors = vec![NONE; 3 * ne];
    let mut boundary_edges = Vec::new();
    let mut node_markers = vec![0; n];
    for e in 0..ne {
        for i in 0..3 {
            let (a, b) = (elements[k * e + i], elements[k * e + (i + 1) % 3]);
            match side.get(&(b, a)) {
                Some(&(f, _)) => neighbors[3 * e + i] = f as u32,
                None => {
                    boundary_edges.extend([a, b]);
                    node_markers[a as usize] = 1;
                    node_markers[b as usize] = 1;
                    if k == 6 {
                        let m = elements[k * e + 3 + i];
                        boundary_edges.push(m);
                        node_markers[m as usize] = 1;
                    }
                }
            }
        }
    }
    let nb = boundary_edges.len() / (order as usize + 1);
    Mesh {
        coords,
        order,
        elements,
        neighbors,
        node_markers,
        boundary_edges,
        boundary_markers: vec![1; nb],
        ..Default::default()
    }
}

fn mesh_graph(mesh: &Mesh) -> Graph {
    Graph::from_elements(&mesh.elements, mesh.nodes_per_element(), mesh.node_count()).unwrap()
}

const METHODS: [Method; 5] = [Method::None, Method::Paper, Method::Rcm, Method::Sloan, Method::Best];

// ---------------------------------------------------------------- exact anchors

fn grid4_edges() -> Vec<[u32; 2]> {
    let mut edges = Vec::new();
    for j in 0..4u32 {
        for i in 0..4u32 {
            if i < 3 {
                edges.push([4 * j + i, 4 * j + i + 1]);
            }
            if j < 3 {
                edges.push([4 * j + i, 4 * j + i + 4]);
            }
        }
    }
    edges
}

#[test]
fn grid4_antidiagonal_anchor() {
    let g = Graph::from_edges(16, &grid4_edges()).unwrap();
    let mut order = Vec::new();
    for d in 0..7u32 {
        for i in 0..4u32 {
            if d >= i && d - i < 4 {
                order.push(4 * (d - i) + i);
            }
        }
    }
    assert!(is_permutation(&order, 16));
    let m = metrics(&g, &order);
    assert_eq!(m.envelope, 46);
    assert_eq!(m.half_bandwidth, 4);
    assert_eq!(m.max_wavefront, 5);
    assert!((m.rms_wavefront * m.rms_wavefront - 16.375).abs() < 1e-12);
    assert_eq!(m.total_profile, 62);
    assert!((m.average_profile - 62.0 / 16.0).abs() < 1e-12);
    assert_same(&m, &brute(&lists(16, &grid4_edges()), &order));
}

const BOOST_EDGES: [[u32; 2]; 14] = [
    [0, 3],
    [0, 5],
    [1, 2],
    [1, 4],
    [1, 6],
    [1, 9],
    [2, 3],
    [2, 4],
    [3, 5],
    [3, 8],
    [4, 6],
    [5, 6],
    [5, 7],
    [6, 7],
];

#[test]
fn boost_graph_anchor() {
    let g = Graph::from_edges(10, &BOOST_EDGES).unwrap();
    let m0 = metrics(&g, &identity(10));
    assert_eq!((m0.half_bandwidth, m0.envelope), (8, 32));
    let m = metrics(&g, &[0, 8, 5, 7, 3, 6, 4, 2, 1, 9]);
    assert_eq!((m.half_bandwidth, m.envelope), (4, 18));

    let rcm = node_order(&g, Method::Rcm, None);
    assert!(is_permutation(&rcm, 10));
    let mr = metrics(&g, &rcm);
    assert!(mr.half_bandwidth <= 4 && mr.envelope <= 18, "rcm {mr:?} order {rcm:?}");

    let sloan = node_order(&g, Method::Sloan, None);
    assert!(is_permutation(&sloan, 10));
    let ms = metrics(&g, &sloan);
    assert!(ms.envelope <= 18, "sloan {ms:?} order {sloan:?}");

    let paper = node_order(&g, Method::Paper, None);
    assert!(is_permutation(&paper, 10));
    assert!(metrics(&g, &paper).envelope < 32);
}

// ---------------------------------------------------------------- metrics

#[test]
fn fast_metrics_match_brute_force_and_sum_wavefronts() {
    let mut rng = Rng(7);
    for round in 0..60 {
        let n = 1 + rng.below(40) as usize;
        let m = rng.below(3 * n as u64 + 1) as usize;
        let (g, edges) = random_graph(&mut rng, n, m);
        let perm = rng.permutation(n);
        let fast = metrics(&g, &perm);
        let slow = brute(&lists(n, &edges), &perm);
        assert_same(&fast, &slow);
        // Σ wf_i = n + E, through the mean: average profile = (E + n) / n = mean wf.
        assert_eq!(fast.total_profile, fast.envelope + n as u64, "round {round}");
        let mut in_s = vec![false; n];
        let adj = lists(n, &edges);
        let mut sum = 0u64;
        for &v in &perm {
            in_s[v as usize] = true;
            let mut out = vec![false; n];
            for (x, ax) in adj.iter().enumerate() {
                if in_s[x] {
                    ax.iter().filter(|&&u| !in_s[u as usize]).for_each(|&u| out[u as usize] = true);
                }
            }
            sum += 1 + out.iter().filter(|&&o| o).count() as u64;
        }
        assert_eq!(sum, n as u64 + fast.envelope);
    }
}

#[test]
fn dof_metrics_match_the_expanded_graph() {
    let mut rng = Rng(11);
    for _ in 0..30 {
        let n = 1 + rng.below(25) as usize;
        let m = rng.below(3 * n as u64) as usize;
        let (g, edges) = random_graph(&mut rng, n, m);
        let perm = rng.permutation(n);
        for k in [1u32, 2, 3] {
            let ku = k as usize;
            // dof d = k·node + j; the dof numbering follows the node numbering node-major.
            let mut dof_edges = Vec::new();
            for v in 0..n as u32 {
                for a in 0..k {
                    for b in a + 1..k {
                        dof_edges.push([k * v + a, k * v + b]);
                    }
                }
            }
            for &[a, b] in &edges {
                for x in 0..k {
                    for y in 0..k {
                        dof_edges.push([k * a + x, k * b + y]);
                    }
                }
            }
            let dof_perm: Vec<u32> = perm.iter().flat_map(|&v| (0..k).map(move |j| k * v + j)).collect();
            let slow = brute(&lists(ku * n, &dof_edges), &dof_perm);
            assert_same(&dof_metrics(&g, &perm, k), &slow);
        }
    }
    let g = Graph::from_edges(3, &[[0, 1]]).unwrap();
    assert_eq!(dof_metrics(&g, &[0, 1, 2], 0), Metrics::default());
}

#[test]
fn metrics_never_panic_on_bad_orders() {
    let g = Graph::from_edges(4, &[[0, 1], [1, 2], [2, 3]]).unwrap();
    // Completed to [3, 1, 0, 2]: rows 3,1,0,2.
    let a = metrics(&g, &[3, 3, 99, 1]);
    let b = metrics(&g, &[3, 1, 0, 2]);
    assert_eq!(a, b);
    assert_eq!(metrics(&Graph::from_edges(0, &[]).unwrap(), &[]), Metrics::default());
}

// ---------------------------------------------------------------- orders

#[test]
fn every_order_is_a_permutation() {
    let mut rng = Rng(3);
    let mut graphs = vec![
        Graph::from_edges(0, &[]).unwrap(),
        Graph::from_edges(1, &[]).unwrap(),
        Graph::from_edges(5, &[]).unwrap(),
        Graph::from_edges(7, &[[0, 1], [2, 3], [3, 4], [4, 2]]).unwrap(),
    ];
    for _ in 0..40 {
        let n = 1 + rng.below(60) as usize;
        let m = rng.below(2 * n as u64) as usize; // sparse: several components, isolated nodes
        graphs.push(random_graph(&mut rng, n, m).0);
    }
    for g in &graphs {
        let n = g.node_count();
        let flags: Vec<bool> = (0..n).map(|v| v % 3 == 0).collect();
        for m in METHODS {
            assert!(is_permutation(&node_order(g, m, None), n), "{m} n={n}");
            assert!(is_permutation(&node_order(g, m, Some(&flags)), n), "{m} n={n}");
            assert!(is_permutation(&node_order(g, m, Some(&[])), n), "{m} n={n}");
        }
    }
}

#[test]
fn components_are_numbered_one_after_another() {
    // Two paths 0-2-4 and 1-3-5 plus isolated 6: each method keeps a component contiguous.
    let g = Graph::from_edges(7, &[[0, 2], [2, 4], [1, 3], [3, 5]]).unwrap();
    for m in [Method::Paper, Method::Rcm, Method::Sloan] {
        let o = node_order(&g, m, None);
        let comp = |v: u32| if v == 6 { 2 } else { v % 2 };
        let labels: Vec<u32> = o.iter().map(|&v| comp(v)).collect();
        assert_eq!(labels, vec![0, 0, 0, 1, 1, 1, 2], "{m}: {o:?}");
        assert_eq!(metrics(&g, &o).half_bandwidth, 1, "{m}");
    }
}

#[test]
fn best_is_the_smallest_total_profile() {
    let mut rng = Rng(5);
    let mesh = grid_mesh(12, 9, 1, true, Some(&mut rng));
    let g = mesh_graph(&mesh);
    let p = |m| metrics(&g, &node_order(&g, m, None)).total_profile;
    let best = p(Method::Best);
    assert_eq!(best, p(Method::Paper).min(p(Method::Rcm)).min(p(Method::Sloan)));
    let (_, r) = renumber(&mesh, Method::Best).unwrap();
    assert_ne!(r.method, Method::Best);
    assert_ne!(r.method, Method::None);
}

#[test]
fn method_names_round_trip() {
    for m in METHODS {
        assert_eq!(m.as_str().parse::<Method>().unwrap(), m);
    }
    let e = "RCM".parse::<Method>().unwrap_err();
    assert_eq!(e.code(), "BAD_OPTION");
}

// ---------------------------------------------------------------- reductions on grids

#[test]
fn shuffled_grid_profiles_drop_fivefold() {
    let mut rng = Rng(2026);
    let mesh = grid_mesh(30, 30, 1, false, Some(&mut rng));
    let g = mesh_graph(&mesh);
    let before = metrics(&g, &identity(g.node_count()));
    let mut envelopes = BTreeMap::new();
    for m in [Method::Paper, Method::Rcm, Method::Sloan, Method::Best] {
        let (_, r) = renumber(&mesh, m).unwrap();
        assert_eq!(r.before, before);
        assert!(r.after.total_profile * 5 <= before.total_profile, "{m}: {:?} vs {before:?}", r.after);
        assert!(r.after.half_bandwidth * 5 <= before.half_bandwidth, "{m}: {:?} vs {before:?}", r.after);
        envelopes.insert(m.as_str(), r.after.envelope);
    }
    assert!(envelopes["sloan"] <= envelopes["rcm"], "{envelopes:?}");
}

#[test]
fn shuffled_six_node_grid_profiles_drop_fivefold() {
    let mut rng = Rng(99);
    let mesh = grid_mesh(16, 12, 2, true, Some(&mut rng));
    for m in [Method::Paper, Method::Rcm, Method::Sloan] {
        let (_, r) = renumber(&mesh, m).unwrap();
        assert!(r.after.total_profile * 5 <= r.before.total_profile, "{m}: {r:?}");
        assert!(r.after.half_bandwidth * 5 <= r.before.half_bandwidth, "{m}: {r:?}");
    }
}

/// Mesh-like graphs that are not structured: cells of an `nx × ny` grid split along random
/// diagonals, about one cell in twelve removed (holes, ragged boundary).
fn irregular_elements(rng: &mut Rng, nx: u32, ny: u32) -> Vec<u32> {
    let id = |i: u32, j: u32| j * (nx + 1) + i;
    let mut elements = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            if rng.below(12) == 0 {
                continue;
            }
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if rng.below(2) == 0 {
                elements.extend([a, b, c, a, c, d]);
            } else {
                elements.extend([a, b, d, b, c, d]);
            }
        }
    }
    elements
}

#[test]
fn sloan_beats_rcm_beats_forward_numbering_on_irregular_meshes() {
    // REFERENCES.md: Sloan's envelope is 8–16 % below RCM's and its max wavefront 13–21 % below
    // on 2D triangle meshes; reversing Cuthill–McKee saves 6–9 %. Summed over seeded meshes:
    // Sloan ≥ 5 % below RCM (envelope and max wavefront), RCM ≥ 3 % below the paper's forward
    // level-by-level numbering.
    let mut rng = Rng(5);
    let (mut sloan, mut rcm, mut paper) = (Metrics::default(), Metrics::default(), Metrics::default());
    for _ in 0..10 {
        let (nx, ny) = (20 + rng.below(30) as u32, 10 + rng.below(30) as u32);
        let elements = irregular_elements(&mut rng, nx, ny);
        let g = Graph::from_elements(&elements, 3, ((nx + 1) * (ny + 1)) as usize).unwrap();
        for (m, acc) in [(Method::Sloan, &mut sloan), (Method::Rcm, &mut rcm), (Method::Paper, &mut paper)] {
            let r = metrics(&g, &node_order(&g, m, None));
            acc.envelope += r.envelope;
            acc.max_wavefront += r.max_wavefront;
        }
    }
    assert!(sloan.envelope * 100 <= rcm.envelope * 95, "sloan {sloan:?} rcm {rcm:?}");
    assert!(sloan.max_wavefront * 100 <= rcm.max_wavefront * 95, "sloan {sloan:?} rcm {rcm:?}");
    assert!(rcm.envelope * 100 <= paper.envelope * 97, "rcm {rcm:?} paper {paper:?}");
}

// ---------------------------------------------------------------- the permuted mesh

fn check_renumbered(mesh: &Mesh, out: &Mesh) {
    mesh.validate().unwrap();
    out.validate().unwrap();
    let k = mesh.nodes_per_element();
    let (n, ne) = (mesh.node_count(), mesh.element_count());
    assert_eq!((out.node_count(), out.element_count()), (n, ne));
    // Recover the node map from coordinates (all distinct on a grid).
    let key = |m: &Mesh, v: usize| (m.coords[2 * v].to_bits(), m.coords[2 * v + 1].to_bits());
    let by_point: BTreeMap<_, usize> = (0..n).map(|v| (key(mesh, v), v)).collect();
    let new_to_old: Vec<usize> = (0..n).map(|v| by_point[&key(out, v)]).collect();
    for (v, &old) in new_to_old.iter().enumerate() {
        assert_eq!(out.node_markers[v], mesh.node_markers[old]);
    }
    // Each new element is an old one, node for node in the same positions (CCW, mid-nodes).
    let mut old_of: BTreeMap<Vec<u32>, usize> = BTreeMap::new();
    for e in 0..ne {
        old_of.insert(mesh.element(e).to_vec(), e);
    }
    let mut elem_new_to_old = vec![0usize; ne];
    for (e, old) in elem_new_to_old.iter_mut().enumerate() {
        let mapped: Vec<u32> = out.element(e).iter().map(|&v| new_to_old[v as usize] as u32).collect();
        *old = *old_of.get(&mapped).expect("element kept with its node order");
    }
    let mut seen = elem_new_to_old.clone();
    seen.sort_unstable();
    assert_eq!(seen, (0..ne).collect::<Vec<_>>());
    for e in 0..ne {
        for i in 0..3 {
            let nb = out.neighbors[3 * e + i];
            let old_nb = mesh.neighbors[3 * elem_new_to_old[e] + i];
            if nb == NONE {
                assert_eq!(old_nb, NONE);
            } else {
                assert_eq!(elem_new_to_old[nb as usize] as u32, old_nb);
            }
        }
    }
    let be = k / 3 + 1;
    assert_eq!(out.boundary_edges.len(), mesh.boundary_edges.len());
    for (a, b) in out.boundary_edges.iter().zip(&mesh.boundary_edges) {
        assert_eq!(new_to_old[*a as usize] as u32, *b);
    }
    assert_eq!(out.boundary_markers, mesh.boundary_markers);
    assert_eq!(out.boundary_edges.len() / be, out.boundary_markers.len());
}

#[test]
fn renumbered_meshes_stay_valid() {
    let mut rng = Rng(42);
    for order in [1u8, 2] {
        for alternate in [false, true] {
            let mesh = grid_mesh(7, 5, order, alternate, Some(&mut rng));
            for m in METHODS {
                let (out, r) = renumber(&mesh, m).unwrap();
                check_renumbered(&mesh, &out);
                let g = mesh_graph(&out);
                assert_eq!(r.after, metrics(&g, &identity(g.node_count())), "{m}");
                if m == Method::None {
                    assert_eq!(out, mesh);
                    assert_eq!(r.after, r.before);
                }
                let f = element_front(
                    &out.elements,
                    out.nodes_per_element(),
                    out.node_count(),
                    &identity(out.element_count()),
                );
                assert_eq!((f.max, f.rms), (r.max_front, r.rms_front));
            }
        }
    }
}

#[test]
fn empty_and_bad_meshes() {
    let empty = Mesh { order: 1, ..Default::default() };
    let (out, r) = renumber(&empty, Method::Best).unwrap();
    assert!(out.elements.is_empty() && out.coords.is_empty());
    assert_eq!(r.after, Metrics::default());
    assert!(node_order(&Graph::from_edges(0, &[]).unwrap(), Method::Best, None).is_empty());
    assert!(element_order(&[], 3, &[]).is_empty());

    let mut bad = grid_mesh(3, 3, 1, false, None);
    bad.elements[4] = 99;
    assert_eq!(renumber(&bad, Method::Rcm).unwrap_err().code(), "INVALID_MESH");
    let mut bad = grid_mesh(3, 3, 1, false, None);
    bad.neighbors[0] = 77;
    assert!(renumber(&bad, Method::Rcm).is_err());
    let mut bad = grid_mesh(3, 3, 1, false, None);
    bad.elements.pop();
    assert!(renumber(&bad, Method::Sloan).is_err());
    let mut bad = grid_mesh(3, 3, 1, false, None);
    bad.boundary_edges[0] = 1000;
    assert!(renumber(&bad, Method::Paper).is_err());
}

// ---------------------------------------------------------------- element order and front

#[test]
fn paper_element_order_has_a_smaller_front_than_random() {
    let mut rng = Rng(8);
    for order in [1u8, 2] {
        let mesh = grid_mesh(20, 14, order, true, Some(&mut rng));
        let k = mesh.nodes_per_element();
        let g = mesh_graph(&mesh);
        let nodes = node_order(&g, Method::Paper, None);
        let elems = element_order(&mesh.elements, k, &nodes);
        assert!(is_permutation(&elems, mesh.element_count()));
        let paper = element_front(&mesh.elements, k, mesh.node_count(), &elems);
        let random =
            element_front(&mesh.elements, k, mesh.node_count(), &rng.permutation(mesh.element_count()));
        assert!(paper.rms * 2.0 < random.rms, "paper {paper:?} random {random:?}");
        assert!(paper.max < random.max);
    }
}

#[test]
fn element_order_follows_the_node_order() {
    // §5.2: the element of new number 1 contains the node of new number 1, and each element's
    // smallest new node number is non-decreasing along the element order.
    let mut rng = Rng(13);
    let mesh = grid_mesh(9, 8, 1, false, Some(&mut rng));
    let g = mesh_graph(&mesh);
    let nodes = node_order(&g, Method::Sloan, None);
    let mut pos = vec![0u32; nodes.len()];
    for (i, &v) in nodes.iter().enumerate() {
        pos[v as usize] = i as u32;
    }
    let elems = element_order(&mesh.elements, 3, &nodes);
    let lows: Vec<u32> = elems
        .iter()
        .map(|&e| mesh.element(e as usize).iter().map(|&v| pos[v as usize]).min().unwrap())
        .collect();
    assert_eq!(lows[0], 0);
    assert!(lows.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn brute_force_agrees_on_mesh_graphs() {
    let mut rng = Rng(21);
    let mesh = grid_mesh(6, 5, 2, true, Some(&mut rng));
    let g = mesh_graph(&mesh);
    let adj = lists(mesh.node_count(), &element_edges(&mesh.elements, 6));
    for m in METHODS {
        let o = node_order(&g, m, None);
        assert_same(&metrics(&g, &o), &brute(&adj, &o));
    }
}

#[test]
fn garbage_meshes_give_errors_not_panics() {
    let mut rng = Rng(77);
    let mut ok = 0;
    for round in 0..400 {
        let order = [0u8, 1, 2, 3][rng.below(4) as usize];
        let n = rng.below(12) as usize;
        let k = if order == 2 { 6 } else { 3 };
        let ne = rng.below(6) as usize;
        let id = |r: &mut Rng| if r.below(20) == 0 { NONE } else { r.below(n as u64 + 2) as u32 };
        let mut mesh = Mesh {
            coords: (0..2 * n + (rng.below(8) == 0) as usize).map(|i| i as f64).collect(),
            order,
            elements: (0..k * ne + (rng.below(8) == 0) as usize).map(|_| id(&mut rng)).collect(),
            neighbors: (0..3 * ne)
                .map(|_| if rng.below(2) == 0 { NONE } else { rng.below(ne as u64 + 1) as u32 })
                .collect(),
            node_markers: vec![0; n],
            boundary_edges: (0..2 * rng.below(4) as usize).map(|_| id(&mut rng)).collect(),
            ..Default::default()
        };
        if rng.below(4) == 0 {
            mesh.neighbors.clear();
            mesh.node_markers.clear();
        }
        for m in METHODS {
            if let Ok((out, r)) = renumber(&mesh, m) {
                ok += 1;
                assert_eq!(out.node_count(), mesh.node_count(), "round {round}");
                assert_eq!(out.elements.len(), mesh.elements.len(), "round {round}");
                assert_ne!(r.method, Method::Best);
            }
        }
    }
    assert!(ok > 0);
}
