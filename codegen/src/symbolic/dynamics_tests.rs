//! The dynamics routes evaluated in the graph against a plain f64 oracle of
//! another formulation: the Lagrangian. M = Σ_k m_k J_vᵀ J_v + J_ωᵀ R I_c Rᵀ J_ω
//! (+ armature) from each body's COM Jacobian in base coordinates,
//! g = −Σ_k m_k J_vᵀ g, and the Coriolis and centrifugal torques
//! Ṁ θ̇ − ½ ∂(θ̇ᵀ M θ̇)/∂θ by central differences of M.

// Matrix code reads best indexed.
#![allow(clippy::needless_range_loop)]

use screwgen_testkit::Rng;

use super::*;
use crate::model::{Body, HomePose, Joint, Motion, Parameter, TermVector};

type V3 = [f64; 3];
type M3 = [[f64; 3]; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: V3, b: V3) -> f64 {
    (0..3).map(|i| a[i] * b[i]).sum()
}

fn mat_vec(m: &M3, v: V3) -> V3 {
    [0, 1, 2].map(|i| dot(m[i], v))
}

fn mat_mat(a: &M3, b: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn transpose(m: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[j][i]))
}

fn rodrigues(axis: V3, angle: f64) -> M3 {
    let (s, c) = angle.sin_cos();
    let k = [
        [0.0, -axis[2], axis[1]],
        [axis[2], 0.0, -axis[0]],
        [-axis[1], axis[0], 0.0],
    ];
    let k2 = mat_mat(&k, &k);
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| f64::from(u8::from(i == j)) + s * k[i][j] + (1.0 - c) * k2[i][j])
    })
}

/// A joint in plain numbers: axis (or direction), point, pitch, kind.
#[derive(Clone, Copy)]
enum Kind {
    Revolute,
    Prismatic,
    Helical(f64),
}

struct Plain {
    kind: Kind,
    axis: V3,
    point: V3,
    mass: f64,
    com: V3,
    inertia: M3,
    armature: f64,
}

/// Each body's rotation R̄_k and centre of mass c_k, and each joint's current
/// axis ω'_j and point o_j, at θ.
struct Pose {
    rotations: Vec<M3>,
    coms: Vec<V3>,
    axes: Vec<V3>,
    points: Vec<V3>,
}

fn pose(joints: &[Plain], theta: &[f64]) -> Pose {
    let mut rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut translation = [0.0; 3];
    let apply = |r: &M3, t: V3, x: V3| {
        let y = mat_vec(r, x);
        [y[0] + t[0], y[1] + t[1], y[2] + t[2]]
    };
    let mut out = Pose {
        rotations: vec![],
        coms: vec![],
        axes: vec![],
        points: vec![],
    };
    for (joint, &angle) in joints.iter().zip(theta) {
        out.axes.push(mat_vec(&rotation, joint.axis));
        out.points.push(apply(&rotation, translation, joint.point));
        // E x = R (x − q) + q + d.
        let (r, d) = match joint.kind {
            Kind::Revolute => (rodrigues(joint.axis, angle), [0.0; 3]),
            Kind::Helical(h) => (
                rodrigues(joint.axis, angle),
                joint.axis.map(|x| h * angle * x),
            ),
            Kind::Prismatic => (rodrigues(joint.axis, 0.0), joint.axis.map(|x| angle * x)),
        };
        let rq = mat_vec(&r, joint.point);
        let local_t = [0, 1, 2].map(|i| joint.point[i] - rq[i] + d[i]);
        translation = apply(&rotation, translation, local_t);
        rotation = mat_mat(&rotation, &r);
        out.rotations.push(rotation);
        out.coms.push(apply(&rotation, translation, joint.com));
    }
    out
}

/// Column j of body k's linear and angular COM Jacobians.
fn jacobian_column(joints: &[Plain], pose: &Pose, k: usize, j: usize) -> (V3, V3) {
    if j > k {
        return ([0.0; 3], [0.0; 3]);
    }
    let axis = pose.axes[j];
    match joints[j].kind {
        Kind::Prismatic => (axis, [0.0; 3]),
        Kind::Revolute | Kind::Helical(_) => {
            let lever = [0, 1, 2].map(|i| pose.coms[k][i] - pose.points[j][i]);
            let mut v = cross(axis, lever);
            if let Kind::Helical(h) = joints[j].kind {
                v = [0, 1, 2].map(|i| v[i] + h * axis[i]);
            }
            (v, axis)
        }
    }
}

