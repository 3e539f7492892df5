const _: () = {
    use ::screwgen::__private as sg;
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    impl TwoArms {
        /// The independent joints' names, in the order of θ: depth-first
        /// from the base, children in the order the description writes them
        /// (mimic joints have no entry).
        pub const JOINT_NAMES: [&'static str; 3] = ["waist", "left", "slide"];
        /// The frames' names, in the order of the frames.
        pub const FRAME_NAMES: [&'static str; 2] = ["left_hand", "tool"];
        /// The number of independent joints, N.
        pub const DOF: usize = 3;
        /// The same tree as the run-time evaluator ([`screwgen::PoeTree`]):
        /// every joint (mimic joints too, with their couplings), parents
        /// first, and every frame.
        ///
        /// # Errors
        /// When a parameter makes the tree invalid (a non-finite length, say).
        pub fn to_poe_tree(
            &self,
        ) -> ::core::result::Result<sg::PoeTree<f64, 3, 2, 3>, sg::TreeError> {
            sg::PoeTree::new(
                [
                    sg::TreeJoint::new(
                        sg::Joint::revolute(
                            sg::Vector3::new(0.0, 0.0, 1.0),
                            sg::Vector3::new(0.0, 0.0, 0.0),
                        ),
                        ::core::option::Option::None,
                    ),
                    sg::TreeJoint::new(
                        sg::Joint::revolute(
                            sg::Vector3::new(0.0, 1.0, 0.0),
                            sg::Vector3::new(0.0, 0.2, 1.0),
                        ),
                        ::core::option::Option::Some(0),
                    ),
                    sg::TreeJoint::new(
                        sg::Joint::prismatic(sg::Vector3::new(1.0, 0.0, 0.0)),
                        ::core::option::Option::Some(0),
                    ),
                ],
                [
                    sg::TreeFrame::new(
                        ::core::option::Option::Some(1),
                        sg::Se3::from_parts(
                            sg::Matrix3::new(
                                1.0,
                                0.0,
                                0.0,
                                0.0,
                                1.0,
                                0.0,
                                0.0,
                                0.0,
                                1.0,
                            ),
                            sg::Vector3::new(self.length, 0.2, 1.0),
                        ),
                    ),
                    sg::TreeFrame::new(
                        ::core::option::Option::Some(2),
                        sg::Se3::from_parts(
                            sg::Matrix3::new(
                                1.0,
                                0.0,
                                0.0,
                                0.0,
                                1.0,
                                0.0,
                                0.0,
                                0.0,
                                1.0,
                            ),
                            sg::Vector3::new(0.0, 0.0, 1.0),
                        ),
                    ),
                ],
            )
        }
    }
    #[doc(hidden)]
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::one_configuration::TreeBodies<3, 2> for TwoArms {
        #[inline(always)]
        fn poses_body<Trig: sg::SinCosMany>(
            &self,
            theta: &[f64; 3],
        ) -> [sg::Se3<f64>; 2] {
            let mut poses = [sg::Se3::identity(); 2];
            let [th1, th2, th3] = *theta;
            let (s1, c1, s2, c2, t0, t1);
            ([s1, s2], [c1, c2]) = Trig::sin_cos_many(&[th1, th2]);
            t0 = c1 * c2;
            t1 = s1 * c2;
            poses[1] = sg::Se3::from_parts(
                sg::Matrix3::new(c1, -s1, 0.0, s1, c1, 0.0, 0.0, 0.0, 1.0),
                sg::Vector3::new(c1 * th3, s1 * th3, 1.0),
            );
            poses[0] = sg::Se3::from_parts(
                sg::Matrix3::new(t0, -s1, c1 * s2, t1, c1, s1 * s2, -s2, 0.0, c2),
                sg::Vector3::new(
                    self.length * t0 - s1 * 0.2,
                    self.length * t1 + c1 * 0.2,
                    1.0 - self.length * s2,
                ),
            );
            poses
        }
        #[inline(always)]
        fn spatial_body<Trig: sg::SinCosMany>(
            &self,
            theta: &[f64; 3],
        ) -> [sg::SMatrix<f64, 6, 3>; 2] {
            let mut jacobians = [sg::SMatrix::<f64, 6, 3>::zeros(); 2];
            let [th1, _, _] = *theta;
            let (s1, c1);
            ([s1], [c1]) = Trig::sin_cos_many(&[th1]);
            jacobians[1].data.0[2] = [c1, s1, 0.0, 0.0, 0.0, 0.0];
            jacobians[0].data.0[0] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            jacobians[1].data.0[0] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            jacobians[0].data.0[1] = [-c1, -s1, 0.0, -s1, c1, 0.0];
            jacobians
        }
        #[inline(always)]
        unsafe fn poses_and_spatial_start(
            poses: *mut [sg::Se3<f64>; 2],
            jacobians: *mut [sg::SMatrix<f64, 6, 3>; 2],
        ) {
            let _ = poses;
            unsafe {
                (*jacobians)[0].data.0[2] = [0.0; 6];
                (*jacobians)[1].data.0[1] = [0.0; 6];
            }
        }
        #[inline(always)]
        fn poses_and_spatial_into_body<Trig: sg::SinCosMany>(
            &self,
            theta: &[f64; 3],
            poses: &mut [sg::Se3<f64>; 2],
            jacobians: &mut [sg::SMatrix<f64, 6, 3>; 2],
        ) {
            let [th1, th2, th3] = *theta;
            let (s1, c1, s2, c2, t0, t1);
            ([s1, s2], [c1, c2]) = Trig::sin_cos_many(&[th1, th2]);
            jacobians[1].data.0[2] = [c1, s1, 0.0, 0.0, 0.0, 0.0];
            jacobians[0].data.0[0] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            jacobians[1].data.0[0] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            jacobians[0].data.0[1] = [-c1, -s1, 0.0, -s1, c1, 0.0];
            t0 = c1 * c2;
            t1 = s1 * c2;
            poses[1] = sg::Se3::from_parts(
                sg::Matrix3::new(c1, -s1, 0.0, s1, c1, 0.0, 0.0, 0.0, 1.0),
                sg::Vector3::new(c1 * th3, s1 * th3, 1.0),
            );
            poses[0] = sg::Se3::from_parts(
                sg::Matrix3::new(t0, -s1, c1 * s2, t1, c1, s1 * s2, -s2, 0.0, c2),
                sg::Vector3::new(
                    self.length * t0 - s1 * 0.2,
                    self.length * t1 + c1 * 0.2,
                    1.0 - self.length * s2,
                ),
            );
        }
        #[inline(always)]
        fn body_jacobians_body<Trig: sg::SinCosMany>(
            &self,
            theta: &[f64; 3],
        ) -> [sg::SMatrix<f64, 6, 3>; 2] {
            let mut jacobians = [sg::SMatrix::<f64, 6, 3>::zeros(); 2];
            let [_, th2, th3] = *theta;
            let (s2, c2);
            ([s2], [c2]) = Trig::sin_cos_many(&[th2]);
            jacobians[1].data.0[2] = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            jacobians[1].data.0[0] = [0.0, th3, 0.0, 0.0, 0.0, 1.0];
            jacobians[0].data.0[1] = [0.0, 0.0, -self.length, 0.0, 1.0, 0.0];
            jacobians[0].data.0[0] = [
                -(c2 * 0.2),
                self.length * c2,
                -(s2 * 0.2),
                -s2,
                0.0,
                c2,
            ];
            jacobians
        }
        #[inline(always)]
        unsafe fn kinematics_start(all: *mut [sg::PoseAndJacobians<f64, 3>; 2]) {
            unsafe {
                (*all)[0].spatial_jacobian.data.0[2] = [0.0; 6];
                (*all)[1].spatial_jacobian.data.0[1] = [0.0; 6];
                (*all)[0].body_jacobian.data.0[2] = [0.0; 6];
                (*all)[1].body_jacobian.data.0[1] = [0.0; 6];
            }
        }
        #[inline(always)]
        fn kinematics_into_body<Trig: sg::SinCosMany>(
            &self,
            theta: &[f64; 3],
            all: &mut [sg::PoseAndJacobians<f64, 3>; 2],
        ) {
            let [th1, th2, th3] = *theta;
            let (s1, c1, s2, c2, t0, t1);
            ([s1, s2], [c1, c2]) = Trig::sin_cos_many(&[th1, th2]);
            all[1].spatial_jacobian.data.0[2] = [c1, s1, 0.0, 0.0, 0.0, 0.0];
            all[0].spatial_jacobian.data.0[0] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            all[1].spatial_jacobian.data.0[0] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            all[1].body_jacobian.data.0[2] = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            all[0].spatial_jacobian.data.0[1] = [-c1, -s1, 0.0, -s1, c1, 0.0];
            all[1].body_jacobian.data.0[0] = [0.0, th3, 0.0, 0.0, 0.0, 1.0];
            t0 = c1 * c2;
            t1 = s1 * c2;
            all[1].pose = sg::Se3::from_parts(
                sg::Matrix3::new(c1, -s1, 0.0, s1, c1, 0.0, 0.0, 0.0, 1.0),
                sg::Vector3::new(c1 * th3, s1 * th3, 1.0),
            );
            all[0].pose = sg::Se3::from_parts(
                sg::Matrix3::new(t0, -s1, c1 * s2, t1, c1, s1 * s2, -s2, 0.0, c2),
                sg::Vector3::new(
                    self.length * t0 - s1 * 0.2,
                    self.length * t1 + c1 * 0.2,
                    1.0 - self.length * s2,
                ),
            );
            all[0].body_jacobian.data.0[1] = [0.0, 0.0, -self.length, 0.0, 1.0, 0.0];
            all[0].body_jacobian.data.0[0] = [
                -(c2 * 0.2),
                self.length * c2,
                -(s2 * 0.2),
                -s2,
                0.0,
                c2,
            ];
        }
    }
    /// Generated by screwgen from a product-of-exponentials tree of 3 joints
    /// (3 independent) and 2 frames.
    ///
    /// Operation counts:
    /// - frame_poses: 2 sin_cos, 11 multiplications, 3 additions
    /// - frame_spatial_jacobians: 1 sin_cos, 0 multiplications, 0 additions
    /// - frame_poses_and_spatial_jacobians: 2 sin_cos, 11 multiplications, 3 additions
    /// - frame_body_jacobians: 1 sin_cos, 3 multiplications, 0 additions
    /// - frame_kinematics: 2 sin_cos, 14 multiplications, 3 additions
    ///
    /// With screwgen's `simd` and `std` features, on an x86 CPU with AVX2 and FMA,
    /// every method computes the sines and cosines of all the joints in SIMD lanes,
    /// four at a time (within a few ulp of the scalar kernel's; the arithmetic is the
    /// same), with AVX-512 too the whole method compiled for it (32 registers, eight
    /// at a time), and takes the scalar path elsewhere.
    #[allow(clippy::approx_constant, clippy::excessive_precision)]
    #[automatically_derived]
    impl sg::Tree<3, 2> for TwoArms {
        type Scalar = f64;
        /// g_k(θ) of every frame, generated: 2 sin_cos, 11 multiplications, 3 additions.
        #[inline]
        fn frame_poses(&self, theta: &[f64; 3]) -> [sg::Se3<f64>; 2] {
            sg::one_configuration::frame_poses(self, theta)
        }
        /// J^s_k(θ) of every frame, generated: 1 sin_cos, 0 multiplications, 0 additions.
        #[inline]
        fn frame_spatial_jacobians(
            &self,
            theta: &[f64; 3],
        ) -> [sg::SMatrix<f64, 6, 3>; 2] {
            sg::one_configuration::frame_spatial_jacobians(self, theta)
        }
        /// g_k(θ) and J^s_k(θ) of every frame together, generated: 2 sin_cos, 11 multiplications, 3 additions.
        #[inline]
        fn frame_poses_and_spatial_jacobians(
            &self,
            theta: &[f64; 3],
        ) -> ([sg::Se3<f64>; 2], [sg::SMatrix<f64, 6, 3>; 2]) {
            sg::one_configuration::frame_poses_and_spatial_jacobians(self, theta)
        }
        /// J^b_k(θ) of every frame, generated: 1 sin_cos, 3 multiplications, 0 additions.
        #[inline]
        fn frame_body_jacobians(&self, theta: &[f64; 3]) -> [sg::SMatrix<f64, 6, 3>; 2] {
            sg::one_configuration::frame_body_jacobians(self, theta)
        }
        /// g_k, J^s_k and J^b_k of every frame together, generated: 2 sin_cos, 14 multiplications, 3 additions.
        #[inline]
        fn frame_kinematics(
            &self,
            theta: &[f64; 3],
        ) -> [sg::PoseAndJacobians<f64, 3>; 2] {
            sg::one_configuration::frame_kinematics(self, theta)
        }
        /// `frame_poses_and_spatial_jacobians` into `out`, writing only what depends on θ.
        #[inline]
        fn frame_poses_and_spatial_jacobians_into(
            &self,
            theta: &[f64; 3],
            out: &mut sg::PosesAndSpatialBuffer<Self, 3, 2>,
        ) {
            sg::one_configuration::frame_poses_and_spatial_jacobians_into(
                self,
                theta,
                out,
            )
        }
        /// `frame_kinematics` into `out`, writing only what depends on θ.
        #[inline]
        fn frame_kinematics_into(
            &self,
            theta: &[f64; 3],
            out: &mut sg::KinematicsBuffer<Self, 3, 2>,
        ) {
            sg::one_configuration::frame_kinematics_into(self, theta, out)
        }
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[f64; 2]>; 3] {
            [
                ::core::option::Option::None,
                ::core::option::Option::None,
                ::core::option::Option::None,
            ]
        }
    }
    sg::simd_lanes! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl sg::LaneTree<3, 2> for TwoArms {
            #[inline(always)]
            fn frame_poses_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
            ) -> [sg::LanePose<T>; 2] {
                let [th1, th2, th3] = *theta;
                let (p_length, zero, one, k0, s1, c1, s2, c2, t0, t1);
                p_length = sg::convert::<f64, T>(self.length);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.2);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                t0 = c1 * c2;
                t1 = s1 * c2;
                [
                    sg::LanePose {
                        rotation: sg::Matrix3::new(
                            t0,
                            -s1,
                            c1 * s2,
                            t1,
                            c1,
                            s1 * s2,
                            -s2,
                            zero,
                            c2,
                        ),
                        translation: sg::Vector3::new(
                            s1.lane_neg_mul_add(k0, p_length * t0),
                            c1.lane_mul_add(k0, p_length * t1),
                            p_length.lane_neg_mul_add(s2, one),
                        ),
                    },
                    sg::LanePose {
                        rotation: sg::Matrix3::new(c1, -s1, zero, s1, c1, zero, zero, zero, one),
                        translation: sg::Vector3::new(c1 * th3, s1 * th3, one),
                    },
                ]
            }
            #[inline(always)]
            fn frame_spatial_jacobians_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
            ) -> [sg::SMatrix<T, 6, 3>; 2] {
                let [th1, _, _] = *theta;
                let (zero, one, s1, c1);
                zero = T::zero();
                one = T::one();
                (s1, c1) = th1.simd_sin_cos_of();
                [
                    sg::SMatrix::from_array_storage(
                        sg::ArrayStorage([
                            [zero, zero, zero, zero, zero, one],
                            [-c1, -s1, zero, -s1, c1, zero],
                            [zero, zero, zero, zero, zero, zero],
                        ]),
                    ),
                    sg::SMatrix::from_array_storage(
                        sg::ArrayStorage([
                            [zero, zero, zero, zero, zero, one],
                            [zero, zero, zero, zero, zero, zero],
                            [c1, s1, zero, zero, zero, zero],
                        ]),
                    ),
                ]
            }
            #[inline(always)]
            fn frame_spatial_jacobian_columns_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
                mut columns: impl sg::JacobianColumns<T>,
            ) {
                let [th1, _, _] = *theta;
                let (zero, one, s1, c1);
                zero = T::zero();
                one = T::one();
                (s1, c1) = th1.simd_sin_cos_of();
                sg::JacobianColumns::column(
                    &mut columns,
                    &[1],
                    2,
                    ::core::option::Option::Some(&[c1, s1, zero, zero, zero, zero]),
                );
                sg::JacobianColumns::column(
                    &mut columns,
                    &[0, 1],
                    0,
                    ::core::option::Option::Some(&[zero, zero, zero, zero, zero, one]),
                );
                sg::JacobianColumns::column(
                    &mut columns,
                    &[0],
                    1,
                    ::core::option::Option::Some(&[-c1, -s1, zero, -s1, c1, zero]),
                );
                sg::JacobianColumns::column(&mut columns, &[1], 1, ::core::option::Option::None);
                sg::JacobianColumns::column(&mut columns, &[0], 2, ::core::option::Option::None);
            }
            #[inline(always)]
            fn frame_poses_lanes_each<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
                mut poses: impl sg::FramePoses<T>,
            ) {
                let [th1, th2, th3] = *theta;
                let (p_length, zero, one, k0, s1, c1, s2, c2, t0, t1);
                p_length = sg::convert::<f64, T>(self.length);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.2);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                t0 = c1 * c2;
                t1 = s1 * c2;
                sg::FramePoses::pose(
                    &mut poses,
                    1,
                    &sg::LanePose {
                        rotation: sg::Matrix3::new(c1, -s1, zero, s1, c1, zero, zero, zero, one),
                        translation: sg::Vector3::new(c1 * th3, s1 * th3, one),
                    },
                );
                sg::FramePoses::pose(
                    &mut poses,
                    0,
                    &sg::LanePose {
                        rotation: sg::Matrix3::new(
                            t0,
                            -s1,
                            c1 * s2,
                            t1,
                            c1,
                            s1 * s2,
                            -s2,
                            zero,
                            c2,
                        ),
                        translation: sg::Vector3::new(
                            s1.lane_neg_mul_add(k0, p_length * t0),
                            c1.lane_mul_add(k0, p_length * t1),
                            p_length.lane_neg_mul_add(s2, one),
                        ),
                    },
                );
            }
            #[inline(always)]
            fn frame_poses_and_spatial_jacobian_columns_lanes<T: sg::SimdReal>(
                &self,
                theta: &[T; 3],
                out: &mut (impl sg::FramePoses<T> + sg::JacobianColumns<T>),
            ) {
                let [th1, th2, th3] = *theta;
                let (p_length, zero, one, k0, s1, c1, s2, c2, t0, t1);
                p_length = sg::convert::<f64, T>(self.length);
                zero = T::zero();
                one = T::one();
                k0 = sg::convert::<f64, T>(0.2);
                (s1, c1) = th1.simd_sin_cos_of();
                (s2, c2) = th2.simd_sin_cos_of();
                sg::JacobianColumns::column(
                    &mut *out,
                    &[1],
                    2,
                    ::core::option::Option::Some(&[c1, s1, zero, zero, zero, zero]),
                );
                sg::JacobianColumns::column(
                    &mut *out,
                    &[0, 1],
                    0,
                    ::core::option::Option::Some(&[zero, zero, zero, zero, zero, one]),
                );
                sg::JacobianColumns::column(
                    &mut *out,
                    &[0],
                    1,
                    ::core::option::Option::Some(&[-c1, -s1, zero, -s1, c1, zero]),
                );
                t0 = c1 * c2;
                t1 = s1 * c2;
                sg::FramePoses::pose(
                    &mut *out,
                    1,
                    &sg::LanePose {
                        rotation: sg::Matrix3::new(c1, -s1, zero, s1, c1, zero, zero, zero, one),
                        translation: sg::Vector3::new(c1 * th3, s1 * th3, one),
                    },
                );
                sg::FramePoses::pose(
                    &mut *out,
                    0,
                    &sg::LanePose {
                        rotation: sg::Matrix3::new(
                            t0,
                            -s1,
                            c1 * s2,
                            t1,
                            c1,
                            s1 * s2,
                            -s2,
                            zero,
                            c2,
                        ),
                        translation: sg::Vector3::new(
                            s1.lane_neg_mul_add(k0, p_length * t0),
                            c1.lane_mul_add(k0, p_length * t1),
                            p_length.lane_neg_mul_add(s2, one),
                        ),
                    },
                );
                sg::JacobianColumns::column(&mut *out, &[1], 1, ::core::option::Option::None);
                sg::JacobianColumns::column(&mut *out, &[0], 2, ::core::option::Option::None);
            }
        }
    }
};
