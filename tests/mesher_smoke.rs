use p2mesh::{mesh, Curve, Domain, Loop, Options, Segment};

fn polygon(pts: &[[f64; 2]], h: f64, marker: i32) -> Loop {
    let n = pts.len();
    Loop {
        segments: (0..n)
            .map(|i| Segment {
                curve: Curve::Line { a: pts[i], b: pts[(i + 1) % n] },
                marker,
                h_start: h,
                h_end: h,
            })
            .collect(),
    }
}

fn circle(c: [f64; 2], r: f64, h: f64, marker: i32) -> Loop {
    let half = |th0: f64| Segment {
        curve: Curve::Arc { center: c, rx: r, ry: r, phi: 0.0, theta0: th0, dtheta: std::f64::consts::PI },
        marker,
        h_start: h,
        h_end: h,
    };
    Loop { segments: vec![half(0.0), half(std::f64::consts::PI)] }
}

#[test]
fn square_meshes_and_validates() {
    let d = Domain {
        loops: vec![polygon(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.1, 1)],
        ..Default::default()
    };
    let m = mesh(&d, &Options::default()).unwrap();
    m.validate().unwrap();
    eprintln!("square: {} nodes {} elements, report {:?}", m.node_count(), m.element_count(), m.report);
    assert!((m.linear_area() - 1.0).abs() < 1e-12);
}

#[test]
fn plate_with_hole() {
    let d = Domain {
        loops: vec![
            polygon(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]], 0.2, 1),
            circle([2.0, 2.0], 1.0, 0.05, 7),
        ],
        ..Default::default()
    };
    let m = mesh(&d, &Options::default()).unwrap();
    m.validate().unwrap();
    eprintln!("plate: {} nodes {} elements, report {:?}", m.node_count(), m.element_count(), m.report);
    let exact = 16.0 - std::f64::consts::PI;
    assert!((m.linear_area() - exact).abs() < 0.01, "{}", m.linear_area());
}

#[test]
fn quality_bound_met_on_plate() {
    let d = Domain {
        loops: vec![
            polygon(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]], 0.2, 1),
            circle([2.0, 2.0], 1.0, 0.05, 7),
        ],
        ..Default::default()
    };
    let m = mesh(&d, &Options::default().with_smooth(0)).unwrap();
    let mut worst = 180.0f64;
    for e in 0..m.element_count() {
        let v = m.element(e);
        let p: Vec<[f64; 2]> = v.iter().map(|&i| m.point(i)).collect();
        for k in 0..3 {
            let (a, b, c) = (p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            let u = [b[0] - a[0], b[1] - a[1]];
            let w = [c[0] - a[0], c[1] - a[1]];
            let ang = ((u[0] * w[0] + u[1] * w[1])
                / ((u[0] * u[0] + u[1] * u[1]).sqrt() * (w[0] * w[0] + w[1] * w[1]).sqrt()))
            .acos()
            .to_degrees();
            if ang < 20.0 {
                eprintln!("bad elem {e} angle {ang} at {:?}", p);
            }
            worst = worst.min(ang);
        }
    }
    eprintln!("worst {worst} unresolved {}", m.report.unresolved.len());
    assert!(worst >= 25.0 - 1e-9);
}
