// `normalize_axes` is a flag: it takes no value, and is written once.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(normalize_axes = true, revolute(omega = [0, 0, 1], q = [0, 0, 0]))]
struct WithValue;

#[derive(Kinematics)]
#[chain(normalize_axes, normalize_axes, revolute(omega = [0, 0, 1], q = [0, 0, 0]))]
struct Twice;

fn main() {}
