//! Stage 3 checked numerically: every route through the expression graph
//! against a plain 4 x 4 matrix product of exponentials (the exponential by
//! its power series, no Rodrigues), and J^s by finite differences of it.

// Matrix code reads best indexed.
#![allow(clippy::needless_range_loop)]

use screwgen_codegen::__private::model::{
    Chain, HomePose, Joint, Motion, Parameter, ScalarType, Term,
};
use screwgen_codegen::__private::symbolic::{BodyJacobianRoute, Graph, Kinematics, PoseRoute};
use screwgen_testkit::Rng;

type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn identity() -> M4 {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    m
}

/// exp of the 4 x 4 matrix `a` by scaling and squaring its Taylor series.
fn expm(a: &M4) -> M4 {
    let norm: f64 = a.iter().flatten().map(|x| x.abs()).sum();
    let squarings = (norm.max(1.0).log2().ceil() as i32 + 4).max(0);
    let scale = 0.5f64.powi(squarings);
    let scaled: M4 = a.map(|row| row.map(|x| x * scale));
    let mut sum = identity();
    let mut term = identity();
    for k in 1..30 {
        term = mul(&term, &scaled).map(|row| row.map(|x| x / k as f64));
        for i in 0..4 {
            for j in 0..4 {
                sum[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..squarings {
        sum = mul(&sum, &sum);
    }
    sum
}

fn twist_hat(xi: [f64; 6]) -> M4 {
    let [v0, v1, v2, w0, w1, w2] = xi;
    [
        [0.0, -w2, w1, v0],
        [w2, 0.0, -w0, v1],
        [-w1, w0, 0.0, v2],
        [0.0, 0.0, 0.0, 0.0],
    ]
}

fn inverse(g: &M4) -> M4 {
    let mut h = identity();
    for i in 0..3 {
        for j in 0..3 {
            h[i][j] = g[j][i];
        }
        h[i][3] = -(0..3).map(|k| g[k][i] * g[k][3]).sum::<f64>();
    }
    h
}

fn vee(m: &M4) -> [f64; 6] {
    [m[0][3], m[1][3], m[2][3], m[2][1], m[0][2], m[1][0]]
}

fn joint_twist(joint: &Joint, parameters: &[f64]) -> [f64; 6] {
    let eval = |v: &[Term; 3]| v.clone().map(|t| t.evaluate(parameters));
    match &joint.motion {
        Motion::Prismatic { direction } => {
            [direction[0], direction[1], direction[2], 0.0, 0.0, 0.0]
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
            [v[0], v[1], v[2], w[0], w[1], w[2]]
        }
    }
}

fn forward(chain: &Chain, parameters: &[f64], theta: &[f64]) -> M4 {
    let mut g = identity();
    for (joint, &angle) in chain.joints.iter().zip(theta) {
        let xi = joint_twist(joint, parameters).map(|x| x * angle);
        g = mul(&g, &expm(&twist_hat(xi)));
    }
    let mut home = identity();
    for i in 0..3 {
        for j in 0..3 {
            home[i][j] = chain.home_pose.rotation[i][j];
        }
        home[i][3] = chain.home_pose.translation[i].evaluate(parameters);
    }
    mul(&g, &home)
}

/// (∂g/∂θ_i g⁻¹)^∨ and (g⁻¹ ∂g/∂θ_i)^∨ by central differences.
fn jacobians_by_differences(
    chain: &Chain,
    parameters: &[f64],
    theta: &[f64],
) -> (Vec<[f64; 6]>, Vec<[f64; 6]>) {
    let step = 1e-6;
    let g = forward(chain, parameters, theta);
    let g_inv = inverse(&g);
    let mut spatial = Vec::new();
    let mut body = Vec::new();
    for i in 0..theta.len() {
        let mut plus = theta.to_vec();
        let mut minus = theta.to_vec();
        plus[i] += step;
        minus[i] -= step;
        let (gp, gm) = (
            forward(chain, parameters, &plus),
            forward(chain, parameters, &minus),
        );
        let mut dg = [[0.0; 4]; 4];
        for r in 0..4 {
            for c in 0..4 {
                dg[r][c] = (gp[r][c] - gm[r][c]) / (2.0 * step);
            }
        }
        spatial.push(vee(&mul(&dg, &g_inv)));
        body.push(vee(&mul(&g_inv, &dg)));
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
                        g[i][j],
                        1e-10,
                    );
                }
                assert_close(
                    &format!("case {case} {route:?} p[{i}]"),
                    value(pose[9 + i]),
                    g[i][3],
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
