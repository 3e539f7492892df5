//! Small inputs that used to cost a lot (issue 27): each must answer in a
//! fraction of a second and a few MB beyond the input. The bounds below are
//! generous (10 s, for a debug build on a shared, loaded machine; alone
//! each test takes well under a second); the readers they guard against
//! took 10 s to minutes on the same inputs, in release builds.

use std::fmt::Write;
use std::time::{Duration, Instant};

use screwgen_urdf::{read_chain, read_file, read_tree, FileError, Rules, MAX_FILE_BYTES};

/// A bound no linear reader of these inputs comes near.
const QUICK: Duration = Duration::from_secs(10);

/// A serial chain of `n` revolute joints `j0..` between links `l0..ln`.
fn chain_urdf(n: usize, extra: &str) -> String {
    let mut text = String::from("<robot name=\"long\">\n");
    for i in 0..=n {
        writeln!(text, "<link name=\"l{i}\"/>").unwrap();
    }
    for i in 0..n {
        writeln!(
            text,
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/>\
             <origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\"/>{}</joint>",
            i + 1,
            if i > 0 { extra.replace("PREV", &format!("j{}", i - 1)) } else { String::new() }
        )
        .unwrap();
    }
    text.push_str("</robot>\n");
    text
}

fn timed<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let value = f();
    let took = start.elapsed();
    assert!(took < QUICK, "{what} took {took:?}");
    value
}

#[test]
fn dtd_entities_are_refused_before_they_expand() {
    // 100 bytes that would expand to 10^9 (the classic) and the nesting of
    // the issue, smaller: both stop at the DTD.
    let mut text = String::from("<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n");
    text.push_str("<!ENTITY a \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\">\n");
    for (name, previous) in [("b", "a"), ("c", "b"), ("d", "c"), ("e", "d"), ("f", "e")] {
        let refs = format!("&{previous};").repeat(10);
        writeln!(text, "<!ENTITY {name} \"{refs}\">").unwrap();
    }
    text.push_str("]>\n<robot name=\"&f;\"><link name=\"a\"/></robot>\n");
    let error = timed("a DTD", || read_chain(&text, "a", "a").unwrap_err());
    assert_eq!(
        error.to_string(),
        "2:1: a URDF must not have a DTD (`<!DOCTYPE ..>`): its entities can expand a small file \
         into gigabytes; remove it and write the values out"
    );
    let at = error.diagnostics()[0].position.clone().unwrap();
    assert_eq!(&text[at.range], "<!DOCTYPE");
}

#[test]
fn many_links_read_in_linear_time() {
    // 100,000 links no joint names (2.2 MB), then a two-joint chain.
    let mut text = chain_urdf(2, "");
    let mut extra = String::new();
    for i in 0..100_000 {
        writeln!(extra, "<link name=\"spare_{i}\"/>").unwrap();
    }
    text.insert_str(text.find("<link").unwrap(), &extra);
    let chain = timed("100,000 links", || read_chain(&text, "l0", "l2").unwrap());
    assert_eq!(chain.joints.len(), 2);
    // Every link listed: one message, 20 names.
    let error = timed("an unknown tip", || {
        read_chain(&text, "l0", "l3").unwrap_err()
    });
    assert!(
        error.message().ends_with("`spare_19` and 99,983 more"),
        "{}",
        error.message()
    );
}

