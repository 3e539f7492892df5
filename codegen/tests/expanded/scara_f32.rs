const _: () = {
    use ::screwgen::__private as sg;
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl Scara {
        /// The joints' names, base to tool (`joint_i` where the chain gives none).
        pub const JOINT_NAMES: [&'static str; 4] = ["j1", "j2", "j3", "j4"];
        /// The number of joints, N.
        pub const DOF: usize = 4;
        /// The same chain as the run-time product-of-exponentials evaluator
        /// ([`screwgen::PoeChain`]), with this struct's parameter values.
        ///
        /// # Errors
        /// When a parameter makes the chain invalid (a non-finite length, say).
        pub fn to_poe_chain(
            &self,
        ) -> ::core::result::Result<sg::PoeChain<f32, 4>, sg::ChainError> {
            sg::PoeChain::new(
                [
                    sg::Joint::revolute(
                            sg::Vector3::new(0.0, 0.0, 1.0),
                            sg::Vector3::new(0.0, 0.0, 0.0),
                        )
                        .with_limits(-2.5, 2.5),
                    sg::Joint::revolute(
                            sg::Vector3::new(0.0, 0.0, 1.0),
                            sg::Vector3::new(0.325, 0.0, 0.0),
                        )
                        .with_limits(-2.6, 2.6),
                    sg::Joint::prismatic(sg::Vector3::new(0.0, 0.0, -1.0))
                        .with_limits(0.0, 0.21),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, -1.0),
                        sg::Vector3::new(0.6, 0.0, 0.0),
                    ),
                ],
                sg::Se3::from_parts(
                    sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0),
                    sg::Vector3::new(0.6, 0.0, 0.0),
                ),
            )
        }
    }
    sg::simd_lanes! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl sg::LaneChain<4> for Scara {
            #[inline(always)]
            fn forward_kinematics_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 4],
            ) -> sg::LanePose<T> {
                let [th1, th2, th3, th4] = *theta;
                let (zero, minus_one, k0, k1, s1, c1, s2, c2, s4, c4, t0, t1, t2, t3);
                zero = T::zero();
                minus_one = -T::one();
                k0 = sg::convert::<f64, T>(0.325);
                k1 = sg::convert::<f64, T>(0.275);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                t0 = s1.lane_neg_mul_add(s2, c1 * c2);
                t1 = s1.lane_mul_add(c2, c1 * s2);
                t2 = s4.lane_mul_add(t1, c4 * t0);
                t3 = c4 * t1 - s4 * t0;
                sg::LanePose {
                    rotation: sg::Matrix3::new(
                        t2,
                        t3,
                        zero,
                        t3,
                        -t2,
                        zero,
                        zero,
                        zero,
                        minus_one,
                    ),
                    translation: sg::Vector3::new(
                        t0.lane_mul_add(k1, c1 * k0),
                        t1.lane_mul_add(k1, s1 * k0),
                        -th3,
                    ),
                }
            }
            #[inline(always)]
            fn spatial_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 4],
            ) -> sg::SMatrix<T, 6, 4> {
                let [th1, th2, _, _] = *theta;
                let (zero, one, minus_one, k0, k1, s1, c1, s2, c2, t0, t1);
                zero = T::zero();
                one = T::one();
                minus_one = -T::one();
                k0 = sg::convert::<f64, T>(0.325);
                k1 = sg::convert::<f64, T>(0.275);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                t0 = c1 * k0;
                t1 = s1 * k0;
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [zero, zero, zero, zero, zero, one],
                        [t1, -t0, zero, zero, zero, one],
                        [zero, zero, minus_one, zero, zero, zero],
                        [
                            -s1.lane_mul_add(c2, c1 * s2).lane_mul_add(k1, t1),
                            s1.lane_neg_mul_add(s2, c1 * c2).lane_mul_add(k1, t0),
                            zero,
                            zero,
                            zero,
                            minus_one,
                        ],
                    ]),
                )
            }
            #[inline(always)]
            fn body_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 4],
            ) -> sg::SMatrix<T, 6, 4> {
                let [_, th2, _, th4] = *theta;
                let (zero, one, minus_one, k0, k1, s2, c2, s4, c4, t0, t1);
                zero = T::zero();
                one = T::one();
                minus_one = -T::one();
                k0 = sg::convert::<f64, T>(0.325);
                k1 = sg::convert::<f64, T>(0.275);
                (s2, c2) = th2.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                t0 = s4 * k1;
                t1 = c4 * k1;
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            -k0.lane_mul_add(s2.lane_neg_mul_add(c4, c2 * s4), t0),
                            -k0.lane_mul_add(s2.lane_mul_add(s4, c2 * c4), t1),
                            zero,
                            zero,
                            zero,
                            minus_one,
                        ],
                        [-t0, -t1, zero, zero, zero, minus_one],
                        [zero, zero, one, zero, zero, zero],
                        [zero, zero, zero, zero, zero, one],
                    ]),
                )
            }
        }
    }
    /// Generated by screwgen from a 4-joint product-of-exponentials chain.
    ///
    /// Operation counts:
    /// - forward_kinematics: 3 sin_cos, 12 multiplications, 6 additions
    /// - spatial_jacobian: 2 sin_cos, 8 multiplications, 4 additions
    /// - body_jacobian: 2 sin_cos, 8 multiplications, 4 additions
    /// - kinematics: 3 sin_cos, 20 multiplications, 10 additions
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Chain<4> for Scara {
        type Scalar = f32;
        /// g_e(θ), generated: 3 sin_cos, 12 multiplications, 6 additions.
        #[inline]
        fn forward_kinematics(&self, theta: &[f32; 4]) -> sg::Se3<f32> {
            let [th1, th2, th3, th4] = *theta;
            let (s1, c1, s2, c2, s4, c4, t0, t1, t2, t3);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = c4 * t0 + s4 * t1;
            t3 = c4 * t1 - s4 * t0;
            sg::Se3::from_parts(
                sg::Matrix3::new(t2, t3, 0.0, t3, -t2, 0.0, 0.0, 0.0, -1.0),
                sg::Vector3::new(c1 * 0.325 + t0 * 0.275, s1 * 0.325 + t1 * 0.275, -th3),
            )
        }
        /// J^s(θ), generated: 2 sin_cos, 8 multiplications, 4 additions.
        #[inline]
        fn spatial_jacobian(&self, theta: &[f32; 4]) -> sg::SMatrix<f32, 6, 4> {
            let [th1, th2, _, _] = *theta;
            let (s1, c1, s2, c2, t0, t1);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * 0.325;
            t1 = s1 * 0.325;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    [t1, -t0, 0.0, 0.0, 0.0, 1.0],
                    [0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
                    [
                        -(t1 + (c1 * s2 + s1 * c2) * 0.275),
                        t0 + (c1 * c2 - s1 * s2) * 0.275,
                        0.0,
                        0.0,
                        0.0,
                        -1.0,
                    ],
                ]),
            )
        }
        /// J^b(θ), generated: 2 sin_cos, 8 multiplications, 4 additions.
        #[inline]
        fn body_jacobian(&self, theta: &[f32; 4]) -> sg::SMatrix<f32, 6, 4> {
            let [_, th2, _, th4] = *theta;
            let (s2, c2, s4, c4, t0, t1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = s4 * 0.275;
            t1 = c4 * 0.275;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(t0 + 0.325 * (c2 * s4 - s2 * c4)),
                        -(t1 + 0.325 * (c2 * c4 + s2 * s4)),
                        0.0,
                        0.0,
                        0.0,
                        -1.0,
                    ],
                    [-t0, -t1, 0.0, 0.0, 0.0, -1.0],
                    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 3 sin_cos, 16 multiplications, 14 additions.
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[f32; 4],
            point: &sg::Vector3<f32>,
        ) -> sg::SMatrix<f32, 6, 4> {
            let [th1, th2, _, th4] = *theta;
            let (s1, c1, s2, c2, s4, c4, t0, t1, t2, t3, t4, t5, t6, t7, t8, t9);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = c4 * t0 + s4 * t1;
            t3 = s4 * t0 - c4 * t1;
            t4 = c1 * 0.325;
            t5 = s1 * 0.325;
            t6 = t4 + t0 * 0.275;
            t7 = t5 + t1 * 0.275;
            t8 = t6 + (t2 * point.x - t3 * point.y);
            t9 = t7 - (t3 * point.x + t2 * point.y);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [-t9, t8, 0.0, 0.0, 0.0, 1.0],
                    [t5 - t9, t8 - t4, 0.0, 0.0, 0.0, 1.0],
                    [0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
                    [t9 - t7, t6 - t8, 0.0, 0.0, 0.0, -1.0],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of `hybrid_jacobian` (3 sin_cos, 16 multiplications, 14 additions; its angular rows cost nothing more).
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[f32; 4],
            point: &sg::Vector3<f32>,
        ) -> sg::SMatrix<f32, 3, 4> {
            self.hybrid_jacobian(theta, point).fixed_rows::<3>(0).into_owned()
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f32; 2]>; 4] {
            [
                ::core::option::Option::Some([-2.5, 2.5]),
                ::core::option::Option::Some([-2.6, 2.6]),
                ::core::option::Option::Some([0.0, 0.21]),
                ::core::option::Option::None,
            ]
        }
        /// g_e, J^s and J^b together, generated: 3 sin_cos, 20 multiplications, 10 additions.
        #[inline]
        fn kinematics(&self, theta: &[f32; 4]) -> sg::PoseAndJacobians<f32, 4> {
            let [th1, th2, th3, th4] = *theta;
            let (s1, c1, s2, c2, s4, c4, t0, t1, t2, t3, t4, t5, t6, t7, t8, t9);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = c4 * t0 + s4 * t1;
            t3 = c4 * t1 - s4 * t0;
            t4 = c1 * 0.325;
            t5 = s1 * 0.325;
            t6 = t4 + t0 * 0.275;
            t7 = t5 + t1 * 0.275;
            t8 = s4 * 0.275;
            t9 = c4 * 0.275;
            sg::PoseAndJacobians {
                pose: sg::Se3::from_parts(
                    sg::Matrix3::new(t2, t3, 0.0, t3, -t2, 0.0, 0.0, 0.0, -1.0),
                    sg::Vector3::new(t6, t7, -th3),
                ),
                spatial_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [t5, -t4, 0.0, 0.0, 0.0, 1.0],
                        [0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
                        [-t7, t6, 0.0, 0.0, 0.0, -1.0],
                    ]),
                ),
                body_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            -(t8 + 0.325 * (c2 * s4 - s2 * c4)),
                            -(t9 + 0.325 * (c2 * c4 + s2 * s4)),
                            0.0,
                            0.0,
                            0.0,
                            -1.0,
                        ],
                        [-t8, -t9, 0.0, 0.0, 0.0, -1.0],
                        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    ]),
                ),
            }
        }
        /// d/dt J^s at θ̇, generated: 2 sin_cos, 14 multiplications, 7 additions.
        #[inline]
        fn spatial_jacobian_derivative(
            &self,
            theta: &[f32; 4],
            theta_dot: &[f32; 4],
        ) -> sg::SMatrix<f32, 6, 4> {
            let [th1, th2, _, _] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * 0.325;
            t1 = s1 * 0.325;
            t2 = theta_dot[0] + theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [t0 * theta_dot[0], t1 * theta_dot[0], 0.0, 0.0, 0.0, 0.0],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [
                        t0 * theta_dot[1] - (t0 + (c1 * c2 - s1 * s2) * 0.275) * t2,
                        t1 * theta_dot[1] - (t1 + (c1 * s2 + s1 * c2) * 0.275) * t2,
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                ]),
            )
        }
        /// J^s and d/dt J^s together, generated: 2 sin_cos, 14 multiplications, 7 additions.
        #[inline]
        fn spatial_jacobian_and_derivative(
            &self,
            theta: &[f32; 4],
            theta_dot: &[f32; 4],
        ) -> (sg::SMatrix<f32, 6, 4>, sg::SMatrix<f32, 6, 4>) {
            let [th1, th2, _, _] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3, t4);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * 0.325;
            t1 = s1 * 0.325;
            t2 = t0 + (c1 * c2 - s1 * s2) * 0.275;
            t3 = t1 + (c1 * s2 + s1 * c2) * 0.275;
            t4 = theta_dot[0] + theta_dot[1];
            (
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [t1, -t0, 0.0, 0.0, 0.0, 1.0],
                        [0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
                        [-t3, t2, 0.0, 0.0, 0.0, -1.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t0 * theta_dot[0], t1 * theta_dot[0], 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t0 * theta_dot[1] - t2 * t4,
                            t1 * theta_dot[1] - t3 * t4,
                            0.0,
                            0.0,
                            0.0,
                            0.0,
                        ],
                    ]),
                ),
            )
        }
        /// d/dt J^b at θ̇, generated: 2 sin_cos, 14 multiplications, 7 additions.
        #[inline]
        fn body_jacobian_derivative(
            &self,
            theta: &[f32; 4],
            theta_dot: &[f32; 4],
        ) -> sg::SMatrix<f32, 6, 4> {
            let [_, th2, _, th4] = *theta;
            let (s2, c2, s4, c4, t0, t1, t2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = s4 * 0.275;
            t1 = c4 * 0.275;
            t2 = theta_dot[1] - theta_dot[3];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        (t1 + 0.325 * (c2 * c4 + s2 * s4)) * t2 - t1 * theta_dot[1],
                        t0 * theta_dot[1] - (t0 + 0.325 * (c2 * s4 - s2 * c4)) * t2,
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [-(t1 * theta_dot[3]), t0 * theta_dot[3], 0.0, 0.0, 0.0, 0.0],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// d/dt of the hybrid Jacobian of the tool point at θ̇, generated: 3 sin_cos, 26 multiplications, 22 additions.
        #[inline]
        fn hybrid_jacobian_derivative(
            &self,
            theta: &[f32; 4],
            theta_dot: &[f32; 4],
            point: &sg::Vector3<f32>,
        ) -> sg::SMatrix<f32, 6, 4> {
            let [th1, th2, _, th4] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s4,
                c4,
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
                t15,
                t16,
                t17,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = c1 * c2 - s1 * s2;
            t1 = c1 * s2 + s1 * c2;
            t2 = c4 * t0 + s4 * t1;
            t3 = s4 * t0 - c4 * t1;
            t4 = c1 * 0.325;
            t5 = s1 * 0.325;
            t6 = t4 + t0 * 0.275;
            t7 = t5 + t1 * 0.275;
            t8 = t6 + (t2 * point.x - t3 * point.y);
            t9 = t7 - (t3 * point.x + t2 * point.y);
            t10 = t4 - t8;
            t11 = t5 - t9;
            t12 = t6 - t8;
            t13 = t7 - t9;
            t14 = theta_dot[0] + theta_dot[1];
            t15 = t14 - theta_dot[3];
            t16 = t13 * theta_dot[3];
            t17 = t12 * theta_dot[3];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(t17 - t10 * theta_dot[1] + t8 * theta_dot[0]),
                        -(t16 - t11 * theta_dot[1] + t9 * theta_dot[0]),
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [t10 * t14 - t17, t11 * t14 - t16, 0.0, 0.0, 0.0, 0.0],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [-(t12 * t15), -(t13 * t15), 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// J̇^s θ̇, generated: 2 sin_cos, 18 multiplications, 9 additions.
        #[inline]
        fn spatial_acceleration_bias(
            &self,
            theta: &[f32; 4],
            theta_dot: &[f32; 4],
        ) -> sg::Twist<f32> {
            let [th1, th2, _, _] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * 0.325;
            t1 = s1 * 0.325;
            t2 = theta_dot[0] + theta_dot[1];
            sg::Twist::new(
                t0 * theta_dot[0] * theta_dot[1]
                    + (t0 * theta_dot[1] - (t0 + (c1 * c2 - s1 * s2) * 0.275) * t2)
                        * theta_dot[3],
                t1 * theta_dot[0] * theta_dot[1]
                    + (t1 * theta_dot[1] - (t1 + (c1 * s2 + s1 * c2) * 0.275) * t2)
                        * theta_dot[3],
                0.0,
                0.0,
                0.0,
                0.0,
            )
        }
        /// J̇^b θ̇, generated: 2 sin_cos, 18 multiplications, 9 additions.
        #[inline]
        fn body_acceleration_bias(
            &self,
            theta: &[f32; 4],
            theta_dot: &[f32; 4],
        ) -> sg::Twist<f32> {
            let [_, th2, _, th4] = *theta;
            let (s2, c2, s4, c4, t0, t1, t2);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = s4 * 0.275;
            t1 = c4 * 0.275;
            t2 = theta_dot[1] - theta_dot[3];
            sg::Twist::new(
                -(theta_dot[1] * (t1 * theta_dot[3])
                    + theta_dot[0]
                        * (t1 * theta_dot[1] - (t1 + 0.325 * (c2 * c4 + s2 * s4)) * t2)),
                theta_dot[1] * (t0 * theta_dot[3])
                    + theta_dot[0]
                        * (t0 * theta_dot[1] - (t0 + 0.325 * (c2 * s4 - s2 * c4)) * t2),
                0.0,
                0.0,
                0.0,
                0.0,
            )
        }
        /// ∂J^s/∂θ_k for every k, generated: 2 sin_cos, 8 multiplications, 6 additions.
        #[inline]
        fn spatial_jacobian_hessian(
            &self,
            theta: &[f32; 4],
        ) -> [sg::SMatrix<f32, 6, 4>; 4] {
            let [th1, th2, _, _] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = c1 * 0.325;
            t1 = s1 * 0.325;
            t2 = t0 + (c1 * c2 - s1 * s2) * 0.275;
            t3 = t1 + (c1 * s2 + s1 * c2) * 0.275;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t0, t1, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [-t2, -t3, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t0 - t2, t1 - t3, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
        /// ∂J^b/∂θ_k for every k, generated: 2 sin_cos, 8 multiplications, 6 additions.
        #[inline]
        fn body_jacobian_hessian(
            &self,
            theta: &[f32; 4],
        ) -> [sg::SMatrix<f32, 6, 4>; 4] {
            let [_, th2, _, th4] = *theta;
            let (s2, c2, s4, c4, t0, t1, t2, t3);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            t0 = s4 * 0.275;
            t1 = c4 * 0.275;
            t2 = t1 + 0.325 * (c2 * c4 + s2 * s4);
            t3 = t0 + 0.325 * (c2 * s4 - s2 * c4);
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [t2 - t1, t0 - t3, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [-t2, t3, 0.0, 0.0, 0.0, 0.0],
                        [-t1, t0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
    }
};
