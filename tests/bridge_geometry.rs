use approx::assert_relative_eq;
use skewwind::bridge::{BridgeError, GeometryParams};

#[test]
fn table4_default_geometry() {
    let g = GeometryParams::default().generate().unwrap();
    assert_eq!(g.n_girder_nodes(), 201);
    assert_eq!(g.n_pontoons(), 49);
    assert_eq!(g.n_nodes(), 250);
    assert_eq!(g.pontoon_girder_node.first(), Some(&4));
    assert_eq!(g.pontoon_girder_node.last(), Some(&196));
    // first node at the origin, girder at 14.5 m, pontoons at the water plane
    assert_relative_eq!(g.girder_nodes[0].xy().norm(), 0.0, epsilon = 1e-12);
    assert!(g.girder_nodes.iter().all(|p| (p.z - 14.5).abs() < 1e-12));
    assert!(g.pontoon_nodes.iter().all(|p| p.z == 0.0));
    // mid-span: X = R sin(0.5), Y = -R (1 - cos 0.5)
    let mid = g.girder_nodes[100];
    assert_relative_eq!(mid.x, 5000.0 * 0.5f64.sin(), epsilon = 1e-9);
    assert_relative_eq!(mid.y, -5000.0 * (1.0 - 0.5f64.cos()), epsilon = 1e-9);
    assert_relative_eq!(mid.y, -612.087_190, epsilon = 1e-5);
    // symmetric ends, chord of the whole arc = 2 R sin(0.5)
    let end = g.girder_nodes[200];
    assert_relative_eq!(end.x, 2.0 * 5000.0 * 0.5f64.sin(), epsilon = 1e-9);
    assert_relative_eq!(end.y, 0.0, epsilon = 1e-9);
    // element chord 2 R sin(L/2R)
    let chord = (g.girder_nodes[1] - g.girder_nodes[0]).norm();
    assert_relative_eq!(
        chord,
        2.0 * 5000.0 * (25.0f64 / 10000.0).sin(),
        epsilon = 1e-9
    );
    // pontoon p sits under girder node 4(p+1)
    for (p, &k) in g.pontoon_girder_node.iter().enumerate() {
        assert_eq!(k, 4 * (p + 1));
        assert_relative_eq!(g.pontoon_nodes[p].x, g.girder_nodes[k].x);
        assert_relative_eq!(g.pontoon_nodes[p].y, g.girder_nodes[k].y);
    }
}

#[test]
fn local_axes_follow_fig14_and_notes() {
    let g = GeometryParams::default().generate().unwrap();
    for f in g
        .girder_element_frames
        .iter()
        .chain(&g.girder_node_frames)
        .chain(&g.pontoon_frames)
        .chain(&g.column_frames)
    {
        assert_relative_eq!(
            f * f.transpose(),
            nalgebra::Matrix3::<f64>::identity(),
            epsilon = 1e-12
        );
        assert_relative_eq!(f.determinant(), 1.0, epsilon = 1e-12);
    }
    // girder x along the element, y horizontal, z up
    let f0 = g.girder_element_frames[0];
    let d = (g.girder_nodes[1] - g.girder_nodes[0]).normalize();
    assert_relative_eq!(f0.row(0).transpose(), d, epsilon = 1e-12);
    assert_relative_eq!(f0[(1, 2)], 0.0, epsilon = 1e-15);
    assert_relative_eq!(f0[(2, 2)], 1.0, epsilon = 1e-12);
    // the arc starts heading at -0.5 rad from X (Table 4: d/dθ (R sin θ, -R cos θ))
    let th: f64 = -0.5 + 0.5 * 25.0 / 5000.0;
    assert_relative_eq!(f0[(0, 0)], th.cos(), epsilon = 1e-12);
    assert_relative_eq!(f0[(0, 1)], th.sin(), epsilon = 1e-12);
    // pontoon: x_p = y_g, y_p = -x_g at its girder node
    for (p, &k) in g.pontoon_girder_node.iter().enumerate() {
        let gf = g.girder_node_frames[k];
        let pf = g.pontoon_frames[p];
        assert_relative_eq!(
            pf.row(0).into_owned(),
            gf.row(1).into_owned(),
            epsilon = 1e-12
        );
        assert_relative_eq!(
            pf.row(1).into_owned(),
            -gf.row(0).into_owned(),
            epsilon = 1e-12
        );
        // column axis vertical, from the pontoon up
        assert_relative_eq!(g.column_frames[p][(0, 2)], 1.0, epsilon = 1e-12);
        // node frame = mean of adjacent element directions = tangent at node k
        let thk = -0.5 + k as f64 * 25.0 / 5000.0;
        assert_relative_eq!(gf[(0, 0)], thk.cos(), epsilon = 1e-12);
        assert_relative_eq!(gf[(0, 1)], thk.sin(), epsilon = 1e-12);
    }
}

fn err(p: GeometryParams) -> String {
    match p.generate() {
        Err(BridgeError::Geometry(s)) => s,
        other => panic!("expected a geometry error, got {other:?}"),
    }
}

#[test]
fn table4_assertions_are_errors() {
    let d = GeometryParams::default();
    assert!(err(GeometryParams { span: 110.0, ..d }).contains("span 110"));
    assert!(err(GeometryParams {
        arc_length: 5050.0,
        ..d
    })
    .contains("arc length 5050"));
    assert!(err(GeometryParams {
        arc_radius: -1.0,
        ..d
    })
    .contains("arc_radius"));
    assert!(err(GeometryParams {
        elem_length: f64::NAN,
        ..d
    })
    .contains("elem_length"));
    assert!(err(GeometryParams {
        arc_length: 100.0,
        ..d
    })
    .contains("no pontoon"));
    assert!(err(GeometryParams {
        arc_radius: 700.0,
        ..d
    })
    .contains("full circle"));
    // a valid other discretisation: 50 m elements (Fig. 17's coarse model)
    let g = GeometryParams {
        elem_length: 50.0,
        ..d
    }
    .generate()
    .unwrap();
    assert_eq!(g.n_girder_nodes(), 101);
    assert_eq!(g.pontoon_girder_node[0], 2);
}