fn oracle_mass_matrix(joints: &[Plain], theta: &[f64]) -> Vec<Vec<f64>> {
    let n = joints.len();
    let pose = pose(joints, theta);
    let mut m = vec![vec![0.0; n]; n];
    for k in 0..n {
        let r = pose.rotations[k];
        let world = mat_mat(&mat_mat(&r, &joints[k].inertia), &transpose(&r));
        for a in 0..n {
            for b in 0..n {
                let (va, wa) = jacobian_column(joints, &pose, k, a);
                let (vb, wb) = jacobian_column(joints, &pose, k, b);
                m[a][b] += joints[k].mass * dot(va, vb) + dot(wa, mat_vec(&world, wb));
            }
        }
    }
    for j in 0..n {
        m[j][j] += joints[j].armature;
    }
    m
}

fn oracle_gravity(joints: &[Plain], theta: &[f64], g: V3) -> Vec<f64> {
    let pose = pose(joints, theta);
    (0..joints.len())
        .map(|j| {
            (0..joints.len())
                .map(|k| -joints[k].mass * dot(jacobian_column(joints, &pose, k, j).0, g))
                .sum()
        })
        .collect()
}

/// Ṁ θ̇ − ½ ∂(θ̇ᵀ M θ̇)/∂θ by central differences.
fn oracle_coriolis(joints: &[Plain], theta: &[f64], rate: &[f64]) -> Vec<f64> {
    let n = joints.len();
    let step = 1e-5;
    let mut out = vec![0.0; n];
    for l in 0..n {
        let mut plus = theta.to_vec();
        let mut minus = theta.to_vec();
        plus[l] += step;
        minus[l] -= step;
        let (mp, mm) = (
            oracle_mass_matrix(joints, &plus),
            oracle_mass_matrix(joints, &minus),
        );
        let d: Vec<Vec<f64>> = (0..n)
            .map(|a| {
                (0..n)
                    .map(|b| (mp[a][b] - mm[a][b]) / (2.0 * step))
                    .collect()
            })
            .collect();
        for a in 0..n {
            for b in 0..n {
                // Ṁ θ̇: Σ_l ∂M/∂θ_l θ̇_l θ̇.
                out[a] += d[a][b] * rate[l] * rate[b];
            }
        }
        let quadratic: f64 = (0..n)
            .flat_map(|a| (0..n).map(move |b| (a, b)))
            .map(|(a, b)| rate[a] * d[a][b] * rate[b])
            .sum();
        out[l] -= 0.5 * quadratic;
    }
    out
}

fn unit(rng: &mut Rng, aligned: bool) -> V3 {
    if aligned {
        let mut v = [0.0; 3];
        let k = (rng.next_u32() % 3) as usize;
        v[k] = if rng.next_u32().is_multiple_of(2) {
            1.0
        } else {
            -1.0
        };
        return v;
    }
    let v = [0; 3].map(|_| rng.uniform(-1.0, 1.0));
    let norm = dot(v, v).sqrt();
    v.map(|x| x / norm)
}

/// A random valid body: a box of random sides, turned at random.
fn random_body(rng: &mut Rng) -> (f64, V3, M3) {
    let mass = rng.uniform(0.3, 4.0);
    let com = [0; 3].map(|_| rng.uniform(-0.4, 0.4));
    let sides = [0; 3].map(|_| rng.uniform(0.02, 0.5));
    let s2 = sides.map(|x| x * x);
    let principal = [
        mass * (s2[1] + s2[2]) / 12.0,
        mass * (s2[0] + s2[2]) / 12.0,
        mass * (s2[0] + s2[1]) / 12.0,
    ];
    let r = rodrigues(unit(rng, false), rng.uniform(-3.0, 3.0));
    let diagonal = [0, 1, 2].map(|i| [0, 1, 2].map(|j| if i == j { principal[i] } else { 0.0 }));
    let inertia = mat_mat(&mat_mat(&r, &diagonal), &transpose(&r));
    // Exactly symmetric, as written in an attribute.
    let inertia = [0, 1, 2].map(|i| [0, 1, 2].map(|j| 0.5 * (inertia[i][j] + inertia[j][i])));
    (mass, com, inertia)
}

