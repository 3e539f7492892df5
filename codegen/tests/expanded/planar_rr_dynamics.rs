const _: () = {
    use ::screwgen::__private as sg;
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl PlanarRR {
        /// The joints' names, base to tool (`joint_i` where the chain gives none).
        pub const JOINT_NAMES: [&'static str; 2] = ["joint_1", "joint_2"];
        /// The number of joints, N.
        pub const DOF: usize = 2;
        /// The same chain as the run-time product-of-exponentials evaluator
        /// ([`screwgen::PoeChain`]), with this struct's parameter values.
        ///
        /// # Errors
        /// When a parameter makes the chain invalid (a non-finite length, say).
        pub fn to_poe_chain(
            &self,
        ) -> ::core::result::Result<sg::PoeChain<f64, 2>, sg::ChainError> {
            sg::PoeChain::new(
                [
                    sg::Joint::revolute(
                            sg::Vector3::new(0.0, 1.0, 0.0),
                            sg::Vector3::new(0.0, 0.0, 0.0),
                        )
                        .with_inertial(
                            sg::Inertial::new(
                                2.0,
                                sg::Vector3::new(0.35, 0.0, 0.0),
                                sg::Matrix3::new(
                                    0.001,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.08,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.08,
                                ),
                            ),
                        )
                        .with_armature(0.05),
                    sg::Joint::revolute(
                            sg::Vector3::new(0.0, 1.0, 0.0),
                            sg::Vector3::new(self.l1, 0.0, 0.0),
                        )
                        .with_inertial(
                            sg::Inertial::new(
                                self.payload,
                                sg::Vector3::new(self.l1 + 0.2, 0.0, 0.0),
                                sg::Matrix3::new(
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                ),
                            ),
                        )
                        .with_armature(0.0),
                ],
                sg::Se3::from_parts(
                    sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
                    sg::Vector3::new(self.l1 + 0.45, 0.0, 0.0),
                ),
            )
        }
    }
    sg::simd_lanes! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl sg::LaneChain<2> for PlanarRR {
            #[inline(always)]
            fn forward_kinematics_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 2],
            ) -> sg::LanePose<T> {
                let [th1, th2] = *theta;
                let (p_l1, zero, one, k0, s1, c1, s2, c2, t0, t1);
                p_l1 = sg::convert::<f64, T>(self.l1);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.45);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                t0 = s1.lane_neg_mul_add(s2, c1 * c2);
                t1 = s1.lane_mul_add(c2, c1 * s2);
                sg::LanePose {
                    rotation: sg::Matrix3::new(t0, zero, t1, zero, one, zero, -t1, zero, t0),
                    translation: sg::Vector3::new(
                        t0.lane_mul_add(k0, p_l1 * c1),
                        zero,
                        -t1.lane_mul_add(k0, p_l1 * s1),
                    ),
                }
            }
            #[inline(always)]
            fn spatial_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 2],
            ) -> sg::SMatrix<T, 6, 2> {
                let [th1, _] = *theta;
                let (p_l1, zero, one, s1, c1);
                p_l1 = sg::convert::<f64, T>(self.l1);
                zero = T::zero();
                one = T::one();
                (s1, c1) = th1.simd_sin_cos_of();
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [zero, zero, zero, zero, one, zero],
                        [p_l1 * s1, zero, p_l1 * c1, zero, one, zero],
                    ]),
                )
            }
            #[inline(always)]
            fn body_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 2],
            ) -> sg::SMatrix<T, 6, 2> {
                let [_, th2] = *theta;
                let (p_l1, zero, one, k0, s2, c2);
                p_l1 = sg::convert::<f64, T>(self.l1);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(-0.45);
                (s2, c2) = th2.simd_sin_cos_of();
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [p_l1 * s2, zero, p_l1.lane_neg_mul_add(c2, k0), zero, one, zero],
                        [zero, zero, k0, zero, one, zero],
                    ]),
                )
            }
        }
    }
    /// Generated by screwgen from a 2-joint product-of-exponentials chain.
    ///
    /// Operation counts:
    /// - forward_kinematics: 2 sin_cos, 8 multiplications, 4 additions
    /// - spatial_jacobian: 1 sin_cos, 2 multiplications, 0 additions
    /// - body_jacobian: 1 sin_cos, 2 multiplications, 1 addition
    /// - kinematics: 2 sin_cos, 10 multiplications, 5 additions
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Chain<2> for PlanarRR {
        type Scalar = f64;
        /// g_e(θ), generated: 2 sin_cos, 8 multiplications, 4 additions.
        #[inline]
        fn forward_kinematics(&self, theta: &[f64; 2]) -> sg::Se3<f64> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            sg::Se3::from_parts(
                sg::Matrix3::new(t0, 0.0, t1, 0.0, 1.0, 0.0, -t1, 0.0, t0),
                sg::Vector3::new(
                    self.l1 * c1 + t0 * 0.45,
                    0.0,
                    -(self.l1 * s1 + t1 * 0.45),
                ),
            )
        }
        /// J^s(θ), generated: 1 sin_cos, 2 multiplications, 0 additions.
        #[inline]
        fn spatial_jacobian(&self, theta: &[f64; 2]) -> sg::SMatrix<f64, 6, 2> {
            let [th1, _] = *theta;
            let (s1, c1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    [self.l1 * s1, 0.0, self.l1 * c1, 0.0, 1.0, 0.0],
                ]),
            )
        }
        /// J^b(θ), generated: 1 sin_cos, 2 multiplications, 1 addition.
        #[inline]
        fn body_jacobian(&self, theta: &[f64; 2]) -> sg::SMatrix<f64, 6, 2> {
            let [_, th2] = *theta;
            let (s2, c2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [self.l1 * s2, 0.0, -0.45 - self.l1 * c2, 0.0, 1.0, 0.0],
                    [0.0, 0.0, -0.45, 0.0, 1.0, 0.0],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 2 sin_cos, 12 multiplications, 10 additions.
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[f64; 2],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 2> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3, t4, t5);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = self.l1 * c1;
            t3 = self.l1 * s1;
            t4 = t2 + t0 * 0.45 + (t0 * point.x + t1 * point.z);
            t5 = t3 + t1 * 0.45 + (t1 * point.x - t0 * point.z);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [-t5, 0.0, -t4, 0.0, 1.0, 0.0],
                    [t3 - t5, 0.0, t2 - t4, 0.0, 1.0, 0.0],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of `hybrid_jacobian` (2 sin_cos, 12 multiplications, 10 additions; its angular rows cost nothing more).
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[f64; 2],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 3, 2> {
            self.hybrid_jacobian(theta, point).fixed_rows::<3>(0).into_owned()
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f64; 2]>; 2] {
            [::core::option::Option::None, ::core::option::Option::None]
        }
        /// g_e, J^s and J^b together, generated: 2 sin_cos, 10 multiplications, 5 additions.
        #[inline]
        fn kinematics(&self, theta: &[f64; 2]) -> sg::PoseAndJacobians<f64, 2> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = self.l1 * c1;
            t3 = self.l1 * s1;
            sg::PoseAndJacobians {
                pose: sg::Se3::from_parts(
                    sg::Matrix3::new(t0, 0.0, t1, 0.0, 1.0, 0.0, -t1, 0.0, t0),
                    sg::Vector3::new(t2 + t0 * 0.45, 0.0, -(t3 + t1 * 0.45)),
                ),
                spatial_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                        [t3, 0.0, t2, 0.0, 1.0, 0.0],
                    ]),
                ),
                body_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [self.l1 * s2, 0.0, -0.45 - self.l1 * c2, 0.0, 1.0, 0.0],
                        [0.0, 0.0, -0.45, 0.0, 1.0, 0.0],
                    ]),
                ),
            }
        }
        /// d/dt J^s at θ̇, generated: 1 sin_cos, 4 multiplications, 0 additions.
        #[inline]
        fn spatial_jacobian_derivative(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
        ) -> sg::SMatrix<f64, 6, 2> {
            let [th1, _] = *theta;
            let (s1, c1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [
                        self.l1 * c1 * theta_dot[0],
                        0.0,
                        -(self.l1 * s1 * theta_dot[0]),
                        0.0,
                        0.0,
                        0.0,
                    ],
                ]),
            )
        }
        /// J^s and d/dt J^s together, generated: 1 sin_cos, 4 multiplications, 0 additions.
        #[inline]
        fn spatial_jacobian_and_derivative(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
        ) -> (sg::SMatrix<f64, 6, 2>, sg::SMatrix<f64, 6, 2>) {
            let [th1, _] = *theta;
            let (s1, c1, t0, t1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            t0 = self.l1 * c1;
            t1 = self.l1 * s1;
            (
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                        [t1, 0.0, t0, 0.0, 1.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t0 * theta_dot[0], 0.0, -(t1 * theta_dot[0]), 0.0, 0.0, 0.0],
                    ]),
                ),
            )
        }
        /// d/dt J^b at θ̇, generated: 1 sin_cos, 5 multiplications, 2 additions.
        #[inline]
        fn body_jacobian_derivative(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
        ) -> sg::SMatrix<f64, 6, 2> {
            let [_, th2] = *theta;
            let (s2, c2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(0.45 * theta_dot[1] + (-0.45 - self.l1 * c2) * theta_dot[1]),
                        0.0,
                        self.l1 * s2 * theta_dot[1],
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// d/dt of the hybrid Jacobian of the tool point at θ̇, generated: 2 sin_cos, 18 multiplications, 13 additions.
        #[inline]
        fn hybrid_jacobian_derivative(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 2> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3, t4, t5, t6, t7, t8);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = self.l1 * c1;
            t3 = self.l1 * s1;
            t4 = t2 + t0 * 0.45 + (t0 * point.x + t1 * point.z);
            t5 = t3 + t1 * 0.45 + (t1 * point.x - t0 * point.z);
            t6 = t2 - t4;
            t7 = t3 - t5;
            t8 = theta_dot[0] + theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t6 * theta_dot[1] - t4 * theta_dot[0],
                        0.0,
                        t5 * theta_dot[0] - t7 * theta_dot[1],
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [t6 * t8, 0.0, -(t7 * t8), 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// J̇^s θ̇, generated: 1 sin_cos, 6 multiplications, 0 additions.
        #[inline]
        fn spatial_acceleration_bias(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
        ) -> sg::Twist<f64> {
            let [th1, _] = *theta;
            let (s1, c1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            sg::Twist::new(
                self.l1 * c1 * theta_dot[0] * theta_dot[1],
                0.0,
                -(self.l1 * s1 * theta_dot[0] * theta_dot[1]),
                0.0,
                0.0,
                0.0,
            )
        }
        /// J̇^b θ̇, generated: 1 sin_cos, 7 multiplications, 2 additions.
        #[inline]
        fn body_acceleration_bias(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
        ) -> sg::Twist<f64> {
            let [_, th2] = *theta;
            let (s2, c2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            sg::Twist::new(
                -(theta_dot[0]
                    * (0.45 * theta_dot[1] + (-0.45 - self.l1 * c2) * theta_dot[1])),
                0.0,
                theta_dot[0] * (self.l1 * s2 * theta_dot[1]),
                0.0,
                0.0,
                0.0,
            )
        }
        /// ∂J^s/∂θ_k for every k, generated: 1 sin_cos, 2 multiplications, 0 additions.
        #[inline]
        fn spatial_jacobian_hessian(
            &self,
            theta: &[f64; 2],
        ) -> [sg::SMatrix<f64, 6, 2>; 2] {
            let [th1, _] = *theta;
            let (s1, c1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [self.l1 * c1, 0.0, -(self.l1 * s1), 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
        /// ∂J^b/∂θ_k for every k, generated: 1 sin_cos, 2 multiplications, 2 additions.
        #[inline]
        fn body_jacobian_hessian(
            &self,
            theta: &[f64; 2],
        ) -> [sg::SMatrix<f64, 6, 2>; 2] {
            let [_, th2] = *theta;
            let (s2, c2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            -0.45 - (-0.45 - self.l1 * c2),
                            0.0,
                            self.l1 * s2,
                            0.0,
                            0.0,
                            0.0,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
    }
    /// Generated by `#[derive(Kinematics)]` with `dynamics`: the 2 bodies in their own frames at θ = 0, so no inertia turns at run time.
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Dynamics<2> for PlanarRR {
        /// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) by Newton–Euler in the bodies' own frames, generated: 2 sin_cos, 26 multiplications, 16 additions.
        #[inline]
        fn inverse_dynamics(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
            theta_ddot: &[f64; 2],
            gravity: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 2, 1> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3, t4, t5, t6, t7);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.payload * 0.2;
            t1 = s1 * gravity.x + c1 * gravity.z;
            t2 = t1 + self.l1 * theta_ddot[0];
            t3 = c1 * gravity.x - s1 * gravity.z
                + theta_dot[0] * (self.l1 * theta_dot[0]);
            t4 = s2 * t3 + c2 * t2;
            t5 = theta_dot[0] + theta_dot[1];
            t6 = theta_ddot[0] + theta_ddot[1];
            t7 = self.payload * 0.04000000000000001 * t6 + t0 * t4;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        0.32499999999999996 * theta_ddot[0] + 0.7 * t1
                            + (t7
                                - self.l1
                                    * (s2
                                        * (self.payload * (c2 * t3 - s2 * t2) + t5 * (t0 * t5))
                                        - c2 * (self.payload * t4 + t0 * t6)))
                            + 0.05 * theta_ddot[0],
                        t7,
                    ],
                ]),
            )
        }
        /// M(θ) by composite rigid bodies (symmetric, armature on the diagonal), generated: 1 sin_cos, 7 multiplications, 4 additions.
        #[inline]
        fn mass_matrix(&self, theta: &[f64; 2]) -> sg::SMatrix<f64, 2, 2> {
            let [_, th2] = *theta;
            let (s2, c2, t0, t1, t2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.payload * 0.04000000000000001;
            t1 = self.l1 * (c2 * (self.payload * 0.2));
            t2 = t0 + t1;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        2.0 * t1 + (t0 + self.payload * (self.l1 * self.l1))
                            + 0.37499999999999994,
                        t2,
                    ],
                    [t2, t0],
                ]),
            )
        }
        /// g(θ) from the composite masses and first moments, generated: 2 sin_cos, 13 multiplications, 6 additions.
        #[inline]
        fn gravity_torques(
            &self,
            theta: &[f64; 2],
            gravity: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 2, 1> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.payload * 0.2;
            t1 = c1 * gravity.x - s1 * gravity.z;
            t2 = s1 * gravity.x + c1 * gravity.z;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t1 * (s2 * t0) + t2 * (0.7 + (c2 * t0 + self.l1 * self.payload)),
                        t0 * (s2 * t1 + c2 * t2),
                    ],
                ]),
            )
        }
        /// C(θ, θ̇) θ̇ + g(θ): Newton–Euler with θ̈ = 0, generated: 2 sin_cos, 20 multiplications, 10 additions.
        #[inline]
        fn bias_torques(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
            gravity: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 2, 1> {
            let [th1, th2] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3, t4, t5);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.payload * 0.2;
            t1 = s1 * gravity.x + c1 * gravity.z;
            t2 = c1 * gravity.x - s1 * gravity.z
                + theta_dot[0] * (self.l1 * theta_dot[0]);
            t3 = theta_dot[0] + theta_dot[1];
            t4 = c2 * t1 + s2 * t2;
            t5 = t0 * t4;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        0.7 * t1
                            + (t5
                                - self.l1
                                    * (s2
                                        * (t3 * (t0 * t3) - self.payload * (s2 * t1 - c2 * t2))
                                        - c2 * (self.payload * t4))),
                        t5,
                    ],
                ]),
            )
        }
        /// θ̈ = M⁻¹ (τ − C θ̇ − g) by M = L D Lᵀ, a pivot at or below 4 N ε max M_ii an error, generated: 2 sin_cos, 32 multiplications, 19 additions, 2 divisions.
        ///
        /// # Errors
        /// `DynamicsError::SingularMassMatrix` at the first pivot that
        /// vanishes (M singular: massless bodies).
        #[inline]
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        fn forward_dynamics(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
            tau: &[f64; 2],
            gravity: &sg::Vector3<f64>,
        ) -> ::core::result::Result<sg::SMatrix<f64, 2, 1>, sg::DynamicsError> {
            let [th1, th2] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                t0,
                t1,
                t2,
                t3,
                t4,
                t5,
                t6,
                t7,
                t8,
                t9,
                t10,
                t11,
                t12,
                t13,
                t14,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.payload * 0.2;
            t1 = self.payload * 0.04000000000000001;
            t2 = s1 * gravity.x + c1 * gravity.z;
            t3 = c1 * gravity.x - s1 * gravity.z
                + theta_dot[0] * (self.l1 * theta_dot[0]);
            t4 = theta_dot[0] + theta_dot[1];
            t5 = c2 * t2 + s2 * t3;
            t6 = t0 * t5;
            t7 = self.l1 * (c2 * t0);
            t8 = t1 + t7;
            t9 = 2.0 * t7 + (t1 + self.payload * (self.l1 * self.l1))
                + 0.37499999999999994;
            t10 = 1.0 / t9;
            t11 = t8 * t10;
            t12 = t1 - t8 * t11;
            t13 = tau[0]
                - (0.7 * t2
                    + (t6
                        - self.l1
                            * (s2 * (t4 * (t0 * t4) - self.payload * (s2 * t2 - c2 * t3))
                                - c2 * (self.payload * t5))));
            t14 = 1.0 / t12 * (tau[1] - t6 - t11 * t13);
            let largest: f64 = t9;
            let largest = largest.max(t1);
            let tolerance = 1.7763568394002505e-15 * largest;
            if !(t9 > tolerance) {
                return ::core::result::Result::Err(sg::DynamicsError::SingularMassMatrix {
                    index: 0,
                });
            }
            if !(t12 > tolerance) {
                return ::core::result::Result::Err(sg::DynamicsError::SingularMassMatrix {
                    index: 1,
                });
            }
            ::core::result::Result::Ok(
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([[t10 * t13 - t11 * t14, t14]]),
                ),
            )
        }
    }
    /// Generated by `#[derive(Kinematics)]` with `dynamics`: τ = Y π + diag(θ̈) a, π per body [m, m c, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz] about the base origin in the base frame at θ = 0 (2 bodies, 20 parameters).
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Regressor<2, 20> for PlanarRR {
        /// Y(θ, θ̇, θ̈, g), 2 × 20: the bodies' wrenches linear in their parameters, seen by each joint, generated: 2 sin_cos, 29 multiplications, 20 additions.
        #[inline]
        fn joint_torque_regressor(
            &self,
            theta: &[f64; 2],
            theta_dot: &[f64; 2],
            theta_ddot: &[f64; 2],
            gravity: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 2, 20> {
            let mut y = sg::SMatrix::<f64, 2, 20>::zeros();
            let [th1, th2] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                t0,
                t1,
                t2,
                t3,
                t4,
                t5,
                t6,
                t7,
                t8,
                t9,
                t10,
                t11,
                t12,
                t13,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            y.data.0[6][0] = theta_ddot[0];
            t0 = c1 * gravity.x - s1 * gravity.z;
            y.data.0[3][0] = -t0;
            t1 = s1 * gravity.x + c1 * gravity.z;
            y.data.0[1][0] = t1;
            t2 = t1 + self.l1 * theta_ddot[0];
            t3 = t0 + theta_dot[0] * (self.l1 * theta_dot[0]);
            t4 = theta_dot[0] + theta_dot[1];
            t5 = theta_ddot[0] + theta_ddot[1];
            y.data.0[16][0] = t5;
            y.data.0[16][1] = t5;
            t6 = self.l1 * s2;
            t7 = self.l1 - self.l1 * c2;
            t8 = c2 * t6 + s2 * t7;
            t9 = s2 * t6 - c2 * t7;
            t10 = self.l1 * t5;
            t11 = s2 * t3 + c2 * t2 - t10;
            t12 = c2 * t3 - s2 * t2 - t4 * (self.l1 * t4);
            t13 = t4 * t4;
            y.data.0[10][0] = -(t8 * t12 + t9 * t11);
            y.data.0[11][0] = t11 - (t8 * t13 + t5 * t9);
            y.data.0[13][0] = t5 * t8 - t9 * t13 - t12;
            y.data.0[10][1] = -(self.l1 * t11);
            y.data.0[11][1] = t11 - t10;
            y.data.0[13][1] = -(t12 + self.l1 * t13);
            y
        }
        /// π of the chain's own inertials (its fields read now), in the order of Y's columns.
        #[inline]
        fn inertial_parameters(&self) -> sg::SMatrix<f64, 20, 1> {
            let (t0, t1);
            t0 = self.l1 + 0.2;
            t1 = self.payload * (t0 * t0);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        2.0,
                        0.7,
                        0.0,
                        0.0,
                        0.001,
                        0.0,
                        0.32499999999999996,
                        0.0,
                        0.0,
                        0.32499999999999996,
                        self.payload,
                        self.payload * t0,
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                        t1,
                        0.0,
                        0.0,
                        t1,
                    ],
                ]),
            )
        }
    }
};
