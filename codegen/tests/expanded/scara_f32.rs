const _: () = {
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl Scara {
        /// The joints' names, base to tool (`joint_i` where the chain gives none).
        pub const JOINT_NAMES: [&'static str; 4usize] = ["j1", "j2", "j3", "j4"];
        /// The number of joints, N.
        pub const DOF: usize = 4usize;
        /// The same chain as the run-time product-of-exponentials evaluator
        /// ([`screwgen::PoeChain`]), with this struct's parameter values.
        ///
        /// # Errors
        /// When a parameter makes the chain invalid (a non-finite length, say).
        pub fn to_poe_chain(
            &self,
        ) -> ::core::result::Result<
            ::screwgen::__private::PoeChain<f32, 4usize>,
            ::screwgen::__private::ChainError,
        > {
            ::screwgen::__private::PoeChain::new(
                [
                    ::screwgen::__private::Joint::revolute(
                            ::screwgen::__private::Vector3::new(0f32, 0f32, 1f32),
                            ::screwgen::__private::Vector3::new(0f32, 0f32, 0f32),
                        )
                        .with_limits(-2.5f32, 2.5f32),
                    ::screwgen::__private::Joint::revolute(
                            ::screwgen::__private::Vector3::new(0f32, 0f32, 1f32),
                            ::screwgen::__private::Vector3::new(0.325f32, 0f32, 0f32),
                        )
                        .with_limits(-2.6f32, 2.6f32),
                    ::screwgen::__private::Joint::prismatic(
                            ::screwgen::__private::Vector3::new(0f32, 0f32, -1f32),
                        )
                        .with_limits(0f32, 0.21f32),
                    ::screwgen::__private::Joint::revolute(
                        ::screwgen::__private::Vector3::new(0f32, 0f32, -1f32),
                        ::screwgen::__private::Vector3::new(0.6f32, 0f32, 0f32),
                    ),
                ],
                ::screwgen::__private::Se3::from_parts(
                    ::screwgen::__private::Matrix3::new(
                        1f32,
                        0f32,
                        0f32,
                        0f32,
                        -1f32,
                        0f32,
                        0f32,
                        0f32,
                        -1f32,
                    ),
                    ::screwgen::__private::Vector3::new(0.6f32, 0f32, 0f32),
                ),
            )
        }
    }
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl ::screwgen::__private::LaneChain<4usize> for Scara {
        #[inline]
        fn forward_kinematics_lanes<T: ::screwgen::__private::SimdReal>(
            &self,
            theta: &[T; 4usize],
        ) -> ::screwgen::__private::LanePose<T> {
            let k0: T = ::screwgen::__private::convert::<f64, T>(0f64);
            let k6: T = ::screwgen::__private::convert::<f64, T>(-1f64);
            let k40: T = ::screwgen::__private::convert::<f64, T>(0.325f64);
            let k43: T = ::screwgen::__private::convert::<f64, T>(0.275f64);
            let [th1, th2, th3, th4] = *theta;
            let (s1, c1) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th4);
            let t23 = c1 * c2 - s1 * s2;
            let t28 = c1 * s2 + s1 * c2;
            let t33 = c4 * t23 + s4 * t28;
            let t34 = s4 * t23;
            let t35 = c4 * t28;
            ::screwgen::__private::LanePose {
                rotation: ::screwgen::__private::Matrix3::new(
                    t33,
                    -(t34 - t35),
                    k0,
                    t35 - t34,
                    -t33,
                    k0,
                    k0,
                    k0,
                    k6,
                ),
                translation: ::screwgen::__private::Vector3::new(
                    c1 * k40 + t23 * k43,
                    s1 * k40 + t28 * k43,
                    -th3,
                ),
            }
        }
        #[inline]
        fn spatial_jacobian_lanes<T: ::screwgen::__private::SimdReal>(
            &self,
            theta: &[T; 4usize],
        ) -> ::screwgen::__private::SMatrix<T, 6, 4usize> {
            let k0: T = ::screwgen::__private::convert::<f64, T>(0f64);
            let k1: T = ::screwgen::__private::convert::<f64, T>(1f64);
            let k6: T = ::screwgen::__private::convert::<f64, T>(-1f64);
            let k40: T = ::screwgen::__private::convert::<f64, T>(0.325f64);
            let k43: T = ::screwgen::__private::convert::<f64, T>(0.275f64);
            let [th1, th2, _, _] = *theta;
            let (s1, c1) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th2);
            let t41 = c1 * k40;
            let t42 = s1 * k40;
            ::screwgen::__private::SMatrix::<
                T,
                6,
                4usize,
            >::from_array_storage(
                ::screwgen::__private::ArrayStorage([
                    [k0, k0, k0, k0, k0, k1],
                    [t42, -t41, k0, k0, k0, k1],
                    [k0, k0, k6, k0, k0, k0],
                    [
                        -(t42 + (c1 * s2 + s1 * c2) * k43),
                        t41 + (c1 * c2 - s1 * s2) * k43,
                        k0,
                        k0,
                        k0,
                        k6,
                    ],
                ]),
            )
        }
        #[inline]
        fn body_jacobian_lanes<T: ::screwgen::__private::SimdReal>(
            &self,
            theta: &[T; 4usize],
        ) -> ::screwgen::__private::SMatrix<T, 6, 4usize> {
            let k0: T = ::screwgen::__private::convert::<f64, T>(0f64);
            let k1: T = ::screwgen::__private::convert::<f64, T>(1f64);
            let k6: T = ::screwgen::__private::convert::<f64, T>(-1f64);
            let k40: T = ::screwgen::__private::convert::<f64, T>(0.325f64);
            let k43: T = ::screwgen::__private::convert::<f64, T>(0.275f64);
            let [_, th2, _, th4] = *theta;
            let (s2, c2) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::SimdReal::simd_sin_cos_of(th4);
            let t99 = s4 * k43;
            let t101 = c4 * k43;
            ::screwgen::__private::SMatrix::<
                T,
                6,
                4usize,
            >::from_array_storage(
                ::screwgen::__private::ArrayStorage([
                    [
                        -(t99 - k40 * (s2 * c4 - c2 * s4)),
                        -(t101 + k40 * (c2 * c4 + s2 * s4)),
                        k0,
                        k0,
                        k0,
                        k6,
                    ],
                    [-t99, -t101, k0, k0, k0, k6],
                    [k0, k0, k1, k0, k0, k0],
                    [k0, k0, k0, k0, k0, k1],
                ]),
            )
        }
    }
    /// Generated by screwgen from a 4-joint product-of-exponentials chain. Operation counts: forward_kinematics 3 sin_cos, 12 multiplications, 7 additions; spatial_jacobian 2 sin_cos, 8 multiplications, 4 additions; body_jacobian 2 sin_cos, 8 multiplications, 4 additions; kinematics 3 sin_cos, 20 multiplications, 11 additions.
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl ::screwgen::__private::Chain<4usize> for Scara {
        type Scalar = f32;
        /// g_e(θ), generated: 3 sin_cos, 12 multiplications, 7 additions.
        #[inline]
        fn forward_kinematics(
            &self,
            theta: &[f32; 4usize],
        ) -> ::screwgen::__private::Se3<f32> {
            let [th1, th2, th3, th4] = *theta;
            let (s1, c1) = ::screwgen::__private::Real::sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::Real::sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::Real::sin_cos_of(th4);
            let t23 = c1 * c2 - s1 * s2;
            let t28 = c1 * s2 + s1 * c2;
            let t33 = c4 * t23 + s4 * t28;
            let t34 = s4 * t23;
            let t35 = c4 * t28;
            ::screwgen::__private::Se3::from_parts(
                ::screwgen::__private::Matrix3::new(
                    t33,
                    -(t34 - t35),
                    0f32,
                    t35 - t34,
                    -t33,
                    0f32,
                    0f32,
                    0f32,
                    -1f32,
                ),
                ::screwgen::__private::Vector3::new(
                    c1 * 0.325f32 + t23 * 0.275f32,
                    s1 * 0.325f32 + t28 * 0.275f32,
                    -th3,
                ),
            )
        }
        /// J^s(θ), generated: 2 sin_cos, 8 multiplications, 4 additions.
        #[inline]
        fn spatial_jacobian(
            &self,
            theta: &[f32; 4usize],
        ) -> ::screwgen::__private::SMatrix<f32, 6, 4usize> {
            let [th1, th2, _, _] = *theta;
            let (s1, c1) = ::screwgen::__private::Real::sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::Real::sin_cos_of(th2);
            let t41 = c1 * 0.325f32;
            let t42 = s1 * 0.325f32;
            ::screwgen::__private::SMatrix::<
                f32,
                6,
                4usize,
            >::from_array_storage(
                ::screwgen::__private::ArrayStorage([
                    [0f32, 0f32, 0f32, 0f32, 0f32, 1f32],
                    [t42, -t41, 0f32, 0f32, 0f32, 1f32],
                    [0f32, 0f32, -1f32, 0f32, 0f32, 0f32],
                    [
                        -(t42 + (c1 * s2 + s1 * c2) * 0.275f32),
                        t41 + (c1 * c2 - s1 * s2) * 0.275f32,
                        0f32,
                        0f32,
                        0f32,
                        -1f32,
                    ],
                ]),
            )
        }
        /// J^b(θ), generated: 2 sin_cos, 8 multiplications, 4 additions.
        #[inline]
        fn body_jacobian(
            &self,
            theta: &[f32; 4usize],
        ) -> ::screwgen::__private::SMatrix<f32, 6, 4usize> {
            let [_, th2, _, th4] = *theta;
            let (s2, c2) = ::screwgen::__private::Real::sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::Real::sin_cos_of(th4);
            let t99 = s4 * 0.275f32;
            let t101 = c4 * 0.275f32;
            ::screwgen::__private::SMatrix::<
                f32,
                6,
                4usize,
            >::from_array_storage(
                ::screwgen::__private::ArrayStorage([
                    [
                        -(t99 - 0.325f32 * (s2 * c4 - c2 * s4)),
                        -(t101 + 0.325f32 * (c2 * c4 + s2 * s4)),
                        0f32,
                        0f32,
                        0f32,
                        -1f32,
                    ],
                    [-t99, -t101, 0f32, 0f32, 0f32, -1f32],
                    [0f32, 0f32, 1f32, 0f32, 0f32, 0f32],
                    [0f32, 0f32, 0f32, 0f32, 0f32, 1f32],
                ]),
            )
        }
        /// The hybrid Jacobian of the tool point, generated: 3 sin_cos, 16 multiplications, 15 additions.
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[f32; 4usize],
            point: &::screwgen::__private::Vector3<f32>,
        ) -> ::screwgen::__private::SMatrix<f32, 6, 4usize> {
            let [th1, th2, _, th4] = *theta;
            let (s1, c1) = ::screwgen::__private::Real::sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::Real::sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::Real::sin_cos_of(th4);
            let t23 = c1 * c2 - s1 * s2;
            let t28 = c1 * s2 + s1 * c2;
            let t33 = c4 * t23 + s4 * t28;
            let t34 = s4 * t23;
            let t35 = c4 * t28;
            let t41 = c1 * 0.325f32;
            let t42 = s1 * 0.325f32;
            let t46 = t41 + t23 * 0.275f32;
            let t47 = t42 + t28 * 0.275f32;
            let t85 = t46 + (t33 * point.x - (t34 - t35) * point.y);
            let t86 = t47 + ((t35 - t34) * point.x - t33 * point.y);
            ::screwgen::__private::SMatrix::<
                f32,
                6,
                4usize,
            >::from_array_storage(
                ::screwgen::__private::ArrayStorage([
                    [-t86, t85, 0f32, 0f32, 0f32, 1f32],
                    [-(t86 - t42), t85 - t41, 0f32, 0f32, 0f32, 1f32],
                    [0f32, 0f32, -1f32, 0f32, 0f32, 0f32],
                    [t86 - t47, -(t85 - t46), 0f32, 0f32, 0f32, -1f32],
                ]),
            )
        }
        /// The coordinate Jacobian ∂p/∂θ of the tool point, generated: 3 sin_cos, 16 multiplications, 15 additions.
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[f32; 4usize],
            point: &::screwgen::__private::Vector3<f32>,
        ) -> ::screwgen::__private::SMatrix<f32, 3, 4usize> {
            let [th1, th2, _, th4] = *theta;
            let (s1, c1) = ::screwgen::__private::Real::sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::Real::sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::Real::sin_cos_of(th4);
            let t23 = c1 * c2 - s1 * s2;
            let t28 = c1 * s2 + s1 * c2;
            let t33 = c4 * t23 + s4 * t28;
            let t34 = s4 * t23;
            let t35 = c4 * t28;
            let t41 = c1 * 0.325f32;
            let t42 = s1 * 0.325f32;
            let t46 = t41 + t23 * 0.275f32;
            let t47 = t42 + t28 * 0.275f32;
            let t85 = t46 + (t33 * point.x - (t34 - t35) * point.y);
            let t86 = t47 + ((t35 - t34) * point.x - t33 * point.y);
            ::screwgen::__private::SMatrix::<
                f32,
                3,
                4usize,
            >::from_array_storage(
                ::screwgen::__private::ArrayStorage([
                    [-t86, t85, 0f32],
                    [-(t86 - t42), t85 - t41, 0f32],
                    [0f32, 0f32, -1f32],
                    [t86 - t47, -(t85 - t46), 0f32],
                ]),
            )
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f32; 2]>; 4usize] {
            [
                ::core::option::Option::Some([-2.5f32, 2.5f32]),
                ::core::option::Option::Some([-2.6f32, 2.6f32]),
                ::core::option::Option::Some([0f32, 0.21f32]),
                ::core::option::Option::None,
            ]
        }
        /// g_e, J^s and J^b together, generated: 3 sin_cos, 20 multiplications, 11 additions.
        #[inline]
        fn kinematics(
            &self,
            theta: &[f32; 4usize],
        ) -> ::screwgen::__private::PoseAndJacobians<f32, 4usize> {
            let [th1, th2, th3, th4] = *theta;
            let (s1, c1) = ::screwgen::__private::Real::sin_cos_of(th1);
            let (s2, c2) = ::screwgen::__private::Real::sin_cos_of(th2);
            let (s4, c4) = ::screwgen::__private::Real::sin_cos_of(th4);
            let t23 = c1 * c2 - s1 * s2;
            let t28 = c1 * s2 + s1 * c2;
            let t33 = c4 * t23 + s4 * t28;
            let t34 = s4 * t23;
            let t35 = c4 * t28;
            let t41 = c1 * 0.325f32;
            let t42 = s1 * 0.325f32;
            let t46 = t41 + t23 * 0.275f32;
            let t47 = t42 + t28 * 0.275f32;
            let t99 = s4 * 0.275f32;
            let t101 = c4 * 0.275f32;
            ::screwgen::__private::PoseAndJacobians {
                pose: ::screwgen::__private::Se3::from_parts(
                    ::screwgen::__private::Matrix3::new(
                        t33,
                        -(t34 - t35),
                        0f32,
                        t35 - t34,
                        -t33,
                        0f32,
                        0f32,
                        0f32,
                        -1f32,
                    ),
                    ::screwgen::__private::Vector3::new(t46, t47, -th3),
                ),
                spatial_jacobian: ::screwgen::__private::SMatrix::<
                    f32,
                    6,
                    4usize,
                >::from_array_storage(
                    ::screwgen::__private::ArrayStorage([
                        [0f32, 0f32, 0f32, 0f32, 0f32, 1f32],
                        [t42, -t41, 0f32, 0f32, 0f32, 1f32],
                        [0f32, 0f32, -1f32, 0f32, 0f32, 0f32],
                        [-t47, t46, 0f32, 0f32, 0f32, -1f32],
                    ]),
                ),
                body_jacobian: ::screwgen::__private::SMatrix::<
                    f32,
                    6,
                    4usize,
                >::from_array_storage(
                    ::screwgen::__private::ArrayStorage([
                        [
                            -(t99 - 0.325f32 * (s2 * c4 - c2 * s4)),
                            -(t101 + 0.325f32 * (c2 * c4 + s2 * s4)),
                            0f32,
                            0f32,
                            0f32,
                            -1f32,
                        ],
                        [-t99, -t101, 0f32, 0f32, 0f32, -1f32],
                        [0f32, 0f32, 1f32, 0f32, 0f32, 0f32],
                        [0f32, 0f32, 0f32, 0f32, 0f32, 1f32],
                    ]),
                ),
            }
        }
    }
};
