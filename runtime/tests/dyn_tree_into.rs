//! `DynTree`'s `_into` forms allocate nothing once their scratch has grown
//! (issue 24: a control loop on a run-time tree allocated its `Vec`
//! outputs per call), counted by this binary's global allocator on the
//! calling thread; the allocating forms, on the same tree, do allocate.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use screwgen::nalgebra::{DMatrix, Matrix3, Vector3};
use screwgen::{DynTree, Joint, Mimic, Se3, TreeFrame, TreeJoint};

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

struct Counting;

// SAFETY: every call is passed on to `System` unchanged; the counting
// touches only a thread-local `Cell<u64>` (no allocation).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|count| count.set(count.get() + 1));
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|count| count.set(count.get() + 1));
        // SAFETY: the caller's contract, passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

/// A torso joint and two arms of five joints, the last of the left arm
/// mimicking the right's: a frame at each hand and one on the torso.
fn two_arms() -> DynTree<f64> {
    let revolute =
        |axis: Vector3<f64>, y: f64, z: f64| Joint::revolute(axis, Vector3::new(0.1 * z, y, z));
    let mut joints = vec![TreeJoint::new(revolute(Vector3::z(), 0.0, 0.0), None)];
    for side in [1.0, -1.0] {
        for i in 0..5 {
            let parent = if i == 0 { 0 } else { joints.len() - 1 };
            let axis = [Vector3::x(), Vector3::y(), Vector3::z()][i % 3];
            joints.push(TreeJoint::new(
                revolute(axis, 0.2 * side, 0.3 * i as f64),
                Some(parent),
            ));
        }
    }
    let last = joints.len() - 1;
    joints[last] = joints[last].mimicking(Mimic::new(5, -1.0, 0.1));
    let at = |x: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(x, 0.0, 1.5));
    let frames = vec![
        TreeFrame::new(Some(5), at(0.1)),
        TreeFrame::new(Some(last), at(-0.1)),
        TreeFrame::new(Some(0), at(0.0)),
    ];
    DynTree::new(joints, frames).unwrap()
}

#[test]
fn the_into_forms_allocate_nothing() {
    let tree = two_arms();
    let (n, f) = (tree.dof(), tree.frames().len());
    assert_eq!((n, f), (10, 3));
    let mut scratch = tree.scratch();
    let mut poses = vec![Se3::identity(); f];
    let mut spatial = vec![DMatrix::zeros(6, n); f];
    let mut body = vec![DMatrix::zeros(6, n); f];
    let thetas: Vec<Vec<f64>> = (0..100)
        .map(|c| (0..n).map(|i| ((c * n + i) as f64).sin()).collect())
        .collect();
    let counted = allocations(|| {
        for theta in &thetas {
            tree.frame_poses_into(theta, &mut scratch, &mut poses);
            tree.frame_spatial_jacobians_into(theta, &mut scratch, &mut spatial);
            tree.frame_body_jacobians_into(theta, &mut body);
            tree.frame_kinematics_into(theta, &mut scratch, &mut poses, &mut spatial, &mut body);
        }
    });
    assert_eq!(counted, 0);
    // The counter counts: the allocating forms allocate their outputs and
    // scratch on every call.
    let theta = &thetas[0];
    assert!(allocations(|| drop(tree.frame_poses(theta))) >= 2);
    assert!(allocations(|| drop(tree.frame_spatial_jacobians(theta))) > f as u64);
    assert!(allocations(|| drop(tree.frame_body_jacobians(theta))) >= f as u64);
    // An empty scratch grows once, on its first use.
    let mut grown = screwgen::DynTreeScratch::default();
    assert!(allocations(|| tree.frame_poses_into(theta, &mut grown, &mut poses)) > 0);
    assert_eq!(
        allocations(|| tree.frame_poses_into(theta, &mut grown, &mut poses)),
        0
    );
    assert_eq!(poses, tree.frame_poses(theta));
}
