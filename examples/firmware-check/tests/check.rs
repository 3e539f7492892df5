//! The f32 bound against a fresh measurement, and the output check against a
//! real QEMU run of the firmware (`tests/data/qemu-output.txt`), unchanged
//! and corrupted.

use screwgen_firmware_check::{
    check_output, measure, single, Panda, Ur5, JACOBIAN_BOUND, POSE_BOUND,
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
fn the_recorded_firmware_output_passes() {
    let report = check_output(RECORDED).unwrap();
    assert_eq!(report.configurations, (4, 3));
    assert!(report.deviation.is_within_bounds());
    assert!(report.ik_error.1 < 1e-4);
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