fn random_chain(rng: &mut Rng, n: usize) -> (Vec<Plain>, Chain, Vec<f64>) {
    let mut plain = Vec::new();
    let mut joints = Vec::new();
    // The last body's mass and the first joint's point x are fields.
    let parameters = vec![rng.uniform(0.5, 2.0), rng.uniform(-0.3, 0.3)];
    let constant = |v: V3| -> TermVector { v.map(Term::Const) };
    for index in 0..n {
        let kind = match rng.next_u32() % 5 {
            0 => Kind::Prismatic,
            1 => Kind::Helical(rng.uniform(-0.1, 0.1)),
            _ => Kind::Revolute,
        };
        let aligned = !rng.next_u32().is_multiple_of(3);
        let axis = unit(rng, aligned);
        let mut point = [0; 3].map(|_| rng.uniform(-0.5, 0.5));
        let mut point_terms = constant(point);
        if index == 0 {
            point[0] = parameters[1];
            point_terms[0] = Term::Parameter(1);
        }
        let (mut mass, com, inertia) = random_body(rng);
        let mut mass_term = Term::Const(mass);
        if index == n - 1 {
            // A field mass: the inertia must then scale with it to stay a
            // body's; keep it a point mass.
            mass = parameters[0];
            mass_term = Term::Parameter(0);
        }
        let inertia = if index == n - 1 {
            [[0.0; 3]; 3]
        } else {
            inertia
        };
        let armature = if rng.next_u32().is_multiple_of(2) {
            rng.uniform(0.0, 0.2)
        } else {
            0.0
        };
        let motion = match kind {
            Kind::Revolute => Motion::Revolute {
                axis,
                point: point_terms,
            },
            Kind::Prismatic => Motion::Prismatic { direction: axis },
            Kind::Helical(h) => Motion::Helical {
                axis,
                point: point_terms,
                pitch: Term::Const(h),
            },
        };
        joints.push(Joint {
            name: None,
            motion,
            limits: None,
            velocity_limit: None,
            effort_limit: None,
            body: Body {
                mass: mass_term,
                center_of_mass: constant(com),
                inertia: inertia.map(constant),
                armature: Term::Const(armature),
            },
        });
        plain.push(Plain {
            kind,
            axis,
            point,
            mass,
            com,
            inertia,
            armature,
        });
    }
    let chain = Chain {
        scalar: ScalarType::F64,
        joints,
        home_pose: HomePose {
            rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            translation: constant([0.1, 0.2, 0.3]),
        },
        parameters: vec![
            Parameter {
                name: "payload".into(),
            },
            Parameter { name: "x0".into() },
        ],
        snap: 1e-9,
    };
    (plain, chain, parameters)
}

struct Sample {
    theta: Vec<f64>,
    rate: Vec<f64>,
    acceleration: Vec<f64>,
    gravity: V3,
    torque: Vec<f64>,
}

impl Sample {
    fn inputs(&self) -> Vec<f64> {
        let mut inputs = vec![0.0; 3];
        inputs.extend(&self.rate);
        inputs.extend(&self.acceleration);
        inputs.extend(self.gravity);
        inputs.extend(&self.torque);
        inputs
    }
}

fn close(found: f64, expected: f64, tolerance: f64) -> bool {
    (found - expected).abs() <= tolerance * (1.0 + expected.abs())
}

fn tolerance(forward: &Forward, values: &[f64]) -> f64 {
    let largest = forward
        .diagonal
        .iter()
        .fold(0.0f64, |m, id| m.max(values[id.index()]));
    forward.tolerance_factor * largest
}

