//! Criterion's medians for the tables the benchmarks print after their
//! report (included with `#[path]` by each bench).

/// The median time of one Criterion benchmark in ns per iteration, read from
/// Criterion's estimates under the target directory (`None` if it did not
/// run).
pub fn criterion_median_ns(group: &str, id: &str) -> Option<f64> {
    use std::path::PathBuf;
    // Criterion's directory for an id: `/` and `^` become `_`.
    let directory: String = id
        .chars()
        .map(|c| if matches!(c, '/' | '^') { '_' } else { c })
        .collect();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .or_else(|| {
            let exe = std::env::current_exe().ok()?;
            exe.ancestors().nth(3).map(PathBuf::from)
        })
        .unwrap_or_else(|| PathBuf::from("target"));
    let path = target
        .join("criterion")
        .join(group)
        .join(directory)
        .join("new/estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    json["median"]["point_estimate"].as_f64()
}
