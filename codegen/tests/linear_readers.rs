//! The derive's readers do work linear in their input (issue 27), counted,
//! not timed, as `screwgen-urdf`'s `tests/linear.rs` counts the reader
//! itself: the URDF tree through the derive's path (`tree_from_text`: the
//! reader, the `<inertial>`s merged, the validation and the snapping in the
//! joint frames) and the TOML tree reader (its mimic chains resolved once
//! per joint: cubic before, a walk to the root with a `contains` per
//! step), each at size n and 4n. The allocations, the bytes allocated and
//! the peak of live bytes on the reading thread may grow at most 5× (a
//! quadratic reader grows 16×).

use std::fmt::Write;

use screwgen_codegen::__private::description::tree_from_toml;
use screwgen_codegen::__private::source::tree_from_text;
use screwgen_codegen::__private::validate::{validate_tree_description, Settings};

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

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
        "{family}: peak {} bytes for {} bytes of input",
        b.peak,
        large.len()
    );
}

/// A URDF chain of `n` revolute joints `j0..` between links `l0..ln`, each
/// link with an `<inertial>`, `extra` in each joint after the first
/// (`PREV`: the joint before).
fn chain_urdf(n: usize, extra: &str) -> String {
    let inertial = "<inertial><origin xyz=\"0.01 0 0.02\"/><mass value=\"0.5\"/>\
                    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"/>\
                    </inertial>";
    let mut text = String::from("<robot name=\"long\">\n");
    for i in 0..=n {
        writeln!(text, "<link name=\"l{i}\">{inertial}</link>").unwrap();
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

/// A TOML tree of `n` revolute joints, each on the one before; with
/// `mimic`, each mimics the one before.
fn chain_toml(n: usize, mimic: bool) -> String {
    let mut text = String::new();
    for i in 0..n {
        text.push_str("[[joints]]\ntype = \"revolute\"\nomega = [0, 0, 1]\n");
        writeln!(text, "q = [0, {}, 0]", i as f64 * 0.1).unwrap();
        if i > 0 {
            writeln!(text, "parent = {}", i - 1).unwrap();
            if mimic {
                writeln!(
                    text,
                    "mimic = {{ joint = {}, multiplier = 1, offset = 0.001 }}",
                    i - 1
                )
                .unwrap();
            }
        }
        text.push('\n');
    }
    writeln!(text, "[[frames]]\nname = \"tip\"\nparent = {}", n - 1).unwrap();
    text
}

fn joints(text: &str) -> usize {
    text.matches("<joint").count()
}

#[test]
fn urdf_trees_are_derived_in_linear_work() {
    let settings = Settings::default();
    linear(
        "a chain, every link a frame",
        500,
        |n| chain_urdf(n, ""),
        |text| {
            let names: Vec<String> = (1..=joints(text)).map(|i| format!("l{i}")).collect();
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            tree_from_text(text, "l0", &names, settings).unwrap()
        },
    );
    let mimic = "<mimic joint=\"PREV\" multiplier=\"1\" offset=\"0.001\"/>";
    linear(
        "a mimic chain",
        500,
        |n| chain_urdf(n, mimic),
        |text| {
            let tree =
                tree_from_text(text, "l0", &[&format!("l{}", joints(text))], settings).unwrap();
            assert!(tree.joints[1..].iter().all(|joint| joint.mimic.is_some()));
            tree
        },
    );
}

#[test]
fn toml_trees_are_read_in_linear_work() {
    let settings = Settings::default();
    linear(
        "a TOML chain",
        500,
        |n| chain_toml(n, false),
        |text| validate_tree_description(&tree_from_toml(text).unwrap(), settings).unwrap(),
    );
    linear(
        "a TOML mimic chain",
        500,
        |n| chain_toml(n, true),
        |text| {
            let tree = tree_from_toml(text).unwrap();
            let last = tree.joints.last().unwrap().mimic.as_ref().unwrap();
            assert_eq!((last.master, last.multiplier), (0, 1.0));
            assert!((last.offset - 0.001 * (tree.joints.len() - 1) as f64).abs() < 1e-9);
            validate_tree_description(&tree, settings).unwrap()
        },
    );
    // The first joint mimics the last: one loop through every joint, one
    // message.
    let looped = |n: usize| {
        chain_toml(n, true).replacen(
            "omega = [0, 0, 1]\n",
            &format!("omega = [0, 0, 1]\nmimic = {{ joint = {} }}\n", n - 1),
            1,
        )
    };
    linear("a TOML mimic loop", 500, looped, |text| {
        let errors = tree_from_toml(text).unwrap_err();
        assert_eq!(errors.len(), 1, "{errors:?}");
        errors
    });
    // The first joint mimics one that is not there: one message.
    let missing = |n: usize| {
        chain_toml(n, true).replacen(
            "omega = [0, 0, 1]\n",
            &format!("omega = [0, 0, 1]\nmimic = {{ joint = {} }}\n", n),
            1,
        )
    };
    linear("a TOML mimic of no joint", 500, missing, |text| {
        let errors = tree_from_toml(text).unwrap_err();
        assert_eq!(errors.len(), 1, "{errors:?}");
        errors
    });
}