#[test]
fn a_chain_of_20000_joints_reads_in_linear_time() {
    let text = chain_urdf(20_000, "");
    assert!(text.len() > 3_000_000);
    let chain = timed("20,000 joints", || {
        read_chain(&text, "l0", "l20000")
            .unwrap()
            .checked(Rules::default())
            .unwrap()
    });
    assert_eq!(chain.joints.len(), 20_000);
    assert!((chain.joints[19_999].point[2] - 2000.0).abs() < 1e-6);
    let last = chain.joints[19_999].position.clone().unwrap();
    assert_eq!((last.line, last.column), (40_002, 1));
    let error = timed("an unknown tip", || {
        read_chain(&text, "l0", "l20001").unwrap_err()
    });
    assert_eq!(
        error.message(),
        "no link `l20001` in the URDF (did you mean `l2000`?); its links are `l0`, `l1`, `l2`, \
         `l3`, `l4`, `l5`, `l6`, `l7`, `l8`, `l9`, `l10`, `l11`, `l12`, `l13`, `l14`, `l15`, \
         `l16`, `l17`, `l18`, `l19` and 19,981 more"
    );
    // Not below: the path is shortened too.
    let error = timed("a tip above the base", || {
        read_chain(&text, "l20000", "l3").unwrap_err()
    });
    assert_eq!(
        error.message(),
        "link `l3` is not below link `l20000`; the links from the root to it are `l0` → `l1` → \
         `l2` → `l3`"
    );
    let error = read_chain(&text, "l1", "l0").unwrap_err();
    assert_eq!(
        error.message(),
        "link `l0` is not below link `l1`; the links from the root to it are `l0`"
    );
    // A tree of the same, every link a frame.
    let frames: Vec<String> = (1..=20_000).map(|i| format!("l{i}")).collect();
    let frames: Vec<&str> = frames.iter().map(String::as_str).collect();
    let tree = timed("a tree of 20,000 frames", || {
        read_tree(&text, "l0", &frames).unwrap()
    });
    assert_eq!(tree.frames[19_999].parent, Some(19_999));
    // 20,000 frames not below the base: each message short.
    let error = timed("20,000 frames not below", || {
        read_tree(&text, "l20000", &frames[..19_999]).unwrap_err()
    });
    assert_eq!(error.diagnostics().len(), 19_999);
    assert!(error.to_string().len() < 3_000_000);
}

#[test]
fn a_cycle_is_found_in_linear_time() {
    // 20,000 joints leading into a cycle of three: one message, at the
    // first joint of the cycle.
    let mut text = chain_urdf(20_000, "");
    let cycle = "<joint name=\"c0\" type=\"fixed\"><parent link=\"x2\"/><child link=\"x0\"/></joint>\
                 <joint name=\"c1\" type=\"fixed\"><parent link=\"x0\"/><child link=\"x1\"/></joint>\
                 <joint name=\"c2\" type=\"fixed\"><parent link=\"x1\"/><child link=\"x2\"/></joint>\
                 <joint name=\"into\" type=\"fixed\"><parent link=\"x2\"/><child link=\"l0\"/></joint>\
                 <link name=\"x0\"/><link name=\"x1\"/><link name=\"x2\"/></robot>";
    text = text.replace("</robot>", cycle);
    let error = timed("a cycle", || read_chain(&text, "l0", "l20000").unwrap_err());
    assert_eq!(
        error.message(),
        "the joints `c1` → `c2` → `c0` form a cycle; a URDF is a tree with one root link"
    );
}

#[test]
fn mimic_chains_resolve_in_linear_time() {
    // 5,000 joints each mimicking the one before (cubic before: 76 s).
    let text = chain_urdf(
        5_000,
        "<mimic joint=\"PREV\" multiplier=\"1\" offset=\"0.001\"/>",
    );
    let tree = timed("a mimic chain", || {
        read_tree(&text, "l0", &["l5000"]).unwrap()
    });
    let last = tree.joints[4_999].mimic.as_ref().unwrap();
    assert_eq!((last.master, last.multiplier), (0, 1.0));
    assert!((last.offset - 4.999).abs() < 1e-9, "{}", last.offset);
    // A mistyped master in the middle: one message, where it is written.
    let bad = text.replace("<mimic joint=\"j2499\"", "<mimic joint=\"j2499x\"");
    let error = timed("a broken mimic chain", || {
        read_tree(&bad, "l0", &["l5000"]).unwrap_err()
    });
    assert_eq!(error.diagnostics().len(), 1);
    assert_eq!(
        error.message(),
        "joint `j2500` mimics `j2499x`, which is not a joint of the URDF (did you mean `j2499`?)"
    );
}

