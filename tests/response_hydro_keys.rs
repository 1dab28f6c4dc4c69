//! A hydrodynamic database keyed by node (issue 22 item 3: "key the hydro file by node id
//! and pontoon axes"): the shipped database keyed to the Bjørnafjord model's pontoon nodes
//! and axes gives the unkeyed problem exactly; a keyed file made for another structure (a
//! pontoon missing, a wrong node id, rotated axes) is refused before any eigen-solution, and a
//! malformed `nodes` list is refused naming the field.

use skewwind::bridge::hydro_db::HydroDatabase;
use skewwind::response::hydro::{HydroModel, SHIPPED};
use skewwind::response::{pontoon_keys, BridgeBase};
use std::sync::Arc;

fn shipped_json() -> serde_json::Value {
    serde_json::from_str(SHIPPED.unwrap().0).unwrap()
}

fn keys_json(keys: &[(usize, nalgebra::Matrix3<f64>)]) -> serde_json::Value {
    serde_json::Value::Array(
        keys.iter()
            .map(|(n, r)| {
                serde_json::json!({
                    "node": n,
                    "axes": (0..3).map(|i| (0..3).map(|j| r[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>()
                })
            })
            .collect(),
    )
}

fn keyed(nodes: serde_json::Value) -> Result<HydroDatabase, String> {
    let mut v = shipped_json();
    v["nodes"] = nodes;
    HydroDatabase::from_json_str(&v.to_string(), "keyed.json").map_err(|e| e.to_string())
}

#[test]
fn a_database_keyed_to_the_models_pontoons_gives_the_unkeyed_problem() {
    let base1 = BridgeBase::thesis(1).unwrap();
    let keys = pontoon_keys(&base1.model);
    assert!(keys.len() > 10, "{} pontoons", keys.len());
    // pontoon nodes follow the girder nodes (0-based ids)
    assert_eq!(keys[0].0, base1.model.geometry.n_girder_nodes());
    let db = keyed(keys_json(&keys)).unwrap();
    assert_eq!(db.nodes.as_ref().map(|n| n.len()), Some(keys.len()));
    let hm_keyed = HydroModel::FrequencyDependent(Arc::new(db));
    let plain = HydroDatabase::from_json_str(SHIPPED.unwrap().0, "shipped.json").unwrap();
    assert!(plain.nodes.is_none());
    let hm_plain = HydroModel::FrequencyDependent(Arc::new(plain));
    let b_k = BridgeBase::with_hydro(12, &hm_keyed).unwrap();
    let b_p = BridgeBase::with_hydro(12, &hm_plain).unwrap();
    assert_eq!(b_k.modes.omega2, b_p.modes.omega2);
    let p_k = b_k.problem_with(&hm_keyed).unwrap();
    let p_p = b_p.problem_with(&hm_plain).unwrap();
    let (hk, hp) = (p_k.hydro.unwrap(), p_p.hydro.unwrap());
    let (w, n) = (1.2, 12);
    let (mut mk, mut ck) = (faer::Mat::zeros(n, n), faer::Mat::zeros(n, n));
    let (mut mp, mut cp) = (faer::Mat::zeros(n, n), faer::Mat::zeros(n, n));
    hk.add_at(w, &mut mk, &mut ck).unwrap();
    hp.add_at(w, &mut mp, &mut cp).unwrap();
    assert_eq!(mk, mp);
    assert_eq!(ck, cp);
    assert!(
        ck[(0, 0)] != 0.0 || ck[(5, 5)] != 0.0,
        "the damping is projected"
    );
}

#[test]
fn a_keyed_database_for_another_structure_is_refused_with_the_node() {
    let base1 = BridgeBase::thesis(1).unwrap();
    let keys = pontoon_keys(&base1.model);
    let refused = |nodes: Vec<(usize, nalgebra::Matrix3<f64>)>, want: &str| {
        let db = keyed(keys_json(&nodes)).unwrap();
        let hm = HydroModel::FrequencyDependent(Arc::new(db));
        let e = BridgeBase::with_hydro(4, &hm).unwrap_err().to_string();
        assert!(
            e.contains("keyed.json") && e.contains(want),
            "want \"{want}\": {e}"
        );
    };
    // one pontoon short
    refused(keys[..keys.len() - 1].to_vec(), "pontoons");
    // a girder node instead of the first pontoon
    let mut k = keys.clone();
    k[0].0 = 100;
    refused(k, "node 100 is not a pontoon node");
    // the first pontoon's axes turned by 5° about z
    let mut k = keys.clone();
    let rz = nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), 5f64.to_radians());
    k[0].1 *= rz.matrix();
    refused(k, &format!("axes at node {}", keys[0].0));
}

#[test]
fn a_malformed_nodes_list_names_the_field() {
    let base1 = BridgeBase::thesis(1).unwrap();
    let keys = pontoon_keys(&base1.model);
    let cases: Vec<(serde_json::Value, &str)> = vec![
        (serde_json::json!({}), "`nodes`"),
        (serde_json::json!([]), "`nodes` is empty"),
        (
            serde_json::json!([{"node": -1, "axes": [[1,0,0],[0,1,0],[0,0,1]]}]),
            "nodes[0].node",
        ),
        (serde_json::json!([{"node": 3}]), "nodes[0].axes"),
        (
            serde_json::json!([{"node": 3, "axes": [[1,0,0],[0,1,0]]}]),
            "nodes[0].axes",
        ),
        (
            serde_json::json!([{"node": 3, "axes": [[2,0,0],[0,1,0],[0,0,1]]}]),
            "not a rotation",
        ),
        (
            serde_json::json!([{"node": 3, "axes": [[1,0,0],[0,1,0],[0,0,-1]]}]),
            "not a rotation",
        ),
        (
            serde_json::json!([{"node": 3, "axes": [[1,0,0],[0,1,0],[0,0,1]]}, {"node": 3, "axes": [[1,0,0],[0,1,0],[0,0,1]]}]),
            "listed twice",
        ),
    ];
    for (nodes, want) in cases {
        let e = keyed(nodes.clone()).unwrap_err();
        assert!(
            e.contains("keyed.json") && e.contains(want),
            "{nodes}: want \"{want}\": {e}"
        );
    }
    // and a well-formed list parses (the checks above are not a blanket refusal)
    assert!(keyed(keys_json(&keys)).is_ok());
}
