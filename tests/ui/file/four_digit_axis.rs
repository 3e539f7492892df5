// A URDF axis written with four digits (`0.7071 0.7071 0`) is refused by
// default; the message says how to opt in.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/four_digit_axis.urdf", base = "base", tip = "tool")]
pub struct FourDigits;

fn main() {}
