//! SE(3) algebra over graph nodes: rotations, poses and twists whose entries
//! are expressions. The conventions of ARCHITECTURE.md: g = (R, p) acts as
//! x ↦ R x + p; twists are [v; ω].

use super::graph::{Graph, NodeId};

/// A 3-vector of expressions.
pub type Vector = [NodeId; 3];
/// A 3 x 3 matrix of expressions, by rows.
pub type Matrix = [[NodeId; 3]; 3];

/// A pose (R, p).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pose {
    /// R.
    pub rotation: Matrix,
    /// p.
    pub translation: Vector,
}

/// A twist [v; ω].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Twist {
    /// v, the linear part.
    pub linear: Vector,
    /// ω, the angular part.
    pub angular: Vector,
}

impl Twist {
    /// The six entries in the order [v; ω].
    pub fn entries(&self) -> [NodeId; 6] {
        let [v0, v1, v2] = self.linear;
        let [w0, w1, w2] = self.angular;
        [v0, v1, v2, w0, w1, w2]
    }
}

impl Graph {
    /// Σ a_i b_i.
    pub fn dot(&mut self, a: Vector, b: Vector) -> NodeId {
        let mut sum = self.zero();
        for i in 0..3 {
            let product = self.mul(a[i], b[i]);
            sum = self.add(sum, product);
        }
        sum
    }

    /// a × b.
    pub fn cross(&mut self, a: Vector, b: Vector) -> Vector {
        let mut component = |i: usize, j: usize| {
            let x = self.mul(a[i], b[j]);
            let y = self.mul(a[j], b[i]);
            self.sub(x, y)
        };
        [component(1, 2), component(2, 0), component(0, 1)]
    }

    /// a + b.
    pub fn add_vectors(&mut self, a: Vector, b: Vector) -> Vector {
        [0, 1, 2].map(|i| self.add(a[i], b[i]))
    }

    /// a − b.
    pub fn sub_vectors(&mut self, a: Vector, b: Vector) -> Vector {
        [0, 1, 2].map(|i| self.sub(a[i], b[i]))
    }

    /// s a for a scalar s.
    pub fn scale(&mut self, s: NodeId, a: Vector) -> Vector {
        a.map(|x| self.mul(s, x))
    }

    /// M a.
    pub fn mat_vec(&mut self, m: &Matrix, a: Vector) -> Vector {
        [0, 1, 2].map(|i| self.dot(m[i], a))
    }

    /// Mᵀ a.
    pub fn mat_t_vec(&mut self, m: &Matrix, a: Vector) -> Vector {
        let t = transpose(m);
        self.mat_vec(&t, a)
    }

    /// A B.
    pub fn mat_mat(&mut self, a: &Matrix, b: &Matrix) -> Matrix {
        let columns = transpose(b);
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| self.dot(a[i], columns[j])))
    }

    /// A vector of constants.
    pub fn constant_vector(&mut self, v: [f64; 3]) -> Vector {
        v.map(|x| self.constant(x))
    }

    /// A matrix of constants, by rows.
    pub fn constant_matrix(&mut self, m: [[f64; 3]; 3]) -> Matrix {
        m.map(|row| self.constant_vector(row))
    }

    /// The identity pose.
    pub fn identity_pose(&mut self) -> Pose {
        let mut eye = [[0.0; 3]; 3];
        for (i, row) in eye.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        Pose {
            rotation: self.constant_matrix(eye),
            translation: self.constant_vector([0.0; 3]),
        }
    }

    /// g h = (R_g R_h, R_g p_h + p_g).
    pub fn compose(&mut self, g: &Pose, h: &Pose) -> Pose {
        let rotation = self.mat_mat(&g.rotation, &h.rotation);
        let moved = self.mat_vec(&g.rotation, h.translation);
        let translation = self.add_vectors(moved, g.translation);
        Pose {
            rotation,
            translation,
        }
    }

    /// Ad_g ξ = [R v + p × (R ω); R ω].
    pub fn adjoint(&mut self, g: &Pose, xi: &Twist) -> Twist {
        let angular = self.mat_vec(&g.rotation, xi.angular);
        let rotated = self.mat_vec(&g.rotation, xi.linear);
        let lever = self.cross(g.translation, angular);
        let linear = self.add_vectors(rotated, lever);
        Twist { linear, angular }
    }

    /// Ad_g⁻¹ ξ = [Rᵀ (v − p × ω); Rᵀ ω].
    pub fn inverse_adjoint(&mut self, g: &Pose, xi: &Twist) -> Twist {
        let angular = self.mat_t_vec(&g.rotation, xi.angular);
        let lever = self.cross(g.translation, xi.angular);
        let shifted = self.sub_vectors(xi.linear, lever);
        let linear = self.mat_t_vec(&g.rotation, shifted);
        Twist { linear, angular }
    }
}

/// Mᵀ.
pub fn transpose(m: &Matrix) -> Matrix {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[j][i]))
}
