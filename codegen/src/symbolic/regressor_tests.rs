//! The regressor in the graph against the graph's own Newton–Euler: Y π is
//! τ without the armature, on a chain with a revolute, a helical and a
//! prismatic joint off the origin (so that every T_j is not the identity)
//! and a field mass and anchor.

use screwgen_testkit::Rng;

use super::super::dynamics::{input_index, Dynamics, InputSlot};
use super::*;
use crate::model::{Body, HomePose, Joint, Motion, Parameter, ScalarType, Term, TermVector};

fn body(mass: Term, com: [f64; 3], inertia: [[f64; 3]; 3]) -> Body {
    Body {
        mass,
        center_of_mass: com.map(Term::Const),
        inertia: inertia.map(|row| row.map(Term::Const)),
        armature: Term::Const(0.0),
    }
}

fn chain() -> Chain {
    let constant = |v: [f64; 3]| -> TermVector { v.map(Term::Const) };
    let joint = |motion, body| Joint {
        name: None,
        motion,
        limits: None,
        velocity_limit: None,
        effort_limit: None,
        body,
    };
    Chain {
        scalar: ScalarType::F64,
        joints: vec![
            joint(
                Motion::Revolute {
                    axis: [0.0, 0.0, 1.0],
                    point: [Term::Parameter(1), Term::Const(0.1), Term::Const(0.0)],
                },
                body(
                    Term::Const(2.0),
                    [0.3, 0.1, 0.2],
                    [
                        [0.02, 0.001, 0.0],
                        [0.001, 0.03, 0.002],
                        [0.0, 0.002, 0.025],
                    ],
                ),
            ),
            joint(
                Motion::Helical {
                    axis: [0.6, 0.0, 0.8],
                    point: constant([0.5, 0.2, 0.3]),
                    pitch: Term::Const(0.05),
                },
                body(
                    Term::Const(1.5),
                    [0.6, 0.3, 0.2],
                    [[0.01, 0.0, 0.0], [0.0, 0.012, 0.0], [0.0, 0.0, 0.008]],
                ),
            ),
            joint(
                Motion::Prismatic {
                    direction: [0.0, 1.0, 0.0],
                },
                body(Term::Parameter(0), [0.7, 0.5, 0.1], [[0.0; 3]; 3]),
            ),
        ],
        home_pose: HomePose {
            rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            translation: constant([0.7, 0.5, 0.1]),
        },
        parameters: vec![
            Parameter {
                name: "payload".into(),
            },
            Parameter { name: "x0".into() },
        ],
        snap: 1e-9,
    }
}

#[test]
fn y_pi_is_newton_euler() {
    let chain = chain();
    let n = chain.dof();
    let mut graph = Graph::new();
    let regressor = Regressor::build(&mut graph, &chain);
    let dynamics = Dynamics::build(&mut graph, &chain);
    assert_eq!(regressor.torques.len(), 10 * n * n);
    assert_eq!(regressor.parameters.len(), 10 * n);
    // Body j moves no joint after it: Y[i, 10 j + k] = 0 for i > j.
    for j in 0..n {
        for i in j + 1..n {
            for k in 0..10 {
                let entry = regressor.torques[(10 * j + k) * n + i];
                assert!(graph.is_constant(entry, 0.0), "Y[{i}, {}]", 10 * j + k);
            }
        }
    }
    let live = graph.live(regressor.torques.iter().copied());
    assert_eq!(
        graph.cost(&live).sin_cos,
        2,
        "the prismatic joint turns nothing"
    );
    let mut rng = Rng::new(23);
    for _ in 0..20 {
        let parameters = [rng.uniform(0.5, 2.0), rng.uniform(-0.3, 0.3)];
        let theta: Vec<f64> = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
        let mut inputs = vec![0.0; input_index(InputSlot::Torque(n - 1), n) + 1];
        for j in 0..n {
            inputs[input_index(InputSlot::Rate(j), n)] = rng.uniform(-2.0, 2.0);
            inputs[input_index(InputSlot::Acceleration(j), n)] = rng.uniform(-2.0, 2.0);
        }
        for k in 0..3 {
            inputs[input_index(InputSlot::Gravity(k), n)] = rng.uniform(-10.0, 10.0);
        }
        let values = graph.evaluate_all_with_inputs(&parameters, &theta, &inputs);
        let value = |id: NodeId| values[id.index()];
        for i in 0..n {
            let y_pi: f64 = (0..10 * n)
                .map(|c| value(regressor.torques[c * n + i]) * value(regressor.parameters[c]))
                .sum();
            let tau = value(dynamics.inverse[i]);
            assert!(
                (y_pi - tau).abs() <= 1e-12 * (1.0 + tau.abs()),
                "τ_{i}: Y π = {y_pi}, Newton–Euler {tau}"
            );
        }
        // π of the field mass reads the field.
        assert_eq!(value(regressor.parameters[20]), parameters[0]);
        assert!((value(regressor.parameters[21]) - 0.7 * parameters[0]).abs() < 1e-15);
    }
}
