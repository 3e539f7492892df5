//! The readers' work is linear in their input (issue 27), counted, not
//! timed: each family of pathological input the issue found (extra links,
//! long chains, mimic chains, long names, many unknown frames, a cycle,
//! many `<inertial>`s to merge) is read at size n and 4n, and the
//! allocations, the bytes allocated and the peak of live bytes, counted by
//! this binary's global allocator on the reading thread, may grow at most
//! 5× (4× and a quarter for slack; a quadratic reader grows 16×, and the
//! readers before issue 27 did, for the error messages that listed every
//! link per frame and the mimic chains, at these sizes). The peak is also
//! bounded against the input (a few dozen bytes per byte of URDF).
//!
//! Allocations count memory, and the work of any loop that allocates, not
//! a loop that only compares: the wall-clock bounds of `hostile.rs` guard
//! those (a `contains` over link names per link, 18 s on 100,000 links).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::fmt::Write;

use screwgen_urdf::{read_chain, read_tree, Rules, UrdfError};

/// What the reading thread allocated.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Work {
    allocations: u64,
    bytes: u64,
    live: i64,
    peak: i64,
}

thread_local! {
    static WORK: Cell<Work> = const {
        Cell::new(Work { allocations: 0, bytes: 0, live: 0, peak: 0 })
    };
}

/// Counts in `WORK` (per thread: the test harness runs tests in parallel).
fn record(allocated: usize, freed: usize) {
    // `try_with`: nothing to count once the thread's storage is gone.
    let _ = WORK.try_with(|work| {
        let mut w = work.get();
        if allocated > 0 {
            w.allocations += 1;
            w.bytes += allocated as u64;
        }
        w.live += allocated as i64 - freed as i64;
        w.peak = w.peak.max(w.live);
        work.set(w);
    });
}

struct Counting;

// SAFETY: every call is passed on to `System` unchanged; the counting
// touches only a thread-local `Cell` of plain integers (no allocation).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        record(layout.size(), 0);
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        record(0, layout.size());
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        record(new_size, layout.size());
        // SAFETY: the caller's contract, passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The work of `f` on this thread, what it returns included.
fn measure<T>(f: impl FnOnce() -> T) -> Work {
    WORK.with(|work| work.set(Work::default()));
    let value = f();
    let work = WORK.with(Cell::get);
    drop(value);
    work
}

/// `read` of the input of size n and of 4n: the work grows at most 5×,
/// and the peak stays within `PER_BYTE` bytes per byte of input.
fn linear<T>(family: &str, n: usize, input: impl Fn(usize) -> String, read: impl Fn(&str) -> T) {
    const PER_BYTE: i64 = 64;
    let (small, large) = (input(n), input(4 * n));
    assert!(
        large.len() >= 3 * small.len(),
        "{family}: the input grows ({} → {} bytes)",
        small.len(),
        large.len()
    );
    // Once unmeasured: the first call sets up what later calls reuse.
    drop(read(&small));
    let (a, b) = (measure(|| read(&small)), measure(|| read(&large)));
    for (what, x, y) in [
        ("allocations", a.allocations, b.allocations),
        ("bytes allocated", a.bytes, b.bytes),
        ("peak live bytes", a.peak as u64, b.peak as u64),
    ] {
        assert!(x > 0, "{family}: nothing counted");
        assert!(
            y * 4 <= x * 20,
            "{family}: {what} grew {:.1}× from n = {n} to 4n ({x} → {y})",
            y as f64 / x as f64
        );
    }
    assert!(
        b.peak <= PER_BYTE * large.len() as i64 + (1 << 20),
        "{family}: peak {} bytes for {} bytes of URDF",
        b.peak,
        large.len()
    );
}

