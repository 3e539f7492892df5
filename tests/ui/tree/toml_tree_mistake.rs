//! A tree in a TOML file with mimic joints that follow each other: the
//! errors name the file and the line, and the tree's items are still there.
use screwgen::{Kinematics, Tree};

#[derive(Kinematics)]
#[chain(file = "fixtures/looped_tree.toml")]
struct Looped;

fn main() {
    let names: [&str; 1] = Looped::FRAME_NAMES;
    let _ = names;
    let theta = [0.0; Looped::DOF];
    let _ = Looped.frame_poses(&theta);
    let _: Result<screwgen::PoeTree<f64, 0, 1, 2>, _> = Looped.to_poe_tree();
}
