//! The set of closed-form inverse kinematics solutions.

use crate::scalar::real::{constant, Real};

/// At most this many solutions: 8 for the 6-joint classes, with room to spare.
///
/// # Example
///
/// ```
/// assert!(screwgen::MAX_SOLUTIONS >= 8);
/// ```
pub const MAX_SOLUTIONS: usize = 16;

/// Which root each stage of a closed-form solution took: +1 for the `+`
/// root of the stage's two, −1 for the `−` root, 0 where the stage had one
/// (or the class has no such stage).
///
/// - `shoulder`: the stage that places the first joints (subproblem 4 of
///   joint 1 for the three-parallel and the parallel-elbow classes; the
///   two-rotation subproblem of joints 1 and 2 for the intersecting-shoulder
///   class);
/// - `elbow`: the distance subproblem of joint 3 (or the slide of a
///   prismatic joint 3): for an arm stretched at θ3 = 0, +1 and −1 are the
///   two signs of the elbow bend;
/// - `wrist`: the wrist flip (subproblem 4 of joint 5 for the
///   three-parallel class, the two-rotation subproblem of joints 4 and 5 for
///   a spherical wrist).
///
/// # Example
///
/// ```
/// use screwgen::Branch;
///
/// let branch = Branch { shoulder: 1, elbow: -1, wrist: 1 };
/// assert_ne!(branch, Branch::default());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Branch {
    /// The shoulder stage's root: +1, −1 or 0.
    pub shoulder: i8,
    /// The elbow stage's root: +1, −1 or 0.
    pub elbow: i8,
    /// The wrist stage's root: +1, −1 or 0.
    pub wrist: i8,
}

/// One solution: the joint values, whether it is exact, its branch.
///
/// # Example
///
/// ```
/// use screwgen::{Branch, IkSolutionEntry};
///
/// let entry = IkSolutionEntry { theta: [0.5, -0.25], exact: true, branch: Branch::default() };
/// assert!(entry.exact && entry.theta[1] < 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolutionEntry<T, const N: usize> {
    /// θ, revolute angles wrapped to (−π, π].
    pub theta: [T; N],
    /// Whether the target is reached exactly (every subproblem had an exact,
    /// well-conditioned solution). False for a least-squares answer: a
    /// target out of reach, or a configuration at (within the solver's
    /// tolerance of) a singularity.
    pub exact: bool,
    /// The roots the stages took.
    pub branch: Branch,
}

/// A joint held at a value while the six others are solved: its place in
/// the chain, its value (wrapped once if revolute), and its kind. Named by
/// the generated code of a chain with a `free` joint (not public API).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldJoint<T> {
    /// The joint's index in the chain.
    pub index: usize,
    /// Its value, revolute angles wrapped to (−π, π].
    pub value: T,
    /// Whether it is revolute.
    pub revolute: bool,
}

impl<T: Real> HeldJoint<T> {
    /// The joint `index` held at `value`.
    pub fn new(index: usize, value: T, revolute: bool) -> Self {
        Self {
            index,
            value: if revolute { wrap(value) } else { value },
            revolute,
        }
    }
}

/// Every closed-form inverse kinematics solution of a target: a
/// fixed-capacity set (at most [`MAX_SOLUTIONS`]), allocation-free, exact
/// solutions first, then the least-squares ones. Revolute angles are wrapped
/// to (−π, π]; prismatic values are as solved.
///
/// # Example
///
/// ```
/// use screwgen::{AnalyticIk, Chain, Kinematics};
///
/// #[derive(Kinematics)]
/// #[chain(
///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
///     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
///     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
///     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
///     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
///     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
///     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
///     analytic_ik,
/// )]
/// struct Arm;
///
/// let theta = [0.1, -0.4, 0.9, -0.3, 0.7, 0.2];
/// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&theta), &[]);
/// assert_eq!(solutions.len(), 8);
/// assert!(solutions.iter().any(|s| s.iter().zip(&theta).all(|(a, b)| (a - b).abs() < 1e-9)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolutions<T, const N: usize> {
    entries: [IkSolutionEntry<T, N>; MAX_SOLUTIONS],
    count: usize,
    revolute: [bool; N],
    /// Set by a search class, or the refinement of a calibrated chain,
    /// that met the target near a singularity (see
    /// [`IkSolutions::near_singularity`]).
    near: bool,
}