/// A serial chain of `n` revolute joints `j0..` between links `l0..ln`,
/// `extra` in each joint after the first (`PREV`: the joint before).
fn chain_urdf(n: usize, extra: &str) -> String {
    let mut text = String::from("<robot name=\"long\">\n");
    for i in 0..=n {
        writeln!(text, "<link name=\"l{i}\"/>").unwrap();
    }
    for i in 0..n {
        let extra = match i {
            0 => String::new(),
            _ => extra.replace("PREV", &format!("j{}", i - 1)),
        };
        writeln!(
            text,
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/>\
             <origin xyz=\"0 0 0.1\" rpy=\"0 1.57079632679 0\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\"/>{extra}</joint>",
            i + 1
        )
        .unwrap();
    }
    text.push_str("</robot>\n");
    text
}

fn checked_tree(text: &str, base: &str, frames: &[&str]) -> Result<usize, UrdfError> {
    let tree = read_tree(text, base, frames)?.checked(Rules::default())?;
    Ok(tree.joints.len() + tree.frames.len())
}

fn frames(n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("l{i}")).collect()
}

#[test]
fn extra_links_are_read_in_linear_work() {
    let input = |n: usize| {
        let mut text = chain_urdf(2, "");
        let mut extra = String::new();
        for i in 0..n {
            writeln!(extra, "<link name=\"spare_{i}\"/>").unwrap();
        }
        text.insert_str(text.find("<link").unwrap(), &extra);
        text
    };
    linear("extra links", 2_000, input, |text| {
        read_chain(text, "l0", "l2").unwrap()
    });
    linear("extra links, a tree", 2_000, input, |text| {
        checked_tree(text, "l0", &["l1", "l2"]).unwrap()
    });
    // The message lists the links once, shortened.
    linear("extra links, an unknown tip", 2_000, input, |text| {
        read_chain(text, "l0", "l3").unwrap_err()
    });
}

#[test]
fn long_chains_are_read_in_linear_work() {
    let input = |n| chain_urdf(n, "");
    linear("a long chain", 1_000, input, |text| {
        let tip = format!("l{}", text.matches("<joint").count());
        read_chain(text, "l0", &tip)
            .unwrap()
            .checked(Rules::default())
            .unwrap()
    });
    linear("a long chain, every link a frame", 1_000, input, |text| {
        let names = frames(text.matches("<joint").count());
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        checked_tree(text, "l0", &names).unwrap()
    });
    linear("a long chain, an unknown tip", 1_000, input, |text| {
        // No link of a length near it: no suggestion work, which is bounded
        // by a budget (see `long_names_are_read_in_linear_work`).
        read_chain(text, "l0", "l_nowhere").unwrap_err()
    });
    linear(
        "a long chain, the tip above the base",
        1_000,
        input,
        |text| {
            let base = format!("l{}", text.matches("<joint").count());
            read_chain(text, &base, "l3").unwrap_err()
        },
    );
    // Every frame not below the base: one message each, each short.
    linear("a long chain, frames not below", 1_000, input, |text| {
        let count = text.matches("<joint").count();
        let names = frames(count - 1);
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        read_tree(text, &format!("l{count}"), &names).unwrap_err()
    });
}

#[test]
fn mimic_chains_are_resolved_in_linear_work() {
    let mimic = "<mimic joint=\"PREV\" multiplier=\"1\" offset=\"0.001\"/>";
    let input = |n| chain_urdf(n, mimic);
    let tip = |text: &str| format!("l{}", text.matches("<joint").count());
    linear("a mimic chain", 1_000, input, |text| {
        checked_tree(text, "l0", &[&tip(text)]).unwrap()
    });
    // A mistyped master in the middle: one message.
    let broken = |n: usize| {
        chain_urdf(n, mimic).replace(
            &format!("<mimic joint=\"j{}\"", n / 2),
            &format!("<mimic joint=\"j{}x\"", n / 2),
        )
    };
    linear("a broken mimic chain", 1_000, broken, |text| {
        read_tree(text, "l0", &[&tip(text)]).unwrap_err()
    });
}

