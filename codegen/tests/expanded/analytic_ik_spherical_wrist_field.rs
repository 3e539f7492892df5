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
                        sg::Vector3::new(0.0, 0.0, self.d1),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.0, self.d1),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(1.0, 0.0, 0.0),
                        sg::Vector3::new(0.0, 0.0, 0.7),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.45, 0.7),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.45, 0.7),
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.0, 0.45, 0.7),
                    ),
                ],
                sg::Se3::from_parts(
                    sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
                    sg::Vector3::new(0.0, 0.55, 0.7),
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
                    p_d1,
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
                    t22,
                );
                p_d1 = sg::convert::<f64, T>(self.d1);
                k0 = sg::convert::<f64, T>(-0.7);
                k1 = sg::convert::<f64, T>(0.45);
                k2 = sg::convert::<f64, T>(0.1);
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
                t4 = s3.lane_neg_mul_add(t1, s1 * c3);
                t5 = c3.lane_mul_add(t1, s1 * s3);
                t6 = s3.lane_mul_add(t3, c1 * c3);
                t7 = c3.lane_neg_mul_add(t3, c1 * s3);
                t8 = c2 * s3;
                t9 = c2 * c3;
                t10 = s4.lane_neg_mul_add(t5, c4 * t0);
                t11 = c4.lane_mul_add(t5, s4 * t0);
                t12 = s4.lane_mul_add(t7, c4 * t2);
                t13 = c4.lane_neg_mul_add(t7, s4 * t2);
                t14 = s4.lane_mul_add(t9, s2 * c4);
                t15 = c4.lane_neg_mul_add(t9, s2 * s4);
                t16 = s5.lane_neg_mul_add(t4, c5 * t10);
                t17 = c5.lane_mul_add(t4, s5 * t10);
                t18 = s5.lane_mul_add(t6, c5 * t12);
                t19 = c5.lane_neg_mul_add(t6, s5 * t12);
                t20 = s5.lane_neg_mul_add(t8, c5 * t14);
                t21 = c5.lane_mul_add(t8, s5 * t14);
                t22 = p_d1 + k0;
                sg::LanePose {
                    rotation: sg::Matrix3::new(
                        s6.lane_neg_mul_add(t11, c6 * t16),
                        -t17,
                        c6.lane_mul_add(t11, s6 * t16),
                        s6.lane_neg_mul_add(t13, c6 * t18),
                        -t19,
                        c6.lane_mul_add(t13, s6 * t18),
                        s6 * t15 - c6 * t20,
                        t21,
                        -c6.lane_mul_add(t15, s6 * t20),
                    ),
                    translation: sg::Vector3::new(
                        -t17.lane_mul_add(k2, t4.lane_mul_add(k1, t1 * t22)),
                        -t19.lane_mul_add(k2, t6.lane_neg_mul_add(k1, t3 * t22)),
                        t21.lane_mul_add(k2, t8.lane_mul_add(k1, c2.lane_neg_mul_add(t22, p_d1))),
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
                    p_d1,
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
                p_d1 = sg::convert::<f64, T>(self.d1);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(-0.7);
                k1 = sg::convert::<f64, T>(0.45);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                t0 = c1 * c2;
                t1 = c1 * s2;
                t2 = s1 * c2;
                t3 = s1 * s2;
                t4 = s3.lane_neg_mul_add(t1, s1 * c3);
                t5 = c3.lane_mul_add(t1, s1 * s3);
                t6 = s3.lane_mul_add(t3, c1 * c3);
                t7 = c3.lane_neg_mul_add(t3, c1 * s3);
                t8 = c2 * s3;
                t9 = c2 * c3;
                t10 = c4.lane_mul_add(t5, s4 * t0);
                t11 = c4.lane_neg_mul_add(t7, s4 * t2);
                t12 = c4.lane_neg_mul_add(t9, s2 * s4);
                t13 = c5.lane_mul_add(t4, s5 * s4.lane_neg_mul_add(t5, c4 * t0));
                t14 = c5.lane_neg_mul_add(t6, s5 * s4.lane_mul_add(t7, c4 * t2));
                t15 = c5.lane_mul_add(t8, s5 * s4.lane_mul_add(t9, s2 * c4));
                t16 = p_d1 + k0;
                t17 = t1 * t16;
                t18 = t3 * t16;
                t19 = c2.lane_neg_mul_add(t16, p_d1);
                t20 = t4.lane_mul_add(k1, t17);
                t21 = t6.lane_neg_mul_add(k1, t18);
                t22 = t8.lane_mul_add(k1, t19);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [zero, zero, zero, zero, zero, one],
                        [-(p_d1 * c1), -(p_d1 * s1), zero, -s1, c1, zero],
                        [
                            t2.lane_neg_mul_add(t19, s2 * t18),
                            s2.lane_neg_mul_add(t17, t0 * t19),
                            t0 * t18 - t2 * t17,
                            t0,
                            t2,
                            -s2,
                        ],
                        [
                            -t6.lane_mul_add(t19, t8 * t18),
                            t8 * t17 - t4 * t19,
                            -t4.lane_mul_add(t18, t6 * t17),
                            -t4,
                            t6,
                            t8,
                        ],
                        [
                            t11.lane_neg_mul_add(t22, t12 * t21),
                            t12.lane_neg_mul_add(t20, t10 * t22),
                            t10 * t21 - t11 * t20,
                            t10,
                            t11,
                            -t12,
                        ],
                        [
                            t14 * t22 - t15 * t21,
                            t15 * t20 - t13 * t22,
                            t13.lane_neg_mul_add(t21, t14 * t20),
                            -t13,
                            -t14,
                            t15,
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
                    p_d1,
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
                p_d1 = sg::convert::<f64, T>(self.d1);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(-0.7);
                k1 = sg::convert::<f64, T>(0.45);
                k2 = sg::convert::<f64, T>(0.1);
                k3 = sg::convert::<f64, T>(-0.1);
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                (s4, c4) = th4.simd_sin_cos_of();
                (s5, c5) = th5.simd_sin_cos_of();
                (s6, c6) = th6.simd_sin_cos_of();
                t0 = p_d1 + k0;
                t1 = c5 * c6;
                t2 = c5 * s6;
                t3 = s5 * c6;
                t4 = s5 * s6;
                t5 = s4.lane_neg_mul_add(s6, c4 * t1);
                t6 = c4 * s5;
                t7 = s4.lane_mul_add(c6, c4 * t2);
                t8 = c4.lane_mul_add(s6, s4 * t1);
                t9 = s4 * s5;
                t10 = c4.lane_neg_mul_add(c6, s4 * t2);
                t11 = s3.lane_mul_add(t8, c3 * t3);
                t12 = s3.lane_neg_mul_add(t9, c3 * c5);
                t13 = s3.lane_mul_add(t10, c3 * t4);
                t14 = c3.lane_neg_mul_add(t8, s3 * t3);
                t15 = c3.lane_mul_add(t9, s3 * c5);
                t16 = c3.lane_neg_mul_add(t10, s3 * t4);
                t17 = c2.lane_neg_mul_add(t14, s2 * t5);
                t18 = c2.lane_mul_add(t15, s2 * t6);
                t19 = c2.lane_neg_mul_add(t16, s2 * t7);
                t20 = k1 * t3;
                t21 = k1 * t4;
                t22 = c5.lane_neg_mul_add(k1, k3);
                t23 = t0.lane_neg_mul_add(t14, t20);
                t24 = t0.lane_mul_add(t15, t22);
                t25 = t0.lane_neg_mul_add(t16, t21);
                t26 = p_d1.lane_neg_mul_add(t17, t23);
                t27 = p_d1.lane_neg_mul_add(t18, t24);
                t28 = p_d1.lane_neg_mul_add(t19, t25);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t18 * t28 - t19 * t27,
                            t19.lane_neg_mul_add(t26, t17 * t28),
                            t17 * t27 - t18 * t26,
                            -t17,
                            t18,
                            -t19,
                        ],
                        [
                            t12.lane_mul_add(t25, t13 * t24),
                            t13 * t23 - t11 * t25,
                            -t11.lane_mul_add(t24, t12 * t23),
                            t11,
                            t12,
                            t13,
                        ],
                        [
                            t6.lane_neg_mul_add(t21, t7 * t22),
                            t7 * t20 - t5 * t21,
                            t5.lane_neg_mul_add(t22, t6 * t20),
                            t5,
                            -t6,
                            t7,
                        ],
                        [
                            c5.lane_mul_add(t21, t4 * t22),
                            t4 * t20 - t3 * t21,
                            -t3.lane_mul_add(t22, c5 * t20),
                            t3,
                            c5,
                            t4,
                        ],
                        [-(c6 * k2), zero, -(s6 * k2), -s6, zero, c6],
                        [zero, zero, zero, zero, one, zero],
                    ]),
                )
            }
        }
    }
    /// Generated by screwgen from a 6-joint product-of-exponentials chain.
    ///
    /// Operation counts:
    /// - forward_kinematics: 6 sin_cos, 59 multiplications, 30 additions
    /// - spatial_jacobian: 5 sin_cos, 64 multiplications, 30 additions
    /// - body_jacobian: 5 sin_cos, 67 multiplications, 33 additions
    /// - kinematics: 6 sin_cos, 152 multiplications, 70 additions
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Chain<6> for Arm {
        type Scalar = f64;
        /// g_e(θ), generated: 6 sin_cos, 59 multiplications, 30 additions.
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
                t22,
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = c4 * t0 - s4 * t5;
            t11 = s4 * t0 + c4 * t5;
            t12 = c4 * t2 + s4 * t7;
            t13 = s4 * t2 - c4 * t7;
            t14 = s2 * c4 + s4 * t9;
            t15 = s2 * s4 - c4 * t9;
            t16 = c5 * t10 - s5 * t4;
            t17 = s5 * t10 + c5 * t4;
            t18 = c5 * t12 + s5 * t6;
            t19 = s5 * t12 - c5 * t6;
            t20 = c5 * t14 - s5 * t8;
            t21 = s5 * t14 + c5 * t8;
            t22 = self.d1 - 0.7;
            sg::Se3::from_parts(
                sg::Matrix3::new(
                    c6 * t16 - s6 * t11,
                    -t17,
                    s6 * t16 + c6 * t11,
                    c6 * t18 - s6 * t13,
                    -t19,
                    s6 * t18 + c6 * t13,
                    s6 * t15 - c6 * t20,
                    t21,
                    -(s6 * t20 + c6 * t15),
                ),
                sg::Vector3::new(
                    -(t1 * t22 + t4 * 0.45 + t17 * 0.1),
                    -(t3 * t22 - t6 * 0.45 + t19 * 0.1),
                    self.d1 - c2 * t22 + t8 * 0.45 + t21 * 0.1,
                ),
            )
        }
        /// J^s(θ), generated: 5 sin_cos, 64 multiplications, 30 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = s4 * t0 + c4 * t5;
            t11 = s4 * t2 - c4 * t7;
            t12 = s2 * s4 - c4 * t9;
            t13 = s5 * (c4 * t0 - s4 * t5) + c5 * t4;
            t14 = s5 * (c4 * t2 + s4 * t7) - c5 * t6;
            t15 = s5 * (s2 * c4 + s4 * t9) + c5 * t8;
            t16 = self.d1 - 0.7;
            t17 = t1 * t16;
            t18 = t3 * t16;
            t19 = self.d1 - c2 * t16;
            t20 = t17 + t4 * 0.45;
            t21 = t18 - t6 * 0.45;
            t22 = t19 + t8 * 0.45;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    [-(self.d1 * c1), -(self.d1 * s1), 0.0, -s1, c1, 0.0],
                    [
                        s2 * t18 - t2 * t19,
                        t0 * t19 - s2 * t17,
                        t0 * t18 - t2 * t17,
                        t0,
                        t2,
                        -s2,
                    ],
                    [
                        -(t8 * t18 + t6 * t19),
                        t8 * t17 - t4 * t19,
                        -(t6 * t17 + t4 * t18),
                        -t4,
                        t6,
                        t8,
                    ],
                    [
                        t12 * t21 - t11 * t22,
                        t10 * t22 - t12 * t20,
                        t10 * t21 - t11 * t20,
                        t10,
                        t11,
                        -t12,
                    ],
                    [
                        t14 * t22 - t15 * t21,
                        t15 * t20 - t13 * t22,
                        t14 * t20 - t13 * t21,
                        -t13,
                        -t14,
                        t15,
                    ],
                ]),
            )
        }
        /// J^b(θ), generated: 5 sin_cos, 67 multiplications, 33 additions.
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
                t23,
                t24,
                t25,
                t26,
                t27,
                t28,
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            (s4, c4) = sg::Real::sin_cos_of(th4);
            (s5, c5) = sg::Real::sin_cos_of(th5);
            (s6, c6) = sg::Real::sin_cos_of(th6);
            t0 = self.d1 - 0.7;
            t1 = c5 * c6;
            t2 = c5 * s6;
            t3 = s5 * c6;
            t4 = s5 * s6;
            t5 = c4 * t1 - s4 * s6;
            t6 = c4 * s5;
            t7 = c4 * t2 + s4 * c6;
            t8 = s4 * t1 + c4 * s6;
            t9 = s4 * s5;
            t10 = s4 * t2 - c4 * c6;
            t11 = c3 * t3 + s3 * t8;
            t12 = c3 * c5 - s3 * t9;
            t13 = c3 * t4 + s3 * t10;
            t14 = s3 * t3 - c3 * t8;
            t15 = s3 * c5 + c3 * t9;
            t16 = s3 * t4 - c3 * t10;
            t17 = s2 * t5 - c2 * t14;
            t18 = s2 * t6 + c2 * t15;
            t19 = s2 * t7 - c2 * t16;
            t20 = 0.45 * t3;
            t21 = 0.45 * t4;
            t22 = -0.1 - c5 * 0.45;
            t23 = t20 - t0 * t14;
            t24 = t22 + t0 * t15;
            t25 = t21 - t0 * t16;
            t26 = t23 - self.d1 * t17;
            t27 = t24 - self.d1 * t18;
            t28 = t25 - self.d1 * t19;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t18 * t28 - t19 * t27,
                        t17 * t28 - t19 * t26,
                        t17 * t27 - t18 * t26,
                        -t17,
                        t18,
                        -t19,
                    ],
                    [
                        t13 * t24 + t12 * t25,
                        t13 * t23 - t11 * t25,
                        -(t12 * t23 + t11 * t24),
                        t11,
                        t12,
                        t13,
                    ],
                    [
                        t7 * t22 - t6 * t21,
                        t7 * t20 - t5 * t21,
                        t6 * t20 - t5 * t22,
                        t5,
                        -t6,
                        t7,
                    ],
                    [
                        t4 * t22 + c5 * t21,
                        t4 * t20 - t3 * t21,
                        -(c5 * t20 + t3 * t22),
                        t3,
                        c5,
                        t4,
                    ],
                    [-(c6 * 0.1), 0.0, -(s6 * 0.1), -s6, 0.0, c6],
                    [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 6 sin_cos, 96 multiplications, 59 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = c4 * t0 - s4 * t5;
            t11 = s4 * t0 + c4 * t5;
            t12 = c4 * t2 + s4 * t7;
            t13 = s4 * t2 - c4 * t7;
            t14 = s2 * c4 + s4 * t9;
            t15 = s2 * s4 - c4 * t9;
            t16 = c5 * t10 - s5 * t4;
            t17 = s5 * t10 + c5 * t4;
            t18 = c5 * t12 + s5 * t6;
            t19 = s5 * t12 - c5 * t6;
            t20 = c5 * t14 - s5 * t8;
            t21 = s5 * t14 + c5 * t8;
            t22 = self.d1 - 0.7;
            t23 = t1 * t22;
            t24 = t3 * t22;
            t25 = self.d1 - c2 * t22;
            t26 = t23 + t4 * 0.45;
            t27 = t24 - t6 * 0.45;
            t28 = t25 + t8 * 0.45;
            t29 = t26 + t17 * 0.1
                - ((c6 * t16 - s6 * t11) * point.x - t17 * point.y
                    + (s6 * t16 + c6 * t11) * point.z);
            t30 = t27 + t19 * 0.1
                - ((c6 * t18 - s6 * t13) * point.x - t19 * point.y
                    + (s6 * t18 + c6 * t13) * point.z);
            t31 = t28 + t21 * 0.1
                - ((c6 * t20 - s6 * t15) * point.x - t21 * point.y
                    + (s6 * t20 + c6 * t15) * point.z);
            t32 = self.d1 - t31;
            t33 = t23 - t29;
            t34 = t24 - t30;
            t35 = t25 - t31;
            t36 = t26 - t29;
            t37 = t27 - t30;
            t38 = t28 - t31;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [t30, -t29, 0.0, 0.0, 0.0, 1.0],
                    [-(c1 * t32), -(s1 * t32), s1 * t30 + c1 * t29, -s1, c1, 0.0],
                    [
                        s2 * t34 - t2 * t35,
                        t0 * t35 - s2 * t33,
                        t0 * t34 - t2 * t33,
                        t0,
                        t2,
                        -s2,
                    ],
                    [
                        -(t6 * t35 + t8 * t34),
                        t8 * t33 - t4 * t35,
                        -(t4 * t34 + t6 * t33),
                        -t4,
                        t6,
                        t8,
                    ],
                    [
                        t15 * t37 - t13 * t38,
                        t11 * t38 - t15 * t36,
                        t11 * t37 - t13 * t36,
                        t11,
                        t13,
                        -t15,
                    ],
                    [
                        t19 * t38 - t21 * t37,
                        t21 * t36 - t17 * t38,
                        t19 * t36 - t17 * t37,
                        -t17,
                        -t19,
                        t21,
                    ],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of `hybrid_jacobian` (6 sin_cos, 96 multiplications, 59 additions; its angular rows cost nothing more).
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
        /// g_e, J^s and J^b together, generated: 6 sin_cos, 152 multiplications, 70 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = s4 * t0 + c4 * t5;
            t11 = s4 * t2 - c4 * t7;
            t12 = s2 * s4 - c4 * t9;
            t13 = s5 * (c4 * t0 - s4 * t5) + c5 * t4;
            t14 = s5 * (c4 * t2 + s4 * t7) - c5 * t6;
            t15 = s5 * (s2 * c4 + s4 * t9) + c5 * t8;
            t16 = self.d1 - 0.7;
            t17 = t1 * t16;
            t18 = t3 * t16;
            t19 = self.d1 - c2 * t16;
            t20 = t17 + t4 * 0.45;
            t21 = t18 - t6 * 0.45;
            t22 = t19 + t8 * 0.45;
            t23 = c5 * c6;
            t24 = c5 * s6;
            t25 = s5 * c6;
            t26 = s5 * s6;
            t27 = s5 * 0.1;
            t28 = 0.45 + c5 * 0.1;
            t29 = c4 * t23 - s4 * s6;
            t30 = c4 * s5;
            t31 = c4 * t24 + s4 * c6;
            t32 = s4 * t23 + c4 * s6;
            t33 = s4 * s5;
            t34 = s4 * t24 - c4 * c6;
            t35 = c4 * t27;
            t36 = s4 * t27;
            t37 = c3 * t25 + s3 * t32;
            t38 = c3 * c5 - s3 * t33;
            t39 = c3 * t26 + s3 * t34;
            t40 = s3 * t25 - c3 * t32;
            t41 = s3 * c5 + c3 * t33;
            t42 = s3 * t26 - c3 * t34;
            t43 = c3 * t28 - s3 * t36;
            t44 = t16 - (s3 * t28 + c3 * t36);
            t45 = c2 * t29 + s2 * t40;
            t46 = c2 * t30 - s2 * t41;
            t47 = c2 * t31 + s2 * t42;
            t48 = c2 * t40 - s2 * t29;
            t49 = s2 * t30 + c2 * t41;
            t50 = c2 * t42 - s2 * t31;
            t51 = c2 * t35 + s2 * t44;
            sg::PoseAndJacobians {
                pose: sg::Se3::from_parts(
                    sg::Matrix3::new(
                        c1 * t45 - s1 * t37,
                        -(c1 * t46 + s1 * t38),
                        c1 * t47 - s1 * t39,
                        s1 * t45 + c1 * t37,
                        c1 * t38 - s1 * t46,
                        s1 * t47 + c1 * t39,
                        t48,
                        t49,
                        t50,
                    ),
                    sg::Vector3::new(
                        -(c1 * t51 + s1 * t43),
                        c1 * t43 - s1 * t51,
                        self.d1 + (s2 * t35 - c2 * t44),
                    ),
                ),
                spatial_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-(self.d1 * c1), -(self.d1 * s1), 0.0, -s1, c1, 0.0],
                        [
                            s2 * t18 - t2 * t19,
                            t0 * t19 - s2 * t17,
                            t0 * t18 - t2 * t17,
                            t0,
                            t2,
                            -s2,
                        ],
                        [
                            -(t8 * t18 + t6 * t19),
                            t8 * t17 - t4 * t19,
                            -(t6 * t17 + t4 * t18),
                            -t4,
                            t6,
                            t8,
                        ],
                        [
                            t12 * t21 - t11 * t22,
                            t10 * t22 - t12 * t20,
                            t10 * t21 - t11 * t20,
                            t10,
                            t11,
                            -t12,
                        ],
                        [
                            t14 * t22 - t15 * t21,
                            t15 * t20 - t13 * t22,
                            t14 * t20 - t13 * t21,
                            -t13,
                            -t14,
                            t15,
                        ],
                    ]),
                ),
                body_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            -(t43 * t45 + t37 * t51),
                            t43 * t46 - t38 * t51,
                            -(t43 * t47 + t39 * t51),
                            t48,
                            t49,
                            t50,
                        ],
                        [
                            t35 * t40 - t29 * t44,
                            t30 * t44 + t35 * t41,
                            t35 * t42 - t31 * t44,
                            t37,
                            t38,
                            t39,
                        ],
                        [
                            -(t25 * t36 + t28 * t32),
                            t28 * t33 - c5 * t36,
                            -(t26 * t36 + t28 * t34),
                            t29,
                            -t30,
                            t31,
                        ],
                        [-(s6 * t27), 0.0, c6 * t27, t25, c5, t26],
                        [-(c6 * 0.1), 0.0, -(s6 * 0.1), -s6, 0.0, c6],
                        [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    ]),
                ),
            }
        }
        /// d/dt J^s at θ̇, generated: 5 sin_cos, 160 multiplications, 93 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = s4 * t0 + c4 * t5;
            t11 = s4 * t2 - c4 * t7;
            t12 = s2 * s4 - c4 * t9;
            t13 = s5 * (c4 * t0 - s4 * t5) + c5 * t4;
            t14 = s5 * (c4 * t2 + s4 * t7) - c5 * t6;
            t15 = s5 * (s2 * c4 + s4 * t9) + c5 * t8;
            t16 = self.d1 - 0.7;
            t17 = t1 * t16;
            t18 = t3 * t16;
            t19 = self.d1 - c2 * t16;
            t20 = t17 + t4 * 0.45;
            t21 = t18 - t6 * 0.45;
            t22 = t19 + t8 * 0.45;
            t23 = self.d1 * c1;
            t24 = self.d1 * s1;
            t25 = s2 * t18 - t2 * t19;
            t26 = t0 * t19 - s2 * t17;
            t27 = t2 * t17 - t0 * t18;
            t28 = t8 * t18 + t6 * t19;
            t29 = t4 * t19 - t8 * t17;
            t30 = t6 * t17 + t4 * t18;
            t31 = t12 * t21 - t11 * t22;
            t32 = t10 * t22 - t12 * t20;
            t33 = t11 * t20 - t10 * t21;
            t34 = t15 * t21 - t14 * t22;
            t35 = t13 * t22 - t15 * t20;
            t36 = t14 * t20 - t13 * t21;
            t37 = t23 * theta_dot[1];
            t38 = t24 * theta_dot[1];
            t39 = s1 * theta_dot[1];
            t40 = c1 * theta_dot[1];
            t41 = t27 * theta_dot[2];
            t42 = t37 - t25 * theta_dot[2];
            t43 = t38 - t26 * theta_dot[2];
            t44 = t39 - t0 * theta_dot[2];
            t45 = t40 + t2 * theta_dot[2];
            t46 = theta_dot[0] - s2 * theta_dot[2];
            t47 = t42 + t28 * theta_dot[3];
            t48 = t43 + t29 * theta_dot[3];
            t49 = t41 + t30 * theta_dot[3];
            t50 = t44 + t4 * theta_dot[3];
            t51 = t45 + t6 * theta_dot[3];
            t52 = t46 + t8 * theta_dot[3];
            t53 = t47 - t31 * theta_dot[4];
            t54 = t48 - t32 * theta_dot[4];
            t55 = t49 + t33 * theta_dot[4];
            t56 = t50 - t10 * theta_dot[4];
            t57 = t51 + t11 * theta_dot[4];
            t58 = t52 - t12 * theta_dot[4];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [
                        t24 * theta_dot[0],
                        -(t23 * theta_dot[0]),
                        0.0,
                        -(c1 * theta_dot[0]),
                        -(s1 * theta_dot[0]),
                        0.0,
                    ],
                    [
                        s2 * t38 - (t27 * t40 + t26 * theta_dot[0]),
                        t25 * theta_dot[0] - t27 * t39 - s2 * t37,
                        -(t26 * t39 + t25 * t40 + (t2 * t37 - t0 * t38)),
                        -(s2 * t40 + t2 * theta_dot[0]),
                        t0 * theta_dot[0] - s2 * t39,
                        -(t2 * t39 + t0 * t40),
                    ],
                    [
                        -(t30 * t45 - t29 * t46 + (t8 * t43 - t6 * t41)),
                        t4 * t41 + t8 * t42 - (t28 * t46 + t30 * t44),
                        t29 * t44 + t28 * t45 - (t6 * t42 + t4 * t43),
                        t8 * t45 - t6 * t46,
                        t8 * t44 - t4 * t46,
                        t4 * t45 - t6 * t44,
                    ],
                    [
                        t12 * t48 + t11 * t49 - (t33 * t51 + t32 * t52),
                        t31 * t52 - t33 * t50 - (t10 * t49 + t12 * t47),
                        -(t32 * t50 + t31 * t51 + (t11 * t47 - t10 * t48)),
                        -(t12 * t51 + t11 * t52),
                        t10 * t52 - t12 * t50,
                        -(t11 * t50 + t10 * t51),
                    ],
                    [
                        t36 * t57 + t35 * t58 - (t15 * t54 + t14 * t55),
                        t13 * t55 + t15 * t53 - (t34 * t58 - t36 * t56),
                        t35 * t56 + t34 * t57 + (t14 * t53 - t13 * t54),
                        t15 * t57 + t14 * t58,
                        t15 * t56 - t13 * t58,
                        t14 * t56 + t13 * t57,
                    ],
                ]),
            )
        }
        /// J^s and d/dt J^s together, generated: 5 sin_cos, 160 multiplications, 93 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = s4 * t0 + c4 * t5;
            t11 = s4 * t2 - c4 * t7;
            t12 = s2 * s4 - c4 * t9;
            t13 = s5 * (c4 * t0 - s4 * t5) + c5 * t4;
            t14 = s5 * (c4 * t2 + s4 * t7) - c5 * t6;
            t15 = s5 * (s2 * c4 + s4 * t9) + c5 * t8;
            t16 = self.d1 - 0.7;
            t17 = t1 * t16;
            t18 = t3 * t16;
            t19 = self.d1 - c2 * t16;
            t20 = t17 + t4 * 0.45;
            t21 = t18 - t6 * 0.45;
            t22 = t19 + t8 * 0.45;
            t23 = self.d1 * c1;
            t24 = self.d1 * s1;
            t25 = s2 * t18 - t2 * t19;
            t26 = t0 * t19 - s2 * t17;
            t27 = t2 * t17 - t0 * t18;
            t28 = t8 * t18 + t6 * t19;
            t29 = t4 * t19 - t8 * t17;
            t30 = t6 * t17 + t4 * t18;
            t31 = t12 * t21 - t11 * t22;
            t32 = t10 * t22 - t12 * t20;
            t33 = t11 * t20 - t10 * t21;
            t34 = t15 * t21 - t14 * t22;
            t35 = t13 * t22 - t15 * t20;
            t36 = t14 * t20 - t13 * t21;
            t37 = t23 * theta_dot[1];
            t38 = t24 * theta_dot[1];
            t39 = s1 * theta_dot[1];
            t40 = c1 * theta_dot[1];
            t41 = t27 * theta_dot[2];
            t42 = t37 - t25 * theta_dot[2];
            t43 = t38 - t26 * theta_dot[2];
            t44 = t39 - t0 * theta_dot[2];
            t45 = t40 + t2 * theta_dot[2];
            t46 = theta_dot[0] - s2 * theta_dot[2];
            t47 = t42 + t28 * theta_dot[3];
            t48 = t43 + t29 * theta_dot[3];
            t49 = t41 + t30 * theta_dot[3];
            t50 = t44 + t4 * theta_dot[3];
            t51 = t45 + t6 * theta_dot[3];
            t52 = t46 + t8 * theta_dot[3];
            t53 = t47 - t31 * theta_dot[4];
            t54 = t48 - t32 * theta_dot[4];
            t55 = t49 + t33 * theta_dot[4];
            t56 = t50 - t10 * theta_dot[4];
            t57 = t51 + t11 * theta_dot[4];
            t58 = t52 - t12 * theta_dot[4];
            (
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-t23, -t24, 0.0, -s1, c1, 0.0],
                        [t25, t26, -t27, t0, t2, -s2],
                        [-t28, -t29, -t30, -t4, t6, t8],
                        [t31, t32, -t33, t10, t11, -t12],
                        [-t34, -t35, t36, -t13, -t14, t15],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t24 * theta_dot[0],
                            -(t23 * theta_dot[0]),
                            0.0,
                            -(c1 * theta_dot[0]),
                            -(s1 * theta_dot[0]),
                            0.0,
                        ],
                        [
                            s2 * t38 - (t27 * t40 + t26 * theta_dot[0]),
                            t25 * theta_dot[0] - t27 * t39 - s2 * t37,
                            -(t26 * t39 + t25 * t40 + (t2 * t37 - t0 * t38)),
                            -(s2 * t40 + t2 * theta_dot[0]),
                            t0 * theta_dot[0] - s2 * t39,
                            -(t2 * t39 + t0 * t40),
                        ],
                        [
                            -(t30 * t45 - t29 * t46 + (t8 * t43 - t6 * t41)),
                            t4 * t41 + t8 * t42 - (t28 * t46 + t30 * t44),
                            t29 * t44 + t28 * t45 - (t6 * t42 + t4 * t43),
                            t8 * t45 - t6 * t46,
                            t8 * t44 - t4 * t46,
                            t4 * t45 - t6 * t44,
                        ],
                        [
                            t12 * t48 + t11 * t49 - (t33 * t51 + t32 * t52),
                            t31 * t52 - t33 * t50 - (t10 * t49 + t12 * t47),
                            -(t32 * t50 + t31 * t51 + (t11 * t47 - t10 * t48)),
                            -(t12 * t51 + t11 * t52),
                            t10 * t52 - t12 * t50,
                            -(t11 * t50 + t10 * t51),
                        ],
                        [
                            t36 * t57 + t35 * t58 - (t15 * t54 + t14 * t55),
                            t13 * t55 + t15 * t53 - (t34 * t58 - t36 * t56),
                            t35 * t56 + t34 * t57 + (t14 * t53 - t13 * t54),
                            t15 * t57 + t14 * t58,
                            t15 * t56 - t13 * t58,
                            t14 * t56 + t13 * t57,
                        ],
                    ]),
                ),
            )
        }
        /// d/dt J^b at θ̇, generated: 5 sin_cos, 161 multiplications, 89 additions.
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
            t7 = 0.45 + c5 * 0.1;
            t8 = s6 * t6;
            t9 = c6 * t6;
            t10 = c4 * t2 - s4 * s6;
            t11 = c4 * s5;
            t12 = c4 * t3 + s4 * c6;
            t13 = s4 * t2 + c4 * s6;
            t14 = s4 * s5;
            t15 = s4 * t3 - c4 * c6;
            t16 = c4 * t6;
            t17 = s4 * t6;
            t18 = t4 * t17 + t7 * t13;
            t19 = c5 * t17 - t7 * t14;
            t20 = t5 * t17 + t7 * t15;
            t21 = c3 * t4 + s3 * t13;
            t22 = c3 * c5 - s3 * t14;
            t23 = c3 * t5 + s3 * t15;
            t24 = s3 * t4 - c3 * t13;
            t25 = s3 * c5 + c3 * t14;
            t26 = s3 * t5 - c3 * t15;
            t27 = c3 * t7 - s3 * t17;
            t28 = self.d1 - 0.7 - (s3 * t7 + c3 * t17);
            t29 = t10 * t28 - t16 * t24;
            t30 = t11 * t28 + t16 * t25;
            t31 = t12 * t28 - t16 * t26;
            t32 = s2 * t10 - c2 * t24;
            t33 = s2 * t11 + c2 * t25;
            t34 = s2 * t12 - c2 * t26;
            t35 = c2 * t16 + s2 * t28;
            t36 = t27 * (c2 * t10 + s2 * t24) + t21 * t35;
            t37 = t27 * (c2 * t11 - s2 * t25) - t22 * t35;
            t38 = t27 * (c2 * t12 + s2 * t26) + t23 * t35;
            t39 = t0 * theta_dot[4];
            t40 = t1 * theta_dot[4];
            t41 = s6 * theta_dot[4];
            t42 = c6 * theta_dot[4];
            t43 = t39 + t8 * theta_dot[3];
            t44 = t40 - t9 * theta_dot[3];
            t45 = t41 - t4 * theta_dot[3];
            t46 = theta_dot[5] + c5 * theta_dot[3];
            t47 = t42 + t5 * theta_dot[3];
            t48 = t19 * theta_dot[2];
            t49 = t43 + t18 * theta_dot[2];
            t50 = t44 + t20 * theta_dot[2];
            t51 = t45 - t10 * theta_dot[2];
            t52 = t46 - t11 * theta_dot[2];
            t53 = t47 + t12 * theta_dot[2];
            t54 = t49 + t29 * theta_dot[1];
            t55 = t48 - t30 * theta_dot[1];
            t56 = t50 + t31 * theta_dot[1];
            t57 = t51 - t21 * theta_dot[1];
            t58 = t52 + t22 * theta_dot[1];
            t59 = t53 + t23 * theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t37 * t59 + t38 * t58 - (t33 * t56 + t34 * t55),
                        t34 * t54 - t32 * t56 + (t38 * t57 + t36 * t59),
                        t32 * t55 + t33 * t54 - (t36 * t58 - t37 * t57),
                        t33 * t59 + t34 * t58,
                        t34 * t57 + t32 * t59,
                        t33 * t57 - t32 * t58,
                    ],
                    [
                        t30 * t53 + t31 * t52 - (t22 * t50 - t23 * t48),
                        t31 * t51 + t29 * t53 - (t23 * t49 - t21 * t50),
                        -(t21 * t48 - t22 * t49 + (t29 * t52 - t30 * t51)),
                        t22 * t53 - t23 * t52,
                        -(t23 * t51 + t21 * t53),
                        t21 * t52 + t22 * t51,
                    ],
                    [
                        t11 * t44 - (t19 * t47 - t20 * t46),
                        t20 * t45 + t18 * t47 - (t12 * t43 - t10 * t44),
                        -(t11 * t43 + (t18 * t46 + t19 * t45)),
                        -(t11 * t47 + t12 * t46),
                        -(t12 * t45 + t10 * t47),
                        t10 * t46 - t11 * t45,
                    ],
                    [
                        -(c5 * t40 + t9 * theta_dot[5]),
                        -(t5 * t39 - t4 * t40 + (t9 * t41 - t8 * t42)),
                        c5 * t39 - t8 * theta_dot[5],
                        c5 * t42 - t5 * theta_dot[5],
                        -(t5 * t41 + t4 * t42),
                        t4 * theta_dot[5] + c5 * t41,
                    ],
                    [
                        t1 * theta_dot[5],
                        0.0,
                        -(t0 * theta_dot[5]),
                        -(c6 * theta_dot[5]),
                        0.0,
                        -(s6 * theta_dot[5]),
                    ],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// d/dt of the hybrid Jacobian of the tool point at θ̇, generated: 6 sin_cos, 204 multiplications, 133 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = c4 * t0 - s4 * t5;
            t11 = s4 * t0 + c4 * t5;
            t12 = c4 * t2 + s4 * t7;
            t13 = s4 * t2 - c4 * t7;
            t14 = s2 * c4 + s4 * t9;
            t15 = s2 * s4 - c4 * t9;
            t16 = c5 * t10 - s5 * t4;
            t17 = s5 * t10 + c5 * t4;
            t18 = c5 * t12 + s5 * t6;
            t19 = s5 * t12 - c5 * t6;
            t20 = c5 * t14 - s5 * t8;
            t21 = s5 * t14 + c5 * t8;
            t22 = self.d1 - 0.7;
            t23 = t1 * t22;
            t24 = t3 * t22;
            t25 = self.d1 - c2 * t22;
            t26 = t23 + t4 * 0.45;
            t27 = t24 - t6 * 0.45;
            t28 = t25 + t8 * 0.45;
            t29 = t26 + t17 * 0.1
                - ((c6 * t16 - s6 * t11) * point.x - t17 * point.y
                    + (s6 * t16 + c6 * t11) * point.z);
            t30 = t27 + t19 * 0.1
                - ((c6 * t18 - s6 * t13) * point.x - t19 * point.y
                    + (s6 * t18 + c6 * t13) * point.z);
            t31 = t28 + t21 * 0.1
                - ((c6 * t20 - s6 * t15) * point.x - t21 * point.y
                    + (s6 * t20 + c6 * t15) * point.z);
            t32 = self.d1 - t31;
            t33 = c1 * t32;
            t34 = s1 * t32;
            t35 = s1 * t30 + c1 * t29;
            t36 = t23 - t29;
            t37 = t24 - t30;
            t38 = t25 - t31;
            t39 = t2 * t38 - s2 * t37;
            t40 = s2 * t36 - t0 * t38;
            t41 = t0 * t37 - t2 * t36;
            t42 = t6 * t38 + t8 * t37;
            t43 = t8 * t36 - t4 * t38;
            t44 = t4 * t37 + t6 * t36;
            t45 = t26 - t29;
            t46 = t27 - t30;
            t47 = t28 - t31;
            t48 = t13 * t47 - t15 * t46;
            t49 = t15 * t45 - t11 * t47;
            t50 = t11 * t46 - t13 * t45;
            t51 = t19 * t47 - t21 * t46;
            t52 = t21 * t45 - t17 * t47;
            t53 = t17 * t46 - t19 * t45;
            t54 = s1 * theta_dot[1];
            t55 = c1 * theta_dot[1];
            t56 = t54 - t0 * theta_dot[2];
            t57 = t55 + t2 * theta_dot[2];
            t58 = theta_dot[0] - s2 * theta_dot[2];
            t59 = t56 + t4 * theta_dot[3];
            t60 = t57 + t6 * theta_dot[3];
            t61 = t58 + t8 * theta_dot[3];
            t62 = t59 - t11 * theta_dot[4];
            t63 = t60 + t13 * theta_dot[4];
            t64 = t61 - t15 * theta_dot[4];
            t65 = t62 + t17 * theta_dot[5];
            t66 = t63 - t19 * theta_dot[5];
            t67 = t64 + t21 * theta_dot[5];
            t68 = t51 * theta_dot[5];
            t69 = t52 * theta_dot[5];
            t70 = t53 * theta_dot[5];
            t71 = t68 - t48 * theta_dot[4];
            t72 = t69 - t49 * theta_dot[4];
            t73 = t70 - t50 * theta_dot[4];
            t74 = t71 - t42 * theta_dot[3];
            t75 = t72 + t43 * theta_dot[3];
            t76 = t73 + t44 * theta_dot[3];
            t77 = t74 - t39 * theta_dot[2];
            t78 = t75 - t40 * theta_dot[2];
            t79 = t76 - t41 * theta_dot[2];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t29 * theta_dot[0] - (t78 - t34 * theta_dot[1]),
                        t77 - t33 * theta_dot[1] + t30 * theta_dot[0],
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [
                        t35 * t55 + t34 * theta_dot[0] - c1 * t79,
                        -(t33 * theta_dot[0] - t35 * t54 + s1 * t79),
                        t34 * t54 + t33 * t55 - (s1 * t78 + c1 * t77),
                        -(c1 * theta_dot[0]),
                        -(s1 * theta_dot[0]),
                        0.0,
                    ],
                    [
                        t41 * t57 + t40 * t58 - (t2 * t76 - s2 * t75),
                        -(t39 * t58 - t41 * t56 + (s2 * t74 - t0 * t76)),
                        t40 * t56 + t39 * t57 + (t0 * t75 - t2 * t74),
                        -(s2 * t55 + t2 * theta_dot[0]),
                        t0 * theta_dot[0] - s2 * t54,
                        -(t2 * t54 + t0 * t55),
                    ],
                    [
                        -(t44 * t60 + t43 * t61 + (t6 * t73 + t8 * t72)),
                        t8 * t71 - t4 * t73 - (t42 * t61 + t44 * t59),
                        -(t43 * t59 - t42 * t60 + (t4 * t72 + t6 * t71)),
                        t8 * t57 - t6 * t58,
                        t8 * t56 - t4 * t58,
                        t4 * t57 - t6 * t56,
                    ],
                    [
                        t50 * t63 + t49 * t64 - (t13 * t70 - t15 * t69),
                        -(t48 * t64 - t50 * t62 + (t15 * t68 - t11 * t70)),
                        t49 * t62 + t48 * t63 + (t11 * t69 - t13 * t68),
                        -(t15 * t60 + t13 * t61),
                        t11 * t61 - t15 * t59,
                        -(t13 * t59 + t11 * t60),
                    ],
                    [
                        -(t53 * t66 + t52 * t67),
                        t51 * t67 - t53 * t65,
                        -(t52 * t65 + t51 * t66),
                        t21 * t63 + t19 * t64,
                        t21 * t62 - t17 * t64,
                        t19 * t62 + t17 * t63,
                    ],
                ]),
            )
        }
        /// J̇^s θ̇, generated: 5 sin_cos, 188 multiplications, 115 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = s4 * t0 + c4 * t5;
            t11 = s4 * t2 - c4 * t7;
            t12 = s2 * s4 - c4 * t9;
            t13 = s5 * (c4 * t0 - s4 * t5) + c5 * t4;
            t14 = s5 * (c4 * t2 + s4 * t7) - c5 * t6;
            t15 = s5 * (s2 * c4 + s4 * t9) + c5 * t8;
            t16 = self.d1 - 0.7;
            t17 = t1 * t16;
            t18 = t3 * t16;
            t19 = self.d1 - c2 * t16;
            t20 = t17 + t4 * 0.45;
            t21 = t18 - t6 * 0.45;
            t22 = t19 + t8 * 0.45;
            t23 = self.d1 * c1;
            t24 = self.d1 * s1;
            t25 = s2 * t18 - t2 * t19;
            t26 = t0 * t19 - s2 * t17;
            t27 = t2 * t17 - t0 * t18;
            t28 = t8 * t18 + t6 * t19;
            t29 = t4 * t19 - t8 * t17;
            t30 = t6 * t17 + t4 * t18;
            t31 = t12 * t21 - t11 * t22;
            t32 = t10 * t22 - t12 * t20;
            t33 = t11 * t20 - t10 * t21;
            t34 = t15 * t21 - t14 * t22;
            t35 = t13 * t22 - t15 * t20;
            t36 = t14 * t20 - t13 * t21;
            t37 = t23 * theta_dot[1];
            t38 = t24 * theta_dot[1];
            t39 = s1 * theta_dot[1];
            t40 = c1 * theta_dot[1];
            t41 = t27 * theta_dot[2];
            t42 = t37 - t25 * theta_dot[2];
            t43 = t38 - t26 * theta_dot[2];
            t44 = t39 - t0 * theta_dot[2];
            t45 = t40 + t2 * theta_dot[2];
            t46 = theta_dot[0] - s2 * theta_dot[2];
            t47 = t42 + t28 * theta_dot[3];
            t48 = t43 + t29 * theta_dot[3];
            t49 = t41 + t30 * theta_dot[3];
            t50 = t44 + t4 * theta_dot[3];
            t51 = t45 + t6 * theta_dot[3];
            t52 = t46 + t8 * theta_dot[3];
            t53 = t47 - t31 * theta_dot[4];
            t54 = t48 - t32 * theta_dot[4];
            t55 = t49 + t33 * theta_dot[4];
            t56 = t50 - t10 * theta_dot[4];
            t57 = t51 + t11 * theta_dot[4];
            t58 = t52 - t12 * theta_dot[4];
            sg::Twist::new(
                t24 * theta_dot[0] * theta_dot[1]
                    - (t27 * t40 + t26 * theta_dot[0] - s2 * t38) * theta_dot[2]
                    - (t30 * t45 - t29 * t46 + (t8 * t43 - t6 * t41)) * theta_dot[3]
                    - (t33 * t51 + t32 * t52 - (t12 * t48 + t11 * t49)) * theta_dot[4]
                    + (t36 * t57 + t35 * t58 - (t15 * t54 + t14 * t55)) * theta_dot[5],
                -(t23 * theta_dot[0] * theta_dot[1]
                    - (t25 * theta_dot[0] - t27 * t39 - s2 * t37) * theta_dot[2]
                    + (t28 * t46 + t30 * t44 - (t4 * t41 + t8 * t42)) * theta_dot[3]
                    - (t31 * t52 - t33 * t50 - (t10 * t49 + t12 * t47)) * theta_dot[4]
                    + (t34 * t58 - t36 * t56 - (t13 * t55 + t15 * t53)) * theta_dot[5]),
                (t35 * t56 + t34 * t57 + (t14 * t53 - t13 * t54)) * theta_dot[5]
                    - ((t26 * t39 + t25 * t40 + (t2 * t37 - t0 * t38)) * theta_dot[2]
                        - (t29 * t44 + t28 * t45 - (t6 * t42 + t4 * t43)) * theta_dot[3]
                        + (t32 * t50 + t31 * t51 + (t11 * t47 - t10 * t48))
                            * theta_dot[4]),
                (t15 * t57 + t14 * t58) * theta_dot[5]
                    - (c1 * theta_dot[0] * theta_dot[1]
                        + (s2 * t40 + t2 * theta_dot[0]) * theta_dot[2]
                        - (t8 * t45 - t6 * t46) * theta_dot[3]
                        + (t12 * t51 + t11 * t52) * theta_dot[4]),
                -(s1 * theta_dot[0] * theta_dot[1]
                    - (t0 * theta_dot[0] - s2 * t39) * theta_dot[2]
                    + (t4 * t46 - t8 * t44) * theta_dot[3]
                    - (t10 * t52 - t12 * t50) * theta_dot[4]
                    + (t13 * t58 - t15 * t56) * theta_dot[5]),
                (t14 * t56 + t13 * t57) * theta_dot[5]
                    - ((t2 * t39 + t0 * t40) * theta_dot[2]
                        + (t6 * t44 - t4 * t45) * theta_dot[3]
                        + (t11 * t50 + t10 * t51) * theta_dot[4]),
            )
        }
        /// J̇^b θ̇, generated: 5 sin_cos, 189 multiplications, 111 additions.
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
            t7 = 0.45 + c5 * 0.1;
            t8 = s6 * t6;
            t9 = c6 * t6;
            t10 = c4 * t2 - s4 * s6;
            t11 = c4 * s5;
            t12 = c4 * t3 + s4 * c6;
            t13 = s4 * t2 + c4 * s6;
            t14 = s4 * s5;
            t15 = s4 * t3 - c4 * c6;
            t16 = c4 * t6;
            t17 = s4 * t6;
            t18 = t4 * t17 + t7 * t13;
            t19 = c5 * t17 - t7 * t14;
            t20 = t5 * t17 + t7 * t15;
            t21 = c3 * t4 + s3 * t13;
            t22 = c3 * c5 - s3 * t14;
            t23 = c3 * t5 + s3 * t15;
            t24 = s3 * t4 - c3 * t13;
            t25 = s3 * c5 + c3 * t14;
            t26 = s3 * t5 - c3 * t15;
            t27 = c3 * t7 - s3 * t17;
            t28 = self.d1 - 0.7 - (s3 * t7 + c3 * t17);
            t29 = t10 * t28 - t16 * t24;
            t30 = t11 * t28 + t16 * t25;
            t31 = t12 * t28 - t16 * t26;
            t32 = s2 * t10 - c2 * t24;
            t33 = s2 * t11 + c2 * t25;
            t34 = s2 * t12 - c2 * t26;
            t35 = c2 * t16 + s2 * t28;
            t36 = t27 * (c2 * t10 + s2 * t24) + t21 * t35;
            t37 = t27 * (c2 * t11 - s2 * t25) - t22 * t35;
            t38 = t27 * (c2 * t12 + s2 * t26) + t23 * t35;
            t39 = t0 * theta_dot[4];
            t40 = t1 * theta_dot[4];
            t41 = s6 * theta_dot[4];
            t42 = c6 * theta_dot[4];
            t43 = t39 + t8 * theta_dot[3];
            t44 = t40 - t9 * theta_dot[3];
            t45 = t41 - t4 * theta_dot[3];
            t46 = theta_dot[5] + c5 * theta_dot[3];
            t47 = t42 + t5 * theta_dot[3];
            t48 = t19 * theta_dot[2];
            t49 = t43 + t18 * theta_dot[2];
            t50 = t44 + t20 * theta_dot[2];
            t51 = t45 - t10 * theta_dot[2];
            t52 = t46 - t11 * theta_dot[2];
            t53 = t47 + t12 * theta_dot[2];
            t54 = t49 + t29 * theta_dot[1];
            t55 = t48 - t30 * theta_dot[1];
            t56 = t50 + t31 * theta_dot[1];
            t57 = t51 - t21 * theta_dot[1];
            t58 = t52 + t22 * theta_dot[1];
            t59 = t53 + t23 * theta_dot[1];
            sg::Twist::new(
                theta_dot[4] * (t1 * theta_dot[5])
                    - theta_dot[3] * (c5 * t40 + t9 * theta_dot[5])
                    + theta_dot[2] * (t11 * t44 - (t19 * t47 - t20 * t46))
                    - theta_dot[1] * (t22 * t50 - t23 * t48 - (t30 * t53 + t31 * t52))
                    - theta_dot[0] * (t33 * t56 + t34 * t55 - (t37 * t59 + t38 * t58)),
                theta_dot[0] * (t34 * t54 - t32 * t56 + (t38 * t57 + t36 * t59))
                    - (theta_dot[3] * (t5 * t39 - t4 * t40 + (t9 * t41 - t8 * t42))
                        + theta_dot[2]
                            * (t12 * t43 - t10 * t44 - (t20 * t45 + t18 * t47))
                        + theta_dot[1]
                            * (t23 * t49 - t21 * t50 - (t31 * t51 + t29 * t53))),
                theta_dot[0] * (t32 * t55 + t33 * t54 - (t36 * t58 - t37 * t57))
                    - (theta_dot[4] * (t0 * theta_dot[5])
                        - theta_dot[3] * (c5 * t39 - t8 * theta_dot[5])
                        + theta_dot[2] * (t11 * t43 + (t18 * t46 + t19 * t45))
                        + theta_dot[1]
                            * (t21 * t48 - t22 * t49 + (t29 * t52 - t30 * t51))),
                theta_dot[0] * (t33 * t59 + t34 * t58)
                    - (theta_dot[4] * (c6 * theta_dot[5])
                        - theta_dot[3] * (c5 * t42 - t5 * theta_dot[5])
                        + theta_dot[2] * (t11 * t47 + t12 * t46)
                        - theta_dot[1] * (t22 * t53 - t23 * t52)),
                theta_dot[0] * (t34 * t57 + t32 * t59)
                    - (theta_dot[3] * (t5 * t41 + t4 * t42)
                        + theta_dot[2] * (t12 * t45 + t10 * t47)
                        + theta_dot[1] * (t23 * t51 + t21 * t53)),
                -(theta_dot[4] * (s6 * theta_dot[5])
                    - theta_dot[3] * (t4 * theta_dot[5] + c5 * t41)
                    - theta_dot[2] * (t10 * t46 - t11 * t45)
                    - theta_dot[1] * (t21 * t52 + t22 * t51)
                    + theta_dot[0] * (t32 * t58 - t33 * t57)),
            )
        }
        /// ∂J^s/∂θ_k for every k, generated: 5 sin_cos, 218 multiplications, 126 additions.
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
            t4 = s1 * c3 - s3 * t1;
            t5 = s1 * s3 + c3 * t1;
            t6 = c1 * c3 + s3 * t3;
            t7 = c1 * s3 - c3 * t3;
            t8 = c2 * s3;
            t9 = c2 * c3;
            t10 = s4 * t0 + c4 * t5;
            t11 = s4 * t2 - c4 * t7;
            t12 = s2 * s4 - c4 * t9;
            t13 = s5 * (c4 * t0 - s4 * t5) + c5 * t4;
            t14 = s5 * (c4 * t2 + s4 * t7) - c5 * t6;
            t15 = s5 * (s2 * c4 + s4 * t9) + c5 * t8;
            t16 = self.d1 - 0.7;
            t17 = t1 * t16;
            t18 = t3 * t16;
            t19 = self.d1 - c2 * t16;
            t20 = t17 + t4 * 0.45;
            t21 = t18 - t6 * 0.45;
            t22 = t19 + t8 * 0.45;
            t23 = self.d1 * c1;
            t24 = self.d1 * s1;
            t25 = s2 * t18 - t2 * t19;
            t26 = t0 * t19 - s2 * t17;
            t27 = t2 * t17 - t0 * t18;
            t28 = t8 * t18 + t6 * t19;
            t29 = t4 * t19 - t8 * t17;
            t30 = t6 * t17 + t4 * t18;
            t31 = t12 * t21 - t11 * t22;
            t32 = t10 * t22 - t12 * t20;
            t33 = t11 * t20 - t10 * t21;
            t34 = t15 * t21 - t14 * t22;
            t35 = t13 * t22 - t15 * t20;
            t36 = t14 * t20 - t13 * t21;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [t24, -t23, 0.0, -c1, -s1, 0.0],
                        [-t26, t25, 0.0, -t2, t0, 0.0],
                        [t29, -t28, 0.0, -t6, -t4, 0.0],
                        [-t32, t31, 0.0, -t11, t10, 0.0],
                        [t35, -t34, 0.0, t14, -t13, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            s2 * t24 - c1 * t27,
                            -(s1 * t27 + s2 * t23),
                            -(s1 * t26 + c1 * t25 + (t2 * t23 - t0 * t24)),
                            -t1,
                            -t3,
                            -(s1 * t2 + c1 * t0),
                        ],
                        [
                            -(c1 * t30 + t8 * t24),
                            t8 * t23 - s1 * t30,
                            s1 * t29 + c1 * t28 - (t6 * t23 + t4 * t24),
                            c1 * t8,
                            s1 * t8,
                            c1 * t4 - s1 * t6,
                        ],
                        [
                            t12 * t24 - c1 * t33,
                            -(s1 * t33 + t12 * t23),
                            -(s1 * t32 + c1 * t31 + (t11 * t23 - t10 * t24)),
                            -(c1 * t12),
                            -(s1 * t12),
                            -(s1 * t11 + c1 * t10),
                        ],
                        [
                            c1 * t36 - t15 * t24,
                            s1 * t36 + t15 * t23,
                            s1 * t35 + c1 * t34 + (t14 * t23 - t13 * t24),
                            c1 * t15,
                            s1 * t15,
                            s1 * t14 + c1 * t13,
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            t8 * t26 + t6 * t27 - (t2 * t30 + s2 * t29),
                            s2 * t28 + t0 * t30 + (t4 * t27 - t8 * t25),
                            t6 * t25 + t4 * t26 - (t0 * t29 - t2 * t28),
                            t2 * t8 + s2 * t6,
                            s2 * t4 - t0 * t8,
                            t0 * t6 + t2 * t4,
                        ],
                        [
                            -(t2 * t33 - s2 * t32 + (t12 * t26 - t11 * t27)),
                            -(s2 * t31 - t0 * t33 + (t10 * t27 - t12 * t25)),
                            t0 * t32 - t2 * t31 + (t11 * t25 - t10 * t26),
                            s2 * t11 - t2 * t12,
                            t0 * t12 - s2 * t10,
                            t0 * t11 - t2 * t10,
                        ],
                        [
                            t2 * t36 - s2 * t35 + (t15 * t26 - t14 * t27),
                            s2 * t34 - t0 * t36 + (t13 * t27 - t15 * t25),
                            -(t0 * t35 - t2 * t34 + (t14 * t25 - t13 * t26)),
                            t2 * t15 - s2 * t14,
                            s2 * t13 - t0 * t15,
                            t2 * t13 - t0 * t14,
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
                            t12 * t29 + t11 * t30 - (t6 * t33 + t8 * t32),
                            t8 * t31 - t4 * t33 - (t10 * t30 + t12 * t28),
                            -(t4 * t32 + t6 * t31 + (t11 * t28 - t10 * t29)),
                            -(t6 * t12 + t8 * t11),
                            t8 * t10 - t4 * t12,
                            -(t4 * t11 + t6 * t10),
                        ],
                        [
                            t6 * t36 + t8 * t35 - (t15 * t29 + t14 * t30),
                            t13 * t30 + t15 * t28 - (t8 * t34 - t4 * t36),
                            t4 * t35 + t6 * t34 + (t14 * t28 - t13 * t29),
                            t6 * t15 + t8 * t14,
                            t4 * t15 - t8 * t13,
                            t4 * t14 + t6 * t13,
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
                            t11 * t36 - t12 * t35 + (t15 * t32 - t14 * t33),
                            t12 * t34 - t10 * t36 + (t13 * t33 - t15 * t31),
                            -(t10 * t35 - t11 * t34 + (t14 * t31 - t13 * t32)),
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
        /// ∂J^b/∂θ_k for every k, generated: 5 sin_cos, 216 multiplications, 119 additions.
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
            t7 = 0.45 + c5 * 0.1;
            t8 = s6 * t6;
            t9 = c6 * t6;
            t10 = c4 * t2 - s4 * s6;
            t11 = c4 * s5;
            t12 = c4 * t3 + s4 * c6;
            t13 = s4 * t2 + c4 * s6;
            t14 = s4 * s5;
            t15 = s4 * t3 - c4 * c6;
            t16 = c4 * t6;
            t17 = s4 * t6;
            t18 = t4 * t17 + t7 * t13;
            t19 = c5 * t17 - t7 * t14;
            t20 = t5 * t17 + t7 * t15;
            t21 = c3 * t4 + s3 * t13;
            t22 = c3 * c5 - s3 * t14;
            t23 = c3 * t5 + s3 * t15;
            t24 = s3 * t4 - c3 * t13;
            t25 = s3 * c5 + c3 * t14;
            t26 = s3 * t5 - c3 * t15;
            t27 = c3 * t7 - s3 * t17;
            t28 = self.d1 - 0.7 - (s3 * t7 + c3 * t17);
            t29 = t10 * t28 - t16 * t24;
            t30 = t11 * t28 + t16 * t25;
            t31 = t12 * t28 - t16 * t26;
            t32 = s2 * t10 - c2 * t24;
            t33 = s2 * t11 + c2 * t25;
            t34 = s2 * t12 - c2 * t26;
            t35 = c2 * t16 + s2 * t28;
            t36 = t27 * (c2 * t10 + s2 * t24) + t21 * t35;
            t37 = t27 * (c2 * t11 - s2 * t25) - t22 * t35;
            t38 = t27 * (c2 * t12 + s2 * t26) + t23 * t35;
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
                            t23 * t37 + t22 * t38 - (t31 * t33 - t30 * t34),
                            t29 * t34 - t31 * t32 - (t21 * t38 - t23 * t36),
                            -(t30 * t32 - t29 * t33 + (t22 * t36 + t21 * t37)),
                            t23 * t33 + t22 * t34,
                            t23 * t32 - t21 * t34,
                            -(t22 * t32 + t21 * t33),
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
                            t12 * t37 - t11 * t38 - (t20 * t33 + t19 * t34),
                            t18 * t34 - t20 * t32 - (t10 * t38 - t12 * t36),
                            t19 * t32 + t18 * t33 + (t11 * t36 - t10 * t37),
                            t12 * t33 - t11 * t34,
                            t12 * t32 - t10 * t34,
                            t11 * t32 - t10 * t33,
                        ],
                        [
                            t12 * t30 - t11 * t31 - (t20 * t22 - t19 * t23),
                            -(t18 * t23 - t20 * t21 + (t10 * t31 - t12 * t29)),
                            t11 * t29 - t10 * t30 - (t19 * t21 - t18 * t22),
                            t12 * t22 + t11 * t23,
                            t10 * t23 - t12 * t21,
                            -(t11 * t21 + t10 * t22),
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
                            t9 * t33 + (t5 * t37 + c5 * t38),
                            t8 * t34 + t9 * t32 - (t4 * t38 - t5 * t36),
                            t8 * t33 - (c5 * t36 + t4 * t37),
                            t5 * t33 + c5 * t34,
                            t5 * t32 - t4 * t34,
                            -(c5 * t32 + t4 * t33),
                        ],
                        [
                            t9 * t22 + (t5 * t30 + c5 * t31),
                            -(t8 * t23 + t9 * t21 + (t4 * t31 - t5 * t29)),
                            t8 * t22 - (c5 * t29 + t4 * t30),
                            t5 * t22 - c5 * t23,
                            t4 * t23 - t5 * t21,
                            c5 * t21 - t4 * t22,
                        ],
                        [
                            -(t9 * t11 + (t5 * t19 - c5 * t20)),
                            -(t8 * t12 + t9 * t10 + (t4 * t20 - t5 * t18)),
                            -(t8 * t11 + (c5 * t18 - t4 * t19)),
                            -(t5 * t11 + c5 * t12),
                            t4 * t12 - t5 * t10,
                            c5 * t10 + t4 * t11,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            c6 * t37 - t1 * t33,
                            t0 * t34 - t1 * t32 + (s6 * t38 + c6 * t36),
                            t0 * t33 + s6 * t37,
                            c6 * t33,
                            s6 * t34 + c6 * t32,
                            s6 * t33,
                        ],
                        [
                            c6 * t30 - t1 * t22,
                            s6 * t31 + c6 * t29 - (t0 * t23 - t1 * t21),
                            t0 * t22 + s6 * t30,
                            c6 * t22,
                            -(s6 * t23 + c6 * t21),
                            s6 * t22,
                        ],
                        [
                            t1 * t11 - c6 * t19,
                            s6 * t20 + c6 * t18 - (t0 * t12 - t1 * t10),
                            -(t0 * t11 + s6 * t19),
                            -(c6 * t11),
                            -(s6 * t12 + c6 * t10),
                            -(s6 * t11),
                        ],
                        [
                            -(c5 * t1),
                            -(t0 * t5 - t1 * t4 + (s6 * t9 - c6 * t8)),
                            c5 * t0,
                            t2,
                            -(s6 * t5 + c6 * t4),
                            t3,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [t38, 0.0, -t36, t34, 0.0, -t32],
                        [t31, 0.0, -t29, -t23, 0.0, t21],
                        [t20, 0.0, -t18, -t12, 0.0, t10],
                        [-t9, 0.0, -t8, -t5, 0.0, t4],
                        [t1, 0.0, -t0, -c6, 0.0, -s6],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
    }
    /// Closed-form inverse kinematics generated by screwgen.
    ///
    /// - Class: a spherical wrist (axes 4, 5, 6 meet) after intersecting axes 1 and 2, revolute joint 3; up to 8 solutions.
    /// - Classified at compile time (parallel and intersecting within 1e-8).
    /// - The class constants computed at run time (from the struct's fields or the held joint's value), then solved by the class's straight-line kernel.
    /// - Singular where:
    ///   - wrist: axes 4 and 6 aligned
    ///   - elbow: the wrist centre, axis 3 and the shoulder point in one plane (arm stretched or folded)
    ///   - shoulder: the wrist centre on axis 1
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
            let joints = [
                sg::Joint::revolute(
                    sg::Vector3::new(0.0, 0.0, 1.0),
                    sg::Vector3::new(0.0, 0.0, self.d1),
                ),
                sg::Joint::revolute(
                    sg::Vector3::new(0.0, 1.0, 0.0),
                    sg::Vector3::new(0.0, 0.0, self.d1),
                ),
                sg::Joint::revolute(
                    sg::Vector3::new(1.0, 0.0, 0.0),
                    sg::Vector3::new(0.0, 0.0, 0.7),
                ),
                sg::Joint::revolute(
                    sg::Vector3::new(0.0, 1.0, 0.0),
                    sg::Vector3::new(0.0, 0.45, 0.7),
                ),
                sg::Joint::revolute(
                    sg::Vector3::new(0.0, 0.0, 1.0),
                    sg::Vector3::new(0.0, 0.45, 0.7),
                ),
                sg::Joint::revolute(
                    sg::Vector3::new(0.0, 1.0, 0.0),
                    sg::Vector3::new(0.0, 0.45, 0.7),
                ),
            ];
            let home_pose = sg::Se3::from_parts(
                sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
                sg::Vector3::new(0.0, 0.55, 0.7),
            );
            sg::SphericalWristConstants::new(
                    &joints,
                    &home_pose,
                    sg::Shoulder::Intersecting,
                )
                .solve(target)
        }
    }
};