impl<T: Real, const N: usize> IkSolutions<T, N> {
    /// An empty set for a chain whose joints are revolute where `revolute`
    /// says so (their angles are wrapped and compared modulo 2π).
    pub(crate) fn empty(revolute: [bool; N]) -> Self {
        let blank = IkSolutionEntry {
            theta: [T::zero(); N],
            exact: false,
            branch: Branch::default(),
        };
        Self {
            entries: [blank; MAX_SOLUTIONS],
            count: 0,
            revolute,
            near: false,
        }
    }

    /// Marks the set near a singularity (two roots merged or all but
    /// merged).
    pub(crate) fn mark_near_singularity(&mut self) {
        self.near = true;
    }

    /// Keeps the search's mark of `other`, a set this one is made from.
    pub(crate) fn keep_mark<const M: usize>(&mut self, other: &IkSolutions<T, M>) {
        self.near |= other.near;
    }

    /// Adds a solution, wrapping its revolute angles; exact solutions are
    /// kept before the least-squares ones. A full set ignores the rest.
    pub(crate) fn push(&mut self, mut theta: [T; N], exact: bool, branch: Branch) {
        for (value, revolute) in theta.iter_mut().zip(&self.revolute) {
            if *revolute {
                *value = wrap(*value);
            }
        }
        self.insert(theta, exact, branch);
    }

    /// Puts a solution in its place: exact ones before the least-squares
    /// ones, each kind in the order pushed. A full set ignores the rest.
    #[inline(always)]
    fn insert(&mut self, theta: [T; N], exact: bool, branch: Branch) {
        // `>=`, not `==`: the optimiser then knows `at` < MAX_SOLUTIONS
        // below, and no bounds check survives.
        if self.count >= MAX_SOLUTIONS {
            return;
        }
        let mut at = self.count;
        if exact {
            while at > 0 && !self.entries[at - 1].exact {
                self.entries[at] = self.entries[at - 1];
                at -= 1;
            }
        }
        // `get_mut`: the optimiser loses `at` < MAX_SOLUTIONS in the loop.
        if let Some(slot) = self.entries.get_mut(at) {
            *slot = IkSolutionEntry {
                theta,
                exact,
                branch,
            };
            self.count += 1;
        }
    }

    /// Takes out solution `index` (the others keep their order).
    pub(crate) fn remove(&mut self, index: usize) {
        if index < self.count {
            self.entries.copy_within(index + 1..self.count, index);
            self.count -= 1;
        }
    }

    /// Which joints are revolute.
    #[inline(always)]
    pub(crate) fn revolute_joints(&self) -> [bool; N] {
        self.revolute
    }

    /// An empty set for six solved joints of kinds `solved` and, for N = 7,
    /// the `held` one inserted at its place.
    #[inline(always)]
    pub(crate) fn empty_holding(solved: [bool; 6], held: &Option<HeldJoint<T>>) -> Self {
        Self::empty(Self::inserted(solved, held.map(|h| (h.index, h.revolute))))
    }

    /// The six solved values with the held one inserted (N = 6 without one,
    /// N = 7 with one).
    ///
    /// Index-free (the six are taken in order from an iterator), so no
    /// bounds check survives: the firmware's no-panic proof covers it.
    #[inline(always)]
    fn inserted<V: Copy>(solved: [V; 6], held: Option<(usize, V)>) -> [V; N] {
        let [first, ..] = solved;
        let mut rest = solved.into_iter();
        let mut out = [first; N];
        for (i, slot) in out.iter_mut().enumerate() {
            let value = match held {
                Some((index, value)) if i == index => Some(value),
                _ => rest.next(),
            };
            if let Some(value) = value {
                *slot = value;
            }
        }
        out
    }

    /// [`push_wrapped`](Self::push_wrapped) of six solved values and the
    /// `held` one.
    #[inline(always)]
    pub(crate) fn push_holding(
        &mut self,
        theta: [T; 6],
        exact: bool,
        branch: Branch,
        held: &Option<HeldJoint<T>>,
    ) {
        let theta = Self::inserted(theta, held.map(|h| (h.index, h.value)));
        self.push_wrapped(theta, exact, branch);
    }

    /// Adds a solution whose revolute angles are already within [−π, π]
    /// (−π is moved to π); exact solutions are kept before the
    /// least-squares ones. A full set ignores the rest.
    #[inline(always)]
    pub(crate) fn push_wrapped(&mut self, mut theta: [T; N], exact: bool, branch: Branch) {
        for (value, revolute) in theta.iter_mut().zip(&self.revolute) {
            if *revolute && *value <= -T::pi() {
                *value = far_wrap(*value);
            }
        }
        self.insert(theta, exact, branch);
    }

