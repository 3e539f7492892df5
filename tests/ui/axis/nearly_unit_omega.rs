// An axis written with four digits is refused by default, and the message
// names the opt-in; with `normalize_axes` a genuinely wrong axis is still refused.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(revolute(omega = [0.7071, 0.7071, 0], q = [0, 0, 0]))]
struct FourDigits;

#[derive(Kinematics)]
#[chain(normalize_axes, revolute(omega = [0, 0, 1.1], q = [0, 0, 0]))]
struct TooLong;

fn main() {}
