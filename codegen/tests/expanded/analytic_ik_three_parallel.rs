const _: () = {
    use ::screwgen::__private as sg;
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl Arm {
        /// The joints' names, base to tool (`joint_i` where the chain gives none).
        pub const JOINT_NAMES: [&'static str; 6] = [
            "joint_1",
            "joint_2",
            "joint_3",
            "joint_4",
            "joint_5",
            "joint_6",
        ];
        /// The number of joints, N.
        pub const DOF: usize = 6;
        /// The same chain as the run-time product-of-exponentials evaluator
        /// ([`screwgen::PoeChain`]), with this struct's parameter values.
        ///
        /// # Errors
        /// When a parameter makes the chain invalid (a non-finite length, say).
        pub fn to_poe_chain(
            &self,
        ) -> ::core::result::Result<sg::PoeChain<f64, 6>, sg::ChainError> {
            sg::PoeChain::new(
                [
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.0, 0.0),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.0, 0.1),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.4, 0.0, 0.1),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.8, 0.0, 0.1),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, -1.0),
                        sg::Vector3::new(0.8, 0.1, 0.0),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.8, 0.0, 0.02),
                    ),
                ],
                sg::Se3::from_parts(
                    sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
                    sg::Vector3::new(0.8, 0.2, 0.02),
                ),
            )
        }
    }
    sg::simd_lanes! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl sg::LaneChain<6> for Arm {
            #[inline(always)]
            fn forward_kinematics_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 6],
            ) -> sg::LanePose<T> {
                let [th1, th2, th3, th4, th5, th6] = *theta;
                let (
                    k0,
                    k1,
                    k2,
                    s1,
                    c1,
                    s2,
                    c2,
                    s3,
                    c3,
                    s4,
                    c4,
                    s5,
                    c5,
                    s6,
                    c6,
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
                    t18,
                    t19,
                    t20,
                    t21,
                );
                k0 = sg::convert::<f64, T>(0.1);
                k1 = sg::convert::<f64, T>(0.4);
                k2 = sg::convert::<f64, T>(0.08);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                (s6, c6) = th6.simd_sin_cos_of();
                t0 = c1 * c2;
                t1 = c1 * s2;
                t2 = s1 * c2;
                t3 = s1 * s2;
                t4 = s3.lane_neg_mul_add(t1, c3 * t0);
                t5 = c3.lane_mul_add(t1, s3 * t0);
                t6 = s3.lane_neg_mul_add(t3, c3 * t2);
                t7 = c3.lane_mul_add(t3, s3 * t2);
                t8 = c2.lane_mul_add(s3, s2 * c3);
                t9 = c2.lane_neg_mul_add(c3, s2 * s3);
                t10 = s4.lane_neg_mul_add(t5, c4 * t4);
                t11 = c4.lane_mul_add(t5, s4 * t4);
                t12 = s4.lane_neg_mul_add(t7, c4 * t6);
                t13 = c4.lane_mul_add(t7, s4 * t6);
                t14 = s4.lane_neg_mul_add(t9, c4 * t8);
                t15 = c4.lane_mul_add(t9, s4 * t8);
                t16 = s1.lane_mul_add(s5, c5 * t10);
                t17 = s1.lane_neg_mul_add(c5, s5 * t10);
                t18 = c1.lane_neg_mul_add(s5, c5 * t12);
                t19 = c1.lane_mul_add(c5, s5 * t12);
                t20 = c5 * t14;
                t21 = s5 * t14;
                sg::LanePose {
                    rotation: sg::Matrix3::new(
                        s6.lane_neg_mul_add(t11, c6 * t16),
                        t17,
                        c6.lane_mul_add(t11, s6 * t16),
                        s6.lane_neg_mul_add(t13, c6 * t18),
                        t19,
                        c6.lane_mul_add(t13, s6 * t18),
                        s6 * t15 - c6 * t20,
                        -t21,
                        -c6.lane_mul_add(t15, s6 * t20),
                    ),
                    translation: sg::Vector3::new(
                        t17
                            .lane_mul_add(
                                k0,
                                t11
                                    .lane_neg_mul_add(
                                        k2,
                                        s1.lane_neg_mul_add(k0, t4.lane_mul_add(k1, t0 * k1)),
                                    ),
                            ),
                        t19
                            .lane_mul_add(
                                k0,
                                t13
                                    .lane_neg_mul_add(
                                        k2,
                                        c1.lane_mul_add(k0, t6.lane_mul_add(k1, t2 * k1)),
                                    ),
                            ),
                        t21
                            .lane_neg_mul_add(
                                k0,
                                t15
                                    .lane_mul_add(
                                        k2,
                                        t8.lane_neg_mul_add(k1, s2.lane_neg_mul_add(k1, k0)),
                                    ),
                            ),
                    ),
                }
            }
            #[inline(always)]
            fn spatial_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 6],
            ) -> sg::SMatrix<T, 6, 6> {
                let [th1, th2, th3, th4, th5, _] = *theta;
                let (
                    zero,
                    one,
                    k0,
                    k1,
                    k2,
                    s1,
                    c1,
                    s2,
                    c2,
                    s3,
                    c3,
                    s4,
                    c4,
                    s5,
                    c5,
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
                    t18,
                    t19,
                    t20,
                    t21,
                    t22,
                    t23,
                    t24,
                    t25,
                    t26,
                    t27,
                    t28,
                );
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.1);
                k1 = sg::convert::<f64, T>(0.4);
                k2 = sg::convert::<f64, T>(0.08);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                t0 = c1 * c2;
                t1 = c1 * s2;
                t2 = s1 * c2;
                t3 = s1 * s2;
                t4 = s3.lane_neg_mul_add(t1, c3 * t0);
                t5 = c3.lane_mul_add(t1, s3 * t0);
                t6 = s3.lane_neg_mul_add(t3, c3 * t2);
                t7 = c3.lane_mul_add(t3, s3 * t2);
                t8 = c2.lane_mul_add(s3, s2 * c3);
                t9 = c2.lane_neg_mul_add(c3, s2 * s3);
                t10 = c4.lane_mul_add(t5, s4 * t4);
                t11 = c4.lane_mul_add(t7, s4 * t6);
                t12 = c4.lane_mul_add(t9, s4 * t8);
                t13 = s1.lane_neg_mul_add(c5, s5 * s4.lane_neg_mul_add(t5, c4 * t4));
                t14 = c1.lane_mul_add(c5, s5 * s4.lane_neg_mul_add(t7, c4 * t6));
                t15 = s5 * s4.lane_neg_mul_add(t9, c4 * t8);
                t16 = t0 * k1;
                t17 = t2 * k1;
                t18 = s2.lane_neg_mul_add(k1, k0);
                t19 = t4.lane_mul_add(k1, t16);
                t20 = t6.lane_mul_add(k1, t17);
                t21 = t8.lane_neg_mul_add(k1, t18);
                t22 = s1 * k0;
                t23 = c1 * k0;
                t24 = t19 - t22;
                t25 = t20 + t23;
                t26 = t10.lane_neg_mul_add(k2, t24);
                t27 = t11.lane_neg_mul_add(k2, t25);
                t28 = t12.lane_mul_add(k2, t21);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [zero, zero, zero, zero, zero, one],
                        [-t23, -t22, zero, -s1, c1, zero],
                        [
                            -(c1 * t18),
                            -(s1 * t18),
                            s1.lane_mul_add(t17, c1 * t16),
                            -s1,
                            c1,
                            zero,
                        ],
                        [
                            -(c1 * t21),
                            -(s1 * t21),
                            s1.lane_mul_add(t20, c1 * t19),
                            -s1,
                            c1,
                            zero,
                        ],
                        [
                            t11.lane_mul_add(t21, t12 * t25),
                            -t12.lane_mul_add(t24, t10 * t21),
                            t10 * t25 - t11 * t24,
                            -t10,
                            -t11,
                            t12,
                        ],
                        [
                            -t14.lane_mul_add(t28, t15 * t27),
                            t15.lane_mul_add(t26, t13 * t28),
                            t13.lane_neg_mul_add(t27, t14 * t26),
                            t13,
                            t14,
                            -t15,
                        ],
                    ]),
                )
            }
            #[inline(always)]
            fn body_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 6],
            ) -> sg::SMatrix<T, 6, 6> {
                let [_, th2, th3, th4, th5, th6] = *theta;
                let (
                    zero,
                    one,
                    k0,
                    k1,
                    k2,
                    s2,
                    c2,
                    s3,
                    c3,
                    s4,
                    c4,
                    s5,
                    c5,
                    s6,
                    c6,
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
                    t18,
                    t19,
                    t20,
                    t21,
                    t22,
                );
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.1);
                k1 = sg::convert::<f64, T>(0.4);
                k2 = sg::convert::<f64, T>(0.08);
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                (s6, c6) = th6.simd_sin_cos_of();
                t0 = c5 * c6;
                t1 = c5 * s6;
                t2 = s5 * c6;
                t3 = s5 * s6;
                t4 = s5 * k0;
                t5 = c5.lane_mul_add(k0, k0);
                t6 = s4.lane_neg_mul_add(s6, c4 * t0);
                t7 = c4 * s5;
                t8 = s4.lane_mul_add(c6, c4 * t1);
                t9 = c4.lane_mul_add(s6, s4 * t0);
                t10 = s4 * s5;
                t11 = c4.lane_neg_mul_add(c6, s4 * t1);
                t12 = c4.lane_mul_add(k2, s4 * t4);
                t13 = k1 + s4.lane_neg_mul_add(k2, c4 * t4);
                t14 = s3.lane_neg_mul_add(t9, c3 * t6);
                t15 = s3.lane_neg_mul_add(t10, c3 * t7);
                t16 = s3.lane_neg_mul_add(t11, c3 * t8);
                t17 = c3.lane_mul_add(t9, s3 * t6);
                t18 = c3.lane_mul_add(t10, s3 * t7);
                t19 = c3.lane_mul_add(t11, s3 * t8);
                t20 = c3.lane_mul_add(t12, s3 * t13);
                t21 = k1 + s3.lane_neg_mul_add(t12, c3 * t13);
                t22 = s2.lane_neg_mul_add(t20, c2 * t21);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            -t2.lane_mul_add(t22, t5 * s2.lane_neg_mul_add(t17, c2 * t14)),
                            c5 * t22 - t5 * s2.lane_neg_mul_add(t18, c2 * t15),
                            -t3.lane_mul_add(t22, t5 * s2.lane_neg_mul_add(t19, c2 * t16)),
                            -c2.lane_mul_add(t17, s2 * t14),
                            -c2.lane_mul_add(t18, s2 * t15),
                            -c2.lane_mul_add(t19, s2 * t16),
                        ],
                        [
                            t17 * t21 - t14 * t20,
                            t18 * t21 - t15 * t20,
                            t19 * t21 - t16 * t20,
                            -t2,
                            c5,
                            -t3,
                        ],
                        [
                            t9 * t13 - t6 * t12,
                            t10 * t13 - t7 * t12,
                            t11 * t13 - t8 * t12,
                            -t2,
                            c5,
                            -t3,
                        ],
                        [
                            s6 * t4 - k2 * t0,
                            -(s5 * k2),
                            -c6.lane_mul_add(t4, k2 * t1),
                            -t2,
                            c5,
                            -t3,
                        ],
                        [c6 * k0, zero, s6 * k0, s6, zero, -c6],
                        [zero, zero, zero, zero, one, zero],
                    ]),
                )
            }
        }
    }
    /// Generated by screwgen from a 6-joint product-of-exponentials chain.
    ///
    /// Operation counts:
    /// - forward_kinematics: 6 sin_cos, 64 multiplications, 34 additions
    /// - spatial_jacobian: 5 sin_cos, 64 multiplications, 31 additions
    /// - body_jacobian: 5 sin_cos, 75 multiplications, 35 additions
    /// - kinematics: 6 sin_cos, 155 multiplications, 76 additions
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Chain<6> for Arm {
        type Scalar = f64;
        /// g_e(θ), generated: 6 sin_cos, 64 multiplications, 34 additions.
        #[inline]
        fn forward_kinematics(&self, theta: &[f64; 6]) -> sg::Se3<f64> {
            let [th1, th2, th3, th4, th5, th6] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = c4 * t4 - s4 * t5;
            t11 = s4 * t4 + c4 * t5;
            t12 = c4 * t6 - s4 * t7;
            t13 = s4 * t6 + c4 * t7;
            t14 = c4 * t8 - s4 * t9;
            t15 = s4 * t8 + c4 * t9;
            t16 = c5 * t10 + s1 * s5;
            t17 = s5 * t10 - s1 * c5;
            t18 = c5 * t12 - c1 * s5;
            t19 = s5 * t12 + c1 * c5;
            t20 = c5 * t14;
            t21 = s5 * t14;
            sg::Se3::from_parts(
                sg::Matrix3::new(
                    c6 * t16 - s6 * t11,
                    t17,
                    s6 * t16 + c6 * t11,
                    c6 * t18 - s6 * t13,
                    t19,
                    s6 * t18 + c6 * t13,
                    s6 * t15 - c6 * t20,
                    -t21,
                    -(s6 * t20 + c6 * t15),
                ),
                sg::Vector3::new(
                    t0 * 0.4 + t4 * 0.4 - s1 * 0.1 - t11 * 0.08 + t17 * 0.1,
                    t2 * 0.4 + t6 * 0.4 + c1 * 0.1 - t13 * 0.08 + t19 * 0.1,
                    0.1 - s2 * 0.4 - t8 * 0.4 + t15 * 0.08 - t21 * 0.1,
                ),
            )
        }
        /// J^s(θ), generated: 5 sin_cos, 64 multiplications, 31 additions.
        #[inline]
        fn spatial_jacobian(&self, theta: &[f64; 6]) -> sg::SMatrix<f64, 6, 6> {
            let [th1, th2, th3, th4, th5, _] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = s4 * t4 + c4 * t5;
            t11 = s4 * t6 + c4 * t7;
            t12 = s4 * t8 + c4 * t9;
            t13 = s5 * (c4 * t4 - s4 * t5) - s1 * c5;
            t14 = s5 * (c4 * t6 - s4 * t7) + c1 * c5;
            t15 = s5 * (c4 * t8 - s4 * t9);
            t16 = t0 * 0.4;
            t17 = t2 * 0.4;
            t18 = 0.1 - s2 * 0.4;
            t19 = t16 + t4 * 0.4;
            t20 = t17 + t6 * 0.4;
            t21 = t18 - t8 * 0.4;
            t22 = s1 * 0.1;
            t23 = c1 * 0.1;
            t24 = t19 - t22;
            t25 = t20 + t23;
            t26 = t24 - t10 * 0.08;
            t27 = t25 - t11 * 0.08;
            t28 = t21 + t12 * 0.08;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    [-t23, -t22, 0.0, -s1, c1, 0.0],
                    [-(c1 * t18), -(s1 * t18), c1 * t16 + s1 * t17, -s1, c1, 0.0],
                    [-(c1 * t21), -(s1 * t21), c1 * t19 + s1 * t20, -s1, c1, 0.0],
                    [
                        t12 * t25 + t11 * t21,
                        -(t10 * t21 + t12 * t24),
                        t10 * t25 - t11 * t24,
                        -t10,
                        -t11,
                        t12,
                    ],
                    [
                        -(t15 * t27 + t14 * t28),
                        t13 * t28 + t15 * t26,
                        t14 * t26 - t13 * t27,
                        t13,
                        t14,
                        -t15,
                    ],
                ]),
            )
        }
        /// J^b(θ), generated: 5 sin_cos, 75 multiplications, 35 additions.
        #[inline]
        fn body_jacobian(&self, theta: &[f64; 6]) -> sg::SMatrix<f64, 6, 6> {
            let [_, th2, th3, th4, th5, th6] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c5 * c6;
            t1 = c5 * s6;
            t2 = s5 * c6;
            t3 = s5 * s6;
            t4 = s5 * 0.1;
            t5 = 0.1 + c5 * 0.1;
            t6 = c4 * t0 - s4 * s6;
            t7 = c4 * s5;
            t8 = c4 * t1 + s4 * c6;
            t9 = s4 * t0 + c4 * s6;
            t10 = s4 * s5;
            t11 = s4 * t1 - c4 * c6;
            t12 = s4 * t4 + c4 * 0.08;
            t13 = 0.4 + (c4 * t4 - s4 * 0.08);
            t14 = c3 * t6 - s3 * t9;
            t15 = c3 * t7 - s3 * t10;
            t16 = c3 * t8 - s3 * t11;
            t17 = s3 * t6 + c3 * t9;
            t18 = s3 * t7 + c3 * t10;
            t19 = s3 * t8 + c3 * t11;
            t20 = s3 * t13 + c3 * t12;
            t21 = 0.4 + (c3 * t13 - s3 * t12);
            t22 = c2 * t21 - s2 * t20;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(t5 * (c2 * t14 - s2 * t17) + t2 * t22),
                        c5 * t22 - t5 * (c2 * t15 - s2 * t18),
                        -(t5 * (c2 * t16 - s2 * t19) + t3 * t22),
                        -(s2 * t14 + c2 * t17),
                        -(s2 * t15 + c2 * t18),
                        -(s2 * t16 + c2 * t19),
                    ],
                    [
                        t17 * t21 - t14 * t20,
                        t18 * t21 - t15 * t20,
                        t19 * t21 - t16 * t20,
                        -t2,
                        c5,
                        -t3,
                    ],
                    [
                        t9 * t13 - t6 * t12,
                        t10 * t13 - t7 * t12,
                        t11 * t13 - t8 * t12,
                        -t2,
                        c5,
                        -t3,
                    ],
                    [
                        s6 * t4 - 0.08 * t0,
                        -(s5 * 0.08),
                        -(0.08 * t1 + c6 * t4),
                        -t2,
                        c5,
                        -t3,
                    ],
                    [c6 * 0.1, 0.0, s6 * 0.1, s6, 0.0, -c6],
                    [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 6 sin_cos, 97 multiplications, 64 additions.
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[f64; 6],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 6> {
            let [th1, th2, th3, th4, th5, th6] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = c4 * t4 - s4 * t5;
            t11 = s4 * t4 + c4 * t5;
            t12 = c4 * t6 - s4 * t7;
            t13 = s4 * t6 + c4 * t7;
            t14 = c4 * t8 - s4 * t9;
            t15 = s4 * t8 + c4 * t9;
            t16 = c5 * t10 + s1 * s5;
            t17 = s5 * t10 - s1 * c5;
            t18 = c5 * t12 - c1 * s5;
            t19 = s5 * t12 + c1 * c5;
            t20 = c5 * t14;
            t21 = s5 * t14;
            t22 = t0 * 0.4;
            t23 = t2 * 0.4;
            t24 = 0.1 - s2 * 0.4;
            t25 = t22 + t4 * 0.4;
            t26 = t23 + t6 * 0.4;
            t27 = t24 - t8 * 0.4;
            t28 = t25 - s1 * 0.1;
            t29 = t26 + c1 * 0.1;
            t30 = t28 - t11 * 0.08;
            t31 = t29 - t13 * 0.08;
            t32 = t27 + t15 * 0.08;
            t33 = t30 + t17 * 0.1
                + ((c6 * t16 - s6 * t11) * point.x + t17 * point.y
                    + (s6 * t16 + c6 * t11) * point.z);
            t34 = t31 + t19 * 0.1
                + ((c6 * t18 - s6 * t13) * point.x + t19 * point.y
                    + (s6 * t18 + c6 * t13) * point.z);
            t35 = t32 - t21 * 0.1
                - ((c6 * t20 - s6 * t15) * point.x + t21 * point.y
                    + (s6 * t20 + c6 * t15) * point.z);
            t36 = t35 - 0.1;
            t37 = t24 - t35;
            t38 = t27 - t35;
            t39 = t28 - t33;
            t40 = t29 - t34;
            t41 = t30 - t33;
            t42 = t31 - t34;
            t43 = t32 - t35;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [-t34, t33, 0.0, 0.0, 0.0, 1.0],
                    [c1 * t36, s1 * t36, -(s1 * t34 + c1 * t33), -s1, c1, 0.0],
                    [
                        -(c1 * t37),
                        -(s1 * t37),
                        s1 * (t23 - t34) + c1 * (t22 - t33),
                        -s1,
                        c1,
                        0.0,
                    ],
                    [
                        -(c1 * t38),
                        -(s1 * t38),
                        s1 * (t26 - t34) + c1 * (t25 - t33),
                        -s1,
                        c1,
                        0.0,
                    ],
                    [
                        t13 * t38 + t15 * t40,
                        -(t15 * t39 + t11 * t38),
                        t11 * t40 - t13 * t39,
                        -t11,
                        -t13,
                        t15,
                    ],
                    [
                        -(t19 * t43 + t21 * t42),
                        t21 * t41 + t17 * t43,
                        t19 * t41 - t17 * t42,
                        t17,
                        t19,
                        -t21,
                    ],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of `hybrid_jacobian` (6 sin_cos, 97 multiplications, 64 additions; its angular rows cost nothing more).
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[f64; 6],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 3, 6> {
            self.hybrid_jacobian(theta, point).fixed_rows::<3>(0).into_owned()
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f64; 2]>; 6] {
            [
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
            ]
        }
        /// g_e, J^s and J^b together, generated: 6 sin_cos, 155 multiplications, 76 additions.
        #[inline]
        fn kinematics(&self, theta: &[f64; 6]) -> sg::PoseAndJacobians<f64, 6> {
            let [th1, th2, th3, th4, th5, th6] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = s4 * t4 + c4 * t5;
            t11 = s4 * t6 + c4 * t7;
            t12 = s4 * t8 + c4 * t9;
            t13 = s1 * c5;
            t14 = s5 * (c4 * t4 - s4 * t5) - t13;
            t15 = c1 * c5;
            t16 = s5 * (c4 * t6 - s4 * t7) + t15;
            t17 = s5 * (c4 * t8 - s4 * t9);
            t18 = t0 * 0.4;
            t19 = t2 * 0.4;
            t20 = 0.1 - s2 * 0.4;
            t21 = t18 + t4 * 0.4;
            t22 = t19 + t6 * 0.4;
            t23 = t20 - t8 * 0.4;
            t24 = s1 * 0.1;
            t25 = c1 * 0.1;
            t26 = t21 - t24;
            t27 = t22 + t25;
            t28 = t26 - t10 * 0.08;
            t29 = t27 - t11 * 0.08;
            t30 = t23 + t12 * 0.08;
            t31 = c5 * c6;
            t32 = c5 * s6;
            t33 = s5 * c6;
            t34 = s5 * s6;
            t35 = s5 * 0.1;
            t36 = 0.1 + c5 * 0.1;
            t37 = c4 * t31 - s4 * s6;
            t38 = c4 * s5;
            t39 = c4 * t32 + s4 * c6;
            t40 = s4 * t31 + c4 * s6;
            t41 = s4 * s5;
            t42 = s4 * t32 - c4 * c6;
            t43 = s4 * t35 + c4 * 0.08;
            t44 = 0.4 + (c4 * t35 - s4 * 0.08);
            t45 = c3 * t37 - s3 * t40;
            t46 = c3 * t38 - s3 * t41;
            t47 = c3 * t39 - s3 * t42;
            t48 = s3 * t37 + c3 * t40;
            t49 = s3 * t38 + c3 * t41;
            t50 = s3 * t39 + c3 * t42;
            t51 = s3 * t44 + c3 * t43;
            t52 = 0.4 + (c3 * t44 - s3 * t43);
            t53 = c2 * t45 - s2 * t48;
            t54 = c2 * t46 - s2 * t49;
            t55 = c2 * t47 - s2 * t50;
            t56 = s2 * t45 + c2 * t48;
            t57 = s2 * t46 + c2 * t49;
            t58 = s2 * t47 + c2 * t50;
            t59 = c2 * t52 - s2 * t51;
            sg::PoseAndJacobians {
                pose: sg::Se3::from_parts(
                    sg::Matrix3::new(
                        c1 * t53 + s1 * t33,
                        c1 * t54 - t13,
                        c1 * t55 + s1 * t34,
                        s1 * t53 - c1 * t33,
                        t15 + s1 * t54,
                        s1 * t55 - c1 * t34,
                        -t56,
                        -t57,
                        -t58,
                    ),
                    sg::Vector3::new(
                        c1 * t59 - s1 * t36,
                        s1 * t59 + c1 * t36,
                        0.1 - (s2 * t52 + c2 * t51),
                    ),
                ),
                spatial_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-t25, -t24, 0.0, -s1, c1, 0.0],
                        [-(c1 * t20), -(s1 * t20), c1 * t18 + s1 * t19, -s1, c1, 0.0],
                        [-(c1 * t23), -(s1 * t23), c1 * t21 + s1 * t22, -s1, c1, 0.0],
                        [
                            t12 * t27 + t11 * t23,
                            -(t10 * t23 + t12 * t26),
                            t10 * t27 - t11 * t26,
                            -t10,
                            -t11,
                            t12,
                        ],
                        [
                            -(t17 * t29 + t16 * t30),
                            t14 * t30 + t17 * t28,
                            t16 * t28 - t14 * t29,
                            t14,
                            t16,
                            -t17,
                        ],
                    ]),
                ),
                body_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            -(t36 * t53 + t33 * t59),
                            c5 * t59 - t36 * t54,
                            -(t36 * t55 + t34 * t59),
                            -t56,
                            -t57,
                            -t58,
                        ],
                        [
                            t48 * t52 - t45 * t51,
                            t49 * t52 - t46 * t51,
                            t50 * t52 - t47 * t51,
                            -t33,
                            c5,
                            -t34,
                        ],
                        [
                            t40 * t44 - t37 * t43,
                            t41 * t44 - t38 * t43,
                            t42 * t44 - t39 * t43,
                            -t33,
                            c5,
                            -t34,
                        ],
                        [
                            s6 * t35 - 0.08 * t31,
                            -(s5 * 0.08),
                            -(0.08 * t32 + c6 * t35),
                            -t33,
                            c5,
                            -t34,
                        ],
                        [c6 * 0.1, 0.0, s6 * 0.1, s6, 0.0, -c6],
                        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    ]),
                ),
            }
        }
        /// d/dt J^s at θ̇, generated: 5 sin_cos, 146 multiplications, 84 additions.
        #[inline]
        fn spatial_jacobian_derivative(
            &self,
            theta: &[f64; 6],
            theta_dot: &[f64; 6],
        ) -> sg::SMatrix<f64, 6, 6> {
            let [th1, th2, th3, th4, th5, _] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
                t60,
                t61,
                t62,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = s4 * t4 + c4 * t5;
            t11 = s4 * t6 + c4 * t7;
            t12 = s4 * t8 + c4 * t9;
            t13 = s5 * (c4 * t4 - s4 * t5) - s1 * c5;
            t14 = s5 * (c4 * t6 - s4 * t7) + c1 * c5;
            t15 = s5 * (c4 * t8 - s4 * t9);
            t16 = t0 * 0.4;
            t17 = t2 * 0.4;
            t18 = 0.1 - s2 * 0.4;
            t19 = t16 + t4 * 0.4;
            t20 = t17 + t6 * 0.4;
            t21 = t18 - t8 * 0.4;
            t22 = s1 * 0.1;
            t23 = c1 * 0.1;
            t24 = t19 - t22;
            t25 = t20 + t23;
            t26 = t24 - t10 * 0.08;
            t27 = t25 - t11 * 0.08;
            t28 = t21 + t12 * 0.08;
            t29 = c1 * t18;
            t30 = s1 * t18;
            t31 = c1 * t16 + s1 * t17;
            t32 = c1 * t21;
            t33 = s1 * t21;
            t34 = c1 * t19 + s1 * t20;
            t35 = t12 * t25 + t11 * t21;
            t36 = t10 * t21 + t12 * t24;
            t37 = t11 * t24 - t10 * t25;
            t38 = t15 * t27 + t14 * t28;
            t39 = t13 * t28 + t15 * t26;
            t40 = t14 * t26 - t13 * t27;
            t41 = c1 * theta_dot[0];
            t42 = s1 * theta_dot[0];
            t43 = t23 * theta_dot[1];
            t44 = t22 * theta_dot[1];
            t45 = s1 * theta_dot[1];
            t46 = c1 * theta_dot[1];
            t47 = t31 * theta_dot[2];
            t48 = t43 + t29 * theta_dot[2];
            t49 = t44 + t30 * theta_dot[2];
            t50 = t45 + s1 * theta_dot[2];
            t51 = t46 + c1 * theta_dot[2];
            t52 = t48 + t32 * theta_dot[3];
            t53 = t49 + t33 * theta_dot[3];
            t54 = t47 + t34 * theta_dot[3];
            t55 = t50 + s1 * theta_dot[3];
            t56 = t51 + c1 * theta_dot[3];
            t57 = t52 - t35 * theta_dot[4];
            t58 = t53 + t36 * theta_dot[4];
            t59 = t54 - t37 * theta_dot[4];
            t60 = t55 + t10 * theta_dot[4];
            t61 = t56 - t11 * theta_dot[4];
            t62 = theta_dot[0] + t12 * theta_dot[4];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [t22 * theta_dot[0], -(t23 * theta_dot[0]), 0.0, -t41, -t42, 0.0],
                    [
                        t31 * t46 + t30 * theta_dot[0],
                        t31 * t45 - t29 * theta_dot[0],
                        t30 * t45 + t29 * t46 - (c1 * t43 + s1 * t44),
                        -t41,
                        -t42,
                        s1 * t46 - c1 * t45,
                    ],
                    [
                        t34 * t51 + t33 * theta_dot[0] - c1 * t47,
                        -(t32 * theta_dot[0] - t34 * t50 + s1 * t47),
                        t33 * t50 + t32 * t51 - (c1 * t48 + s1 * t49),
                        -t41,
                        -t42,
                        s1 * t51 - c1 * t50,
                    ],
                    [
                        -(t37 * t56 - t36 * theta_dot[0] + (t12 * t53 - t11 * t54)),
                        t35 * theta_dot[0] - t37 * t55 - (t10 * t54 - t12 * t52),
                        t36 * t55 - t35 * t56 + (t11 * t52 - t10 * t53),
                        t12 * t56 + t11 * theta_dot[0],
                        t12 * t55 - t10 * theta_dot[0],
                        t11 * t55 + t10 * t56,
                    ],
                    [
                        t40 * t61 - t39 * t62 + (t15 * t58 - t14 * t59),
                        t13 * t59 - t15 * t57 - (t38 * t62 - t40 * t60),
                        -(t39 * t60 - t38 * t61 + (t14 * t57 - t13 * t58)),
                        -(t15 * t61 + t14 * t62),
                        t13 * t62 - t15 * t60,
                        -(t14 * t60 + t13 * t61),
                    ],
                ]),
            )
        }
        /// J^s and d/dt J^s together, generated: 5 sin_cos, 146 multiplications, 84 additions.
        #[inline]
        fn spatial_jacobian_and_derivative(
            &self,
            theta: &[f64; 6],
            theta_dot: &[f64; 6],
        ) -> (sg::SMatrix<f64, 6, 6>, sg::SMatrix<f64, 6, 6>) {
            let [th1, th2, th3, th4, th5, _] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
                t60,
                t61,
                t62,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = s4 * t4 + c4 * t5;
            t11 = s4 * t6 + c4 * t7;
            t12 = s4 * t8 + c4 * t9;
            t13 = s5 * (c4 * t4 - s4 * t5) - s1 * c5;
            t14 = s5 * (c4 * t6 - s4 * t7) + c1 * c5;
            t15 = s5 * (c4 * t8 - s4 * t9);
            t16 = t0 * 0.4;
            t17 = t2 * 0.4;
            t18 = 0.1 - s2 * 0.4;
            t19 = t16 + t4 * 0.4;
            t20 = t17 + t6 * 0.4;
            t21 = t18 - t8 * 0.4;
            t22 = s1 * 0.1;
            t23 = c1 * 0.1;
            t24 = t19 - t22;
            t25 = t20 + t23;
            t26 = t24 - t10 * 0.08;
            t27 = t25 - t11 * 0.08;
            t28 = t21 + t12 * 0.08;
            t29 = c1 * t18;
            t30 = s1 * t18;
            t31 = c1 * t16 + s1 * t17;
            t32 = c1 * t21;
            t33 = s1 * t21;
            t34 = c1 * t19 + s1 * t20;
            t35 = t12 * t25 + t11 * t21;
            t36 = t10 * t21 + t12 * t24;
            t37 = t11 * t24 - t10 * t25;
            t38 = t15 * t27 + t14 * t28;
            t39 = t13 * t28 + t15 * t26;
            t40 = t14 * t26 - t13 * t27;
            t41 = c1 * theta_dot[0];
            t42 = s1 * theta_dot[0];
            t43 = t23 * theta_dot[1];
            t44 = t22 * theta_dot[1];
            t45 = s1 * theta_dot[1];
            t46 = c1 * theta_dot[1];
            t47 = t31 * theta_dot[2];
            t48 = t43 + t29 * theta_dot[2];
            t49 = t44 + t30 * theta_dot[2];
            t50 = t45 + s1 * theta_dot[2];
            t51 = t46 + c1 * theta_dot[2];
            t52 = t48 + t32 * theta_dot[3];
            t53 = t49 + t33 * theta_dot[3];
            t54 = t47 + t34 * theta_dot[3];
            t55 = t50 + s1 * theta_dot[3];
            t56 = t51 + c1 * theta_dot[3];
            t57 = t52 - t35 * theta_dot[4];
            t58 = t53 + t36 * theta_dot[4];
            t59 = t54 - t37 * theta_dot[4];
            t60 = t55 + t10 * theta_dot[4];
            t61 = t56 - t11 * theta_dot[4];
            t62 = theta_dot[0] + t12 * theta_dot[4];
            (
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-t23, -t22, 0.0, -s1, c1, 0.0],
                        [-t29, -t30, t31, -s1, c1, 0.0],
                        [-t32, -t33, t34, -s1, c1, 0.0],
                        [t35, -t36, -t37, -t10, -t11, t12],
                        [-t38, t39, t40, t13, t14, -t15],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t22 * theta_dot[0],
                            -(t23 * theta_dot[0]),
                            0.0,
                            -t41,
                            -t42,
                            0.0,
                        ],
                        [
                            t31 * t46 + t30 * theta_dot[0],
                            t31 * t45 - t29 * theta_dot[0],
                            t30 * t45 + t29 * t46 - (c1 * t43 + s1 * t44),
                            -t41,
                            -t42,
                            s1 * t46 - c1 * t45,
                        ],
                        [
                            t34 * t51 + t33 * theta_dot[0] - c1 * t47,
                            -(t32 * theta_dot[0] - t34 * t50 + s1 * t47),
                            t33 * t50 + t32 * t51 - (c1 * t48 + s1 * t49),
                            -t41,
                            -t42,
                            s1 * t51 - c1 * t50,
                        ],
                        [
                            -(t37 * t56 - t36 * theta_dot[0] + (t12 * t53 - t11 * t54)),
                            t35 * theta_dot[0] - t37 * t55 - (t10 * t54 - t12 * t52),
                            t36 * t55 - t35 * t56 + (t11 * t52 - t10 * t53),
                            t12 * t56 + t11 * theta_dot[0],
                            t12 * t55 - t10 * theta_dot[0],
                            t11 * t55 + t10 * t56,
                        ],
                        [
                            t40 * t61 - t39 * t62 + (t15 * t58 - t14 * t59),
                            t13 * t59 - t15 * t57 - (t38 * t62 - t40 * t60),
                            -(t39 * t60 - t38 * t61 + (t14 * t57 - t13 * t58)),
                            -(t15 * t61 + t14 * t62),
                            t13 * t62 - t15 * t60,
                            -(t14 * t60 + t13 * t61),
                        ],
                    ]),
                ),
            )
        }
        /// d/dt J^b at θ̇, generated: 5 sin_cos, 171 multiplications, 98 additions.
        #[inline]
        fn body_jacobian_derivative(
            &self,
            theta: &[f64; 6],
            theta_dot: &[f64; 6],
        ) -> sg::SMatrix<f64, 6, 6> {
            let [_, th2, th3, th4, th5, th6] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
                t60,
                t61,
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c6 * 0.1;
            t1 = s6 * 0.1;
            t2 = c5 * c6;
            t3 = c5 * s6;
            t4 = s5 * c6;
            t5 = s5 * s6;
            t6 = s5 * 0.1;
            t7 = 0.1 + c5 * 0.1;
            t8 = 0.08 * t2 - s6 * t6;
            t9 = s5 * 0.08;
            t10 = 0.08 * t3 + c6 * t6;
            t11 = c4 * t2 - s4 * s6;
            t12 = c4 * s5;
            t13 = c4 * t3 + s4 * c6;
            t14 = s4 * t2 + c4 * s6;
            t15 = s4 * s5;
            t16 = s4 * t3 - c4 * c6;
            t17 = s4 * t6 + c4 * 0.08;
            t18 = 0.4 + (c4 * t6 - s4 * 0.08);
            t19 = t11 * t17 - t14 * t18;
            t20 = t12 * t17 - t15 * t18;
            t21 = t13 * t17 - t16 * t18;
            t22 = c3 * t11 - s3 * t14;
            t23 = c3 * t12 - s3 * t15;
            t24 = c3 * t13 - s3 * t16;
            t25 = s3 * t11 + c3 * t14;
            t26 = s3 * t12 + c3 * t15;
            t27 = s3 * t13 + c3 * t16;
            t28 = s3 * t18 + c3 * t17;
            t29 = 0.4 + (c3 * t18 - s3 * t17);
            t30 = t22 * t28 - t25 * t29;
            t31 = t23 * t28 - t26 * t29;
            t32 = t24 * t28 - t27 * t29;
            t33 = s2 * t22 + c2 * t25;
            t34 = s2 * t23 + c2 * t26;
            t35 = s2 * t24 + c2 * t27;
            t36 = c2 * t29 - s2 * t28;
            t37 = t7 * (c2 * t22 - s2 * t25) + t4 * t36;
            t38 = t7 * (c2 * t23 - s2 * t26) - c5 * t36;
            t39 = t7 * (c2 * t24 - s2 * t27) + t5 * t36;
            t40 = t0 * theta_dot[4];
            t41 = t1 * theta_dot[4];
            t42 = s6 * theta_dot[4];
            t43 = c6 * theta_dot[4];
            t44 = t9 * theta_dot[3];
            t45 = t40 - t8 * theta_dot[3];
            t46 = t41 - t10 * theta_dot[3];
            t47 = t42 - t4 * theta_dot[3];
            t48 = theta_dot[5] + c5 * theta_dot[3];
            t49 = t43 + t5 * theta_dot[3];
            t50 = t45 - t19 * theta_dot[2];
            t51 = t44 + t20 * theta_dot[2];
            t52 = t46 - t21 * theta_dot[2];
            t53 = t47 - t4 * theta_dot[2];
            t54 = t48 + c5 * theta_dot[2];
            t55 = t49 + t5 * theta_dot[2];
            t56 = t50 - t30 * theta_dot[1];
            t57 = t51 + t31 * theta_dot[1];
            t58 = t52 - t32 * theta_dot[1];
            t59 = t53 - t4 * theta_dot[1];
            t60 = t54 + c5 * theta_dot[1];
            t61 = t55 + t5 * theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t38 * t61 + t39 * t60 - (t34 * t58 + t35 * t57),
                        -(t35 * t56 - t33 * t58 + (t39 * t59 + t37 * t61)),
                        t33 * t57 + t34 * t56 - (t37 * t60 - t38 * t59),
                        t34 * t61 + t35 * t60,
                        -(t35 * t59 + t33 * t61),
                        t34 * t59 - t33 * t60,
                    ],
                    [
                        c5 * t52 - t5 * t51 + (t31 * t55 + t32 * t54),
                        -(t5 * t50 - t4 * t52 + (t32 * t53 + t30 * t55)),
                        t4 * t51 - c5 * t50 - (t30 * t54 - t31 * t53),
                        t5 * t54 - c5 * t55,
                        -(t5 * t53 + t4 * t55),
                        -(t4 * t54 + c5 * t53),
                    ],
                    [
                        c5 * t46 - t5 * t44 + (t20 * t49 + t21 * t48),
                        -(t5 * t45 - t4 * t46 + (t21 * t47 + t19 * t49)),
                        t4 * t44 - c5 * t45 - (t19 * t48 - t20 * t47),
                        t5 * t48 - c5 * t49,
                        -(t5 * t47 + t4 * t49),
                        -(t4 * t48 + c5 * t47),
                    ],
                    [
                        c5 * t41 + (t9 * t43 + t10 * theta_dot[5]),
                        -(t5 * t40 - t4 * t41 + (t10 * t42 + t8 * t43)),
                        -(c5 * t40 + (t8 * theta_dot[5] - t9 * t42)),
                        t5 * theta_dot[5] - c5 * t43,
                        -(t5 * t42 + t4 * t43),
                        -(t4 * theta_dot[5] + c5 * t42),
                    ],
                    [
                        -(t1 * theta_dot[5]),
                        0.0,
                        t0 * theta_dot[5],
                        c6 * theta_dot[5],
                        0.0,
                        s6 * theta_dot[5],
                    ],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// d/dt of the hybrid Jacobian of the tool point at θ̇, generated: 6 sin_cos, 191 multiplications, 128 additions.
        #[inline]
        fn hybrid_jacobian_derivative(
            &self,
            theta: &[f64; 6],
            theta_dot: &[f64; 6],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 6> {
            let [th1, th2, th3, th4, th5, th6] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
                t60,
                t61,
                t62,
                t63,
                t64,
                t65,
                t66,
                t67,
                t68,
                t69,
                t70,
                t71,
                t72,
                t73,
                t74,
                t75,
                t76,
                t77,
                t78,
                t79,
                t80,
                t81,
                t82,
                t83,
                t84,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = c4 * t4 - s4 * t5;
            t11 = s4 * t4 + c4 * t5;
            t12 = c4 * t6 - s4 * t7;
            t13 = s4 * t6 + c4 * t7;
            t14 = c4 * t8 - s4 * t9;
            t15 = s4 * t8 + c4 * t9;
            t16 = c5 * t10 + s1 * s5;
            t17 = s5 * t10 - s1 * c5;
            t18 = c5 * t12 - c1 * s5;
            t19 = s5 * t12 + c1 * c5;
            t20 = c5 * t14;
            t21 = s5 * t14;
            t22 = t0 * 0.4;
            t23 = t2 * 0.4;
            t24 = 0.1 - s2 * 0.4;
            t25 = t22 + t4 * 0.4;
            t26 = t23 + t6 * 0.4;
            t27 = t24 - t8 * 0.4;
            t28 = t25 - s1 * 0.1;
            t29 = t26 + c1 * 0.1;
            t30 = t28 - t11 * 0.08;
            t31 = t29 - t13 * 0.08;
            t32 = t27 + t15 * 0.08;
            t33 = t30 + t17 * 0.1
                + ((c6 * t16 - s6 * t11) * point.x + t17 * point.y
                    + (s6 * t16 + c6 * t11) * point.z);
            t34 = t31 + t19 * 0.1
                + ((c6 * t18 - s6 * t13) * point.x + t19 * point.y
                    + (s6 * t18 + c6 * t13) * point.z);
            t35 = t32 - t21 * 0.1
                - ((c6 * t20 - s6 * t15) * point.x + t21 * point.y
                    + (s6 * t20 + c6 * t15) * point.z);
            t36 = t35 - 0.1;
            t37 = c1 * t36;
            t38 = s1 * t36;
            t39 = s1 * t34 + c1 * t33;
            t40 = t24 - t35;
            t41 = c1 * t40;
            t42 = s1 * t40;
            t43 = s1 * (t23 - t34) + c1 * (t22 - t33);
            t44 = t27 - t35;
            t45 = c1 * t44;
            t46 = s1 * t44;
            t47 = s1 * (t26 - t34) + c1 * (t25 - t33);
            t48 = t28 - t33;
            t49 = t29 - t34;
            t50 = t13 * t44 + t15 * t49;
            t51 = t15 * t48 + t11 * t44;
            t52 = t11 * t49 - t13 * t48;
            t53 = t30 - t33;
            t54 = t31 - t34;
            t55 = t32 - t35;
            t56 = t19 * t55 + t21 * t54;
            t57 = t21 * t53 + t17 * t55;
            t58 = t17 * t54 - t19 * t53;
            t59 = c1 * theta_dot[0];
            t60 = s1 * theta_dot[0];
            t61 = s1 * theta_dot[1];
            t62 = c1 * theta_dot[1];
            t63 = t61 + s1 * theta_dot[2];
            t64 = t62 + c1 * theta_dot[2];
            t65 = t63 + s1 * theta_dot[3];
            t66 = t64 + c1 * theta_dot[3];
            t67 = t65 + t11 * theta_dot[4];
            t68 = t66 - t13 * theta_dot[4];
            t69 = theta_dot[0] + t15 * theta_dot[4];
            t70 = t67 - t17 * theta_dot[5];
            t71 = t68 + t19 * theta_dot[5];
            t72 = t69 - t21 * theta_dot[5];
            t73 = t56 * theta_dot[5];
            t74 = t57 * theta_dot[5];
            t75 = t58 * theta_dot[5];
            t76 = t73 - t50 * theta_dot[4];
            t77 = t74 - t51 * theta_dot[4];
            t78 = t75 - t52 * theta_dot[4];
            t79 = t76 + t45 * theta_dot[3];
            t80 = t77 - t46 * theta_dot[3];
            t81 = t78 - t47 * theta_dot[3];
            t82 = t79 + t41 * theta_dot[2];
            t83 = t80 - t42 * theta_dot[2];
            t84 = t81 - t43 * theta_dot[2];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(t83 + t38 * theta_dot[1] + t33 * theta_dot[0]),
                        -(t82 - t37 * theta_dot[1] + t34 * theta_dot[0]),
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [
                        -(t39 * t62 + t38 * theta_dot[0] + c1 * t84),
                        t37 * theta_dot[0] - t39 * t61 - s1 * t84,
                        -(t38 * t61 + t37 * t62 + (s1 * t83 - c1 * t82)),
                        -t59,
                        -t60,
                        0.0,
                    ],
                    [
                        t43 * t64 + t42 * theta_dot[0] - c1 * t81,
                        -(t41 * theta_dot[0] - t43 * t63 + s1 * t81),
                        t42 * t63 + t41 * t64 - (s1 * t80 - c1 * t79),
                        -t59,
                        -t60,
                        s1 * t62 - c1 * t61,
                    ],
                    [
                        t47 * t66 + t46 * theta_dot[0] - c1 * t78,
                        -(t45 * theta_dot[0] - t47 * t65 + s1 * t78),
                        t46 * t65 + t45 * t66 - (s1 * t77 - c1 * t76),
                        -t59,
                        -t60,
                        s1 * t64 - c1 * t63,
                    ],
                    [
                        t52 * t68 + t51 * t69 + (t13 * t75 - t15 * t74),
                        t50 * t69 + t52 * t67 - (t15 * t73 + t11 * t75),
                        t51 * t67 - t50 * t68 - (t11 * t74 + t13 * t73),
                        t15 * t66 + t13 * theta_dot[0],
                        t15 * t65 - t11 * theta_dot[0],
                        t13 * t65 + t11 * t66,
                    ],
                    [
                        -(t58 * t71 + t57 * t72),
                        -(t56 * t72 + t58 * t70),
                        t56 * t71 - t57 * t70,
                        -(t21 * t68 + t19 * t69),
                        t17 * t69 - t21 * t67,
                        -(t19 * t67 + t17 * t68),
                    ],
                ]),
            )
        }
        /// J̇^s θ̇, generated: 5 sin_cos, 174 multiplications, 106 additions.
        #[inline]
        fn spatial_acceleration_bias(
            &self,
            theta: &[f64; 6],
            theta_dot: &[f64; 6],
        ) -> sg::Twist<f64> {
            let [th1, th2, th3, th4, th5, _] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
                t60,
                t61,
                t62,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = s4 * t4 + c4 * t5;
            t11 = s4 * t6 + c4 * t7;
            t12 = s4 * t8 + c4 * t9;
            t13 = s5 * (c4 * t4 - s4 * t5) - s1 * c5;
            t14 = s5 * (c4 * t6 - s4 * t7) + c1 * c5;
            t15 = s5 * (c4 * t8 - s4 * t9);
            t16 = t0 * 0.4;
            t17 = t2 * 0.4;
            t18 = 0.1 - s2 * 0.4;
            t19 = t16 + t4 * 0.4;
            t20 = t17 + t6 * 0.4;
            t21 = t18 - t8 * 0.4;
            t22 = s1 * 0.1;
            t23 = c1 * 0.1;
            t24 = t19 - t22;
            t25 = t20 + t23;
            t26 = t24 - t10 * 0.08;
            t27 = t25 - t11 * 0.08;
            t28 = t21 + t12 * 0.08;
            t29 = c1 * t18;
            t30 = s1 * t18;
            t31 = c1 * t16 + s1 * t17;
            t32 = c1 * t21;
            t33 = s1 * t21;
            t34 = c1 * t19 + s1 * t20;
            t35 = t12 * t25 + t11 * t21;
            t36 = t10 * t21 + t12 * t24;
            t37 = t11 * t24 - t10 * t25;
            t38 = t15 * t27 + t14 * t28;
            t39 = t13 * t28 + t15 * t26;
            t40 = t14 * t26 - t13 * t27;
            t41 = c1 * theta_dot[0];
            t42 = s1 * theta_dot[0];
            t43 = t23 * theta_dot[1];
            t44 = t22 * theta_dot[1];
            t45 = s1 * theta_dot[1];
            t46 = c1 * theta_dot[1];
            t47 = t31 * theta_dot[2];
            t48 = t43 + t29 * theta_dot[2];
            t49 = t44 + t30 * theta_dot[2];
            t50 = t45 + s1 * theta_dot[2];
            t51 = t46 + c1 * theta_dot[2];
            t52 = t48 + t32 * theta_dot[3];
            t53 = t49 + t33 * theta_dot[3];
            t54 = t47 + t34 * theta_dot[3];
            t55 = t50 + s1 * theta_dot[3];
            t56 = t51 + c1 * theta_dot[3];
            t57 = t52 - t35 * theta_dot[4];
            t58 = t53 + t36 * theta_dot[4];
            t59 = t54 - t37 * theta_dot[4];
            t60 = t55 + t10 * theta_dot[4];
            t61 = t56 - t11 * theta_dot[4];
            t62 = theta_dot[0] + t12 * theta_dot[4];
            sg::Twist::new(
                t22 * theta_dot[0] * theta_dot[1]
                    + (t31 * t46 + t30 * theta_dot[0]) * theta_dot[2]
                    + (t34 * t51 + t33 * theta_dot[0] - c1 * t47) * theta_dot[3]
                    - (t37 * t56 - t36 * theta_dot[0] + (t12 * t53 - t11 * t54))
                        * theta_dot[4]
                    + (t40 * t61 - t39 * t62 + (t15 * t58 - t14 * t59)) * theta_dot[5],
                -(t23 * theta_dot[0] * theta_dot[1]
                    + (t29 * theta_dot[0] - t31 * t45) * theta_dot[2]
                    + (t32 * theta_dot[0] - t34 * t50 + s1 * t47) * theta_dot[3]
                    - (t35 * theta_dot[0] - t37 * t55 - (t10 * t54 - t12 * t52))
                        * theta_dot[4]
                    + (t38 * t62 - t40 * t60 - (t13 * t59 - t15 * t57)) * theta_dot[5]),
                (t30 * t45 + t29 * t46 - (c1 * t43 + s1 * t44)) * theta_dot[2]
                    + (t33 * t50 + t32 * t51 - (c1 * t48 + s1 * t49)) * theta_dot[3]
                    + (t36 * t55 - t35 * t56 + (t11 * t52 - t10 * t53)) * theta_dot[4]
                    - (t39 * t60 - t38 * t61 + (t14 * t57 - t13 * t58)) * theta_dot[5],
                -(t41 * theta_dot[1] + t41 * theta_dot[2] + t41 * theta_dot[3]
                    - (t12 * t56 + t11 * theta_dot[0]) * theta_dot[4]
                    + (t15 * t61 + t14 * t62) * theta_dot[5]),
                (t13 * t62 - t15 * t60) * theta_dot[5]
                    - (t42 * theta_dot[1] + t42 * theta_dot[2] + t42 * theta_dot[3]
                        + (t10 * theta_dot[0] - t12 * t55) * theta_dot[4]),
                -((c1 * t45 - s1 * t46) * theta_dot[2]
                    + (c1 * t50 - s1 * t51) * theta_dot[3]
                    - (t11 * t55 + t10 * t56) * theta_dot[4]
                    + (t14 * t60 + t13 * t61) * theta_dot[5]),
            )
        }
        /// J̇^b θ̇, generated: 5 sin_cos, 199 multiplications, 120 additions.
        #[inline]
        fn body_acceleration_bias(
            &self,
            theta: &[f64; 6],
            theta_dot: &[f64; 6],
        ) -> sg::Twist<f64> {
            let [_, th2, th3, th4, th5, th6] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
                t60,
                t61,
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c6 * 0.1;
            t1 = s6 * 0.1;
            t2 = c5 * c6;
            t3 = c5 * s6;
            t4 = s5 * c6;
            t5 = s5 * s6;
            t6 = s5 * 0.1;
            t7 = 0.1 + c5 * 0.1;
            t8 = 0.08 * t2 - s6 * t6;
            t9 = s5 * 0.08;
            t10 = 0.08 * t3 + c6 * t6;
            t11 = c4 * t2 - s4 * s6;
            t12 = c4 * s5;
            t13 = c4 * t3 + s4 * c6;
            t14 = s4 * t2 + c4 * s6;
            t15 = s4 * s5;
            t16 = s4 * t3 - c4 * c6;
            t17 = s4 * t6 + c4 * 0.08;
            t18 = 0.4 + (c4 * t6 - s4 * 0.08);
            t19 = t11 * t17 - t14 * t18;
            t20 = t12 * t17 - t15 * t18;
            t21 = t13 * t17 - t16 * t18;
            t22 = c3 * t11 - s3 * t14;
            t23 = c3 * t12 - s3 * t15;
            t24 = c3 * t13 - s3 * t16;
            t25 = s3 * t11 + c3 * t14;
            t26 = s3 * t12 + c3 * t15;
            t27 = s3 * t13 + c3 * t16;
            t28 = s3 * t18 + c3 * t17;
            t29 = 0.4 + (c3 * t18 - s3 * t17);
            t30 = t22 * t28 - t25 * t29;
            t31 = t23 * t28 - t26 * t29;
            t32 = t24 * t28 - t27 * t29;
            t33 = s2 * t22 + c2 * t25;
            t34 = s2 * t23 + c2 * t26;
            t35 = s2 * t24 + c2 * t27;
            t36 = c2 * t29 - s2 * t28;
            t37 = t7 * (c2 * t22 - s2 * t25) + t4 * t36;
            t38 = t7 * (c2 * t23 - s2 * t26) - c5 * t36;
            t39 = t7 * (c2 * t24 - s2 * t27) + t5 * t36;
            t40 = t0 * theta_dot[4];
            t41 = t1 * theta_dot[4];
            t42 = s6 * theta_dot[4];
            t43 = c6 * theta_dot[4];
            t44 = t9 * theta_dot[3];
            t45 = t40 - t8 * theta_dot[3];
            t46 = t41 - t10 * theta_dot[3];
            t47 = t42 - t4 * theta_dot[3];
            t48 = theta_dot[5] + c5 * theta_dot[3];
            t49 = t43 + t5 * theta_dot[3];
            t50 = t45 - t19 * theta_dot[2];
            t51 = t44 + t20 * theta_dot[2];
            t52 = t46 - t21 * theta_dot[2];
            t53 = t47 - t4 * theta_dot[2];
            t54 = t48 + c5 * theta_dot[2];
            t55 = t49 + t5 * theta_dot[2];
            t56 = t50 - t30 * theta_dot[1];
            t57 = t51 + t31 * theta_dot[1];
            t58 = t52 - t32 * theta_dot[1];
            t59 = t53 - t4 * theta_dot[1];
            t60 = t54 + c5 * theta_dot[1];
            t61 = t55 + t5 * theta_dot[1];
            sg::Twist::new(
                -(theta_dot[4] * (t1 * theta_dot[5])
                    - theta_dot[3] * (c5 * t41 + (t9 * t43 + t10 * theta_dot[5]))
                    - theta_dot[2] * (c5 * t46 - t5 * t44 + (t20 * t49 + t21 * t48))
                    - theta_dot[1] * (c5 * t52 - t5 * t51 + (t31 * t55 + t32 * t54))
                    + theta_dot[0] * (t34 * t58 + t35 * t57 - (t38 * t61 + t39 * t60))),
                -(theta_dot[3] * (t5 * t40 - t4 * t41 + (t10 * t42 + t8 * t43))
                    + theta_dot[2] * (t5 * t45 - t4 * t46 + (t21 * t47 + t19 * t49))
                    + theta_dot[1] * (t5 * t50 - t4 * t52 + (t32 * t53 + t30 * t55))
                    + theta_dot[0] * (t35 * t56 - t33 * t58 + (t39 * t59 + t37 * t61))),
                theta_dot[4] * (t0 * theta_dot[5])
                    - theta_dot[3] * (c5 * t40 + (t8 * theta_dot[5] - t9 * t42))
                    + theta_dot[2] * (t4 * t44 - c5 * t45 - (t19 * t48 - t20 * t47))
                    + theta_dot[1] * (t4 * t51 - c5 * t50 - (t30 * t54 - t31 * t53))
                    + theta_dot[0] * (t33 * t57 + t34 * t56 - (t37 * t60 - t38 * t59)),
                theta_dot[4] * (c6 * theta_dot[5])
                    - theta_dot[3] * (c5 * t43 - t5 * theta_dot[5])
                    - theta_dot[2] * (c5 * t49 - t5 * t48)
                    - theta_dot[1] * (c5 * t55 - t5 * t54)
                    + theta_dot[0] * (t34 * t61 + t35 * t60),
                -(theta_dot[3] * (t5 * t42 + t4 * t43)
                    + theta_dot[2] * (t5 * t47 + t4 * t49)
                    + theta_dot[1] * (t5 * t53 + t4 * t55)
                    + theta_dot[0] * (t35 * t59 + t33 * t61)),
                theta_dot[4] * (s6 * theta_dot[5])
                    - theta_dot[3] * (t4 * theta_dot[5] + c5 * t42)
                    - theta_dot[2] * (t4 * t48 + c5 * t47)
                    - theta_dot[1] * (t4 * t54 + c5 * t53)
                    - theta_dot[0] * (t33 * t60 - t34 * t59),
            )
        }
        /// ∂J^s/∂θ_k for every k, generated: 5 sin_cos, 140 multiplications, 87 additions.
        #[inline]
        fn spatial_jacobian_hessian(
            &self,
            theta: &[f64; 6],
        ) -> [sg::SMatrix<f64, 6, 6>; 6] {
            let [th1, th2, th3, th4, th5, _] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
                t59,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s3 * t1;
            t5 = s3 * t0 + c3 * t1;
            t6 = c3 * t2 - s3 * t3;
            t7 = s3 * t2 + c3 * t3;
            t8 = s2 * c3 + c2 * s3;
            t9 = s2 * s3 - c2 * c3;
            t10 = s4 * t4 + c4 * t5;
            t11 = s4 * t6 + c4 * t7;
            t12 = s4 * t8 + c4 * t9;
            t13 = s5 * (c4 * t4 - s4 * t5) - s1 * c5;
            t14 = s5 * (c4 * t6 - s4 * t7) + c1 * c5;
            t15 = s5 * (c4 * t8 - s4 * t9);
            t16 = t0 * 0.4;
            t17 = t2 * 0.4;
            t18 = 0.1 - s2 * 0.4;
            t19 = t16 + t4 * 0.4;
            t20 = t17 + t6 * 0.4;
            t21 = t18 - t8 * 0.4;
            t22 = s1 * 0.1;
            t23 = c1 * 0.1;
            t24 = t19 - t22;
            t25 = t20 + t23;
            t26 = t24 - t10 * 0.08;
            t27 = t25 - t11 * 0.08;
            t28 = t21 + t12 * 0.08;
            t29 = c1 * t18;
            t30 = s1 * t18;
            t31 = c1 * t16 + s1 * t17;
            t32 = c1 * t21;
            t33 = s1 * t21;
            t34 = c1 * t19 + s1 * t20;
            t35 = t12 * t25 + t11 * t21;
            t36 = t10 * t21 + t12 * t24;
            t37 = t11 * t24 - t10 * t25;
            t38 = t15 * t27 + t14 * t28;
            t39 = t13 * t28 + t15 * t26;
            t40 = t14 * t26 - t13 * t27;
            t41 = c1 * t31;
            t42 = s1 * t31;
            t43 = s1 * t30 + c1 * t29;
            t44 = c1 * t23 + s1 * t22;
            t45 = c1 * t34;
            t46 = s1 * t34;
            t47 = s1 * t33 + c1 * t32;
            t48 = c1 * t37;
            t49 = s1 * t37;
            t50 = s1 * t36 - c1 * t35;
            t51 = c1 * t12;
            t52 = s1 * t12;
            t53 = s1 * t11 + c1 * t10;
            t54 = c1 * t40;
            t55 = s1 * t40;
            t56 = s1 * t39 - c1 * t38;
            t57 = c1 * t15;
            t58 = s1 * t15;
            t59 = s1 * t14 + c1 * t13;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t22, -t23, 0.0, -c1, -s1, 0.0],
                        [t30, -t29, 0.0, -c1, -s1, 0.0],
                        [t33, -t32, 0.0, -c1, -s1, 0.0],
                        [t36, t35, 0.0, t11, -t10, 0.0],
                        [-t39, -t38, 0.0, -t14, t13, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t41, t42, t43 - t44, 0.0, 0.0, 0.0],
                        [t45, t46, t47 - t44, 0.0, 0.0, 0.0],
                        [
                            -(t48 + t12 * t22),
                            t12 * t23 - t49,
                            t50 + (t11 * t23 - t10 * t22),
                            t51,
                            t52,
                            t53,
                        ],
                        [
                            t54 + t15 * t22,
                            t55 - t15 * t23,
                            -(t56 + (t14 * t23 - t13 * t22)),
                            -t57,
                            -t58,
                            -t59,
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t45 - t41, t46 - t42, t47 - t43, 0.0, 0.0, 0.0],
                        [
                            -(t48 + (t12 * t30 - t11 * t31)),
                            -(t49 + (t10 * t31 - t12 * t29)),
                            t50 + (t11 * t29 - t10 * t30),
                            t51,
                            t52,
                            t53,
                        ],
                        [
                            t54 + (t15 * t30 - t14 * t31),
                            t55 + (t13 * t31 - t15 * t29),
                            -(t56 + (t14 * t29 - t13 * t30)),
                            -t57,
                            -t58,
                            -t59,
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            -(t48 + (t12 * t33 - t11 * t34)),
                            -(t49 + (t10 * t34 - t12 * t32)),
                            t50 + (t11 * t32 - t10 * t33),
                            t51,
                            t52,
                            t53,
                        ],
                        [
                            t54 + (t15 * t33 - t14 * t34),
                            t55 + (t13 * t34 - t15 * t32),
                            -(t56 + (t14 * t32 - t13 * t33)),
                            -t57,
                            -t58,
                            -t59,
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t15 * t36 + t14 * t37 - (t11 * t40 + t12 * t39),
                            -(t12 * t38 - t10 * t40 + (t13 * t37 - t15 * t35)),
                            t14 * t35 + t13 * t36 - (t10 * t39 + t11 * t38),
                            t11 * t15 - t12 * t14,
                            t12 * t13 - t10 * t15,
                            t11 * t13 - t10 * t14,
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
        /// ∂J^b/∂θ_k for every k, generated: 5 sin_cos, 153 multiplications, 97 additions.
        #[inline]
        fn body_jacobian_hessian(
            &self,
            theta: &[f64; 6],
        ) -> [sg::SMatrix<f64, 6, 6>; 6] {
            let [_, th2, th3, th4, th5, th6] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
                s4,
                c4,
                s5,
                c5,
                s6,
                c6,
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
                t18,
                t19,
                t20,
                t21,
                t22,
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
                t29,
                t30,
                t31,
                t32,
                t33,
                t34,
                t35,
                t36,
                t37,
                t38,
                t39,
                t40,
                t41,
                t42,
                t43,
                t44,
                t45,
                t46,
                t47,
                t48,
                t49,
                t50,
                t51,
                t52,
                t53,
                t54,
                t55,
                t56,
                t57,
                t58,
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = c6 * 0.1;
            t1 = s6 * 0.1;
            t2 = c5 * c6;
            t3 = c5 * s6;
            t4 = s5 * c6;
            t5 = s5 * s6;
            t6 = s5 * 0.1;
            t7 = 0.1 + c5 * 0.1;
            t8 = 0.08 * t2 - s6 * t6;
            t9 = s5 * 0.08;
            t10 = 0.08 * t3 + c6 * t6;
            t11 = c4 * t2 - s4 * s6;
            t12 = c4 * s5;
            t13 = c4 * t3 + s4 * c6;
            t14 = s4 * t2 + c4 * s6;
            t15 = s4 * s5;
            t16 = s4 * t3 - c4 * c6;
            t17 = s4 * t6 + c4 * 0.08;
            t18 = 0.4 + (c4 * t6 - s4 * 0.08);
            t19 = t11 * t17 - t14 * t18;
            t20 = t12 * t17 - t15 * t18;
            t21 = t13 * t17 - t16 * t18;
            t22 = c3 * t11 - s3 * t14;
            t23 = c3 * t12 - s3 * t15;
            t24 = c3 * t13 - s3 * t16;
            t25 = s3 * t11 + c3 * t14;
            t26 = s3 * t12 + c3 * t15;
            t27 = s3 * t13 + c3 * t16;
            t28 = s3 * t18 + c3 * t17;
            t29 = 0.4 + (c3 * t18 - s3 * t17);
            t30 = t22 * t28 - t25 * t29;
            t31 = t23 * t28 - t26 * t29;
            t32 = t24 * t28 - t27 * t29;
            t33 = s2 * t22 + c2 * t25;
            t34 = s2 * t23 + c2 * t26;
            t35 = s2 * t24 + c2 * t27;
            t36 = c2 * t29 - s2 * t28;
            t37 = t7 * (c2 * t22 - s2 * t25) + t4 * t36;
            t38 = t7 * (c2 * t23 - s2 * t26) - c5 * t36;
            t39 = t7 * (c2 * t24 - s2 * t27) + t5 * t36;
            t40 = t5 * t38 + c5 * t39;
            t41 = t4 * t39 - t5 * t37;
            t42 = c5 * t37 + t4 * t38;
            t43 = t5 * t34 + c5 * t35;
            t44 = t4 * t35 - t5 * t33;
            t45 = c5 * t33 + t4 * t34;
            t46 = c5 * t21 + t5 * t20;
            t47 = t5 * t19 - t4 * t21;
            t48 = t4 * t20 + c5 * t19;
            t49 = t5 * t31 + c5 * t32;
            t50 = t4 * t32 - t5 * t30;
            t51 = c5 * t30 + t4 * t31;
            t52 = c5 * t10 + t5 * t9;
            t53 = t5 * t8 - t4 * t10;
            t54 = t4 * t9 + c5 * t8;
            t55 = c5 * t1;
            t56 = t0 * t5 - t1 * t4;
            t57 = c5 * t0;
            t58 = s6 * t5 + c6 * t4;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t32 * t34 - t31 * t35 + t40,
                            t30 * t35 - t32 * t33 + t41,
                            t31 * t33 - t30 * t34 - t42,
                            t43,
                            t44,
                            -t45,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t40 + (t21 * t34 - t20 * t35),
                            t41 + (t19 * t35 - t21 * t33),
                            t20 * t33 - t19 * t34 - t42,
                            t43,
                            t44,
                            -t45,
                        ],
                        [t49 - t46, t47 + t50, t48 - t51, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t40 + (t10 * t34 - t9 * t35),
                            t41 + (t8 * t35 - t10 * t33),
                            t9 * t33 - t8 * t34 - t42,
                            t43,
                            t44,
                            -t45,
                        ],
                        [t49 - t52, t50 + t53, t54 - t51, 0.0, 0.0, 0.0],
                        [t46 - t52, t53 - t47, t54 - t48, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            c6 * t38 - t1 * t34,
                            -(t0 * t35 - t1 * t33 + (s6 * t39 + c6 * t37)),
                            t0 * t34 + s6 * t38,
                            c6 * t34,
                            -(s6 * t35 + c6 * t33),
                            s6 * t34,
                        ],
                        [
                            t55 + c6 * t31,
                            -(t56 + (s6 * t32 + c6 * t30)),
                            s6 * t31 - t57,
                            -t2,
                            -t58,
                            -t3,
                        ],
                        [
                            t55 + c6 * t20,
                            -(t56 + (s6 * t21 + c6 * t19)),
                            s6 * t20 - t57,
                            -t2,
                            -t58,
                            -t3,
                        ],
                        [
                            t55 + c6 * t9,
                            -(t56 + (s6 * t10 + c6 * t8)),
                            s6 * t9 - t57,
                            -t2,
                            -t58,
                            -t3,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [t39, 0.0, -t37, t35, 0.0, -t33],
                        [t32, 0.0, -t30, t5, 0.0, -t4],
                        [t21, 0.0, -t19, t5, 0.0, -t4],
                        [t10, 0.0, -t8, t5, 0.0, -t4],
                        [-t1, 0.0, t0, c6, 0.0, s6],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
    }
    /// Closed-form inverse kinematics generated by screwgen.
    ///
    /// - Class: three parallel axes (2, 3, 4) and two intersecting ones (5, 6), the UR family; up to 8 solutions.
    /// - Classified at compile time (parallel and intersecting within 1e-8).
    /// - The class constants computed at compile time, written below as literals, and solved by the class's straight-line kernel.
    /// - Singular where:
    ///   - wrist: axis 6 parallel to axes 2-4, θ5 = 0.000000 or 3.141593
    ///   - elbow: axes 2, 3, 4 in one plane (arm stretched or folded), θ3 = 0.000000 or 3.141593
    ///   - shoulder: the point where axes 5 and 6 meet at distance 0.100000 m from axis 1, its least (the offset along the parallel axes)
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::AnalyticIk<6> for Arm {
        #[inline]
        fn analytic_ik(
            &self,
            target: &sg::Se3<f64>,
            free: &[f64],
        ) -> sg::IkSolutions<f64, 6> {
            ::core::assert!(free.is_empty(), "this chain has no free joint");
            let constants = sg::ThreeParallelConstants {
                shoulder: sg::ShoulderConstants {
                    axis: sg::Vector3::new(0.0, 0.0, 1.0),
                    point: sg::Vector3::new(0.0, 0.0, 0.0),
                    cosine: sg::Vector3::new(0.0, 1.0, 0.0),
                    sine: sg::Vector3::new(1.0, 0.0, 0.0),
                    tilt: 0.0,
                    height: 0.1,
                },
                tool_wrist_point: sg::Vector3::new(0.0, -0.1, 0.0),
                tool_last_axis: sg::Vector3::new(0.0, 1.0, 0.0),
                lifted: sg::Turned {
                    fixed: sg::Vector3::new(0.0, 0.0, 0.0),
                    cosine: sg::Vector3::new(0.0, 1.0, 0.0),
                    sine: sg::Vector3::new(-1.0, 0.0, 0.0),
                },
                wrist: sg::HeightConstants {
                    cosine: 1.0,
                    sine: 0.0,
                    fixed: 0.0,
                    length: 1.0,
                    amplitude: 1.0,
                    centre: 0.0,
                },
                tool_back_direction: sg::Turned {
                    fixed: sg::Vector3::new(0.0, 0.0, 0.0),
                    cosine: sg::Vector3::new(0.0, 1.0, 0.0),
                    sine: sg::Vector3::new(-1.0, 0.0, 0.0),
                },
                probe: sg::Vector3::new(0.0, 0.0, -1.0),
                tool_back_probe: sg::Turned {
                    fixed: sg::Vector3::new(0.0, 0.0, -1.0),
                    cosine: sg::Vector3::new(0.0, 0.0, 0.0),
                    sine: sg::Vector3::new(0.0, 0.0, 0.0),
                },
                tool_last_point: sg::Vector3::new(0.0, -0.2, 0.0),
                tool_back_elbow: sg::Turned {
                    fixed: sg::Vector3::new(0.0, 0.1, 0.08),
                    cosine: sg::Vector3::new(0.0, -0.1, 0.0),
                    sine: sg::Vector3::new(0.1, 0.0, 0.0),
                },
                first_to_second: sg::Vector3::new(0.0, 0.0, -0.1),
                elbow: sg::DistanceConstants {
                    length: 0.4,
                    radii: 0.16000000000000003,
                    squares: 0.32000000000000006,
                    centre: 3.141592653589793,
                    centre_sin: 0.0,
                    centre_cos: -1.0,
                },
                moved: sg::Turned {
                    fixed: sg::Vector3::new(0.4, 0.0, 0.0),
                    cosine: sg::Vector3::new(0.4, 0.0, 0.0),
                    sine: sg::Vector3::new(0.0, 0.0, -0.4),
                },
                direction: sg::Vector3::new(0.0, 1.0, 0.0),
                sign3: 1.0,
                sign4: 1.0,
                symmetric: true,
            };
            constants.solve(target)
        }
    }
};
