const _: () = {
    use ::screwgen::__private as sg;
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl Snapped {
        /// The joints' names, base to tool (`joint_i` where the chain gives none).
        pub const JOINT_NAMES: [&'static str; 3] = ["joint_1", "joint_2", "joint_3"];
        /// The number of joints, N.
        pub const DOF: usize = 3;
        /// The same chain as the run-time product-of-exponentials evaluator
        /// ([`screwgen::PoeChain`]), with this struct's parameter values.
        ///
        /// # Errors
        /// When a parameter makes the chain invalid (a non-finite length, say).
        pub fn to_poe_chain(
            &self,
        ) -> ::core::result::Result<sg::PoeChain<f64, 3>, sg::ChainError> {
            sg::PoeChain::new(
                [
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.0, 1.0),
                        sg::Vector3::new(0.0, 0.0, 0.1),
                    ),
                    sg::Joint::helical(
                        sg::Vector3::new(0.0, 1.0, 0.0),
                        sg::Vector3::new(0.2, 0.0, 0.0),
                        self.h,
                    ),
                    sg::Joint::revolute(
                        sg::Vector3::new(0.0, 0.999999999993, -3.67e-6),
                        sg::Vector3::new(0.0, 0.0, 0.3),
                    ),
                ],
                sg::Se3::from_parts(
                    sg::Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0),
                    sg::Vector3::new(0.0, 0.0, 0.0),
                ),
            )
        }
    }
    sg::simd_lanes! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl sg::LaneChain<3> for Snapped {
            #[inline(always)]
            fn forward_kinematics_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
            ) -> sg::LanePose<T> {
                let [th1, th2, th3] = *theta;
                let (
                    p_h,
                    one,
                    k0,
                    k1,
                    k2,
                    k3,
                    k4,
                    k5,
                    k6,
                    k7,
                    k8,
                    k9,
                    k10,
                    k11,
                    s1,
                    c1,
                    s2,
                    c2,
                    s3,
                    c3,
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
                p_h = sg::convert::<f64, T>(self.h);
                one = T::one();
                k0 = sg::convert::<f64, T>(0.999999999993);
                k1 = sg::convert::<f64, T>(3.67e-6);
                k2 = sg::convert::<f64, T>(0.9999999999860001);
                k3 = sg::convert::<f64, T>(1.3999912340523224e-11);
                k4 = sg::convert::<f64, T>(3.6699999999743104e-6);
                k5 = sg::convert::<f64, T>(1.34689e-11);
                k6 = sg::convert::<f64, T>(0.9999999999865311);
                k7 = sg::convert::<f64, T>(0.2);
                k8 = sg::convert::<f64, T>(-0.2);
                k9 = sg::convert::<f64, T>(0.3);
                k10 = sg::convert::<f64, T>(0.2999999999979);
                k11 = sg::convert::<f64, T>(1.100999999992293e-6);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                t0 = one - c3;
                t1 = s3 * k1;
                t2 = k0 * s3;
                t3 = c3.lane_mul_add(k3, k2);
                t4 = t0 * k4;
                t5 = c3.lane_mul_add(k6, k5);
                t6 = c2 * t2;
                t7 = s2 * t2;
                t8 = s3.lane_neg_mul_add(k10, k8);
                t9 = t5.lane_neg_mul_add(k9, k9);
                t10 = c2.lane_neg_mul_add(c3, t7);
                t11 = s2.lane_mul_add(t5, t6);
                t12 = s2.lane_neg_mul_add(t4, c2 * t1);
                t13 = t0.lane_mul_add(k11, p_h * th2);
                t14 = k7 + s2.lane_mul_add(t9, c2 * t8);
                sg::LanePose {
                    rotation: sg::Matrix3::new(
                        c1.lane_neg_mul_add(t10, s1 * t1),
                        c1.lane_mul_add(t11, s1 * t4),
                        c1.lane_neg_mul_add(t12, s1 * t3),
                        -s1.lane_mul_add(t10, c1 * t1),
                        s1 * t11 - c1 * t4,
                        -s1.lane_mul_add(t12, c1 * t3),
                        -s2.lane_mul_add(c3, t6),
                        c2 * t5 - t7,
                        c2.lane_mul_add(t4, s2 * t1),
                    ),
                    translation: sg::Vector3::new(
                        s1.lane_neg_mul_add(t13, c1 * t14),
                        c1.lane_mul_add(t13, s1 * t14),
                        c2 * t9 - s2 * t8,
                    ),
                }
            }
            #[inline(always)]
            fn spatial_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
            ) -> sg::SMatrix<T, 6, 3> {
                let [th1, th2, _] = *theta;
                let (
                    p_h,
                    zero,
                    one,
                    k0,
                    k1,
                    k2,
                    k3,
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
                );
                p_h = sg::convert::<f64, T>(self.h);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.999999999993);
                k1 = sg::convert::<f64, T>(3.67e-6);
                k2 = sg::convert::<f64, T>(0.2);
                k3 = sg::convert::<f64, T>(0.3);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                t0 = p_h * th2;
                t1 = c1 * s2;
                t2 = s1 * s2;
                t3 = c1 * k2;
                t4 = s1 * k2;
                t5 = c2.lane_mul_add(k3, s2 * k2);
                t6 = s1.lane_neg_mul_add(t0, t3) - t1.lane_neg_mul_add(k3, c1 * c2 * k2);
                t7 = c1.lane_mul_add(t0, t4) - t2.lane_neg_mul_add(k3, s1 * c2 * k2);
                t8 = k1.lane_mul_add(t1, s1 * k0);
                t9 = k1.lane_neg_mul_add(t2, c1 * k0);
                t10 = c2 * k1;
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [zero, zero, zero, zero, zero, one],
                        [-(p_h * s1), p_h * c1, s1.lane_mul_add(t4, c1 * t3), -s1, c1, zero],
                        [
                            -t5.lane_mul_add(t9, t7 * t10),
                            t6 * t10 - t5 * t8,
                            t7.lane_mul_add(t8, t6 * t9),
                            -t8,
                            t9,
                            -t10,
                        ],
                    ]),
                )
            }
            #[inline(always)]
            fn body_jacobian_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
            ) -> sg::SMatrix<T, 6, 3> {
                let [_, th2, th3] = *theta;
                let (
                    p_h,
                    zero,
                    one,
                    k0,
                    k1,
                    k2,
                    k3,
                    k4,
                    k5,
                    k6,
                    k7,
                    k8,
                    k9,
                    k10,
                    k11,
                    k12,
                    k13,
                    k14,
                    s2,
                    c2,
                    s3,
                    c3,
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
                );
                p_h = sg::convert::<f64, T>(self.h);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.999999999993);
                k1 = sg::convert::<f64, T>(-3.67e-6);
                k2 = sg::convert::<f64, T>(3.67e-6);
                k3 = sg::convert::<f64, T>(0.9999999999860001);
                k4 = sg::convert::<f64, T>(1.3999912340523224e-11);
                k5 = sg::convert::<f64, T>(3.6699999999743104e-6);
                k6 = sg::convert::<f64, T>(-0.999999999993);
                k7 = sg::convert::<f64, T>(1.34689e-11);
                k8 = sg::convert::<f64, T>(0.9999999999865311);
                k9 = sg::convert::<f64, T>(0.2);
                k10 = sg::convert::<f64, T>(-0.2);
                k11 = sg::convert::<f64, T>(0.3);
                k12 = sg::convert::<f64, T>(-0.2999999999979);
                k13 = sg::convert::<f64, T>(0.2999999999979);
                k14 = sg::convert::<f64, T>(1.100999999992293e-6);
                (s2, c2) = th2.simd_sin_cos_of();
                (s3, c3) = th3.simd_sin_cos_of();
                t0 = one - c3;
                t1 = s3 * k2;
                t2 = k0 * s3;
                t3 = c3.lane_mul_add(k4, k3);
                t4 = t0 * k5;
                t5 = c3.lane_mul_add(k8, k7);
                t6 = c2 * t2;
                t7 = s2 * t2;
                t8 = s3.lane_neg_mul_add(k13, k10);
                t9 = t5.lane_neg_mul_add(k11, k11);
                t10 = t0.lane_mul_add(k14, p_h * th2);
                t11 = k9 + s2.lane_mul_add(t9, c2 * t8);
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t1.lane_neg_mul_add(t11, c2.lane_neg_mul_add(c3, t7) * t10),
                            -t4.lane_mul_add(t11, s2.lane_mul_add(t5, t6) * t10),
                            t3.lane_neg_mul_add(t11, s2.lane_neg_mul_add(t4, c2 * t1) * t10),
                            -s2.lane_mul_add(c3, t6),
                            c2 * t5 - t7,
                            c2.lane_mul_add(t4, s2 * t1),
                        ],
                        [
                            p_h.lane_neg_mul_add(t1, t2.lane_mul_add(t8, c3 * t9)),
                            p_h.lane_neg_mul_add(t4, t5.lane_neg_mul_add(t8, t2 * t9)),
                            -p_h.lane_mul_add(t3, t4.lane_mul_add(t8, t1 * t9)),
                            -t1,
                            -t4,
                            -t3,
                        ],
                        [k12, zero, zero, zero, k1, k6],
                    ]),
                )
            }
        }
    }
    /// Generated by screwgen from a 3-joint product-of-exponentials chain.
    ///
    /// Operation counts:
    /// - forward_kinematics: 3 sin_cos, 39 multiplications, 23 additions
    /// - spatial_jacobian: 2 sin_cos, 30 multiplications, 13 additions
    /// - body_jacobian: 2 sin_cos, 36 multiplications, 23 additions
    /// - kinematics: 3 sin_cos, 83 multiplications, 45 additions
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Chain<3> for Snapped {
        type Scalar = f64;
        /// g_e(θ), generated: 3 sin_cos, 39 multiplications, 23 additions.
        #[inline]
        fn forward_kinematics(&self, theta: &[f64; 3]) -> sg::Se3<f64> {
            let [th1, th2, th3] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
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
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = 1.0 - c3;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = t0 * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c2 * t2;
            t7 = s2 * t2;
            t8 = -0.2 - s3 * 0.2999999999979;
            t9 = 0.3 - t5 * 0.3;
            t10 = t7 - c2 * c3;
            t11 = t6 + s2 * t5;
            t12 = c2 * t1 - s2 * t4;
            t13 = self.h * th2 + t0 * 1.100999999992293e-6;
            t14 = 0.2 + (c2 * t8 + s2 * t9);
            sg::Se3::from_parts(
                sg::Matrix3::new(
                    s1 * t1 - c1 * t10,
                    s1 * t4 + c1 * t11,
                    s1 * t3 - c1 * t12,
                    -(c1 * t1 + s1 * t10),
                    s1 * t11 - c1 * t4,
                    -(c1 * t3 + s1 * t12),
                    -(s2 * c3 + t6),
                    c2 * t5 - t7,
                    s2 * t1 + c2 * t4,
                ),
                sg::Vector3::new(
                    c1 * t14 - s1 * t13,
                    s1 * t14 + c1 * t13,
                    c2 * t9 - s2 * t8,
                ),
            )
        }
        /// J^s(θ), generated: 2 sin_cos, 30 multiplications, 13 additions.
        #[inline]
        fn spatial_jacobian(&self, theta: &[f64; 3]) -> sg::SMatrix<f64, 6, 3> {
            let [th1, th2, _] = *theta;
            let (s1, c1, s2, c2, t0, t1, t2, t3, t4, t5, t6, t7, t8, t9, t10);
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.h * th2;
            t1 = c1 * s2;
            t2 = s1 * s2;
            t3 = c1 * 0.2;
            t4 = s1 * 0.2;
            t5 = s2 * 0.2 + c2 * 0.3;
            t6 = t3 - s1 * t0 - (c1 * c2 * 0.2 - t1 * 0.3);
            t7 = t4 + c1 * t0 - (s1 * c2 * 0.2 - t2 * 0.3);
            t8 = s1 * 0.999999999993 + 3.67e-6 * t1;
            t9 = c1 * 0.999999999993 - 3.67e-6 * t2;
            t10 = c2 * 3.67e-6;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    [-(self.h * s1), self.h * c1, c1 * t3 + s1 * t4, -s1, c1, 0.0],
                    [
                        -(t7 * t10 + t5 * t9),
                        t6 * t10 - t5 * t8,
                        t6 * t9 + t7 * t8,
                        -t8,
                        t9,
                        -t10,
                    ],
                ]),
            )
        }
        /// J^b(θ), generated: 2 sin_cos, 36 multiplications, 23 additions.
        #[inline]
        fn body_jacobian(&self, theta: &[f64; 3]) -> sg::SMatrix<f64, 6, 3> {
            let [_, th2, th3] = *theta;
            let (s2, c2, s3, c3, t0, t1, t2, t3, t4, t5, t6, t7, t8, t9, t10, t11);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = 1.0 - c3;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = t0 * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c2 * t2;
            t7 = s2 * t2;
            t8 = -0.2 - s3 * 0.2999999999979;
            t9 = 0.3 - t5 * 0.3;
            t10 = self.h * th2 + t0 * 1.100999999992293e-6;
            t11 = 0.2 + (c2 * t8 + s2 * t9);
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        (t7 - c2 * c3) * t10 - t1 * t11,
                        -((t6 + s2 * t5) * t10 + t4 * t11),
                        (c2 * t1 - s2 * t4) * t10 - t3 * t11,
                        -(s2 * c3 + t6),
                        c2 * t5 - t7,
                        s2 * t1 + c2 * t4,
                    ],
                    [
                        c3 * t9 + t2 * t8 - self.h * t1,
                        t2 * t9 - t5 * t8 - self.h * t4,
                        -(t1 * t9 + t4 * t8 + self.h * t3),
                        -t1,
                        -t4,
                        -t3,
                    ],
                    [-0.2999999999979, 0.0, 0.0, 0.0, -3.67e-6, -0.999999999993],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 3 sin_cos, 73 multiplications, 50 additions.
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[f64; 3],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 3> {
            let [th1, th2, th3] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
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
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = self.h * th2;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = (1.0 - c3) * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c1 * c2;
            t7 = c1 * s2;
            t8 = s1 * c2;
            t9 = s1 * s2;
            t10 = t2 * t6 + s1 * t4 + t5 * t7;
            t11 = t2 * t8 - c1 * t4 + t5 * t9;
            t12 = s2 * t2 - c2 * t5;
            t13 = c1 * 0.2;
            t14 = s1 * 0.2;
            t15 = s2 * 0.2 + c2 * 0.3;
            t16 = t13 - s1 * t0 - (t6 * 0.2 - t7 * 0.3);
            t17 = t14 + c1 * t0 - (t8 * 0.2 - t9 * 0.3);
            t18 = s1 * 0.999999999993 + 3.67e-6 * t7;
            t19 = c1 * 0.999999999993 - 3.67e-6 * t9;
            t20 = c2 * 3.67e-6;
            t21 = t16 - t10 * 0.3
                + ((c3 * t6 + s1 * t1 - t2 * t7) * point.x + t10 * point.y
                    - (t1 * t6 - s1 * t3 - t4 * t7) * point.z);
            t22 = t17 - t11 * 0.3
                + ((c3 * t8 - c1 * t1 - t2 * t9) * point.x + t11 * point.y
                    - (t1 * t8 + c1 * t3 - t4 * t9) * point.z);
            t23 = t15 + t12 * 0.3
                - ((s2 * c3 + c2 * t2) * point.x + t12 * point.y
                    - (s2 * t1 + c2 * t4) * point.z);
            t24 = t16 - t21;
            t25 = t17 - t22;
            t26 = t15 - t23;
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [-t22, t21, 0.0, 0.0, 0.0, 1.0],
                    [
                        c1 * t23 - self.h * s1,
                        self.h * c1 + s1 * t23,
                        s1 * (t14 - t22) + c1 * (t13 - t21),
                        -s1,
                        c1,
                        0.0,
                    ],
                    [
                        -(t19 * t26 + t20 * t25),
                        t20 * t24 - t18 * t26,
                        t18 * t25 + t19 * t24,
                        -t18,
                        t19,
                        -t20,
                    ],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of `hybrid_jacobian` (3 sin_cos, 73 multiplications, 50 additions; its angular rows cost nothing more).
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[f64; 3],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 3, 3> {
            self.hybrid_jacobian(theta, point).fixed_rows::<3>(0).into_owned()
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f64; 2]>; 3] {
            [
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
            ]
        }
        /// g_e, J^s and J^b together, generated: 3 sin_cos, 83 multiplications, 45 additions.
        #[inline]
        fn kinematics(&self, theta: &[f64; 3]) -> sg::PoseAndJacobians<f64, 3> {
            let [th1, th2, th3] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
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
            t0 = self.h * th2;
            t1 = 1.0 - c3;
            t2 = s3 * 3.67e-6;
            t3 = 0.999999999993 * s3;
            t4 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t5 = t1 * 3.6699999999743104e-6;
            t6 = 1.34689e-11 + c3 * 0.9999999999865311;
            t7 = c1 * s2;
            t8 = s1 * s2;
            t9 = c2 * t3;
            t10 = s2 * c3 + t9;
            t11 = s2 * t2 + c2 * t5;
            t12 = s2 * t3;
            t13 = c2 * t6 - t12;
            t14 = c1 * 0.2;
            t15 = s1 * 0.2;
            t16 = s2 * 0.2 + c2 * 0.3;
            t17 = t14 - s1 * t0 - (c1 * c2 * 0.2 - t7 * 0.3);
            t18 = t15 + c1 * t0 - (s1 * c2 * 0.2 - t8 * 0.3);
            t19 = s1 * 0.999999999993 + 3.67e-6 * t7;
            t20 = c1 * 0.999999999993 - 3.67e-6 * t8;
            t21 = c2 * 3.67e-6;
            t22 = -0.2 - s3 * 0.2999999999979;
            t23 = 0.3 - t6 * 0.3;
            t24 = t12 - c2 * c3;
            t25 = t9 + s2 * t6;
            t26 = c2 * t2 - s2 * t5;
            t27 = t0 + t1 * 1.100999999992293e-6;
            t28 = 0.2 + (c2 * t22 + s2 * t23);
            sg::PoseAndJacobians {
                pose: sg::Se3::from_parts(
                    sg::Matrix3::new(
                        s1 * t2 - c1 * t24,
                        s1 * t5 + c1 * t25,
                        s1 * t4 - c1 * t26,
                        -(c1 * t2 + s1 * t24),
                        s1 * t25 - c1 * t5,
                        -(c1 * t4 + s1 * t26),
                        -t10,
                        t13,
                        t11,
                    ),
                    sg::Vector3::new(
                        c1 * t28 - s1 * t27,
                        s1 * t28 + c1 * t27,
                        c2 * t23 - s2 * t22,
                    ),
                ),
                spatial_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-(self.h * s1), self.h * c1, c1 * t14 + s1 * t15, -s1, c1, 0.0],
                        [
                            -(t18 * t21 + t16 * t20),
                            t17 * t21 - t16 * t19,
                            t17 * t20 + t18 * t19,
                            -t19,
                            t20,
                            -t21,
                        ],
                    ]),
                ),
                body_jacobian: sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t24 * t27 - t2 * t28,
                            -(t25 * t27 + t5 * t28),
                            t26 * t27 - t4 * t28,
                            -t10,
                            t13,
                            t11,
                        ],
                        [
                            c3 * t23 + t3 * t22 - self.h * t2,
                            t3 * t23 - t6 * t22 - self.h * t5,
                            -(t2 * t23 + t5 * t22 + self.h * t4),
                            -t2,
                            -t5,
                            -t4,
                        ],
                        [-0.2999999999979, 0.0, 0.0, 0.0, -3.67e-6, -0.999999999993],
                    ]),
                ),
            }
        }
        /// d/dt J^s at θ̇, generated: 2 sin_cos, 57 multiplications, 25 additions.
        #[inline]
        fn spatial_jacobian_derivative(
            &self,
            theta: &[f64; 3],
            theta_dot: &[f64; 3],
        ) -> sg::SMatrix<f64, 6, 3> {
            let [th1, th2, _] = *theta;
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
                t15,
                t16,
                t17,
                t18,
                t19,
                t20,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.h * th2;
            t1 = c1 * s2;
            t2 = s1 * s2;
            t3 = c1 * 0.2;
            t4 = s1 * 0.2;
            t5 = s2 * 0.2 + c2 * 0.3;
            t6 = t3 - s1 * t0 - (c1 * c2 * 0.2 - t1 * 0.3);
            t7 = t4 + c1 * t0 - (s1 * c2 * 0.2 - t2 * 0.3);
            t8 = self.h * s1;
            t9 = self.h * c1;
            t10 = s1 * 0.999999999993 + 3.67e-6 * t1;
            t11 = c1 * 0.999999999993 - 3.67e-6 * t2;
            t12 = c2 * 3.67e-6;
            t13 = t7 * t12 + t5 * t11;
            t14 = t5 * t10 - t6 * t12;
            t15 = t6 * t11 + t7 * t10;
            t16 = t8 * theta_dot[1];
            t17 = t9 * theta_dot[1];
            t18 = (c1 * t3 + s1 * t4) * theta_dot[1];
            t19 = s1 * theta_dot[1];
            t20 = c1 * theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [
                        -(t9 * theta_dot[0]),
                        -(t8 * theta_dot[0]),
                        0.0,
                        -(c1 * theta_dot[0]),
                        -(s1 * theta_dot[0]),
                        0.0,
                    ],
                    [
                        t15 * t20 + t14 * theta_dot[0] - (t12 * t17 + t11 * t18),
                        -(t13 * theta_dot[0] - t15 * t19 + (t10 * t18 + t12 * t16)),
                        t14 * t19 + t13 * t20 - (t11 * t16 - t10 * t17),
                        -(t12 * t20 + t11 * theta_dot[0]),
                        -(t10 * theta_dot[0] + t12 * t19),
                        t10 * t20 - t11 * t19,
                    ],
                ]),
            )
        }
        /// J^s and d/dt J^s together, generated: 2 sin_cos, 57 multiplications, 25 additions.
        #[inline]
        fn spatial_jacobian_and_derivative(
            &self,
            theta: &[f64; 3],
            theta_dot: &[f64; 3],
        ) -> (sg::SMatrix<f64, 6, 3>, sg::SMatrix<f64, 6, 3>) {
            let [th1, th2, _] = *theta;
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
            t0 = self.h * th2;
            t1 = c1 * s2;
            t2 = s1 * s2;
            t3 = c1 * 0.2;
            t4 = s1 * 0.2;
            t5 = s2 * 0.2 + c2 * 0.3;
            t6 = t3 - s1 * t0 - (c1 * c2 * 0.2 - t1 * 0.3);
            t7 = t4 + c1 * t0 - (s1 * c2 * 0.2 - t2 * 0.3);
            t8 = c1 * t3 + s1 * t4;
            t9 = self.h * s1;
            t10 = self.h * c1;
            t11 = s1 * 0.999999999993 + 3.67e-6 * t1;
            t12 = c1 * 0.999999999993 - 3.67e-6 * t2;
            t13 = c2 * 3.67e-6;
            t14 = t7 * t13 + t5 * t12;
            t15 = t5 * t11 - t6 * t13;
            t16 = t6 * t12 + t7 * t11;
            t17 = t9 * theta_dot[1];
            t18 = t10 * theta_dot[1];
            t19 = t8 * theta_dot[1];
            t20 = s1 * theta_dot[1];
            t21 = c1 * theta_dot[1];
            (
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        [-t9, t10, t8, -s1, c1, 0.0],
                        [-t14, -t15, t16, -t11, t12, -t13],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            -(t10 * theta_dot[0]),
                            -(t9 * theta_dot[0]),
                            0.0,
                            -(c1 * theta_dot[0]),
                            -(s1 * theta_dot[0]),
                            0.0,
                        ],
                        [
                            t16 * t21 + t15 * theta_dot[0] - (t13 * t18 + t12 * t19),
                            -(t14 * theta_dot[0] - t16 * t20 + (t11 * t19 + t13 * t17)),
                            t15 * t20 + t14 * t21 - (t12 * t17 - t11 * t18),
                            -(t13 * t21 + t12 * theta_dot[0]),
                            -(t11 * theta_dot[0] + t13 * t20),
                            t11 * t21 - t12 * t20,
                        ],
                    ]),
                ),
            )
        }
        /// d/dt J^b at θ̇, generated: 2 sin_cos, 73 multiplications, 42 additions.
        #[inline]
        fn body_jacobian_derivative(
            &self,
            theta: &[f64; 3],
            theta_dot: &[f64; 3],
        ) -> sg::SMatrix<f64, 6, 3> {
            let [_, th2, th3] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = 1.0 - c3;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = t0 * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c2 * t2;
            t7 = s2 * c3 + t6;
            t8 = s2 * t1 + c2 * t4;
            t9 = s2 * t2;
            t10 = t9 - c2 * t5;
            t11 = -0.2 - s3 * 0.2999999999979;
            t12 = 0.3 - t5 * 0.3;
            t13 = c3 * t12 + t2 * t11 - self.h * t1;
            t14 = t2 * t12 - t5 * t11 - self.h * t4;
            t15 = t1 * t12 + t4 * t11 + self.h * t3;
            t16 = self.h * th2 + t0 * 1.100999999992293e-6;
            t17 = 0.2 + (c2 * t11 + s2 * t12);
            t18 = (t9 - c2 * c3) * t16 - t1 * t17;
            t19 = (t6 + s2 * t5) * t16 + t4 * t17;
            t20 = (c2 * t1 - s2 * t4) * t16 - t3 * t17;
            t21 = 0.2999999999979 * theta_dot[2];
            t22 = 3.67e-6 * theta_dot[2];
            t23 = 0.999999999993 * theta_dot[2];
            t24 = t14 * theta_dot[1];
            t25 = t15 * theta_dot[1];
            t26 = t1 * theta_dot[1];
            t27 = t21 - t13 * theta_dot[1];
            t28 = t22 + t4 * theta_dot[1];
            t29 = t23 + t3 * theta_dot[1];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        t10 * t25 - t8 * t24 + (t19 * t29 + t20 * t28),
                        -(t8 * t27 + t7 * t25 + (t20 * t26 - t18 * t29)),
                        -(t7 * t24 + t10 * t27 + (t18 * t28 + t19 * t26)),
                        t10 * t29 + t8 * t28,
                        -(t8 * t26 + t7 * t29),
                        t7 * t28 - t10 * t26,
                    ],
                    [
                        -(t14 * t23 + t15 * t22),
                        t3 * t21 + t13 * t23,
                        -(t4 * t21 + t13 * t22),
                        t4 * t23 - t3 * t22,
                        -(t1 * t23),
                        t1 * t22,
                    ],
                    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                ]),
            )
        }
        /// d/dt of the hybrid Jacobian of the tool point at θ̇, generated: 3 sin_cos, 109 multiplications, 70 additions.
        #[inline]
        fn hybrid_jacobian_derivative(
            &self,
            theta: &[f64; 3],
            theta_dot: &[f64; 3],
            point: &sg::Vector3<f64>,
        ) -> sg::SMatrix<f64, 6, 3> {
            let [th1, th2, th3] = *theta;
            let (
                s1,
                c1,
                s2,
                c2,
                s3,
                c3,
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
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = self.h * th2;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = (1.0 - c3) * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c1 * c2;
            t7 = c1 * s2;
            t8 = s1 * c2;
            t9 = s1 * s2;
            t10 = t2 * t6 + s1 * t4 + t5 * t7;
            t11 = t2 * t8 - c1 * t4 + t5 * t9;
            t12 = s2 * t2 - c2 * t5;
            t13 = c1 * 0.2;
            t14 = s1 * 0.2;
            t15 = s2 * 0.2 + c2 * 0.3;
            t16 = t13 - s1 * t0 - (t6 * 0.2 - t7 * 0.3);
            t17 = t14 + c1 * t0 - (t8 * 0.2 - t9 * 0.3);
            t18 = s1 * 0.999999999993 + 3.67e-6 * t7;
            t19 = c1 * 0.999999999993 - 3.67e-6 * t9;
            t20 = c2 * 3.67e-6;
            t21 = t16 - t10 * 0.3
                + ((c3 * t6 + s1 * t1 - t2 * t7) * point.x + t10 * point.y
                    - (t1 * t6 - s1 * t3 - t4 * t7) * point.z);
            t22 = t17 - t11 * 0.3
                + ((c3 * t8 - c1 * t1 - t2 * t9) * point.x + t11 * point.y
                    - (t1 * t8 + c1 * t3 - t4 * t9) * point.z);
            t23 = t15 + t12 * 0.3
                - ((s2 * c3 + c2 * t2) * point.x + t12 * point.y
                    - (s2 * t1 + c2 * t4) * point.z);
            t24 = s1 * (t14 - t22) + c1 * (t13 - t21);
            t25 = self.h * s1 - c1 * t23;
            t26 = self.h * c1 + s1 * t23;
            t27 = t16 - t21;
            t28 = t17 - t22;
            t29 = t15 - t23;
            t30 = t19 * t29 + t20 * t28;
            t31 = t20 * t27 - t18 * t29;
            t32 = t18 * t28 + t19 * t27;
            t33 = s1 * theta_dot[1];
            t34 = c1 * theta_dot[1];
            t35 = t33 + t18 * theta_dot[2];
            t36 = t34 + t19 * theta_dot[2];
            t37 = theta_dot[0] - t20 * theta_dot[2];
            t38 = t30 * theta_dot[2];
            t39 = t31 * theta_dot[2];
            t40 = t32 * theta_dot[2];
            sg::SMatrix::from_array_storage(
                sg::ArrayStorage([
                    [
                        -(t39 + t26 * theta_dot[1] + t21 * theta_dot[0]),
                        -(t38 + t25 * theta_dot[1] + t22 * theta_dot[0]),
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    ],
                    [
                        t24 * t34 - t26 * theta_dot[0] + c1 * t40,
                        s1 * t40 - (t25 * theta_dot[0] - t24 * t33),
                        -(t26 * t33 - t25 * t34 + (s1 * t39 - c1 * t38)),
                        -(c1 * theta_dot[0]),
                        -(s1 * theta_dot[0]),
                        0.0,
                    ],
                    [
                        t32 * t36 - t31 * t37,
                        t32 * t35 - t30 * t37,
                        t30 * t36 - t31 * t35,
                        -(t20 * t34 + t19 * theta_dot[0]),
                        -(t18 * theta_dot[0] + t20 * t33),
                        t18 * t34 - t19 * t33,
                    ],
                ]),
            )
        }
        /// J̇^s θ̇, generated: 2 sin_cos, 67 multiplications, 29 additions.
        #[inline]
        fn spatial_acceleration_bias(
            &self,
            theta: &[f64; 3],
            theta_dot: &[f64; 3],
        ) -> sg::Twist<f64> {
            let [th1, th2, _] = *theta;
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
                t15,
                t16,
                t17,
                t18,
                t19,
                t20,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.h * th2;
            t1 = c1 * s2;
            t2 = s1 * s2;
            t3 = c1 * 0.2;
            t4 = s1 * 0.2;
            t5 = s2 * 0.2 + c2 * 0.3;
            t6 = t3 - s1 * t0 - (c1 * c2 * 0.2 - t1 * 0.3);
            t7 = t4 + c1 * t0 - (s1 * c2 * 0.2 - t2 * 0.3);
            t8 = self.h * s1;
            t9 = self.h * c1;
            t10 = s1 * 0.999999999993 + 3.67e-6 * t1;
            t11 = c1 * 0.999999999993 - 3.67e-6 * t2;
            t12 = c2 * 3.67e-6;
            t13 = t7 * t12 + t5 * t11;
            t14 = t5 * t10 - t6 * t12;
            t15 = t6 * t11 + t7 * t10;
            t16 = t8 * theta_dot[1];
            t17 = t9 * theta_dot[1];
            t18 = (c1 * t3 + s1 * t4) * theta_dot[1];
            t19 = s1 * theta_dot[1];
            t20 = c1 * theta_dot[1];
            sg::Twist::new(
                (t15 * t20 + t14 * theta_dot[0] - (t12 * t17 + t11 * t18)) * theta_dot[2]
                    - t9 * theta_dot[0] * theta_dot[1],
                -(t8 * theta_dot[0] * theta_dot[1]
                    + (t13 * theta_dot[0] - t15 * t19 + (t10 * t18 + t12 * t16))
                        * theta_dot[2]),
                (t14 * t19 + t13 * t20 - (t11 * t16 - t10 * t17)) * theta_dot[2],
                -(c1 * theta_dot[0] * theta_dot[1]
                    + (t12 * t20 + t11 * theta_dot[0]) * theta_dot[2]),
                -(s1 * theta_dot[0] * theta_dot[1]
                    + (t10 * theta_dot[0] + t12 * t19) * theta_dot[2]),
                -((t11 * t19 - t10 * t20) * theta_dot[2]),
            )
        }
        /// J̇^b θ̇, generated: 2 sin_cos, 85 multiplications, 48 additions.
        #[inline]
        fn body_acceleration_bias(
            &self,
            theta: &[f64; 3],
            theta_dot: &[f64; 3],
        ) -> sg::Twist<f64> {
            let [_, th2, th3] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = 1.0 - c3;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = t0 * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c2 * t2;
            t7 = s2 * c3 + t6;
            t8 = s2 * t1 + c2 * t4;
            t9 = s2 * t2;
            t10 = t9 - c2 * t5;
            t11 = -0.2 - s3 * 0.2999999999979;
            t12 = 0.3 - t5 * 0.3;
            t13 = c3 * t12 + t2 * t11 - self.h * t1;
            t14 = t2 * t12 - t5 * t11 - self.h * t4;
            t15 = t1 * t12 + t4 * t11 + self.h * t3;
            t16 = self.h * th2 + t0 * 1.100999999992293e-6;
            t17 = 0.2 + (c2 * t11 + s2 * t12);
            t18 = (t9 - c2 * c3) * t16 - t1 * t17;
            t19 = (t6 + s2 * t5) * t16 + t4 * t17;
            t20 = (c2 * t1 - s2 * t4) * t16 - t3 * t17;
            t21 = 0.2999999999979 * theta_dot[2];
            t22 = 3.67e-6 * theta_dot[2];
            t23 = 0.999999999993 * theta_dot[2];
            t24 = t14 * theta_dot[1];
            t25 = t15 * theta_dot[1];
            t26 = t1 * theta_dot[1];
            t27 = t21 - t13 * theta_dot[1];
            t28 = t22 + t4 * theta_dot[1];
            t29 = t23 + t3 * theta_dot[1];
            sg::Twist::new(
                theta_dot[0] * (t10 * t25 - t8 * t24 + (t19 * t29 + t20 * t28))
                    - theta_dot[1] * (t14 * t23 + t15 * t22),
                theta_dot[1] * (t3 * t21 + t13 * t23)
                    - theta_dot[0] * (t8 * t27 + t7 * t25 + (t20 * t26 - t18 * t29)),
                -(theta_dot[1] * (t4 * t21 + t13 * t22)
                    + theta_dot[0] * (t7 * t24 + t10 * t27 + (t18 * t28 + t19 * t26))),
                theta_dot[1] * (t4 * t23 - t3 * t22)
                    + theta_dot[0] * (t10 * t29 + t8 * t28),
                -(theta_dot[1] * (t1 * t23) + theta_dot[0] * (t8 * t26 + t7 * t29)),
                theta_dot[1] * (t1 * t22) + theta_dot[0] * (t7 * t28 - t10 * t26),
            )
        }
        /// ∂J^s/∂θ_k for every k, generated: 2 sin_cos, 44 multiplications, 21 additions.
        #[inline]
        fn spatial_jacobian_hessian(
            &self,
            theta: &[f64; 3],
        ) -> [sg::SMatrix<f64, 6, 3>; 3] {
            let [th1, th2, _] = *theta;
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
                t15,
                t16,
            );
            (s1, c1) = sg::Real::sin_cos_of(th1);
            (s2, c2) = sg::Real::sin_cos_of(th2);
            t0 = self.h * th2;
            t1 = c1 * s2;
            t2 = s1 * s2;
            t3 = c1 * 0.2;
            t4 = s1 * 0.2;
            t5 = s2 * 0.2 + c2 * 0.3;
            t6 = t3 - s1 * t0 - (c1 * c2 * 0.2 - t1 * 0.3);
            t7 = t4 + c1 * t0 - (s1 * c2 * 0.2 - t2 * 0.3);
            t8 = c1 * t3 + s1 * t4;
            t9 = self.h * s1;
            t10 = self.h * c1;
            t11 = s1 * 0.999999999993 + 3.67e-6 * t1;
            t12 = c1 * 0.999999999993 - 3.67e-6 * t2;
            t13 = c2 * 3.67e-6;
            t14 = t7 * t13 + t5 * t12;
            t15 = t5 * t11 - t6 * t13;
            t16 = t6 * t12 + t7 * t11;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [-t10, -t9, 0.0, -c1, -s1, 0.0],
                        [t15, -t14, 0.0, -t12, -t11, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [
                            c1 * t16 - (t10 * t13 + t8 * t12),
                            s1 * t16 - (t8 * t11 + t9 * t13),
                            s1 * t15 + c1 * t14 - (t9 * t12 - t10 * t11),
                            -(c1 * t13),
                            -(s1 * t13),
                            c1 * t11 - s1 * t12,
                        ],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
        /// ∂J^b/∂θ_k for every k, generated: 2 sin_cos, 74 multiplications, 43 additions.
        #[inline]
        fn body_jacobian_hessian(
            &self,
            theta: &[f64; 3],
        ) -> [sg::SMatrix<f64, 6, 3>; 3] {
            let [_, th2, th3] = *theta;
            let (
                s2,
                c2,
                s3,
                c3,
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
            );
            (s2, c2) = sg::Real::sin_cos_of(th2);
            (s3, c3) = sg::Real::sin_cos_of(th3);
            t0 = 1.0 - c3;
            t1 = s3 * 3.67e-6;
            t2 = 0.999999999993 * s3;
            t3 = 0.9999999999860001 + c3 * 1.3999912340523224e-11;
            t4 = t0 * 3.6699999999743104e-6;
            t5 = 1.34689e-11 + c3 * 0.9999999999865311;
            t6 = c2 * t2;
            t7 = s2 * c3 + t6;
            t8 = s2 * t1 + c2 * t4;
            t9 = s2 * t2;
            t10 = t9 - c2 * t5;
            t11 = -0.2 - s3 * 0.2999999999979;
            t12 = 0.3 - t5 * 0.3;
            t13 = c3 * t12 + t2 * t11 - self.h * t1;
            t14 = t2 * t12 - t5 * t11 - self.h * t4;
            t15 = t1 * t12 + t4 * t11 + self.h * t3;
            t16 = self.h * th2 + t0 * 1.100999999992293e-6;
            t17 = 0.2 + (c2 * t11 + s2 * t12);
            t18 = (t9 - c2 * c3) * t16 - t1 * t17;
            t19 = (t6 + s2 * t5) * t16 + t4 * t17;
            t20 = (c2 * t1 - s2 * t4) * t16 - t3 * t17;
            [
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            t10 * t15 - t8 * t14 + (t3 * t19 + t4 * t20),
                            t8 * t13 - t7 * t15 - (t1 * t20 - t3 * t18),
                            -(t7 * t14 - t10 * t13 + (t4 * t18 + t1 * t19)),
                            t3 * t10 + t4 * t8,
                            -(t1 * t8 + t3 * t7),
                            t4 * t7 - t1 * t10,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
                sg::SMatrix::from_array_storage(
                    sg::ArrayStorage([
                        [
                            0.999999999993 * t19 + 3.67e-6 * t20,
                            0.999999999993 * t18 - t8 * 0.2999999999979,
                            -(t10 * 0.2999999999979 + 3.67e-6 * t18),
                            0.999999999993 * t10 + 3.67e-6 * t8,
                            -(0.999999999993 * t7),
                            3.67e-6 * t7,
                        ],
                        [
                            -(0.999999999993 * t14 + 3.67e-6 * t15),
                            t3 * 0.2999999999979 + 0.999999999993 * t13,
                            -(t0 * 1.100999999984586e-6 + 3.67e-6 * t13),
                            t0 * 3.6699999999486207e-6 - 3.67e-6 * t3,
                            -(s3 * 3.6699999999743104e-6),
                            s3 * 1.34689e-11,
                        ],
                        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ]),
                ),
            ]
        }
    }
};
