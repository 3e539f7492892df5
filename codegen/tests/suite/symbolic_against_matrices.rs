//! Stage 3 checked numerically: every route through the expression graph
//! against a plain 4 x 4 matrix product of exponentials (the exponential by
//! its power series, no Rodrigues), and J^s by finite differences of it.

use nalgebra::{Matrix4, Vector6};
use screwgen_codegen::__private::model::{
    Chain, HomePose, Joint, Motion, Parameter, ScalarType, Term,
};
use screwgen_codegen::__private::symbolic::{BodyJacobianRoute, Graph, Kinematics, PoseRoute};
use screwgen_testkit::se3::{expm, hat, rigid_inverse, vee};
use screwgen_testkit::Rng;

fn joint_twist(joint: &Joint, parameters: &[f64]) -> Vector6<f64> {
    let eval = |v: &[Term; 3]| v.clone().map(|t| t.evaluate(parameters));
    match &joint.motion {
        Motion::Prismatic { direction } => {
            Vector6::new(direction[0], direction[1], direction[2], 0.0, 0.0, 0.0)
        }
        Motion::Revolute { axis, point } | Motion::Helical { axis, point, .. } => {
            let q = eval(point);
            let w = *axis;
            let h = match &joint.motion {
                Motion::Helical { pitch, .. } => pitch.evaluate(parameters),
                _ => 0.0,
            };
            let v = [
                -(w[1] * q[2] - w[2] * q[1]) + h * w[0],
                -(w[2] * q[0] - w[0] * q[2]) + h * w[1],
                -(w[0] * q[1] - w[1] * q[0]) + h * w[2],
            ];
            Vector6::new(v[0], v[1], v[2], w[0], w[1], w[2])
        }
    }
}

/// The product of the joints' 4 x 4 exponentials (the kit's power series,
/// no Rodrigues) and the home pose.
fn forward(chain: &Chain, parameters: &[f64], theta: &[f64]) -> Matrix4<f64> {
    let mut g = Matrix4::<f64>::identity();
    for (joint, &angle) in chain.joints.iter().zip(theta) {
        g *= expm(&hat(&(joint_twist(joint, parameters) * angle)));
    }
    let mut home = Matrix4::<f64>::identity();
    for i in 0..3 {
        for j in 0..3 {
            home[(i, j)] = chain.home_pose.rotation[i][j];
        }
        home[(i, 3)] = chain.home_pose.translation[i].evaluate(parameters);
    }
    g * home
}

/// (∂g/∂θ_i g⁻¹)^∨ and (g⁻¹ ∂g/∂θ_i)^∨ by central differences.
fn jacobians_by_differences(
    chain: &Chain,
    parameters: &[f64],
    theta: &[f64],
) -> (Vec<Vector6<f64>>, Vec<Vector6<f64>>) {
    let step = 1e-6;
    let g = forward(chain, parameters, theta);
    let g_inv = rigid_inverse(&g);
    let mut spatial = Vec::new();
    let mut body = Vec::new();
    for i in 0..theta.len() {
        let mut plus = theta.to_vec();
        let mut minus = theta.to_vec();
        plus[i] += step;
        minus[i] -= step;
        let dg =
            (forward(chain, parameters, &plus) - forward(chain, parameters, &minus)) / (2.0 * step);
        spatial.push(vee(&(dg * g_inv)));
        body.push(vee(&(g_inv * dg)));
    }
    (spatial, body)
}

/// The kit's seeded generator, with the chains' terms.
trait Terms {
    fn term(&mut self) -> Term;
}

impl Terms for Rng {
    fn term(&mut self) -> Term {
        match self.pick(4) {
            0 => Term::Const(0.0),
            1 => Term::Parameter(0),
            2 => Term::Add(Box::new(Term::Parameter(1)), Box::new(Term::Const(0.25))),
            _ => Term::Const(self.uniform(-1.0, 1.0)),
        }
    }
}

fn random_chain(rng: &mut Rng, dof: usize) -> Chain {
    let joints = (0..dof)
        .map(|_| {
            let motion = match rng.pick(3) {
                0 => Motion::Prismatic {
                    direction: rng.unit_vector(),
                },
                1 => Motion::Helical {
                    axis: rng.unit_vector(),
                    point: [rng.term(), rng.term(), rng.term()],
                    pitch: Term::Mul(Box::new(Term::Parameter(1)), Box::new(Term::Const(0.3))),
                },
                _ => Motion::Revolute {
                    axis: rng.unit_vector(),
                    point: [rng.term(), rng.term(), rng.term()],
                },
            };
            Joint {
                name: None,
                motion,
                limits: None,
                velocity_limit: None,
                effort_limit: None,
                body: screwgen_codegen::__private::model::Body::massless(),
            }
        })
        .collect();
    let (s, c) = rng.uniform(-3.0, 3.0).sin_cos();
    Chain {
        scalar: ScalarType::F64,
        joints,
        home_pose: HomePose {
            rotation: [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
            translation: [rng.term(), rng.term(), Term::Parameter(0)],
        },
        parameters: vec![
            Parameter { name: "a".into() },
            Parameter { name: "b".into() },
        ],
        snap: 1e-9,
    }
}

fn assert_close(what: &str, found: f64, expected: f64, tolerance: f64) {
    assert!(
        (found - expected).abs() <= tolerance,
        "{what}: found {found}, expected {expected}"
    );
}

#[test]
fn every_route_matches_the_matrix_exponential_product() {
    let mut rng = Rng::new(0x5eed_1234_abcd_ef01);
    for case in 0..60 {
        let dof = 1 + case % 7;
        let chain = random_chain(&mut rng, dof);
        let parameters = [rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0)];
        let theta: Vec<f64> = (0..dof).map(|_| rng.uniform(-3.0, 3.0)).collect();

        let mut graph = Graph::new();
        let kinematics = Kinematics::build(&mut graph, &chain);
        let values = graph.evaluate_all(&parameters, &theta);
        let value = |id: screwgen_codegen::__private::symbolic::NodeId| values[id.index()];

        let g = forward(&chain, &parameters, &theta);
        for route in [PoseRoute::Prefix, PoseRoute::Suffix] {
            let pose = kinematics.pose_outputs(route);
            for i in 0..3 {
                for j in 0..3 {
                    assert_close(
                        &format!("case {case} {route:?} R[{i}][{j}]"),
                        value(pose[3 * i + j]),
                        g[(i, j)],
                        1e-10,
                    );
                }
                assert_close(
                    &format!("case {case} {route:?} p[{i}]"),
                    value(pose[9 + i]),
                    g[(i, 3)],
                    1e-10,
                );
            }
        }
        let (spatial, body) = jacobians_by_differences(&chain, &parameters, &theta);
        let js = kinematics.spatial_outputs();
        for column in 0..dof {
            for row in 0..6 {
                assert_close(
                    &format!("case {case} J^s[{row}][{column}]"),
                    value(js[6 * column + row]),
                    spatial[column][row],
                    1e-6,
                );
            }
        }
        for route in [
            BodyJacobianRoute::InverseAdjointOfSpatial,
            BodyJacobianRoute::SuffixProducts,
        ] {
            let jb = kinematics.body_outputs(route);
            for column in 0..dof {
                for row in 0..6 {
                    assert_close(
                        &format!("case {case} {route:?} J^b[{row}][{column}]"),
                        value(jb[6 * column + row]),
                        body[column][row],
                        1e-6,
                    );
                }
            }
        }
    }
}
