//! The f32 bounds (kinematics, the UR5's dynamics and closed-form IK) against a fresh
//! measurement, and the output check against a real QEMU run of the firmware
//! (`tests/data/qemu-output.txt`), unchanged and corrupted.

use screwgen_firmware_check::{
    check_output, measure, measure_analytic, measure_dynamics, single, Panda, Ur5,
    ANALYTIC_ANGLE_SCALE, ANALYTIC_POSE_BOUND, JACOBIAN_BOUND, POSE_BOUND, TORQUE_BOUND,
};

const RECORDED: &str = include_str!("data/qemu-output.txt");

#[test]
fn f32_error_over_random_configurations_is_within_the_stated_bounds() {
    for (name, deviation) in [
        ("UR5", measure(&single::Ur5, &Ur5, 10_000, 1)),
        ("Panda", measure(&single::Panda, &Panda, 10_000, 2)),
    ] {
        assert!(deviation.is_within_bounds(), "{name}: {deviation:?}");
        // The measurement sees real f32 rounding (a few ulps of 1), so it is
        // not comparing f64 with itself, and the bounds are not loose by more
        // than 10x.
        assert!(deviation.pose > 0.1 * POSE_BOUND, "{name}: {deviation:?}");
        assert!(
            deviation.jacobian > 0.1 * JACOBIAN_BOUND,
            "{name}: {deviation:?}"
        );
    }
}

#[test]
fn f32_dynamics_over_random_states_is_within_the_stated_bound() {
    let found = measure_dynamics(10_000, 3);
    assert!(found.deviation.is_within_bounds(), "{found:?}");
    // Real f32 rounding of torques up to about 200 N·m, and the bound not
    // more than 10x loose.
    assert!(found.largest_torque > 100.0, "{found:?}");
    assert!(
        found.deviation.inverse.max(found.deviation.gravity) > 0.1 * TORQUE_BOUND,
        "{found:?}"
    );
}

#[test]
fn f32_closed_form_ik_over_random_targets_is_within_the_stated_bounds() {
    let found = measure_analytic(10_000, 15);
    assert!(found.deviation.is_within_bounds(), "{found:?}");
    // Real f32 error, bounds not more than 10x loose.
    assert!(
        found.deviation.scaled_angle > 0.1 * ANALYTIC_ANGLE_SCALE,
        "{found:?}"
    );
    assert!(
        found.deviation.pose > 0.1 * ANALYTIC_POSE_BOUND,
        "{found:?}"
    );
    // The sets match (count, branches, flags) but within rounding of a
    // singularity, as docs/guide/firmware.md states: at most 0.5 % of the targets, each
    // with an f64 solution where σ_min(J^s) < 1e-3.
    assert!(found.mismatched <= 50, "{found:?}");
    assert!(found.mismatched_smallest_singular_value < 1e-3, "{found:?}");
    assert!(found.solutions > 70_000, "{found:?}");
}

#[test]
fn the_recorded_firmware_output_passes() {
    let report = check_output(RECORDED).unwrap();
    assert_eq!(report.configurations, (4, 3));
    assert!(report.deviation.is_within_bounds());
    assert!(report.ik_error.1 < 1e-4);
    // Three reachable targets with 8 exact solutions, one out of reach with 4
    // least-squares ones.
    assert_eq!(report.analytic, (4, 28));
    assert!(report.analytic_deviation.is_within_bounds());
    assert_eq!(report.dynamics, 4);
    assert!(report.torque_deviation.is_within_bounds());
    assert!(report.torque_deviation.inverse > 0.0);
}