#[test]
fn long_names_are_read_in_linear_work() {
    // A long joint name mimicking a mistyped master.
    let input = |n: usize| {
        let long = "a".repeat(n);
        chain_urdf(2, "<mimic joint=\"PREV\"/>")
            .replace("\"j0\"", &format!("\"{long}\""))
            .replace("\"j1\"", &format!("\"{long}b\""))
            .replace(
                &format!("<mimic joint=\"{long}\"/>"),
                &format!("<mimic joint=\"{long}c\"/>"),
            )
    };
    linear("a long name", 20_000, input, |text| {
        read_tree(text, "l0", &["l2"]).unwrap_err()
    });
    // Long link names that are not there, with suggestions looked for.
    let links = |n: usize| {
        let mut text = chain_urdf(2, "");
        for i in 0..n / 100 {
            writeln!(text, "<link name=\"{}{i}\"/>", "b".repeat(100)).unwrap();
        }
        text.replace("</robot>\n", "") + "</robot>\n"
    };
    linear("long link names, an unknown tip", 20_000, links, |text| {
        read_chain(text, "l0", &format!("{}x", "b".repeat(100))).unwrap_err()
    });
}

#[test]
fn many_unknown_frames_are_reported_in_linear_work() {
    // n links and n / 10 frames that are none of them.
    let input = |n| chain_urdf(n, "");
    linear("unknown frames", 1_000, input, |text| {
        let links = text.matches("<link").count();
        let names: Vec<String> = (0..links / 10).map(|i| format!("missing_{i}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        read_tree(text, "l0", &names).unwrap_err()
    });
}

#[test]
fn a_cycle_is_found_in_linear_work() {
    let input = |n| {
        let cycle = "<joint name=\"c0\" type=\"fixed\"><parent link=\"x2\"/><child link=\"x0\"/></joint>\
                     <joint name=\"c1\" type=\"fixed\"><parent link=\"x0\"/><child link=\"x1\"/></joint>\
                     <joint name=\"c2\" type=\"fixed\"><parent link=\"x1\"/><child link=\"x2\"/></joint>\
                     <joint name=\"into\" type=\"fixed\"><parent link=\"x2\"/><child link=\"l0\"/></joint>\
                     <link name=\"x0\"/><link name=\"x1\"/><link name=\"x2\"/></robot>";
        chain_urdf(n, "").replace("</robot>", cycle)
    };
    linear("a cycle", 1_000, input, |text| {
        let tip = format!("l{}", text.matches("type=\"revolute\"").count());
        read_chain(text, "l0", &tip).unwrap_err()
    });
}

#[test]
fn inertials_are_merged_in_linear_work() {
    // One moving joint, then n links with an <inertial> each behind fixed
    // joints: all merged into its body; and a tree of n moving joints,
    // each link with an <inertial>.
    let inertial = "<inertial><origin xyz=\"0.01 0 0.02\" rpy=\"0.1 0 0\"/><mass value=\"0.5\"/>\
                    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"/>\
                    </inertial>";
    let rigid = move |n: usize| {
        let mut text = String::from("<robot name=\"rigid\"><link name=\"base\"/>");
        write!(text, "<link name=\"r0\">{inertial}</link>").unwrap();
        text.push_str(
            "<joint name=\"drive\" type=\"continuous\"><parent link=\"base\"/>\
             <child link=\"r0\"/><axis xyz=\"0 0 1\"/></joint>",
        );
        for i in 1..=n {
            write!(
                text,
                "<link name=\"r{i}\">{inertial}</link><joint name=\"f{i}\" type=\"fixed\">\
                 <parent link=\"r{}\"/><child link=\"r{i}\"/><origin xyz=\"0 0.1 0\"/></joint>",
                i - 1
            )
            .unwrap();
        }
        text + "</robot>"
    };
    linear("inertials merged into one body", 1_000, rigid, |text| {
        let tip = format!("r{}", text.matches("type=\"fixed\"").count());
        let tree = read_tree(text, "base", &[&tip])
            .unwrap()
            .checked(Rules::default())
            .unwrap();
        assert!(tree.joints[0].joint.inertial.mass > 0.0);
        tree
    });
    let tree = move |n: usize| {
        chain_urdf(n, "").replace("\"/>\n<link", &format!("\">{inertial}</link>\n<link"))
    };
    linear("a chain with inertials", 1_000, tree, |text| {
        let names = frames(text.matches("<joint").count());
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        checked_tree(text, "l0", &names).unwrap()
    });
}