    /// The number of solutions.
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// // A target 10 m away: no exact solution, least-squares ones only.
    /// let mut target = Arm.forward_kinematics(&[0.0; 6]);
    /// target.translation.x += 10.0;
    /// let solutions = Arm.analytic_ik(&target, &[]);
    /// assert!(solutions.len() > 0 && solutions.exact_count() == 0);
    /// ```
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether there is no solution.
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&[0.3; 6]), &[]);
    /// assert!(!solutions.is_empty());
    /// assert!(solutions.within_limits(&[Some([0.0, 0.0]); 6]).is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// How many solutions are exact (they come first).
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&[0.3; 6]), &[]);
    /// assert_eq!(solutions.exact_count(), 8);
    /// ```
    pub fn exact_count(&self) -> usize {
        self.entries[..self.count]
            .iter()
            .filter(|e| e.exact)
            .count()
    }

    /// Whether the solver met the target near a singularity, where two of
    /// its solutions merge: a root where a search's equations are
    /// ill-conditioned (the 1D search's error with a slope below 0.01, the
    /// 2D search's Jacobian near singular), or a least-squares solution
    /// (two roots merged into one, kept within 1e-5 of the target). Next to
    /// a singularity two solutions lie closer together than a search's
    /// sampling resolves, so one of them may be missing or returned for
    /// both; where the flag is down, the searches were tested to find every
    /// source configuration (4000 random ones of the 1D search's offset
    /// Panda, 6000 of the 2D search's arms: every source missed was
    /// flagged).
    ///
    /// The searches (the chains with no closed form) set it, and so does
    /// the Newton refinement of a chain accepted within a tolerance (a
    /// calibrated one, solved by its idealised chain's closed form), where
    /// a root stays least squares within 1e-5 of the target: the idealised
    /// pair merged where the chain's two roots lie a few milliradians apart
    /// (tested on a calibrated UR10: its one source missed in 1000 is
    /// marked). The closed form of an exact chain never sets it: it finds
    /// every solution whatever the target, and marks those at a singularity
    /// least squares (`exact: false` in [`entries`](Self::entries)). Kept
    /// by [`within_limits`](Self::within_limits).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{AnalyticIk, Chain, Kinematics};
    ///
    /// // The Panda with joints 3 and 5 off the base axis and joint 7 held:
    /// // no closed form, the 1D search.
    /// #[derive(Kinematics)]
    /// #[chain(
    ///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    ///     revolute(omega = [0, 1, 0], q = [0, 0, 0.333]),
    ///     revolute(omega = [0, 0, 1], q = [0.05, 0, 0]),
    ///     revolute(omega = [0, -1, 0], q = [0.1325, 0, 0.649]),
    ///     revolute(omega = [0, 0, 1], q = [0.05, 0, 0]),
    ///     revolute(omega = [0, -1, 0], q = [0.05, 0, 1.033]),
    ///     revolute(omega = [0, 0, -1], q = [0.138, 0, 0], name = "joint7"),
    ///     g0(rotation = [[1, 0, 0], [0, -1, 0], [0, 0, -1]], translation = [0.138, 0, 0.926]),
    ///     analytic_ik(free = ["joint7"]),
    /// )]
    /// struct OffsetPanda;
    ///
    /// let clear = [0.3, -0.4, 0.2, -1.9, 0.1, 1.6, 0.0];
    /// let solutions = OffsetPanda.analytic_ik(&OffsetPanda.forward_kinematics(&clear), &[0.0]);
    /// assert!(!solutions.near_singularity());
    /// // Three roots of the search all but merged (the body Jacobian's least
    /// // singular value 1.8e-6): flagged.
    /// let merged = [
    ///     -0.2681551083131324, -1.3270056503462042, 1.4897237785561859, -0.2883454296406036,
    ///     -2.2053160254758986, 0.4804192618265952, 1.6110628809932668,
    /// ];
    /// let solutions = OffsetPanda.analytic_ik(&OffsetPanda.forward_kinematics(&merged), &[merged[6]]);
    /// assert!(solutions.near_singularity());
    /// ```
    pub fn near_singularity(&self) -> bool {
        self.near
    }

    /// The joint values of each solution, exact ones first.
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// let target = Arm.forward_kinematics(&[0.3; 6]);
    /// for theta in Arm.analytic_ik(&target, &[]).iter() {
    ///     let reached = Arm.forward_kinematics(theta);
    ///     assert!((reached.translation - target.translation).norm() < 1e-10);
    /// }
    /// ```
    pub fn iter(&self) -> impl Iterator<Item = &[T; N]> + '_ {
        self.entries[..self.count].iter().map(|entry| &entry.theta)
    }

    /// Each solution with its exact flag and branch.
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&[0.3; 6]), &[]);
    /// // Both elbow roots of the first shoulder and wrist branch.
    /// let elbows: Vec<i8> = solutions
    ///     .entries()
    ///     .iter()
    ///     .filter(|e| e.branch.shoulder == 1 && e.branch.wrist == 1)
    ///     .map(|e| e.branch.elbow)
    ///     .collect();
    /// assert_eq!(elbows, [1, -1]);
    /// ```
    pub fn entries(&self) -> &[IkSolutionEntry<T, N>] {
        &self.entries[..self.count]
    }

    /// The solutions whose every joint value lies within its `[lower, upper]`
    /// (`None`: unbounded), e.g. `chain.joint_limits()`. A revolute angle
    /// counts as within when the wrapped angle, or it plus or minus 2π, is:
    /// the returned solutions hold that value.
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&[0.3; 6]), &[]);
    /// // Keep the elbow (joint 3) positive.
    /// let mut limits = [None; 6];
    /// limits[2] = Some([0.0, 3.2]);
    /// let elbow_up = solutions.within_limits(&limits);
    /// assert_eq!(elbow_up.len(), 4);
    /// assert!(elbow_up.iter().all(|theta| theta[2] >= 0.0));
    /// ```
    pub fn within_limits(&self, limits: &[Option<[T; 2]>; N]) -> Self {
        let mut kept = Self::empty(self.revolute);
        let turn: T = constant(core::f64::consts::TAU);
        'solutions: for entry in self.entries() {
            let mut theta = entry.theta;
            for ((value, limit), revolute) in theta.iter_mut().zip(limits).zip(&self.revolute) {
                let Some([lower, upper]) = *limit else {
                    continue;
                };
                let candidates = if *revolute {
                    [*value, *value - turn, *value + turn]
                } else {
                    [*value; 3]
                };
                match candidates.iter().find(|c| **c >= lower && **c <= upper) {
                    Some(inside) => *value = *inside,
                    None => continue 'solutions,
                }
            }
            kept.entries[kept.count] = IkSolutionEntry { theta, ..*entry };
            kept.count += 1;
        }
        kept.keep_mark(self);
        kept
    }

    /// The solution nearest `current` (squared distance, revolute angles
    /// compared modulo 2π), each revolute angle moved by whole turns to
    /// within π of its value in `current`: the configuration to move to
    /// from `current` without a needless turn. Exact solutions are preferred
    /// when there are any. `None` when the set is empty or `current` has a
    /// NaN or infinite entry.
    ///
    /// # Example
    ///
    /// ```
    /// # use screwgen::{AnalyticIk, Chain, Kinematics};
    /// # #[derive(Kinematics)]
    /// # #[chain(
    /// #     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
    /// #     revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
    /// #     revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
    /// #     g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
    /// #     analytic_ik,
    /// # )]
    /// # struct Arm;
    /// use core::f64::consts::TAU;
    ///
    /// let theta = [0.1, -0.4, 0.9, -0.3, 0.7, 3.0];
    /// let solutions = Arm.analytic_ik(&Arm.forward_kinematics(&theta), &[]);
    /// // The robot is at theta with its last joint one turn further on.
    /// let mut current = theta;
    /// current[5] += TAU;
    /// let nearest = solutions.nearest(&current).unwrap();
    /// assert!(nearest.iter().zip(&current).all(|(a, b)| (a - b).abs() < 1e-9));
    /// ```
    pub fn nearest(&self, current: &[T; N]) -> Option<[T; N]> {
        if !current.iter().all(|x| x.is_finite()) {
            return None;
        }
        let exact = self.exact_count();
        let candidates = if exact > 0 {
            &self.entries[..exact]
        } else {
            self.entries()
        };
        let mut best: Option<([T; N], T)> = None;
        for entry in candidates {
            let mut theta = entry.theta;
            let mut distance = T::zero();
            for ((value, now), revolute) in theta.iter_mut().zip(current).zip(&self.revolute) {
                if *revolute {
                    *value = *now + wrap(*value - *now);
                }
                distance += (*value - *now) * (*value - *now);
            }
            if distance.is_finite() && best.as_ref().is_none_or(|(_, d)| distance < *d) {
                best = Some((theta, distance));
            }
        }
        best.map(|(theta, _)| theta)
    }

    /// The same solutions with the held joint's `value` inserted at `index`:
    /// a set of an M = N + 1 joint chain from the N-joint chain solved with
    /// that joint held.
    pub(crate) fn with_held_joint<const M: usize>(
        &self,
        index: usize,
        value: T,
        revolute: bool,
    ) -> IkSolutions<T, M> {
        assert!(M == N + 1 && index < M, "a held joint adds one joint");
        let mut mask = [revolute; M];
        for (slot, source) in (0..M).filter(|&i| i != index).zip(0..N) {
            mask[slot] = self.revolute[source];
        }
        let mut expanded = IkSolutions::empty(mask);
        // The solved angles are wrapped already: only the held one needs it.
        let value = if revolute { wrap(value) } else { value };
        for entry in self.entries() {
            let mut theta = [value; M];
            for (slot, source) in (0..M).filter(|&i| i != index).zip(0..N) {
                theta[slot] = entry.theta[source];
            }
            expanded.push_wrapped(theta, entry.exact, entry.branch);
        }
        expanded.keep_mark(self);
        expanded
    }
}

