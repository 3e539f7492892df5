//! The URDF tree reader on arbitrary text, through both front ends: the
//! first line names the base link and the frames, the rest is the URDF.
//! The derive's path (`tree_from_text`) and the run-time loader's
//! (`read_tree` then `checked`) must accept the same files and give the
//! same numbers, bit for bit; every error must point inside the text.

use screwgen_codegen::__private::model::{Motion, Term};
use screwgen_codegen::__private::source::tree_from_text;
use screwgen_codegen::__private::validate::Settings;
use screwgen_urdf::{read_tree, Rules};

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let (names, urdf) = text.split_once('\n').unwrap_or(("base tool", text));
    let mut names = names.split(' ');
    let base = names.next().unwrap_or("base");
    let frames: Vec<&str> = names.take(8).collect();
    let loaded = read_tree(urdf, base, &frames).and_then(|tree| tree.checked(Rules::default()));
    let derived = tree_from_text(urdf, base, &frames, Settings::default());
    match (loaded, derived) {
        (Err(error), Err(diagnostics)) => {
            assert!(!diagnostics.is_empty());
            for diagnostic in error.diagnostics() {
                if let Some(at) = &diagnostic.position {
                    assert!(at.range.start <= at.range.end && at.range.end <= urdf.len());
                    assert!(at.line >= 1 && at.column >= 1);
                }
            }
            assert!(!error.to_string().is_empty());
        }
        (Ok(loaded), Ok(derived)) => {
            assert_eq!(loaded.joints.len(), derived.joints.len());
            let constant = |term: &Term| term.constant().expect("a file has constants only");
            for (read, model) in loaded.joints.iter().zip(&derived.joints) {
                let (axis, point) = match &model.joint.motion {
                    Motion::Revolute { axis, point } => {
                        (*axis, Some(point.each_ref().map(constant)))
                    }
                    Motion::Prismatic { direction } => (*direction, None),
                    Motion::Helical { .. } => panic!("a URDF has no helical joint"),
                };
                assert_eq!(read.joint.axis, axis);
                if let Some(point) = point {
                    assert_eq!(read.joint.point, point);
                }
                let limits = model
                    .joint
                    .limits
                    .as_ref()
                    .map(|l| l.each_ref().map(constant));
                assert_eq!(read.joint.limits, limits);
                assert_eq!(read.parent, model.parent);
                let coupling = |m: &screwgen_codegen::__private::model::Coupling| {
                    (m.master, m.multiplier, m.offset)
                };
                let mimic = read
                    .mimic
                    .as_ref()
                    .map(|m| (m.master, m.multiplier, m.offset));
                assert_eq!(mimic, model.mimic.as_ref().map(coupling));
            }
            for (read, model) in loaded.frames.iter().zip(&derived.frames) {
                assert_eq!(read.parent, model.parent);
                assert_eq!(read.home_pose.rotation, model.home_pose.rotation);
                let translation = model.home_pose.translation.each_ref().map(constant);
                assert_eq!(read.home_pose.translation, translation);
            }
        }
        (loaded, derived) => panic!(
            "the front ends disagree: loaded {:?}, derived {:?}",
            loaded.map(|_| ()),
            derived.map(|_| ())
        ),
    }
}