#[test]
fn long_names_get_no_suggestion() {
    // A 100,000-character joint name mimicking a mistyped master (30 s of
    // edit distance before).
    let long = "a".repeat(100_000);
    let text = chain_urdf(2, "<mimic joint=\"PREV\"/>")
        .replace("\"j0\"", &format!("\"{long}\""))
        .replace("\"j1\"", &format!("\"{long}b\""))
        .replace(
            &format!("<mimic joint=\"{long}\"/>"),
            &format!("<mimic joint=\"{long}c\"/>"),
        );
    let error = timed("a long name", || {
        read_tree(&text, "l0", &["l2"]).unwrap_err()
    });
    assert!(
        error
            .message()
            .ends_with(" (100,001 characters)`, which is not a joint of the URDF"),
        "{}",
        &error.message()[..200.min(error.message().len())]
    );
    assert!(error.message().len() < 300);
}

#[test]
fn unknown_frames_list_the_links_once() {
    // 2,000 unknown frames against 20,000 links (378 MB of messages before).
    let text = chain_urdf(20_000, "");
    let frames: Vec<String> = (0..2_000).map(|i| format!("missing_{i}")).collect();
    let frames: Vec<&str> = frames.iter().map(String::as_str).collect();
    let error = timed("2,000 unknown frames", || {
        read_tree(&text, "l0", &frames).unwrap_err()
    });
    assert_eq!(error.diagnostics().len(), 2_000);
    assert!(error.diagnostics()[0]
        .message
        .contains("its links are `l0`"));
    let second = &error.diagnostics()[1].message;
    assert!(
        second.starts_with("no link `missing_1` in the URDF; its links are `l0`, "),
        "{second}"
    );
    assert!(second.ends_with("`l19` and 19,981 more"), "{second}");
    assert!(error.to_string().len() < 1_000_000);
}

#[test]
fn composed_mimic_overflow_is_named_as_such() {
    let text = chain_urdf(3, "<mimic joint=\"PREV\" multiplier=\"1e200\"/>");
    let error = read_tree(&text, "l0", &["l3"]).unwrap_err();
    assert_eq!(error.diagnostics().len(), 1);
    assert_eq!(
        error.message(),
        "joint `j2`: mimic: composed with the mimics of its masters, the coupling to `j0` \
         overflows: θ = inf · θ_master + 0e0; a coupling's multiplier and offset must stay finite"
    );
}

#[test]
fn empty_documents_and_frame_lists_say_so() {
    let error = read_chain("<robot/>", "a", "b").unwrap_err();
    assert_eq!(
        error.message(),
        "no link `a` in the URDF; the URDF has no `<link>`"
    );
    let text = chain_urdf(1, "");
    let error = read_tree(&text, "l0", &[]).unwrap_err();
    assert_eq!(
        error.message(),
        "`frames` is empty: list the links whose poses the tree computes"
    );
}

#[test]
fn huge_numbers_print_short() {
    let text = chain_urdf(1, "").replace(
        "lower=\"-1\" upper=\"1\"",
        "lower=\"1e308\" upper=\"-2.5e-300\"",
    );
    let error = read_chain(&text, "l0", "l1")
        .unwrap()
        .checked(Rules::default())
        .unwrap_err();
    assert_eq!(
        error.message(),
        "joint 1 (`j0`): limits must be `[lower, upper]` with lower ≤ upper, found [1e308, -2.5e-300]"
    );
}

#[test]
fn files_are_read_bounded() {
    #[cfg(unix)]
    {
        let error = timed("/dev/zero", || read_file("/dev/zero".as_ref()).unwrap_err());
        assert!(matches!(error, FileError::NotAFile), "{error}");
        assert_eq!(error.to_string(), "it is not a regular file");
    }
    let dir = std::env::temp_dir().join(format!("screwgen-urdf-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    assert!(matches!(read_file(&dir), Err(FileError::NotAFile)));
    // A sparse file one byte over the limit: refused before it is read.
    let big = dir.join("big.urdf");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(MAX_FILE_BYTES + 1)
        .unwrap();
    let error = timed("a large file", || read_file(&big).unwrap_err());
    assert_eq!(
        error.to_string(),
        "it has 16777217 bytes; a description file is at most 16777216 bytes (16 MiB)"
    );
    let latin1 = dir.join("latin1.urdf");
    std::fs::write(
        &latin1,
        b"<robot name=\"r\">\n<link name=\"b\xe4se\"/></robot>",
    )
    .unwrap();
    assert_eq!(
        read_file(&latin1).unwrap_err().to_string(),
        "it is not UTF-8 text: byte 30 (line 2) is not valid UTF-8"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
