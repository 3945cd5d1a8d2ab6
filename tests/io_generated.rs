//! Exports of a generated mesh (a plate with a circular hole, two markers) read back.

mod io_support;

use io_support::assert_same_mesh;
use p2mesh::{mesh, read_msh, write, Curve, Domain, Format, Loop, Options, Segment};

fn plate() -> Domain {
    let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]];
    let outer = Loop {
        segments: (0..4)
            .map(|i| Segment {
                curve: Curve::Line { a: pts[i], b: pts[(i + 1) % 4] },
                marker: 1 + i as i32,
                h_start: 0.4,
                h_end: 0.4,
            })
            .collect(),
    };
    let half = |th0: f64| Segment {
        curve: Curve::Arc {
            center: [1.7, 1.4],
            rx: 0.8,
            ry: 0.8,
            phi: 0.0,
            theta0: th0,
            dtheta: std::f64::consts::PI,
        },
        marker: 9,
        h_start: 0.15,
        h_end: 0.15,
    };
    let hole = Loop { segments: vec![half(0.0), half(std::f64::consts::PI)] };
    Domain { loops: vec![outer, hole], ..Default::default() }
}

#[test]
fn generated_mesh_round_trips_through_msh() {
    for order in [1, 2] {
        let m = mesh(&plate(), &Options::default().with_order(order)).unwrap();
        m.validate().unwrap();
        assert_eq!(m.order, order);
        for format in [Format::Msh41, Format::Msh22] {
            let back = read_msh(&write(&m, format).unwrap()).unwrap();
            assert_same_mesh(&m, &back, &format!("order {order} {format:?}"));
        }
        for format in [Format::Vtk, Format::Vtu, Format::Json, Format::Svg, Format::TriangleNode] {
            assert!(!write(&m, format).unwrap().is_empty());
        }
    }
}