#[test]
fn a_torque_off_by_a_millinewton_metre_or_missing_fails() {
    // The upright UR5 at θ = 0: its shoulder holds −86.68273 N·m (g(θ), then τ).
    let error = check_output(&corrupted("-86.68273", "-86.68373")).unwrap_err();
    assert!(error.contains("f32 torques deviate"), "{error}");
    let line = RECORDED
        .lines()
        .find(|l| l.starts_with("dynamics ur5 6 0.1"))
        .unwrap();
    let error = check_output(&corrupted(line, &line.replace(" -1.0040133", ""))).unwrap_err();
    assert!(error.contains("expected 6 values, found 5"), "{error}");
    let error = check_output(&corrupted(
        line,
        &line.replace("| 0 0 -9.81 |", "| 0 -9.81 |"),
    ))
    .unwrap_err();
    assert!(error.contains("3 gravity components"), "{error}");
    let without: String = RECORDED
        .lines()
        .filter(|l| !l.starts_with("dynamics"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(check_output(&without)
        .unwrap_err()
        .contains("no `dynamics` line"));
}

#[test]
fn a_closed_form_solution_off_missing_or_mislabelled_fails() {
    // The target's own configuration (IK_TARGET) among its solutions, θ2 moved by 1e-4.
    let from = "solution ur5 2 true -1 -1 1 | 0.29999995 -1.0999999";
    let error =
        check_output(&corrupted(from, &from.replace("-1.0999999", "-1.0998999"))).unwrap_err();
    assert!(error.contains("f32 solutions"), "{error}");
    // One solution dropped.
    let line = RECORDED
        .lines()
        .find(|l| l.starts_with("solution ur5 1 true -1 -1 -1"))
        .unwrap();
    let error = check_output(&corrupted(&format!("{line}\n"), "")).unwrap_err();
    assert!(
        error.contains("announced 8 solutions, printed 7"),
        "{error}"
    );
    // A branch label swapped: the angles belong to another branch.
    let error = check_output(&corrupted(
        "solution ur5 0 true 1 1 1 |",
        "solution ur5 0 true 1 -1 1 |",
    ))
    .unwrap_err();
    assert!(error.contains("not among the f64 solutions"), "{error}");
    // A least-squares solution called exact.
    let error = check_output(&corrupted(
        "solution ur5 3 false 1 0 1 |",
        "solution ur5 3 true 1 0 1 |",
    ))
    .unwrap_err();
    assert!(error.contains("exact true in f32, false in f64"), "{error}");
}

/// `RECORDED` with the first occurrence of `from` replaced by `to`.
fn corrupted(from: &str, to: &str) -> String {
    assert!(RECORDED.contains(from), "{from}");
    RECORDED.replacen(from, to, 1)
}

#[test]
fn a_pose_entry_off_by_ten_micrometres_fails() {
    // The second UR5 configuration's tool x, −0.7230234 m.
    let error = check_output(&corrupted("-0.7230234", "-0.7230334")).unwrap_err();
    assert!(error.contains("f32 deviates from f64"), "{error}");
}

#[test]
fn a_jacobian_entry_off_fails() {
    let error = check_output(&corrupted("0.08871357", "0.08872357")).unwrap_err();
    assert!(error.contains("f32 deviates from f64"), "{error}");
}

#[test]
fn a_missing_entry_fails() {
    let error = check_output(&corrupted(" 0.08871357", "")).unwrap_err();
    assert!(error.contains("(Jacobians)"), "{error}");
}

#[test]
fn an_ik_solution_off_target_or_not_converged_fails() {
    let error = check_output(&corrupted("| 0.29999986", "| 0.30099986")).unwrap_err();
    assert!(error.contains("from the target"), "{error}");
    let error = check_output(&corrupted("ik ur5 6 true", "ik ur5 6 false")).unwrap_err();
    assert!(error.contains("did not converge"), "{error}");
}

#[test]
fn an_output_cut_short_fails() {
    let error = check_output(&corrupted("done", "")).unwrap_err();
    assert!(error.contains("no `done` line"), "{error}");
    let cut = RECORDED.split("kinematics panda").next().unwrap();
    assert!(check_output(cut).unwrap_err().contains("both arms"));
}