#[test]
fn every_route_matches_the_lagrangian() {
    let mut rng = Rng::new(22);
    for trial in 0..40 {
        let n = 1 + trial % 7;
        let (plain, chain, parameters) = random_chain(&mut rng, n);
        let mut graph = Graph::new();
        let dynamics = Dynamics::build(&mut graph, &chain);
        assert_eq!(
            input_slot(input_index(InputSlot::Torque(n - 1), n), n),
            InputSlot::Torque(n - 1)
        );
        for _ in 0..3 {
            let random = |rng: &mut Rng, s: f64| -> Vec<f64> {
                (0..n).map(|_| rng.uniform(-s, s)).collect()
            };
            let sample = Sample {
                theta: random(&mut rng, 3.0),
                rate: random(&mut rng, 2.0),
                acceleration: random(&mut rng, 2.0),
                gravity: [0; 3].map(|_| rng.uniform(-10.0, 10.0)),
                torque: random(&mut rng, 5.0),
            };
            let values =
                graph.evaluate_all_with_inputs(&parameters, &sample.theta, &sample.inputs());
            let read =
                |ids: &[NodeId]| -> Vec<f64> { ids.iter().map(|id| values[id.index()]).collect() };
            let m = oracle_mass_matrix(&plain, &sample.theta);
            let found_m = read(&dynamics.mass_matrix);
            for a in 0..n {
                for b in 0..n {
                    assert!(
                        close(found_m[a * n + b], m[a][b], 1e-10),
                        "trial {trial}: M[{a}][{b}] = {} against {}",
                        found_m[a * n + b],
                        m[a][b]
                    );
                }
            }
            let g = oracle_gravity(&plain, &sample.theta, sample.gravity);
            let coriolis = oracle_coriolis(&plain, &sample.theta, &sample.rate);
            let gravity = read(&dynamics.gravity);
            let inverse = read(&dynamics.inverse);
            let inverse_split = read(&dynamics.inverse_split);
            let bias = read(&dynamics.bias);
            let bias_split = read(&dynamics.bias_split);
            for a in 0..n {
                assert!(
                    close(gravity[a], g[a], 1e-10),
                    "trial {trial}: g[{a}] {} against {}",
                    gravity[a],
                    g[a]
                );
                let expected_bias = coriolis[a] + g[a];
                assert!(
                    close(bias[a], expected_bias, 1e-6),
                    "trial {trial}: bias[{a}] {} against {expected_bias}",
                    bias[a]
                );
                assert!(close(bias_split[a], bias[a], 1e-11));
                let mut expected = expected_bias;
                for b in 0..n {
                    expected += m[a][b] * sample.acceleration[b];
                }
                assert!(
                    close(inverse[a], expected, 1e-6),
                    "trial {trial}: τ[{a}] {} against {expected}",
                    inverse[a]
                );
                assert!(close(inverse_split[a], inverse[a], 1e-11));
            }
            // Forward dynamics: M θ̈ = τ − bias, every pivot clear of its tolerance.
            let acceleration = read(&dynamics.forward.acceleration);
            let tolerance = tolerance(&dynamics.forward, &values);
            for pivot in read(&dynamics.forward.pivots) {
                assert!(pivot > tolerance);
            }
            for a in 0..n {
                let lhs: f64 = (0..n).map(|b| m[a][b] * acceleration[b]).sum();
                let rhs = sample.torque[a] - bias[a];
                assert!(
                    close(lhs, rhs, 1e-8),
                    "trial {trial}: (M θ̈)[{a}] {lhs} against {rhs}"
                );
            }
        }
    }
}

#[test]
fn a_massless_tip_joint_has_a_vanishing_pivot() {
    let mut rng = Rng::new(7);
    let (_, mut chain, parameters) = random_chain(&mut rng, 3);
    // The last joint moves nothing: no mass, no armature.
    chain.joints[2].body = Body::massless();
    let mut graph = Graph::new();
    let dynamics = Dynamics::build(&mut graph, &chain);
    let inputs = vec![0.0; 3 + 3 * 3 + 3];
    let values = graph.evaluate_all_with_inputs(&parameters, &[0.1, 0.2, 0.3], &inputs);
    let tolerance = tolerance(&dynamics.forward, &values);
    let pivots: Vec<f64> = dynamics
        .forward
        .pivots
        .iter()
        .map(|id| values[id.index()])
        .collect();
    assert!(pivots[0] > tolerance && pivots[1] > tolerance);
    assert!(pivots[2] <= tolerance, "{pivots:?} against {tolerance}");
}