/// [`wrap`] out of line: inlined, the compiler evaluates its `round`
/// speculatively wherever an angle might need it.
#[cold]
#[inline(never)]
pub(crate) fn far_wrap<T: Real>(angle: T) -> T {
    wrap(angle)
}

/// An angle wrapped to (−π, π].
pub(crate) fn wrap<T: Real>(angle: T) -> T {
    let turn: T = constant(core::f64::consts::TAU);
    let mut wrapped = angle - turn * (angle / turn).round();
    if wrapped <= -T::pi() {
        wrapped += turn;
    } else if wrapped > T::pi() {
        wrapped -= turn;
    }
    wrapped
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_wrap_into_the_half_open_interval() {
        use core::f64::consts::PI;
        assert_eq!(wrap(PI), PI);
        assert_eq!(wrap(-PI), PI);
        assert!((wrap(3.0 * PI + 0.5) - (-PI + 0.5)).abs() < 1e-12);
        assert!((wrap(-0.25 - 4.0 * PI) - -0.25).abs() < 1e-12);
        assert_eq!(wrap(0.0), 0.0);
    }

    #[test]
    fn exact_solutions_come_before_least_squares_ones() {
        let mut set = IkSolutions::<f64, 2>::empty([true, false]);
        set.push([0.1, 5.0], false, Branch::default());
        set.push([7.0, 5.0], true, Branch::default());
        set.push([0.3, -9.0], false, Branch::default());
        set.push([0.4, 1.0], true, Branch::default());
        let flags: Vec<bool> = set.entries().iter().map(|e| e.exact).collect();
        assert_eq!(flags, [true, true, false, false]);
        // The revolute angle is wrapped, the prismatic value is not.
        assert!((set.entries()[0].theta[0] - (7.0 - core::f64::consts::TAU)).abs() < 1e-15);
        assert_eq!(set.entries()[3].theta[1], -9.0);
        assert_eq!(set.exact_count(), 2);
    }

    #[test]
    fn the_nearest_solution_wraps_whole_turns() {
        let mut set = IkSolutions::<f64, 2>::empty([true, true]);
        set.push([3.0, 0.0], true, Branch::default());
        set.push([0.0, 0.0], true, Branch::default());
        // −3.1 is 0.18 from 3.0 across the ±π seam, 3.1 from 0.
        let nearest = set.nearest(&[-3.1, 0.0]).unwrap();
        assert!((nearest[0] - (3.0 - core::f64::consts::TAU)).abs() < 1e-12);
    }

    #[test]
    fn a_held_joint_value_is_wrapped_once() {
        let held = HeldJoint::new(2, 7.0, true);
        assert!((held.value - (7.0 - core::f64::consts::TAU)).abs() < 1e-15);
        assert_eq!(HeldJoint::new(2, 7.0, false).value, 7.0);
        let mut set = IkSolutions::<f64, 7>::empty_holding([true; 6], &Some(held));
        set.push_holding(
            [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
            true,
            Branch::default(),
            &Some(held),
        );
        assert_eq!(set.entries()[0].theta[..2], [0.1, 0.2]);
        assert_eq!(set.entries()[0].theta[2], held.value);
        assert_eq!(set.entries()[0].theta[3..], [0.3, 0.4, 0.5, 0.6]);
    }

    #[test]
    fn a_held_joint_is_inserted_at_its_place() {
        let mut set = IkSolutions::<f64, 2>::empty([true, false]);
        set.push([0.5, 2.0], true, Branch::default());
        let expanded: IkSolutions<f64, 3> = set.with_held_joint(1, 0.25, true);
        assert_eq!(expanded.entries()[0].theta, [0.5, 0.25, 2.0]);
        assert_eq!(expanded.revolute, [true, true, false]);
    }
}
