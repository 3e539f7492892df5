const _: () = {
    use ::screwgen::__private as sg;
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl Arm {
        /// The joints' names, base to tool (`joint_i` where the chain gives none).
        pub const JOINT_NAMES: [&'static str; 7] = [
            "joint_1",
            "joint_2",
            "turn",
            "joint_4",
            "joint_5",
            "joint_6",
            "joint_7",
        ];
        /// The number of joints, N.
        pub const DOF: usize = 7;
        /// The same chain as the run-time product-of-exponentials evaluator
        /// ([`screwgen::PoeChain`]), with this struct's parameter values.
        ///
        /// # Errors
        /// When a parameter makes the chain invalid (a non-finite length, say).
        pub fn to_poe_chain(
            &self,
        ) -> ::core::result::Result<sg::PoeChain<f64, 7>, sg::ChainError> {
            sg::PoeChain::new(
                [
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.0, 0.0),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.0, 0.3),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.0, 0.0),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.0, 0.7),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.0, 0.0),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.0, 1.1),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.0, 0.0),
                    ),
                ],
                sg::Se3::from_parts(
                    sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
                    sg::Vector3::new(0.0, 0.0, 1.2),
                ),
            )
        }
    }
    sg::simd_lanes! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl sg::LaneChain<7> for Arm {
            #[inline(always)]
            fn forward_kinematics_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 7],
            ) -> sg::LanePose<T> {
                let [th1, th2, th3, th4, th5, th6, th7] = *theta;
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
                    s7,
                    c7,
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
                );
                k0 = sg::convert::<f64, T>(0.3);
                k1 = sg::convert::<f64, T>(0.4);
                k2 = sg::convert::<f64, T>(0.1);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                (s6, c6) = th6.simd_sin_cos_of();
                (s7, c7) = th7.simd_sin_cos_of();
                t0 = c1 * c2;
                t1 = c1 * s2;
                t2 = s1 * c2;
                t3 = s1 * s2;
                t4 = s1.lane_neg_mul_add(s3, c3 * t0);
                t5 = s1.lane_mul_add(c3, s3 * t0);
                t6 = c1.lane_mul_add(s3, c3 * t2);
                t7 = c1.lane_neg_mul_add(c3, s3 * t2);
                t8 = s2 * c3;
                t9 = s2 * s3;
                t10 = s4.lane_neg_mul_add(t1, c4 * t4);
                t11 = c4.lane_mul_add(t1, s4 * t4);
                t12 = s4.lane_neg_mul_add(t3, c4 * t6);
                t13 = c4.lane_mul_add(t3, s4 * t6);
                t14 = c2.lane_mul_add(s4, c4 * t8);
                t15 = c2.lane_neg_mul_add(c4, s4 * t8);
                t16 = s5.lane_neg_mul_add(t5, c5 * t10);
                t17 = c5.lane_mul_add(t5, s5 * t10);
                t18 = s5.lane_neg_mul_add(t7, c5 * t12);
                t19 = c5.lane_mul_add(t7, s5 * t12);
                t20 = s5.lane_neg_mul_add(t9, c5 * t14);
                t21 = c5.lane_mul_add(t9, s5 * t14);
                t22 = s6.lane_neg_mul_add(t11, c6 * t16);
                t23 = c6.lane_mul_add(t11, s6 * t16);
                t24 = s6.lane_neg_mul_add(t13, c6 * t18);
                t25 = c6.lane_mul_add(t13, s6 * t18);
                t26 = s6.lane_neg_mul_add(t15, c6 * t20);
                t27 = c6.lane_mul_add(t15, s6 * t20);
                sg::LanePose {
                    rotation: sg::Matrix3::new(
                        s7.lane_neg_mul_add(t17, c7 * t22),
                        -c7.lane_mul_add(t17, s7 * t22),
                        t23,
                        s7.lane_neg_mul_add(t19, c7 * t24),
                        -c7.lane_mul_add(t19, s7 * t24),
                        t25,
                        s7 * t21 - c7 * t26,
                        c7.lane_mul_add(t21, s7 * t26),
                        -t27,
                    ),
                    translation: sg::Vector3::new(
                        t23.lane_mul_add(k2, t11.lane_mul_add(k1, t1 * k1)),
                        t25.lane_mul_add(k2, t13.lane_mul_add(k1, t3 * k1)),
                        t27
                            .lane_neg_mul_add(
                                k2,
                                t15.lane_neg_mul_add(k1, c2.lane_mul_add(k1, k0)),
                            ),
                    ),
                }
            }
            #[inline(always)]
            fn spatial_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 7],
            ) -> sg::SMatrix<T, 6, 7> {
                let [th1, th2, th3, th4, th5, th6, _] = *theta;
                let (
                    zero,
                    one,
                    k0,
                    k1,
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
                );
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.3);
                k1 = sg::convert::<f64, T>(0.4);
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
                t4 = s1.lane_neg_mul_add(s3, c3 * t0);
                t5 = s1.lane_mul_add(c3, s3 * t0);
                t6 = c1.lane_mul_add(s3, c3 * t2);
                t7 = c1.lane_neg_mul_add(c3, s3 * t2);
                t8 = s2 * c3;
                t9 = s2 * s3;
                t10 = s4.lane_neg_mul_add(t1, c4 * t4);
                t11 = c4.lane_mul_add(t1, s4 * t4);
                t12 = s4.lane_neg_mul_add(t3, c4 * t6);
                t13 = c4.lane_mul_add(t3, s4 * t6);
                t14 = c2.lane_mul_add(s4, c4 * t8);
                t15 = c2.lane_neg_mul_add(c4, s4 * t8);
                t16 = c5.lane_mul_add(t5, s5 * t10);
                t17 = c5.lane_mul_add(t7, s5 * t12);
                t18 = c5.lane_mul_add(t9, s5 * t14);
                t19 = c6.lane_mul_add(t11, s6 * s5.lane_neg_mul_add(t5, c5 * t10));
                t20 = c6.lane_mul_add(t13, s6 * s5.lane_neg_mul_add(t7, c5 * t12));
                t21 = c6.lane_mul_add(t15, s6 * s5.lane_neg_mul_add(t9, c5 * t14));
                t22 = t1 * k1;
                t23 = t3 * k1;
                t24 = c2.lane_mul_add(k1, k0);
                t25 = t11.lane_mul_add(k1, t22);
                t26 = t13.lane_mul_add(k1, t23);
                t27 = t15.lane_neg_mul_add(k1, t24);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [zero, zero, zero, zero, zero, one],
                        [-(c1 * k0), -(s1 * k0), zero, -s1, c1, zero],
                        [-(t3 * k0), t1 * k0, zero, t1, t3, c2],
                        [
                            t7.lane_mul_add(t24, t9 * t23),
                            -t9.lane_mul_add(t22, t5 * t24),
                            t5 * t23 - t7 * t22,
                            -t5,
                            -t7,
                            t9,
                        ],
                        [
                            -t13.lane_mul_add(t24, t15 * t23),
                            t15.lane_mul_add(t22, t11 * t24),
                            t11.lane_neg_mul_add(t23, t13 * t22),
                            t11,
                            t13,
                            -t15,
                        ],
                        [
                            t17.lane_mul_add(t27, t18 * t26),
                            -t18.lane_mul_add(t25, t16 * t27),
                            t16 * t26 - t17 * t25,
                            -t16,
                            -t17,
                            t18,
                        ],
                        [
                            -t20.lane_mul_add(t27, t21 * t26),
                            t21.lane_mul_add(t25, t19 * t27),
                            t19.lane_neg_mul_add(t26, t20 * t25),
                            t19,
                            t20,
                            -t21,
                        ],
                    ]),
                )
            }
            #[inline(always)]
            fn body_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 7],
            ) -> sg::SMatrix<T, 6, 7> {
                let [_, th2, th3, th4, th5, th6, th7] = *theta;
                let (
                    zero,
                    one,
                    k0,
                    k1,
                    k2,
                    k3,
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
                    s7,
                    c7,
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
                );
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.3);
                k1 = sg::convert::<f64, T>(0.4);
                k2 = sg::convert::<f64, T>(0.1);
                k3 = sg::convert::<f64, T>(-0.1);
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                (s6, c6) = th6.simd_sin_cos_of();
                (s7, c7) = th7.simd_sin_cos_of();
                t0 = c6 * c7;
                t1 = c6 * s7;
                t2 = s6 * c7;
                t3 = s6 * s7;
                t4 = s5.lane_neg_mul_add(s7, c5 * t0);
                t5 = s5.lane_mul_add(c7, c5 * t1);
                t6 = c5 * s6;
                t7 = c5.lane_mul_add(s7, s5 * t0);
                t8 = c5.lane_neg_mul_add(c7, s5 * t1);
                t9 = s5 * s6;
                t10 = s4.lane_neg_mul_add(t2, c4 * t4);
                t11 = s4.lane_neg_mul_add(t3, c4 * t5);
                t12 = s4.lane_mul_add(c6, c4 * t6);
                t13 = c4.lane_mul_add(t2, s4 * t4);
                t14 = c4.lane_mul_add(t3, s4 * t5);
                t15 = c4.lane_neg_mul_add(c6, s4 * t6);
                t16 = c3.lane_mul_add(t7, s3 * t10);
                t17 = c3.lane_mul_add(t8, s3 * t11);
                t18 = c3.lane_mul_add(t9, s3 * t12);
                t19 = c2.lane_mul_add(t13, s2 * s3.lane_neg_mul_add(t7, c3 * t10));
                t20 = c2.lane_mul_add(t14, s2 * s3.lane_neg_mul_add(t8, c3 * t11));
                t21 = c2.lane_mul_add(t15, s2 * s3.lane_neg_mul_add(t9, c3 * t12));
                t22 = k1 * t2;
                t23 = k1 * t3;
                t24 = c6.lane_neg_mul_add(k1, k3);
                t25 = k1.lane_mul_add(t13, t22);
                t26 = k1.lane_mul_add(t14, t23);
                t27 = k1.lane_mul_add(t15, t24);
                t28 = k0.lane_mul_add(t19, t25);
                t29 = k0.lane_mul_add(t20, t26);
                t30 = k0.lane_mul_add(t21, t27);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t20.lane_neg_mul_add(t30, t21 * t29),
                            t21 * t28 - t19 * t30,
                            t19.lane_neg_mul_add(t29, t20 * t28),
                            -t19,
                            t20,
                            -t21,
                        ],
                        [
                            t17 * t27 - t18 * t26,
                            t18.lane_neg_mul_add(t25, t16 * t27),
                            t16 * t26 - t17 * t25,
                            t16,
                            -t17,
                            t18,
                        ],
                        [
                            t14.lane_neg_mul_add(t27, t15 * t26),
                            t15 * t25 - t13 * t27,
                            t13.lane_neg_mul_add(t26, t14 * t25),
                            -t13,
                            t14,
                            -t15,
                        ],
                        [
                            t8 * t24 - t9 * t23,
                            t9.lane_neg_mul_add(t22, t7 * t24),
                            t7 * t23 - t8 * t22,
                            t7,
                            -t8,
                            t9,
                        ],
                        [
                            -t3.lane_mul_add(t24, c6 * t23),
                            -c6.lane_mul_add(t22, t2 * t24),
                            t2.lane_neg_mul_add(t23, t3 * t22),
                            -t2,
                            t3,
                            c6,
                        ],
                        [c7 * k2, -(s7 * k2), zero, s7, c7, zero],
                        [zero, zero, zero, zero, zero, one],
                    ]),
                )
            }
        }
    }
    /// Generated by screwgen from a 7-joint product-of-exponentials chain.
    ///
    /// Operation counts:
    /// - forward_kinematics: 7 sin_cos, 71 multiplications, 35 additions
    /// - spatial_jacobian: 6 sin_cos, 78 multiplications, 35 additions
    /// - body_jacobian: 6 sin_cos, 85 multiplications, 41 additions
    /// - kinematics: 7 sin_cos, 184 multiplications, 88 additions
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Chain<7> for Arm {
        type Scalar = f64;
        /// g_e(θ), generated: 7 sin_cos, 71 multiplications, 35 additions.
        #[inline]
        fn forward_kinematics(&self, theta: &[f64; 7]) -> sg::Se3<f64> {
            let [th1, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = c5 * t10 - s5 * t5;
            t17 = s5 * t10 + c5 * t5;
            t18 = c5 * t12 - s5 * t7;
            t19 = s5 * t12 + c5 * t7;
            t20 = c5 * t14 - s5 * t9;
            t21 = s5 * t14 + c5 * t9;
            t22 = c6 * t16 - s6 * t11;
            t23 = s6 * t16 + c6 * t11;
            t24 = c6 * t18 - s6 * t13;
            t25 = s6 * t18 + c6 * t13;
            t26 = c6 * t20 - s6 * t15;
            t27 = s6 * t20 + c6 * t15;
            sg::Se3::from_parts(
                sg::Matrix3::new(
                    c7 * t22 - s7 * t17,
                    -(s7 * t22 + c7 * t17),
                    t23,
                    c7 * t24 - s7 * t19,
                    -(s7 * t24 + c7 * t19),
                    t25,
                    s7 * t21 - c7 * t26,
                    s7 * t26 + c7 * t21,
                    -t27,
                ),
                sg::Vector3::new(
                    t1 * 0.4 + t11 * 0.4 + t23 * 0.1,
                    t3 * 0.4 + t13 * 0.4 + t25 * 0.1,
                    0.3 + c2 * 0.4 - t15 * 0.4 - t27 * 0.1,
                ),
            )
        }
        /// J^s(θ), generated: 6 sin_cos, 78 multiplications, 35 additions.
        #[inline]
        fn spatial_jacobian(&self, theta: &[f64; 7]) -> sg::SMatrix<f64, 6, 7> {
            let [th1, th2, th3, th4, th5, th6, _] = *theta;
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
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = s5 * t10 + c5 * t5;
            t17 = s5 * t12 + c5 * t7;
            t18 = s5 * t14 + c5 * t9;
            t19 = s6 * (c5 * t10 - s5 * t5) + c6 * t11;
            t20 = s6 * (c5 * t12 - s5 * t7) + c6 * t13;
            t21 = s6 * (c5 * t14 - s5 * t9) + c6 * t15;
            t22 = t1 * 0.4;
            t23 = t3 * 0.4;
            t24 = 0.3 + c2 * 0.4;
            t25 = t22 + t11 * 0.4;
            t26 = t23 + t13 * 0.4;
            t27 = t24 - t15 * 0.4;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    [-(c1 * 0.3), -(s1 * 0.3), 0.0, -s1, c1, 0.0],
                    [-(t3 * 0.3), t1 * 0.3, 0.0, t1, t3, c2],
                    [
                        t9 * t23 + t7 * t24,
                        -(t5 * t24 + t9 * t22),
                        t5 * t23 - t7 * t22,
                        -t5,
                        -t7,
                        t9,
                    ],
                    [
                        -(t15 * t23 + t13 * t24),
                        t11 * t24 + t15 * t22,
                        t13 * t22 - t11 * t23,
                        t11,
                        t13,
                        -t15,
                    ],
                    [
                        t18 * t26 + t17 * t27,
                        -(t16 * t27 + t18 * t25),
                        t16 * t26 - t17 * t25,
                        -t16,
                        -t17,
                        t18,
                    ],
                    [
                        -(t21 * t26 + t20 * t27),
                        t19 * t27 + t21 * t25,
                        t20 * t25 - t19 * t26,
                        t19,
                        t20,
                        -t21,
                    ],
                ]),
            )
        }
        /// J^b(θ), generated: 6 sin_cos, 85 multiplications, 41 additions.
        #[inline]
        fn body_jacobian(&self, theta: &[f64; 7]) -> sg::SMatrix<f64, 6, 7> {
            let [_, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c6 * c7;
            t1 = c6 * s7;
            t2 = s6 * c7;
            t3 = s6 * s7;
            t4 = c5 * t0 - s5 * s7;
            t5 = c5 * t1 + s5 * c7;
            t6 = c5 * s6;
            t7 = s5 * t0 + c5 * s7;
            t8 = s5 * t1 - c5 * c7;
            t9 = s5 * s6;
            t10 = c4 * t4 - s4 * t2;
            t11 = c4 * t5 - s4 * t3;
            t12 = c4 * t6 + s4 * c6;
            t13 = s4 * t4 + c4 * t2;
            t14 = s4 * t5 + c4 * t3;
            t15 = s4 * t6 - c4 * c6;
            t16 = s3 * t10 + c3 * t7;
            t17 = s3 * t11 + c3 * t8;
            t18 = s3 * t12 + c3 * t9;
            t19 = s2 * (c3 * t10 - s3 * t7) + c2 * t13;
            t20 = s2 * (c3 * t11 - s3 * t8) + c2 * t14;
            t21 = s2 * (c3 * t12 - s3 * t9) + c2 * t15;
            t22 = 0.4 * t2;
            t23 = 0.4 * t3;
            t24 = -0.1 - c6 * 0.4;
            t25 = t22 + 0.4 * t13;
            t26 = t23 + 0.4 * t14;
            t27 = t24 + 0.4 * t15;
            t28 = t25 + 0.3 * t19;
            t29 = t26 + 0.3 * t20;
            t30 = t27 + 0.3 * t21;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t21 * t29 - t20 * t30,
                        t21 * t28 - t19 * t30,
                        t20 * t28 - t19 * t29,
                        -t19,
                        t20,
                        -t21,
                    ],
                    [
                        t17 * t27 - t18 * t26,
                        t16 * t27 - t18 * t25,
                        t16 * t26 - t17 * t25,
                        t16,
                        -t17,
                        t18,
                    ],
                    [
                        t15 * t26 - t14 * t27,
                        t15 * t25 - t13 * t27,
                        t14 * t25 - t13 * t26,
                        -t13,
                        t14,
                        -t15,
                    ],
                    [
                        t8 * t24 - t9 * t23,
                        t7 * t24 - t9 * t22,
                        t7 * t23 - t8 * t22,
                        t7,
                        -t8,
                        t9,
                    ],
                    [
                        -(c6 * t23 + t3 * t24),
                        -(t2 * t24 + c6 * t22),
                        t3 * t22 - t2 * t23,
                        -t2,
                        t3,
                        c6,
                    ],
                    [c7 * 0.1, -(s7 * 0.1), 0.0, s7, c7, 0.0],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 7 sin_cos, 114 multiplications, 67 additions.
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[f64; 7],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 7> {
            let [th1, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = c5 * t10 - s5 * t5;
            t17 = s5 * t10 + c5 * t5;
            t18 = c5 * t12 - s5 * t7;
            t19 = s5 * t12 + c5 * t7;
            t20 = c5 * t14 - s5 * t9;
            t21 = s5 * t14 + c5 * t9;
            t22 = c6 * t16 - s6 * t11;
            t23 = s6 * t16 + c6 * t11;
            t24 = c6 * t18 - s6 * t13;
            t25 = s6 * t18 + c6 * t13;
            t26 = c6 * t20 - s6 * t15;
            t27 = s6 * t20 + c6 * t15;
            t28 = t1 * 0.4;
            t29 = t3 * 0.4;
            t30 = 0.3 + c2 * 0.4;
            t31 = t28 + t11 * 0.4;
            t32 = t29 + t13 * 0.4;
            t33 = t30 - t15 * 0.4;
            t34 = t31 + t23 * 0.1
                + ((c7 * t22 - s7 * t17) * point.x - (s7 * t22 + c7 * t17) * point.y
                    + t23 * point.z);
            t35 = t32 + t25 * 0.1
                + ((c7 * t24 - s7 * t19) * point.x - (s7 * t24 + c7 * t19) * point.y
                    + t25 * point.z);
            t36 = t33 - t27 * 0.1
                - ((c7 * t26 - s7 * t21) * point.x - (s7 * t26 + c7 * t21) * point.y
                    + t27 * point.z);
            t37 = t36 - 0.3;
            t38 = t28 - t34;
            t39 = t29 - t35;
            t40 = t30 - t36;
            t41 = t31 - t34;
            t42 = t32 - t35;
            t43 = t33 - t36;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [-t35, t34, 0.0, 0.0, 0.0, 1.0],
                    [c1 * t37, s1 * t37, -(s1 * t35 + c1 * t34), -s1, c1, 0.0],
                    [
                        t3 * t37 - c2 * t35,
                        c2 * t34 - t1 * t37,
                        t1 * t35 - t3 * t34,
                        t1,
                        t3,
                        c2,
                    ],
                    [
                        t7 * t40 + t9 * t39,
                        -(t9 * t38 + t5 * t40),
                        t5 * t39 - t7 * t38,
                        -t5,
                        -t7,
                        t9,
                    ],
                    [
                        -(t13 * t40 + t15 * t39),
                        t15 * t38 + t11 * t40,
                        t13 * t38 - t11 * t39,
                        t11,
                        t13,
                        -t15,
                    ],
                    [
                        t19 * t43 + t21 * t42,
                        -(t21 * t41 + t17 * t43),
                        t17 * t42 - t19 * t41,
                        -t17,
                        -t19,
                        t21,
                    ],
                    [
                        -(t25 * t43 + t27 * t42),
                        t27 * t41 + t23 * t43,
                        t25 * t41 - t23 * t42,
                        t23,
                        t25,
                        -t27,
                    ],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of `hybrid_jacobian` (7 sin_cos, 114 multiplications, 67 additions; its angular rows cost nothing more).
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[f64; 7],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 3, 7> {
            self.hybrid_jacobian(theta, point).fixed_rows::<3>(0).into_owned()
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f64; 2]>; 7] {
            [
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
            ]
        }
        /// g_e, J^s and J^b together, generated: 7 sin_cos, 184 multiplications, 88 additions.
        #[inline]
        fn kinematics(&self, theta: &[f64; 7]) -> sg::PoseAndJacobians<f64, 7> {
            let [th1, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = c5 * t10 - s5 * t5;
            t17 = s5 * t10 + c5 * t5;
            t18 = c5 * t12 - s5 * t7;
            t19 = s5 * t12 + c5 * t7;
            t20 = c5 * t14 - s5 * t9;
            t21 = s5 * t14 + c5 * t9;
            t22 = c6 * t16 - s6 * t11;
            t23 = s6 * t16 + c6 * t11;
            t24 = c6 * t18 - s6 * t13;
            t25 = s6 * t18 + c6 * t13;
            t26 = c6 * t20 - s6 * t15;
            t27 = s6 * t20 + c6 * t15;
            t28 = t1 * 0.4;
            t29 = t3 * 0.4;
            t30 = 0.3 + c2 * 0.4;
            t31 = t28 + t11 * 0.4;
            t32 = t29 + t13 * 0.4;
            t33 = t30 - t15 * 0.4;
            t34 = c6 * c7;
            t35 = c6 * s7;
            t36 = s6 * c7;
            t37 = s6 * s7;
            t38 = c5 * t34 - s5 * s7;
            t39 = c5 * t35 + s5 * c7;
            t40 = c5 * s6;
            t41 = s5 * t34 + c5 * s7;
            t42 = s5 * t35 - c5 * c7;
            t43 = s5 * s6;
            t44 = c4 * t38 - s4 * t36;
            t45 = c4 * t39 - s4 * t37;
            t46 = c4 * t40 + s4 * c6;
            t47 = s4 * t38 + c4 * t36;
            t48 = s4 * t39 + c4 * t37;
            t49 = s4 * t40 - c4 * c6;
            t50 = s3 * t44 + c3 * t41;
            t51 = s3 * t45 + c3 * t42;
            t52 = s3 * t46 + c3 * t43;
            t53 = s2 * (c3 * t44 - s3 * t41) + c2 * t47;
            t54 = s2 * (c3 * t45 - s3 * t42) + c2 * t48;
            t55 = s2 * (c3 * t46 - s3 * t43) + c2 * t49;
            t56 = 0.4 * t36;
            t57 = 0.4 * t37;
            t58 = -0.1 - c6 * 0.4;
            t59 = t56 + 0.4 * t47;
            t60 = t57 + 0.4 * t48;
            t61 = t58 + 0.4 * t49;
            t62 = t59 + 0.3 * t53;
            t63 = t60 + 0.3 * t54;
            t64 = t61 + 0.3 * t55;
            sg::PoseAndJacobians {
                pose: sg::Se3::from_parts(
                    sg::Matrix3::new(
                        c7 * t22 - s7 * t17,
                        -(s7 * t22 + c7 * t17),
                        t23,
                        c7 * t24 - s7 * t19,
                        -(s7 * t24 + c7 * t19),
                        t25,
                        s7 * t21 - c7 * t26,
                        s7 * t26 + c7 * t21,
                        -t27,
                    ),
                    sg::Vector3::new(t31 + t23 * 0.1, t32 + t25 * 0.1, t33 - t27 * 0.1),
                ),
                spatial_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-(c1 * 0.3), -(s1 * 0.3), 0.0, -s1, c1, 0.0],
                        [-(t3 * 0.3), t1 * 0.3, 0.0, t1, t3, c2],
                        [
                            t9 * t29 + t7 * t30,
                            -(t5 * t30 + t9 * t28),
                            t5 * t29 - t7 * t28,
                            -t5,
                            -t7,
                            t9,
                        ],
                        [
                            -(t15 * t29 + t13 * t30),
                            t11 * t30 + t15 * t28,
                            t13 * t28 - t11 * t29,
                            t11,
                            t13,
                            -t15,
                        ],
                        [
                            t21 * t32 + t19 * t33,
                            -(t17 * t33 + t21 * t31),
                            t17 * t32 - t19 * t31,
                            -t17,
                            -t19,
                            t21,
                        ],
                        [
                            -(t27 * t32 + t25 * t33),
                            t23 * t33 + t27 * t31,
                            t25 * t31 - t23 * t32,
                            t23,
                            t25,
                            -t27,
                        ],
                    ]),
                ),
                body_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t55 * t63 - t54 * t64,
                            t55 * t62 - t53 * t64,
                            t54 * t62 - t53 * t63,
                            -t53,
                            t54,
                            -t55,
                        ],
                        [
                            t51 * t61 - t52 * t60,
                            t50 * t61 - t52 * t59,
                            t50 * t60 - t51 * t59,
                            t50,
                            -t51,
                            t52,
                        ],
                        [
                            t49 * t60 - t48 * t61,
                            t49 * t59 - t47 * t61,
                            t48 * t59 - t47 * t60,
                            -t47,
                            t48,
                            -t49,
                        ],
                        [
                            t42 * t58 - t43 * t57,
                            t41 * t58 - t43 * t56,
                            t41 * t57 - t42 * t56,
                            t41,
                            -t42,
                            t43,
                        ],
                        [
                            -(c6 * t57 + t37 * t58),
                            -(t36 * t58 + c6 * t56),
                            t37 * t56 - t36 * t57,
                            -t36,
                            t37,
                            c6,
                        ],
                        [c7 * 0.1, -(s7 * 0.1), 0.0, s7, c7, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    ]),
                ),
            }
        }
        /// d/dt J^s at θ̇, generated: 6 sin_cos, 193 multiplications, 111 additions.
        #[inline]
        fn spatial_jacobian_derivative(
            &self,
            theta: &[f64; 7],
            theta_dot: &[f64; 7],
        ) -> sg::SMatrix<f64, 6, 7> {
            let [th1, th2, th3, th4, th5, th6, _] = *theta;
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
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = s5 * t10 + c5 * t5;
            t17 = s5 * t12 + c5 * t7;
            t18 = s5 * t14 + c5 * t9;
            t19 = s6 * (c5 * t10 - s5 * t5) + c6 * t11;
            t20 = s6 * (c5 * t12 - s5 * t7) + c6 * t13;
            t21 = s6 * (c5 * t14 - s5 * t9) + c6 * t15;
            t22 = t1 * 0.4;
            t23 = t3 * 0.4;
            t24 = 0.3 + c2 * 0.4;
            t25 = t22 + t11 * 0.4;
            t26 = t23 + t13 * 0.4;
            t27 = t24 - t15 * 0.4;
            t28 = c1 * 0.3;
            t29 = s1 * 0.3;
            t30 = t3 * 0.3;
            t31 = t1 * 0.3;
            t32 = t9 * t23 + t7 * t24;
            t33 = t5 * t24 + t9 * t22;
            t34 = t7 * t22 - t5 * t23;
            t35 = t15 * t23 + t13 * t24;
            t36 = t11 * t24 + t15 * t22;
            t37 = t13 * t22 - t11 * t23;
            t38 = t18 * t26 + t17 * t27;
            t39 = t16 * t27 + t18 * t25;
            t40 = t17 * t25 - t16 * t26;
            t41 = t21 * t26 + t20 * t27;
            t42 = t19 * t27 + t21 * t25;
            t43 = t20 * t25 - t19 * t26;
            t44 = t28 * theta_dot[1];
            t45 = t29 * theta_dot[1];
            t46 = s1 * theta_dot[1];
            t47 = c1 * theta_dot[1];
            t48 = t44 + t30 * theta_dot[2];
            t49 = t45 - t31 * theta_dot[2];
            t50 = t46 - t1 * theta_dot[2];
            t51 = t47 + t3 * theta_dot[2];
            t52 = theta_dot[0] + c2 * theta_dot[2];
            t53 = t34 * theta_dot[3];
            t54 = t48 - t32 * theta_dot[3];
            t55 = t49 + t33 * theta_dot[3];
            t56 = t50 + t5 * theta_dot[3];
            t57 = t51 - t7 * theta_dot[3];
            t58 = t52 + t9 * theta_dot[3];
            t59 = t54 + t35 * theta_dot[4];
            t60 = t55 - t36 * theta_dot[4];
            t61 = t53 - t37 * theta_dot[4];
            t62 = t56 - t11 * theta_dot[4];
            t63 = t57 + t13 * theta_dot[4];
            t64 = t58 - t15 * theta_dot[4];
            t65 = t59 - t38 * theta_dot[5];
            t66 = t60 + t39 * theta_dot[5];
            t67 = t61 + t40 * theta_dot[5];
            t68 = t62 + t16 * theta_dot[5];
            t69 = t63 - t17 * theta_dot[5];
            t70 = t64 + t18 * theta_dot[5];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [
                        t29 * theta_dot[0],
                        -(t28 * theta_dot[0]),
                        0.0,
                        -(c1 * theta_dot[0]),
                        -(s1 * theta_dot[0]),
                        0.0,
                    ],
                    [
                        -(t31 * theta_dot[0] + c2 * t45),
                        c2 * t44 - t30 * theta_dot[0],
                        -(t31 * t46 - t30 * t47 + (t3 * t44 - t1 * t45)),
                        c2 * t47 - t3 * theta_dot[0],
                        t1 * theta_dot[0] + c2 * t46,
                        -(t3 * t46 + t1 * t47),
                    ],
                    [
                        -(t34 * t51 - t33 * t52 + t9 * t49),
                        t32 * t52 - t34 * t50 + t9 * t48,
                        t33 * t50 - t32 * t51 + (t7 * t48 - t5 * t49),
                        t9 * t51 + t7 * t52,
                        t9 * t50 - t5 * t52,
                        t7 * t50 + t5 * t51,
                    ],
                    [
                        t37 * t57 - t36 * t58 + (t15 * t55 + t13 * t53),
                        -(t35 * t58 - t37 * t56 + (t11 * t53 + t15 * t54)),
                        -(t36 * t56 - t35 * t57 + (t13 * t54 - t11 * t55)),
                        -(t15 * t57 + t13 * t58),
                        t11 * t58 - t15 * t56,
                        -(t13 * t56 + t11 * t57),
                    ],
                    [
                        -(t40 * t63 - t39 * t64 + (t18 * t60 + t17 * t61)),
                        t38 * t64 - t40 * t62 + (t16 * t61 + t18 * t59),
                        t39 * t62 - t38 * t63 + (t17 * t59 - t16 * t60),
                        t18 * t63 + t17 * t64,
                        t18 * t62 - t16 * t64,
                        t17 * t62 + t16 * t63,
                    ],
                    [
                        t43 * t69 - t42 * t70 + (t21 * t66 + t20 * t67),
                        -(t41 * t70 - t43 * t68 + (t19 * t67 + t21 * t65)),
                        -(t42 * t68 - t41 * t69 + (t20 * t65 - t19 * t66)),
                        -(t21 * t69 + t20 * t70),
                        t19 * t70 - t21 * t68,
                        -(t20 * t68 + t19 * t69),
                    ],
                ]),
            )
        }
        /// J^s and d/dt J^s together, generated: 6 sin_cos, 193 multiplications, 111 additions.
        #[inline]
        fn spatial_jacobian_and_derivative(
            &self,
            theta: &[f64; 7],
            theta_dot: &[f64; 7],
        ) -> (sg::SMatrix<f64, 6, 7>, sg::SMatrix<f64, 6, 7>) {
            let [th1, th2, th3, th4, th5, th6, _] = *theta;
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
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = s5 * t10 + c5 * t5;
            t17 = s5 * t12 + c5 * t7;
            t18 = s5 * t14 + c5 * t9;
            t19 = s6 * (c5 * t10 - s5 * t5) + c6 * t11;
            t20 = s6 * (c5 * t12 - s5 * t7) + c6 * t13;
            t21 = s6 * (c5 * t14 - s5 * t9) + c6 * t15;
            t22 = t1 * 0.4;
            t23 = t3 * 0.4;
            t24 = 0.3 + c2 * 0.4;
            t25 = t22 + t11 * 0.4;
            t26 = t23 + t13 * 0.4;
            t27 = t24 - t15 * 0.4;
            t28 = c1 * 0.3;
            t29 = s1 * 0.3;
            t30 = t3 * 0.3;
            t31 = t1 * 0.3;
            t32 = t9 * t23 + t7 * t24;
            t33 = t5 * t24 + t9 * t22;
            t34 = t7 * t22 - t5 * t23;
            t35 = t15 * t23 + t13 * t24;
            t36 = t11 * t24 + t15 * t22;
            t37 = t13 * t22 - t11 * t23;
            t38 = t18 * t26 + t17 * t27;
            t39 = t16 * t27 + t18 * t25;
            t40 = t17 * t25 - t16 * t26;
            t41 = t21 * t26 + t20 * t27;
            t42 = t19 * t27 + t21 * t25;
            t43 = t20 * t25 - t19 * t26;
            t44 = t28 * theta_dot[1];
            t45 = t29 * theta_dot[1];
            t46 = s1 * theta_dot[1];
            t47 = c1 * theta_dot[1];
            t48 = t44 + t30 * theta_dot[2];
            t49 = t45 - t31 * theta_dot[2];
            t50 = t46 - t1 * theta_dot[2];
            t51 = t47 + t3 * theta_dot[2];
            t52 = theta_dot[0] + c2 * theta_dot[2];
            t53 = t34 * theta_dot[3];
            t54 = t48 - t32 * theta_dot[3];
            t55 = t49 + t33 * theta_dot[3];
            t56 = t50 + t5 * theta_dot[3];
            t57 = t51 - t7 * theta_dot[3];
            t58 = t52 + t9 * theta_dot[3];
            t59 = t54 + t35 * theta_dot[4];
            t60 = t55 - t36 * theta_dot[4];
            t61 = t53 - t37 * theta_dot[4];
            t62 = t56 - t11 * theta_dot[4];
            t63 = t57 + t13 * theta_dot[4];
            t64 = t58 - t15 * theta_dot[4];
            t65 = t59 - t38 * theta_dot[5];
            t66 = t60 + t39 * theta_dot[5];
            t67 = t61 + t40 * theta_dot[5];
            t68 = t62 + t16 * theta_dot[5];
            t69 = t63 - t17 * theta_dot[5];
            t70 = t64 + t18 * theta_dot[5];
            (
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-t28, -t29, 0.0, -s1, c1, 0.0],
                        [-t30, t31, 0.0, t1, t3, c2],
                        [t32, -t33, -t34, -t5, -t7, t9],
                        [-t35, t36, t37, t11, t13, -t15],
                        [t38, -t39, -t40, -t16, -t17, t18],
                        [-t41, t42, t43, t19, t20, -t21],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t29 * theta_dot[0],
                            -(t28 * theta_dot[0]),
                            0.0,
                            -(c1 * theta_dot[0]),
                            -(s1 * theta_dot[0]),
                            0.0,
                        ],
                        [
                            -(t31 * theta_dot[0] + c2 * t45),
                            c2 * t44 - t30 * theta_dot[0],
                            -(t31 * t46 - t30 * t47 + (t3 * t44 - t1 * t45)),
                            c2 * t47 - t3 * theta_dot[0],
                            t1 * theta_dot[0] + c2 * t46,
                            -(t3 * t46 + t1 * t47),
                        ],
                        [
                            -(t34 * t51 - t33 * t52 + t9 * t49),
                            t32 * t52 - t34 * t50 + t9 * t48,
                            t33 * t50 - t32 * t51 + (t7 * t48 - t5 * t49),
                            t9 * t51 + t7 * t52,
                            t9 * t50 - t5 * t52,
                            t7 * t50 + t5 * t51,
                        ],
                        [
                            t37 * t57 - t36 * t58 + (t15 * t55 + t13 * t53),
                            -(t35 * t58 - t37 * t56 + (t11 * t53 + t15 * t54)),
                            -(t36 * t56 - t35 * t57 + (t13 * t54 - t11 * t55)),
                            -(t15 * t57 + t13 * t58),
                            t11 * t58 - t15 * t56,
                            -(t13 * t56 + t11 * t57),
                        ],
                        [
                            -(t40 * t63 - t39 * t64 + (t18 * t60 + t17 * t61)),
                            t38 * t64 - t40 * t62 + (t16 * t61 + t18 * t59),
                            t39 * t62 - t38 * t63 + (t17 * t59 - t16 * t60),
                            t18 * t63 + t17 * t64,
                            t18 * t62 - t16 * t64,
                            t17 * t62 + t16 * t63,
                        ],
                        [
                            t43 * t69 - t42 * t70 + (t21 * t66 + t20 * t67),
                            -(t41 * t70 - t43 * t68 + (t19 * t67 + t21 * t65)),
                            -(t42 * t68 - t41 * t69 + (t20 * t65 - t19 * t66)),
                            -(t21 * t69 + t20 * t70),
                            t19 * t70 - t21 * t68,
                            -(t20 * t68 + t19 * t69),
                        ],
                    ]),
                ),
            )
        }
        /// d/dt J^b at θ̇, generated: 6 sin_cos, 207 multiplications, 117 additions.
        #[inline]
        fn body_jacobian_derivative(
            &self,
            theta: &[f64; 7],
            theta_dot: &[f64; 7],
        ) -> sg::SMatrix<f64, 6, 7> {
            let [_, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c7 * 0.1;
            t1 = s7 * 0.1;
            t2 = c6 * c7;
            t3 = c6 * s7;
            t4 = s6 * c7;
            t5 = s6 * s7;
            t6 = s6 * 0.1;
            t7 = 0.4 + c6 * 0.1;
            t8 = s7 * t6;
            t9 = c7 * t6;
            t10 = c5 * t2 - s5 * s7;
            t11 = c5 * t3 + s5 * c7;
            t12 = c5 * s6;
            t13 = s5 * t2 + c5 * s7;
            t14 = s5 * t3 - c5 * c7;
            t15 = s5 * s6;
            t16 = c5 * t6;
            t17 = s5 * t6;
            t18 = t7 * t10 + t4 * t16;
            t19 = t7 * t11 + t5 * t16;
            t20 = t7 * t12 - c6 * t16;
            t21 = c4 * t10 - s4 * t4;
            t22 = c4 * t11 - s4 * t5;
            t23 = c4 * t12 + s4 * c6;
            t24 = s4 * t10 + c4 * t4;
            t25 = s4 * t11 + c4 * t5;
            t26 = s4 * t12 - c4 * c6;
            t27 = c4 * t16 + s4 * t7;
            t28 = 0.4 - (s4 * t16 - c4 * t7);
            t29 = t17 * t21 - t13 * t27;
            t30 = t17 * t22 - t14 * t27;
            t31 = t17 * t23 - t15 * t27;
            t32 = c3 * t21 - s3 * t13;
            t33 = c3 * t22 - s3 * t14;
            t34 = c3 * t23 - s3 * t15;
            t35 = s3 * t21 + c3 * t13;
            t36 = s3 * t22 + c3 * t14;
            t37 = s3 * t23 + c3 * t15;
            t38 = c3 * t27 - s3 * t17;
            t39 = s3 * t27 + c3 * t17;
            t40 = t28 * t32 + t24 * t38;
            t41 = t28 * t33 + t25 * t38;
            t42 = t28 * t34 + t26 * t38;
            t43 = s2 * t32 + c2 * t24;
            t44 = s2 * t33 + c2 * t25;
            t45 = s2 * t34 + c2 * t26;
            t46 = c2 * t38 + s2 * t28;
            t47 = t39 * (c2 * t32 - s2 * t24) - t35 * t46;
            t48 = t39 * (c2 * t33 - s2 * t25) - t36 * t46;
            t49 = t39 * (c2 * t34 - s2 * t26) - t37 * t46;
            t50 = t0 * theta_dot[5];
            t51 = t1 * theta_dot[5];
            t52 = s7 * theta_dot[5];
            t53 = c7 * theta_dot[5];
            t54 = t50 + t8 * theta_dot[4];
            t55 = t51 - t9 * theta_dot[4];
            t56 = t52 - t4 * theta_dot[4];
            t57 = t53 + t5 * theta_dot[4];
            t58 = theta_dot[6] + c6 * theta_dot[4];
            t59 = t20 * theta_dot[3];
            t60 = t54 + t18 * theta_dot[3];
            t61 = t55 + t19 * theta_dot[3];
            t62 = t56 + t13 * theta_dot[3];
            t63 = t57 - t14 * theta_dot[3];
            t64 = t58 + t15 * theta_dot[3];
            t65 = t60 - t29 * theta_dot[2];
            t66 = t61 - t30 * theta_dot[2];
            t67 = t59 - t31 * theta_dot[2];
            t68 = t62 - t24 * theta_dot[2];
            t69 = t63 + t25 * theta_dot[2];
            t70 = t64 - t26 * theta_dot[2];
            t71 = t65 + t40 * theta_dot[1];
            t72 = t66 + t41 * theta_dot[1];
            t73 = t67 + t42 * theta_dot[1];
            t74 = t68 + t35 * theta_dot[1];
            t75 = t69 - t36 * theta_dot[1];
            t76 = t70 + t37 * theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t44 * t73 - t45 * t72 + (t48 * t76 + t49 * t75),
                        -(t45 * t71 - t43 * t73 + (t49 * t74 - t47 * t76)),
                        t43 * t72 - t44 * t71 - (t47 * t75 + t48 * t74),
                        t44 * t76 + t45 * t75,
                        t43 * t76 - t45 * t74,
                        -(t43 * t75 + t44 * t74),
                    ],
                    [
                        -(t36 * t67 - t37 * t66 + (t41 * t70 + t42 * t69)),
                        t37 * t65 - t35 * t67 + (t42 * t68 - t40 * t70),
                        t40 * t69 + t41 * t68 - (t35 * t66 - t36 * t65),
                        -(t36 * t70 + t37 * t69),
                        t37 * t68 - t35 * t70,
                        t35 * t69 + t36 * t68,
                    ],
                    [
                        t25 * t59 - t26 * t61 + (t30 * t64 + t31 * t63),
                        -(t26 * t60 - t24 * t59 + (t31 * t62 - t29 * t64)),
                        t24 * t61 - t25 * t60 - (t29 * t63 + t30 * t62),
                        t25 * t64 + t26 * t63,
                        t24 * t64 - t26 * t62,
                        -(t24 * t63 + t25 * t62),
                    ],
                    [
                        t15 * t55 - (t19 * t58 + t20 * t57),
                        t15 * t54 + (t20 * t56 - t18 * t58),
                        t18 * t57 + t19 * t56 - (t13 * t55 - t14 * t54),
                        -(t14 * t58 + t15 * t57),
                        t15 * t56 - t13 * t58,
                        t13 * t57 + t14 * t56,
                    ],
                    [
                        c6 * t51 + t9 * theta_dot[6],
                        c6 * t50 - t8 * theta_dot[6],
                        t4 * t51 - t5 * t50 + (t8 * t53 - t9 * t52),
                        t5 * theta_dot[6] - c6 * t53,
                        c6 * t52 + t4 * theta_dot[6],
                        -(t4 * t53 + t5 * t52),
                    ],
                    [
                        -(t1 * theta_dot[6]),
                        -(t0 * theta_dot[6]),
                        0.0,
                        c7 * theta_dot[6],
                        -(s7 * theta_dot[6]),
                        0.0,
                    ],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// d/dt of the hybrid Jacobian of the tool point at θ̇, generated: 7 sin_cos, 246 multiplications, 159 additions.
        #[inline]
        fn hybrid_jacobian_derivative(
            &self,
            theta: &[f64; 7],
            theta_dot: &[f64; 7],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 7> {
            let [th1, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
                t85,
                t86,
                t87,
                t88,
                t89,
                t90,
                t91,
                t92,
                t93,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c1 * c2;
            t1 = c1 * s2;
            t2 = s1 * c2;
            t3 = s1 * s2;
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = c5 * t10 - s5 * t5;
            t17 = s5 * t10 + c5 * t5;
            t18 = c5 * t12 - s5 * t7;
            t19 = s5 * t12 + c5 * t7;
            t20 = c5 * t14 - s5 * t9;
            t21 = s5 * t14 + c5 * t9;
            t22 = c6 * t16 - s6 * t11;
            t23 = s6 * t16 + c6 * t11;
            t24 = c6 * t18 - s6 * t13;
            t25 = s6 * t18 + c6 * t13;
            t26 = c6 * t20 - s6 * t15;
            t27 = s6 * t20 + c6 * t15;
            t28 = t1 * 0.4;
            t29 = t3 * 0.4;
            t30 = 0.3 + c2 * 0.4;
            t31 = t28 + t11 * 0.4;
            t32 = t29 + t13 * 0.4;
            t33 = t30 - t15 * 0.4;
            t34 = t31 + t23 * 0.1
                + ((c7 * t22 - s7 * t17) * point.x - (s7 * t22 + c7 * t17) * point.y
                    + t23 * point.z);
            t35 = t32 + t25 * 0.1
                + ((c7 * t24 - s7 * t19) * point.x - (s7 * t24 + c7 * t19) * point.y
                    + t25 * point.z);
            t36 = t33 - t27 * 0.1
                - ((c7 * t26 - s7 * t21) * point.x - (s7 * t26 + c7 * t21) * point.y
                    + t27 * point.z);
            t37 = t36 - 0.3;
            t38 = c1 * t37;
            t39 = s1 * t37;
            t40 = s1 * t35 + c1 * t34;
            t41 = t3 * t37 - c2 * t35;
            t42 = c2 * t34 - t1 * t37;
            t43 = t1 * t35 - t3 * t34;
            t44 = t28 - t34;
            t45 = t29 - t35;
            t46 = t30 - t36;
            t47 = t7 * t46 + t9 * t45;
            t48 = t9 * t44 + t5 * t46;
            t49 = t5 * t45 - t7 * t44;
            t50 = t13 * t46 + t15 * t45;
            t51 = t15 * t44 + t11 * t46;
            t52 = t11 * t45 - t13 * t44;
            t53 = t31 - t34;
            t54 = t32 - t35;
            t55 = t33 - t36;
            t56 = t19 * t55 + t21 * t54;
            t57 = t21 * t53 + t17 * t55;
            t58 = t17 * t54 - t19 * t53;
            t59 = t25 * t55 + t27 * t54;
            t60 = t27 * t53 + t23 * t55;
            t61 = t23 * t54 - t25 * t53;
            t62 = s1 * theta_dot[1];
            t63 = c1 * theta_dot[1];
            t64 = t62 - t1 * theta_dot[2];
            t65 = t63 + t3 * theta_dot[2];
            t66 = theta_dot[0] + c2 * theta_dot[2];
            t67 = t64 + t5 * theta_dot[3];
            t68 = t65 - t7 * theta_dot[3];
            t69 = t66 + t9 * theta_dot[3];
            t70 = t67 - t11 * theta_dot[4];
            t71 = t68 + t13 * theta_dot[4];
            t72 = t69 - t15 * theta_dot[4];
            t73 = t70 + t17 * theta_dot[5];
            t74 = t71 - t19 * theta_dot[5];
            t75 = t72 + t21 * theta_dot[5];
            t76 = t73 - t23 * theta_dot[6];
            t77 = t74 + t25 * theta_dot[6];
            t78 = t75 - t27 * theta_dot[6];
            t79 = t59 * theta_dot[6];
            t80 = t60 * theta_dot[6];
            t81 = t61 * theta_dot[6];
            t82 = t79 - t56 * theta_dot[5];
            t83 = t80 - t57 * theta_dot[5];
            t84 = t81 - t58 * theta_dot[5];
            t85 = t82 + t50 * theta_dot[4];
            t86 = t83 + t51 * theta_dot[4];
            t87 = t84 + t52 * theta_dot[4];
            t88 = t85 - t47 * theta_dot[3];
            t89 = t86 - t48 * theta_dot[3];
            t90 = t87 - t49 * theta_dot[3];
            t91 = t88 - t41 * theta_dot[2];
            t92 = t89 + t42 * theta_dot[2];
            t93 = t90 - t43 * theta_dot[2];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(t92 + t39 * theta_dot[1] + t34 * theta_dot[0]),
                        -(t91 - t38 * theta_dot[1] + t35 * theta_dot[0]),
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [
                        -(t40 * t63 + t39 * theta_dot[0] + c1 * t93),
                        t38 * theta_dot[0] - t40 * t62 - s1 * t93,
                        -(t39 * t62 + t38 * t63 + (s1 * t92 - c1 * t91)),
                        -(c1 * theta_dot[0]),
                        -(s1 * theta_dot[0]),
                        0.0,
                    ],
                    [
                        t43 * t65 - t42 * t66 - (t3 * t90 + c2 * t89),
                        t41 * t66 + t43 * t64 - (c2 * t88 - t1 * t90),
                        t1 * t89 + t3 * t88 - (t42 * t64 + t41 * t65),
                        c2 * t63 - t3 * theta_dot[0],
                        t1 * theta_dot[0] + c2 * t62,
                        -(t3 * t62 + t1 * t63),
                    ],
                    [
                        t49 * t68 + t48 * t69 + (t7 * t87 - t9 * t86),
                        t47 * t69 + t49 * t67 - (t9 * t85 + t5 * t87),
                        t48 * t67 - t47 * t68 - (t5 * t86 + t7 * t85),
                        t9 * t65 + t7 * t66,
                        t9 * t64 - t5 * t66,
                        t7 * t64 + t5 * t65,
                    ],
                    [
                        -(t52 * t71 + t51 * t72 + (t13 * t84 - t15 * t83)),
                        t15 * t82 + t11 * t84 - (t50 * t72 + t52 * t70),
                        t11 * t83 + t13 * t82 - (t51 * t70 - t50 * t71),
                        -(t15 * t68 + t13 * t69),
                        t11 * t69 - t15 * t67,
                        -(t13 * t67 + t11 * t68),
                    ],
                    [
                        t58 * t74 + t57 * t75 + (t19 * t81 - t21 * t80),
                        t56 * t75 + t58 * t73 - (t21 * t79 + t17 * t81),
                        t57 * t73 - t56 * t74 - (t17 * t80 + t19 * t79),
                        t21 * t71 + t19 * t72,
                        t21 * t70 - t17 * t72,
                        t19 * t70 + t17 * t71,
                    ],
                    [
                        -(t61 * t77 + t60 * t78),
                        -(t59 * t78 + t61 * t76),
                        t59 * t77 - t60 * t76,
                        -(t27 * t74 + t25 * t75),
                        t23 * t75 - t27 * t73,
                        -(t25 * t73 + t23 * t74),
                    ],
                ]),
            )
        }
        /// J̇^s θ̇, generated: 6 sin_cos, 227 multiplications, 139 additions.
        #[inline]
        fn spatial_acceleration_bias(
            &self,
            theta: &[f64; 7],
            theta_dot: &[f64; 7],
        ) -> sg::Twist<f64> {
            let [th1, th2, th3, th4, th5, th6, _] = *theta;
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
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = s5 * t10 + c5 * t5;
            t17 = s5 * t12 + c5 * t7;
            t18 = s5 * t14 + c5 * t9;
            t19 = s6 * (c5 * t10 - s5 * t5) + c6 * t11;
            t20 = s6 * (c5 * t12 - s5 * t7) + c6 * t13;
            t21 = s6 * (c5 * t14 - s5 * t9) + c6 * t15;
            t22 = t1 * 0.4;
            t23 = t3 * 0.4;
            t24 = 0.3 + c2 * 0.4;
            t25 = t22 + t11 * 0.4;
            t26 = t23 + t13 * 0.4;
            t27 = t24 - t15 * 0.4;
            t28 = c1 * 0.3;
            t29 = s1 * 0.3;
            t30 = t3 * 0.3;
            t31 = t1 * 0.3;
            t32 = t9 * t23 + t7 * t24;
            t33 = t5 * t24 + t9 * t22;
            t34 = t7 * t22 - t5 * t23;
            t35 = t15 * t23 + t13 * t24;
            t36 = t11 * t24 + t15 * t22;
            t37 = t13 * t22 - t11 * t23;
            t38 = t18 * t26 + t17 * t27;
            t39 = t16 * t27 + t18 * t25;
            t40 = t17 * t25 - t16 * t26;
            t41 = t21 * t26 + t20 * t27;
            t42 = t19 * t27 + t21 * t25;
            t43 = t20 * t25 - t19 * t26;
            t44 = t28 * theta_dot[1];
            t45 = t29 * theta_dot[1];
            t46 = s1 * theta_dot[1];
            t47 = c1 * theta_dot[1];
            t48 = t44 + t30 * theta_dot[2];
            t49 = t45 - t31 * theta_dot[2];
            t50 = t46 - t1 * theta_dot[2];
            t51 = t47 + t3 * theta_dot[2];
            t52 = theta_dot[0] + c2 * theta_dot[2];
            t53 = t34 * theta_dot[3];
            t54 = t48 - t32 * theta_dot[3];
            t55 = t49 + t33 * theta_dot[3];
            t56 = t50 + t5 * theta_dot[3];
            t57 = t51 - t7 * theta_dot[3];
            t58 = t52 + t9 * theta_dot[3];
            t59 = t54 + t35 * theta_dot[4];
            t60 = t55 - t36 * theta_dot[4];
            t61 = t53 - t37 * theta_dot[4];
            t62 = t56 - t11 * theta_dot[4];
            t63 = t57 + t13 * theta_dot[4];
            t64 = t58 - t15 * theta_dot[4];
            t65 = t59 - t38 * theta_dot[5];
            t66 = t60 + t39 * theta_dot[5];
            t67 = t61 + t40 * theta_dot[5];
            t68 = t62 + t16 * theta_dot[5];
            t69 = t63 - t17 * theta_dot[5];
            t70 = t64 + t18 * theta_dot[5];
            sg::Twist::new(
                t29 * theta_dot[0] * theta_dot[1]
                    - (t31 * theta_dot[0] + c2 * t45) * theta_dot[2]
                    - (t34 * t51 - t33 * t52 + t9 * t49) * theta_dot[3]
                    + (t37 * t57 - t36 * t58 + (t15 * t55 + t13 * t53)) * theta_dot[4]
                    - (t40 * t63 - t39 * t64 + (t18 * t60 + t17 * t61)) * theta_dot[5]
                    + (t43 * t69 - t42 * t70 + (t21 * t66 + t20 * t67)) * theta_dot[6],
                -(t28 * theta_dot[0] * theta_dot[1]
                    + (t30 * theta_dot[0] - c2 * t44) * theta_dot[2]
                    - (t32 * t52 - t34 * t50 + t9 * t48) * theta_dot[3]
                    + (t35 * t58 - t37 * t56 + (t11 * t53 + t15 * t54)) * theta_dot[4]
                    - (t38 * t64 - t40 * t62 + (t16 * t61 + t18 * t59)) * theta_dot[5]
                    + (t41 * t70 - t43 * t68 + (t19 * t67 + t21 * t65)) * theta_dot[6]),
                -((t31 * t46 - t30 * t47 + (t3 * t44 - t1 * t45)) * theta_dot[2]
                    - (t33 * t50 - t32 * t51 + (t7 * t48 - t5 * t49)) * theta_dot[3]
                    + (t36 * t56 - t35 * t57 + (t13 * t54 - t11 * t55)) * theta_dot[4]
                    - (t39 * t62 - t38 * t63 + (t17 * t59 - t16 * t60)) * theta_dot[5]
                    + (t42 * t68 - t41 * t69 + (t20 * t65 - t19 * t66)) * theta_dot[6]),
                -(c1 * theta_dot[0] * theta_dot[1]
                    - (c2 * t47 - t3 * theta_dot[0]) * theta_dot[2]
                    - (t9 * t51 + t7 * t52) * theta_dot[3]
                    + (t15 * t57 + t13 * t58) * theta_dot[4]
                    - (t18 * t63 + t17 * t64) * theta_dot[5]
                    + (t21 * t69 + t20 * t70) * theta_dot[6]),
                (t19 * t70 - t21 * t68) * theta_dot[6]
                    - (s1 * theta_dot[0] * theta_dot[1]
                        - (t1 * theta_dot[0] + c2 * t46) * theta_dot[2]
                        + (t5 * t52 - t9 * t50) * theta_dot[3]
                        - (t11 * t58 - t15 * t56) * theta_dot[4]
                        + (t16 * t64 - t18 * t62) * theta_dot[5]),
                -((t3 * t46 + t1 * t47) * theta_dot[2]
                    - (t7 * t50 + t5 * t51) * theta_dot[3]
                    + (t13 * t56 + t11 * t57) * theta_dot[4]
                    - (t17 * t62 + t16 * t63) * theta_dot[5]
                    + (t20 * t68 + t19 * t69) * theta_dot[6]),
            )
        }
        /// J̇^b θ̇, generated: 6 sin_cos, 241 multiplications, 145 additions.
        #[inline]
        fn body_acceleration_bias(
            &self,
            theta: &[f64; 7],
            theta_dot: &[f64; 7],
        ) -> sg::Twist<f64> {
            let [_, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c7 * 0.1;
            t1 = s7 * 0.1;
            t2 = c6 * c7;
            t3 = c6 * s7;
            t4 = s6 * c7;
            t5 = s6 * s7;
            t6 = s6 * 0.1;
            t7 = 0.4 + c6 * 0.1;
            t8 = s7 * t6;
            t9 = c7 * t6;
            t10 = c5 * t2 - s5 * s7;
            t11 = c5 * t3 + s5 * c7;
            t12 = c5 * s6;
            t13 = s5 * t2 + c5 * s7;
            t14 = s5 * t3 - c5 * c7;
            t15 = s5 * s6;
            t16 = c5 * t6;
            t17 = s5 * t6;
            t18 = t7 * t10 + t4 * t16;
            t19 = t7 * t11 + t5 * t16;
            t20 = t7 * t12 - c6 * t16;
            t21 = c4 * t10 - s4 * t4;
            t22 = c4 * t11 - s4 * t5;
            t23 = c4 * t12 + s4 * c6;
            t24 = s4 * t10 + c4 * t4;
            t25 = s4 * t11 + c4 * t5;
            t26 = s4 * t12 - c4 * c6;
            t27 = c4 * t16 + s4 * t7;
            t28 = 0.4 - (s4 * t16 - c4 * t7);
            t29 = t17 * t21 - t13 * t27;
            t30 = t17 * t22 - t14 * t27;
            t31 = t17 * t23 - t15 * t27;
            t32 = c3 * t21 - s3 * t13;
            t33 = c3 * t22 - s3 * t14;
            t34 = c3 * t23 - s3 * t15;
            t35 = s3 * t21 + c3 * t13;
            t36 = s3 * t22 + c3 * t14;
            t37 = s3 * t23 + c3 * t15;
            t38 = c3 * t27 - s3 * t17;
            t39 = s3 * t27 + c3 * t17;
            t40 = t28 * t32 + t24 * t38;
            t41 = t28 * t33 + t25 * t38;
            t42 = t28 * t34 + t26 * t38;
            t43 = s2 * t32 + c2 * t24;
            t44 = s2 * t33 + c2 * t25;
            t45 = s2 * t34 + c2 * t26;
            t46 = c2 * t38 + s2 * t28;
            t47 = t39 * (c2 * t32 - s2 * t24) - t35 * t46;
            t48 = t39 * (c2 * t33 - s2 * t25) - t36 * t46;
            t49 = t39 * (c2 * t34 - s2 * t26) - t37 * t46;
            t50 = t0 * theta_dot[5];
            t51 = t1 * theta_dot[5];
            t52 = s7 * theta_dot[5];
            t53 = c7 * theta_dot[5];
            t54 = t50 + t8 * theta_dot[4];
            t55 = t51 - t9 * theta_dot[4];
            t56 = t52 - t4 * theta_dot[4];
            t57 = t53 + t5 * theta_dot[4];
            t58 = theta_dot[6] + c6 * theta_dot[4];
            t59 = t20 * theta_dot[3];
            t60 = t54 + t18 * theta_dot[3];
            t61 = t55 + t19 * theta_dot[3];
            t62 = t56 + t13 * theta_dot[3];
            t63 = t57 - t14 * theta_dot[3];
            t64 = t58 + t15 * theta_dot[3];
            t65 = t60 - t29 * theta_dot[2];
            t66 = t61 - t30 * theta_dot[2];
            t67 = t59 - t31 * theta_dot[2];
            t68 = t62 - t24 * theta_dot[2];
            t69 = t63 + t25 * theta_dot[2];
            t70 = t64 - t26 * theta_dot[2];
            t71 = t65 + t40 * theta_dot[1];
            t72 = t66 + t41 * theta_dot[1];
            t73 = t67 + t42 * theta_dot[1];
            t74 = t68 + t35 * theta_dot[1];
            t75 = t69 - t36 * theta_dot[1];
            t76 = t70 + t37 * theta_dot[1];
            sg::Twist::new(
                theta_dot[0] * (t44 * t73 - t45 * t72 + (t48 * t76 + t49 * t75))
                    - (theta_dot[5] * (t1 * theta_dot[6])
                        - theta_dot[4] * (c6 * t51 + t9 * theta_dot[6])
                        - theta_dot[3] * (t15 * t55 - (t19 * t58 + t20 * t57))
                        - theta_dot[2]
                            * (t25 * t59 - t26 * t61 + (t30 * t64 + t31 * t63))
                        + theta_dot[1]
                            * (t36 * t67 - t37 * t66 + (t41 * t70 + t42 * t69))),
                -(theta_dot[5] * (t0 * theta_dot[6])
                    - theta_dot[4] * (c6 * t50 - t8 * theta_dot[6])
                    - theta_dot[3] * (t15 * t54 + (t20 * t56 - t18 * t58))
                    + theta_dot[2] * (t26 * t60 - t24 * t59 + (t31 * t62 - t29 * t64))
                    - theta_dot[1] * (t37 * t65 - t35 * t67 + (t42 * t68 - t40 * t70))
                    + theta_dot[0] * (t45 * t71 - t43 * t73 + (t49 * t74 - t47 * t76))),
                theta_dot[4] * (t4 * t51 - t5 * t50 + (t8 * t53 - t9 * t52))
                    - theta_dot[3] * (t13 * t55 - t14 * t54 - (t18 * t57 + t19 * t56))
                    + theta_dot[2] * (t24 * t61 - t25 * t60 - (t29 * t63 + t30 * t62))
                    - theta_dot[1] * (t35 * t66 - t36 * t65 - (t40 * t69 + t41 * t68))
                    + theta_dot[0] * (t43 * t72 - t44 * t71 - (t47 * t75 + t48 * t74)),
                theta_dot[5] * (c7 * theta_dot[6])
                    + theta_dot[4] * (t5 * theta_dot[6] - c6 * t53)
                    - theta_dot[3] * (t14 * t58 + t15 * t57)
                    + theta_dot[2] * (t25 * t64 + t26 * t63)
                    - theta_dot[1] * (t36 * t70 + t37 * t69)
                    + theta_dot[0] * (t44 * t76 + t45 * t75),
                -(theta_dot[5] * (s7 * theta_dot[6])
                    - theta_dot[4] * (c6 * t52 + t4 * theta_dot[6])
                    - theta_dot[3] * (t15 * t56 - t13 * t58)
                    + theta_dot[2] * (t26 * t62 - t24 * t64)
                    - theta_dot[1] * (t37 * t68 - t35 * t70)
                    + theta_dot[0] * (t45 * t74 - t43 * t76)),
                -(theta_dot[4] * (t4 * t53 + t5 * t52)
                    - theta_dot[3] * (t13 * t57 + t14 * t56)
                    + theta_dot[2] * (t24 * t63 + t25 * t62)
                    - theta_dot[1] * (t35 * t69 + t36 * t68)
                    + theta_dot[0] * (t43 * t75 + t44 * t74)),
            )
        }
        /// ∂J^s/∂θ_k for every k, generated: 6 sin_cos, 306 multiplications, 175 additions.
        #[inline]
        fn spatial_jacobian_hessian(
            &self,
            theta: &[f64; 7],
        ) -> [sg::SMatrix<f64, 6, 7>; 7] {
            let [th1, th2, th3, th4, th5, th6, _] = *theta;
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
            t4 = c3 * t0 - s1 * s3;
            t5 = s3 * t0 + s1 * c3;
            t6 = c3 * t2 + c1 * s3;
            t7 = s3 * t2 - c1 * c3;
            t8 = s2 * c3;
            t9 = s2 * s3;
            t10 = c4 * t4 - s4 * t1;
            t11 = s4 * t4 + c4 * t1;
            t12 = c4 * t6 - s4 * t3;
            t13 = s4 * t6 + c4 * t3;
            t14 = c4 * t8 + c2 * s4;
            t15 = s4 * t8 - c2 * c4;
            t16 = s5 * t10 + c5 * t5;
            t17 = s5 * t12 + c5 * t7;
            t18 = s5 * t14 + c5 * t9;
            t19 = s6 * (c5 * t10 - s5 * t5) + c6 * t11;
            t20 = s6 * (c5 * t12 - s5 * t7) + c6 * t13;
            t21 = s6 * (c5 * t14 - s5 * t9) + c6 * t15;
            t22 = t1 * 0.4;
            t23 = t3 * 0.4;
            t24 = 0.3 + c2 * 0.4;
            t25 = t22 + t11 * 0.4;
            t26 = t23 + t13 * 0.4;
            t27 = t24 - t15 * 0.4;
            t28 = c1 * 0.3;
            t29 = s1 * 0.3;
            t30 = t3 * 0.3;
            t31 = t1 * 0.3;
            t32 = t9 * t23 + t7 * t24;
            t33 = t5 * t24 + t9 * t22;
            t34 = t7 * t22 - t5 * t23;
            t35 = t15 * t23 + t13 * t24;
            t36 = t11 * t24 + t15 * t22;
            t37 = t13 * t22 - t11 * t23;
            t38 = t18 * t26 + t17 * t27;
            t39 = t16 * t27 + t18 * t25;
            t40 = t17 * t25 - t16 * t26;
            t41 = t21 * t26 + t20 * t27;
            t42 = t19 * t27 + t21 * t25;
            t43 = t20 * t25 - t19 * t26;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t29, -t28, 0.0, -c1, -s1, 0.0],
                        [-t31, -t30, 0.0, -t3, t1, 0.0],
                        [t33, t32, 0.0, t7, -t5, 0.0],
                        [-t36, -t35, 0.0, -t13, t11, 0.0],
                        [t39, t38, 0.0, t17, -t16, 0.0],
                        [-t42, -t41, 0.0, -t20, t19, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            -(c2 * t29),
                            c2 * t28,
                            -(s1 * t31 - c1 * t30 + (t3 * t28 - t1 * t29)),
                            t0,
                            t2,
                            -(s1 * t3 + c1 * t1),
                        ],
                        [
                            -(c1 * t34 + t9 * t29),
                            t9 * t28 - s1 * t34,
                            s1 * t33 - c1 * t32 + (t7 * t28 - t5 * t29),
                            c1 * t9,
                            s1 * t9,
                            s1 * t7 + c1 * t5,
                        ],
                        [
                            c1 * t37 + t15 * t29,
                            s1 * t37 - t15 * t28,
                            -(s1 * t36 - c1 * t35 + (t13 * t28 - t11 * t29)),
                            -(c1 * t15),
                            -(s1 * t15),
                            -(s1 * t13 + c1 * t11),
                        ],
                        [
                            -(c1 * t40 + t18 * t29),
                            t18 * t28 - s1 * t40,
                            s1 * t39 - c1 * t38 + (t17 * t28 - t16 * t29),
                            c1 * t18,
                            s1 * t18,
                            s1 * t17 + c1 * t16,
                        ],
                        [
                            c1 * t43 + t21 * t29,
                            s1 * t43 - t21 * t28,
                            -(s1 * t42 - c1 * t41 + (t20 * t28 - t19 * t29)),
                            -(c1 * t21),
                            -(s1 * t21),
                            -(s1 * t20 + c1 * t19),
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t9 * t31 - (t3 * t34 - c2 * t33),
                            c2 * t32 + t1 * t34 + t9 * t30,
                            t7 * t30 + t5 * t31 - (t1 * t33 + t3 * t32),
                            t3 * t9 + c2 * t7,
                            -(c2 * t5 + t1 * t9),
                            t3 * t5 - t1 * t7,
                        ],
                        [
                            t3 * t37 - c2 * t36 - t15 * t31,
                            -(c2 * t35 + t1 * t37 + t15 * t30),
                            t1 * t36 + t3 * t35 - (t13 * t30 + t11 * t31),
                            -(t3 * t15 + c2 * t13),
                            c2 * t11 + t1 * t15,
                            t1 * t13 - t3 * t11,
                        ],
                        [
                            t18 * t31 - (t3 * t40 - c2 * t39),
                            c2 * t38 + t1 * t40 + t18 * t30,
                            t17 * t30 + t16 * t31 - (t1 * t39 + t3 * t38),
                            t3 * t18 + c2 * t17,
                            -(c2 * t16 + t1 * t18),
                            t3 * t16 - t1 * t17,
                        ],
                        [
                            t3 * t43 - c2 * t42 - t21 * t31,
                            -(c2 * t41 + t1 * t43 + t21 * t30),
                            t1 * t42 + t3 * t41 - (t20 * t30 + t19 * t31),
                            -(t3 * t21 + c2 * t20),
                            c2 * t19 + t1 * t21,
                            t1 * t20 - t3 * t19,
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
                            t15 * t33 + t13 * t34 - (t7 * t37 + t9 * t36),
                            -(t9 * t35 - t5 * t37 + (t11 * t34 - t15 * t32)),
                            t13 * t32 + t11 * t33 - (t5 * t36 + t7 * t35),
                            t7 * t15 - t9 * t13,
                            t9 * t11 - t5 * t15,
                            t7 * t11 - t5 * t13,
                        ],
                        [
                            t7 * t40 + t9 * t39 - (t18 * t33 + t17 * t34),
                            t9 * t38 - t5 * t40 + (t16 * t34 - t18 * t32),
                            t5 * t39 + t7 * t38 - (t17 * t32 + t16 * t33),
                            t9 * t17 - t7 * t18,
                            t5 * t18 - t9 * t16,
                            t5 * t17 - t7 * t16,
                        ],
                        [
                            t21 * t33 + t20 * t34 - (t7 * t43 + t9 * t42),
                            -(t9 * t41 - t5 * t43 + (t19 * t34 - t21 * t32)),
                            t20 * t32 + t19 * t33 - (t5 * t42 + t7 * t41),
                            t7 * t21 - t9 * t20,
                            t9 * t19 - t5 * t21,
                            t7 * t19 - t5 * t20,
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
                            t18 * t36 + t17 * t37 - (t13 * t40 + t15 * t39),
                            -(t15 * t38 - t11 * t40 + (t16 * t37 - t18 * t35)),
                            t17 * t35 + t16 * t36 - (t11 * t39 + t13 * t38),
                            t13 * t18 - t15 * t17,
                            t15 * t16 - t11 * t18,
                            t13 * t16 - t11 * t17,
                        ],
                        [
                            t13 * t43 + t15 * t42 - (t21 * t36 + t20 * t37),
                            t15 * t41 - t11 * t43 + (t19 * t37 - t21 * t35),
                            t11 * t42 + t13 * t41 - (t20 * t35 + t19 * t36),
                            t15 * t20 - t13 * t21,
                            t11 * t21 - t15 * t19,
                            t11 * t20 - t13 * t19,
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
                        [
                            t21 * t39 + t20 * t40 - (t17 * t43 + t18 * t42),
                            -(t18 * t41 - t16 * t43 + (t19 * t40 - t21 * t38)),
                            t20 * t38 + t19 * t39 - (t16 * t42 + t17 * t41),
                            t17 * t21 - t18 * t20,
                            t18 * t19 - t16 * t21,
                            t17 * t19 - t16 * t20,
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
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
        /// ∂J^b/∂θ_k for every k, generated: 6 sin_cos, 320 multiplications, 181 additions.
        #[inline]
        fn body_jacobian_hessian(
            &self,
            theta: &[f64; 7],
        ) -> [sg::SMatrix<f64, 6, 7>; 7] {
            let [_, th2, th3, th4, th5, th6, th7] = *theta;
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
                s7,
                c7,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            (s7, c7) = sg::Real::sin_cos_of(th7);
            t0 = c7 * 0.1;
            t1 = s7 * 0.1;
            t2 = c6 * c7;
            t3 = c6 * s7;
            t4 = s6 * c7;
            t5 = s6 * s7;
            t6 = s6 * 0.1;
            t7 = 0.4 + c6 * 0.1;
            t8 = s7 * t6;
            t9 = c7 * t6;
            t10 = c5 * t2 - s5 * s7;
            t11 = c5 * t3 + s5 * c7;
            t12 = c5 * s6;
            t13 = s5 * t2 + c5 * s7;
            t14 = s5 * t3 - c5 * c7;
            t15 = s5 * s6;
            t16 = c5 * t6;
            t17 = s5 * t6;
            t18 = t7 * t10 + t4 * t16;
            t19 = t7 * t11 + t5 * t16;
            t20 = t7 * t12 - c6 * t16;
            t21 = c4 * t10 - s4 * t4;
            t22 = c4 * t11 - s4 * t5;
            t23 = c4 * t12 + s4 * c6;
            t24 = s4 * t10 + c4 * t4;
            t25 = s4 * t11 + c4 * t5;
            t26 = s4 * t12 - c4 * c6;
            t27 = c4 * t16 + s4 * t7;
            t28 = 0.4 - (s4 * t16 - c4 * t7);
            t29 = t17 * t21 - t13 * t27;
            t30 = t17 * t22 - t14 * t27;
            t31 = t17 * t23 - t15 * t27;
            t32 = c3 * t21 - s3 * t13;
            t33 = c3 * t22 - s3 * t14;
            t34 = c3 * t23 - s3 * t15;
            t35 = s3 * t21 + c3 * t13;
            t36 = s3 * t22 + c3 * t14;
            t37 = s3 * t23 + c3 * t15;
            t38 = c3 * t27 - s3 * t17;
            t39 = s3 * t27 + c3 * t17;
            t40 = t28 * t32 + t24 * t38;
            t41 = t28 * t33 + t25 * t38;
            t42 = t28 * t34 + t26 * t38;
            t43 = s2 * t32 + c2 * t24;
            t44 = s2 * t33 + c2 * t25;
            t45 = s2 * t34 + c2 * t26;
            t46 = c2 * t38 + s2 * t28;
            t47 = t39 * (c2 * t32 - s2 * t24) - t35 * t46;
            t48 = t39 * (c2 * t33 - s2 * t25) - t36 * t46;
            t49 = t39 * (c2 * t34 - s2 * t26) - t37 * t46;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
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
                            t42 * t44 - t41 * t45 + (t37 * t48 - t36 * t49),
                            -(t40 * t45 - t42 * t43 + (t35 * t49 - t37 * t47)),
                            t41 * t43 - t40 * t44 + (t36 * t47 - t35 * t48),
                            t37 * t44 - t36 * t45,
                            t37 * t43 - t35 * t45,
                            t36 * t43 - t35 * t44,
                        ],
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
                            -(t31 * t44 - t30 * t45 + (t26 * t48 - t25 * t49)),
                            t29 * t45 - t31 * t43 + (t24 * t49 - t26 * t47),
                            -(t30 * t43 - t29 * t44 + (t25 * t47 - t24 * t48)),
                            t25 * t45 - t26 * t44,
                            t24 * t45 - t26 * t43,
                            t24 * t44 - t25 * t43,
                        ],
                        [
                            t31 * t36 - t30 * t37 + (t26 * t41 - t25 * t42),
                            -(t29 * t37 - t31 * t35 + (t24 * t42 - t26 * t40)),
                            t30 * t35 - t29 * t36 + (t25 * t40 - t24 * t41),
                            t26 * t36 - t25 * t37,
                            t26 * t35 - t24 * t37,
                            t25 * t35 - t24 * t36,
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
                            t20 * t44 - t19 * t45 + (t15 * t48 - t14 * t49),
                            -(t18 * t45 - t20 * t43 + (t13 * t49 - t15 * t47)),
                            t19 * t43 - t18 * t44 + (t14 * t47 - t13 * t48),
                            t15 * t44 - t14 * t45,
                            t15 * t43 - t13 * t45,
                            t14 * t43 - t13 * t44,
                        ],
                        [
                            -(t20 * t36 - t19 * t37 + (t15 * t41 - t14 * t42)),
                            t18 * t37 - t20 * t35 + (t13 * t42 - t15 * t40),
                            -(t19 * t35 - t18 * t36 + (t14 * t40 - t13 * t41)),
                            t14 * t37 - t15 * t36,
                            t13 * t37 - t15 * t35,
                            t13 * t36 - t14 * t35,
                        ],
                        [
                            t20 * t25 - t19 * t26 + (t15 * t30 - t14 * t31),
                            -(t18 * t26 - t20 * t24 + (t13 * t31 - t15 * t29)),
                            t19 * t24 - t18 * t25 + (t14 * t29 - t13 * t30),
                            t15 * t25 - t14 * t26,
                            t15 * t24 - t13 * t26,
                            t14 * t24 - t13 * t25,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t9 * t45 + (c6 * t48 + t5 * t49),
                            t4 * t49 + c6 * t47 - t8 * t45,
                            -(t9 * t43 + t8 * t44 + (t5 * t47 - t4 * t48)),
                            c6 * t44 + t5 * t45,
                            t4 * t45 + c6 * t43,
                            t4 * t44 - t5 * t43,
                        ],
                        [
                            -(t9 * t37 + (c6 * t41 + t5 * t42)),
                            t8 * t37 - (t4 * t42 + c6 * t40),
                            t9 * t35 + t8 * t36 + (t5 * t40 - t4 * t41),
                            -(c6 * t36 + t5 * t37),
                            -(t4 * t37 + c6 * t35),
                            t5 * t35 - t4 * t36,
                        ],
                        [
                            t9 * t26 + (c6 * t30 + t5 * t31),
                            t4 * t31 + c6 * t29 - t8 * t26,
                            -(t9 * t24 + t8 * t25 + (t5 * t29 - t4 * t30)),
                            c6 * t25 + t5 * t26,
                            t4 * t26 + c6 * t24,
                            t4 * t25 - t5 * t24,
                        ],
                        [
                            -(t9 * t15 + (c6 * t19 + t5 * t20)),
                            t8 * t15 - (t4 * t20 + c6 * t18),
                            t9 * t13 + t8 * t14 + (t5 * t18 - t4 * t19),
                            -(c6 * t14 + t5 * t15),
                            -(t4 * t15 + c6 * t13),
                            t5 * t13 - t4 * t14,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            c7 * t49 - t1 * t45,
                            -(t0 * t45 + s7 * t49),
                            t1 * t43 - t0 * t44 - (c7 * t47 + s7 * t48),
                            c7 * t45,
                            -(s7 * t45),
                            -(c7 * t43 + s7 * t44),
                        ],
                        [
                            t1 * t37 - c7 * t42,
                            t0 * t37 + s7 * t42,
                            c7 * t40 + s7 * t41 - (t1 * t35 - t0 * t36),
                            -(c7 * t37),
                            s7 * t37,
                            c7 * t35 + s7 * t36,
                        ],
                        [
                            c7 * t31 - t1 * t26,
                            -(t0 * t26 + s7 * t31),
                            t1 * t24 - t0 * t25 - (c7 * t29 + s7 * t30),
                            c7 * t26,
                            -(s7 * t26),
                            -(c7 * t24 + s7 * t25),
                        ],
                        [
                            t1 * t15 - c7 * t20,
                            t0 * t15 + s7 * t20,
                            c7 * t18 + s7 * t19 - (t1 * t13 - t0 * t14),
                            -(c7 * t15),
                            s7 * t15,
                            c7 * t13 + s7 * t14,
                        ],
                        [
                            c6 * t1,
                            c6 * t0,
                            t1 * t4 - t0 * t5 + (c7 * t8 - s7 * t9),
                            -t2,
                            t3,
                            -(c7 * t4 + s7 * t5),
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [t48, t47, 0.0, t44, t43, 0.0],
                        [-t41, -t40, 0.0, -t36, -t35, 0.0],
                        [t30, t29, 0.0, t25, t24, 0.0],
                        [-t19, -t18, 0.0, -t14, -t13, 0.0],
                        [t9, -t8, 0.0, t5, t4, 0.0],
                        [-t1, -t0, 0.0, c7, -s7, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
    }
    /// Closed-form inverse kinematics generated by screwgen.
    ///
    /// - Class with joint 3 (`turn`) held: a spherical wrist (axes 4, 5, 6 meet) after intersecting axes 1 and 2, revolute joint 3; up to 8 solutions.
    /// - Classified at compile time (parallel and intersecting within 1e-8).
    /// - The class constants computed at compile time as functions of the held value (literals, and a + b cos θ + c sin θ of the held angle, or a + b θ of a held slide, where they move with it), then solved by the class's straight-line kernel.
    /// - Singular where:
    ///   - wrist: axes 4 and 6 aligned, θ5 = 0.000000 or 3.141593
    ///   - elbow: the wrist centre, axis 3 and the shoulder point in one plane (arm stretched or folded), θ3 = 0.000000 or 3.141593
    ///   - shoulder: the wrist centre on axis 1
    ///
    /// Joints are numbered in the 6-joint chain left by the held one; the values are those at the held joint = 0.
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::AnalyticIk<7> for Arm {
        #[inline]
        fn analytic_ik(
            &self,
            target: &sg::Se3<f64>,
            free: &[f64],
        ) -> sg::IkSolutions<f64, 7> {
            ::core::assert!(free.len() == 1, "one value for the free joint");
            #[allow(unused_variables)]
            let (held_sin, held_cos) = sg::Real::sin_cos_of(free[0]);
            let constants = sg::SphericalWristConstants {
                axes: [
                    sg::Vector3::new(0.0, 0.0, 1.0),
                    sg::Vector3::new(0.0, 1.0, 0.0),
                    sg::Vector3::new(-held_sin, held_cos, 0.0),
                    sg::Vector3::new(0.0, 0.0, 1.0),
                    sg::Vector3::new(-held_sin, held_cos, 0.0),
                    sg::Vector3::new(0.0, 0.0, 1.0),
                ],
                revolute3: true,
                tool_wrist_point: sg::Vector3::new(0.0, 0.0, -0.09999999999999987),
                shoulder_point: sg::Vector3::new(0.0, 0.0, 0.3),
                shoulder: ::core::option::Option::None,
                elbow: sg::ElbowConstants::Revolute {
                    distance: sg::DistanceConstants {
                        length: 0.40000000000000013,
                        radii: 0.16000000000000003,
                        squares: 0.32000000000000006,
                        centre: 3.141592653589793,
                        centre_sin: 0.0,
                        centre_cos: -1.0,
                    },
                    moved: sg::Turned {
                        fixed: sg::Vector3::new(0.0, 0.0, 0.39999999999999997),
                        cosine: sg::Vector3::new(0.0, 0.0, 0.40000000000000013),
                        sine: sg::Vector3::new(
                            0.40000000000000013 * held_cos,
                            0.40000000000000013 * held_sin,
                            0.0,
                        ),
                    },
                },
                tool_last_axis: sg::Vector3::new(0.0, 0.0, 1.0),
                wrist: sg::HeightConstants {
                    cosine: 1.0,
                    sine: 0.0,
                    fixed: 0.0,
                    length: 1.0,
                    amplitude: 1.0,
                    centre: 0.0,
                },
                fifth_last: sg::Turned {
                    fixed: sg::Vector3::new(0.0, 0.0, 0.0),
                    cosine: sg::Vector3::new(0.0, 0.0, 0.0),
                    sine: sg::Vector3::new(held_cos, held_sin, 0.0),
                },
                symmetric: true,
                tool_back_fourth: sg::Turned {
                    fixed: sg::Vector3::new(0.0, 0.0, 0.0),
                    cosine: sg::Vector3::new(0.0, 0.0, 0.0),
                    sine: sg::Vector3::new(-1.0, 0.0, 0.0),
                },
            };
            constants
                .solve_holding(
                    target,
                    ::core::option::Option::Some(sg::HeldJoint::new(2, free[0], true)),
                )
        }
    }
};
