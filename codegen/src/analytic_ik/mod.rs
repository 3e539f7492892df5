//! `analytic_ik`: the chain's closed-form class, found at compile time from
//! its axes and points, and the `impl AnalyticIk<N>`: the class's constants
//! (axes, points, the home pose folded into tool-frame vectors, the fixed
//! radii, centre angles and height coefficients of the subproblems),
//! computed here in f64 and written as literals for a chain of numbers, as
//! literals and functions of the held value (a + b cos θ + c sin θ, fitted
//! here) for a chain of numbers with a held joint, or computed at run time
//! for a chain with fields, and one call of the class's straight-line
//! kernel on them
//! (`runtime/src/analysis/analytic_ik/kernels.rs`).
//!
//! Why literal constants and a kernel rather than fully expanded code: the
//! closed form branches over its roots and tests each for exactness; written
//! once in the runtime it is tested once (against the generic class solvers
//! and forward kinematics) for every chain, the generated code shows the
//! chain's own numbers, and the `#[inline]` kernel folds them.
//!
//! Two axes are parallel when the angle between their lines is at most
//! [`TOLERANCE`] radians, intersecting when not parallel and their common
//! perpendicular is at most [`TOLERANCE`] long, and neither otherwise. A
//! chain whose points depend on struct fields is classified at two sets of
//! field values and must come out the same at both.
//!
//! `analytic_ik(angle_tolerance = .., distance_tolerance = ..)` loosens the
//! two (up to [`MAX_TOLERANCE`]) for calibrated descriptions whose axes are
//! a hair off parallel or off meeting. The class constants are then those of
//! the chain's own lines, the closed form is exact only for the idealised
//! chain, and the generated code refines each solution by Newton steps on
//! the chain's own forward kinematics (`sg::refined`); the relations
//! accepted only within the loosened tolerance are listed in the impl's docs
//! and returned by `near_relations()`. Without the keys, a chain that would
//! classify within [`MAX_TOLERANCE`] gets an error naming those relations
//! and the keys that accept them.

mod classify;
mod constants;
mod emit;

use proc_macro2::TokenStream;

use crate::attr;
use crate::expand::Target;
use crate::model::Chain;
use crate::parse::{KeyValue, RawAnalyticIk};

use classify::{classify_chain, general_class, near_relations, Classified, Tolerance};

/// How far from parallel (radians) or from meeting (metres) two axes may be
/// and still count as parallel or intersecting, unless the attribute says
/// otherwise.
pub const TOLERANCE: f64 = 1e-8;

/// The largest `angle_tolerance` (radians) and `distance_tolerance` the
/// attribute accepts: beyond, the idealised chain's solutions are too far
/// from the chain's own for a few Newton steps to be sure to converge (and
/// a chain that is not calibrated but simply of another class would be
/// taken for one).
pub const MAX_TOLERANCE: f64 = 1e-3;

/// The value of `key = value`: a positive number at most [`MAX_TOLERANCE`].
fn tolerance_value(key_value: &KeyValue<syn::Expr>) -> Result<f64, syn::Error> {
    let key = &key_value.key;
    let number = |lit: &syn::Lit| match lit {
        syn::Lit::Float(float) => float.base10_parse::<f64>().ok(),
        syn::Lit::Int(int) => int.base10_parse::<f64>().ok(),
        _ => None,
    };
    let value = match &key_value.value {
        syn::Expr::Lit(lit) => number(&lit.lit),
        syn::Expr::Unary(syn::ExprUnary {
            op: syn::UnOp::Neg(_),
            expr,
            ..
        }) => match &**expr {
            syn::Expr::Lit(lit) => number(&lit.lit).map(|v| -v),
            _ => None,
        },
        _ => None,
    };
    let value = value.ok_or_else(|| {
        syn::Error::new_spanned(
            &key_value.value,
            format!("`{key}` must be a number, such as `1e-5`"),
        )
    })?;
    if !(value > 0.0 && value <= MAX_TOLERANCE) {
        return Err(syn::Error::new_spanned(
            &key_value.value,
            format!("`{key}` must be positive and at most {MAX_TOLERANCE:e}, found {value:e}"),
        ));
    }
    Ok(value)
}

/// The tolerance the attribute asks for: its keys, [`TOLERANCE`] for those
/// it does not give.
fn requested_tolerance(request: &RawAnalyticIk) -> Result<Tolerance, syn::Error> {
    let mut tolerance = Tolerance::DEFAULT;
    if let Some(angle) = &request.angle_tolerance {
        tolerance.angle = tolerance_value(angle)?;
    }
    if let Some(distance) = &request.distance_tolerance {
        tolerance.distance = tolerance_value(distance)?;
    }
    Ok(tolerance)
}

/// The error of a chain with no class within `tolerance`: `message`, and if
/// it has one within [`MAX_TOLERANCE`], the relations that are only near and
/// the keys that would accept them.
fn no_class_message(
    chain: &Chain,
    held: Option<usize>,
    tolerance: &Tolerance,
    message: String,
) -> String {
    let loosest = Tolerance {
        angle: MAX_TOLERANCE,
        distance: MAX_TOLERANCE,
    };
    let Ok(found) = classify_chain(chain, held, &loosest) else {
        return message;
    };
    let near: Vec<_> = near_relations(&found)
        .into_iter()
        .filter(|needed| {
            needed.deviation
                > if needed.parallel {
                    tolerance.angle
                } else {
                    tolerance.distance
                }
        })
        .collect();
    // The smallest power of ten at least twice the largest deviation.
    let key = |parallel: bool, name: &str| {
        let largest = near
            .iter()
            .filter(|needed| needed.parallel == parallel)
            .map(|needed| needed.deviation)
            .fold(0.0f64, f64::max);
        (largest > 0.0).then(|| {
            let value = 10f64.powi((2.0 * largest).log10().ceil() as i32);
            format!("{name} = {value:e}")
        })
    };
    let keys: Vec<String> = [
        key(true, attr::ANGLE_TOLERANCE),
        key(false, attr::DISTANCE_TOLERANCE),
    ]
    .into_iter()
    .flatten()
    .collect();
    let label = |k: usize| chain_label(chain, &found, held, k);
    let relations: Vec<String> = near.iter().map(|needed| needed.describe(&label)).collect();
    format!(
        "{message}; but within a looser tolerance it is {}, with {} (a calibrated description?): \
         `analytic_ik({})` accepts them and refines each solution on the chain as written",
        found.describe(),
        relations.join(", "),
        keys.join(", ")
    )
}

/// The chain's joint number (1-based, the held one counted) of the class's
/// joint `k` (1-based in its reading).
pub(super) fn chain_joint(found: &Classified, held: Option<usize>, k: usize) -> usize {
    let six = found.label(k);
    match held {
        Some(index) if six > index => six + 1,
        _ => six,
    }
}

/// The class's joint `k` named as the chain's joint: `2` or `2 (`name`)`.
fn chain_label(chain: &Chain, found: &Classified, held: Option<usize>, k: usize) -> String {
    classify::joint_label(chain, chain_joint(found, held, k) - 1)
}

/// The `impl AnalyticIk<N>` of a validated chain, or the error at the
/// `analytic_ik` key (or at a `free` name).
///
/// # Errors
/// The chain has no supported class, or `free` names the wrong joints.
pub fn expand(
    target: &Target,
    chain: &Chain,
    request: &RawAnalyticIk,
) -> Result<TokenStream, syn::Error> {
    let mut held = Vec::new();
    for name in &request.free {
        let found = chain
            .joints
            .iter()
            .position(|j| j.name.as_deref() == Some(name.value().as_str()));
        match found {
            Some(index) => held.push(index),
            None => {
                let names: Vec<&str> = chain
                    .joints
                    .iter()
                    .filter_map(|j| j.name.as_deref())
                    .collect();
                let listed = if names.is_empty() {
                    "the joints have no names".to_string()
                } else {
                    format!("the joints are {}", attr::list(&names, ", "))
                };
                return Err(syn::Error::new(
                    name.span(),
                    format!("no joint named `{}`; {listed}", name.value()),
                ));
            }
        }
    }
    let dof = chain.dof();
    if dof != 6 + held.len() || held.len() > 1 {
        let message = match (dof, held.len()) {
            (7, 0) => "`analytic_ik` solves 6 joints and this chain has 7: name the joint to hold with `free = [\"..\"]`".to_string(),
            (6, _) => "`analytic_ik` of a 6-joint chain holds no joint: remove `free`".to_string(),
            _ => format!(
                "`analytic_ik` solves 6-joint chains and 7-joint ones with one `free` joint; this chain has {dof} joints and {} free",
                held.len()
            ),
        };
        return Err(syn::Error::new(request.key.span(), message));
    }
    let tolerance = requested_tolerance(request)?;
    let held = held.first().copied();
    let found = match classify_chain(chain, held, &tolerance) {
        Ok(found) => found,
        Err(message) => {
            let full = no_class_message(chain, held, &tolerance, message.clone());
            // A chain near a faster class keeps the error naming the keys;
            // any other six revolute joints get the 2D search.
            match general_class(chain, held) {
                Some(general) if full == message && message.contains("found no closed form") => {
                    general
                }
                _ => return Err(syn::Error::new(request.key.span(), full)),
            }
        }
    };
    Ok(emit::emit(target, chain, &found, held, &tolerance))
}

#[cfg(test)]
mod tests {
    use super::classify::{relation, singular_conditions, Class, Line, Relation, Vector};
    use super::*;

    fn revolute(direction: Vector, point: Vector) -> Line {
        Line {
            revolute: true,
            direction,
            point,
        }
    }

    fn urdf_chain(file: &str, base: &str, tip: &str) -> Chain {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../robots/urdf")
            .join(file);
        let text = std::fs::read_to_string(path).expect("the catalog's URDF");
        let format = crate::source::Format::Urdf {
            base: base.into(),
            tip: tip.into(),
        };
        crate::source::chain_from_text(&text, &format, crate::validate::Settings::default())
            .unwrap_or_else(|_| panic!("{file} reads"))
    }

    #[test]
    fn the_catalogs_urdfs_classify() {
        let ur5 = urdf_chain("ur5.urdf", "base_link", "tool0");
        assert_eq!(
            classify_chain(&ur5, None, &Tolerance::DEFAULT)
                .unwrap()
                .class,
            Class::ThreeParallel
        );
        let iiwa = urdf_chain("iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee");
        assert_eq!(
            classify_chain(&iiwa, Some(2), &Tolerance::DEFAULT)
                .unwrap()
                .class,
            Class::SphericalWristIntersecting
        );
        // Holding joint 1 leaves 2-3 meeting and the spherical wrist 5-6-7.
        assert_eq!(
            classify_chain(&iiwa, Some(0), &Tolerance::DEFAULT)
                .unwrap()
                .class,
            Class::SphericalWristIntersecting
        );
    }

    /// The Panda has no spherical wrist (axis 7 is 88 mm off axes 5 and 6) and
    /// no three parallel axes; with joint 7 held, read from the tool, its
    /// shoulder (axes 1, 2, 3 meet) is a spherical wrist after intersecting
    /// axes 6 and 5, joint 4 the elbow. No other joint held leaves a class.
    #[test]
    fn the_panda_with_joint_7_held_is_a_spherical_wrist_read_from_the_tool() {
        let panda = urdf_chain("panda.urdf", "panda_link0", "panda_link8");
        assert_eq!(panda.dof(), 7);
        let found = classify_chain(&panda, Some(6), &Tolerance::DEFAULT).unwrap();
        assert_eq!(found.class, Class::SphericalWristIntersecting);
        assert!(found.reversed);
        assert!(
            found
                .describe()
                .contains("spherical shoulder (axes 1, 2, 3 meet)"),
            "{}",
            found.describe()
        );
        let conditions = singular_conditions(&found);
        // Axes 1 and 3 line up at θ2 = 0 (the shoulder's singularity).
        assert!(
            conditions[0].starts_with("shoulder: axes 1 and 3 aligned, θ2 = 0.000000 or 3.141593"),
            "{}",
            conditions[0]
        );
        assert!(conditions[1].contains("axis 4"), "{}", conditions[1]);
        assert_eq!(conditions[2], "wrist: the shoulder centre on axis 6");
        for held in 0..6 {
            let message = classify_chain(&panda, Some(held), &Tolerance::DEFAULT).unwrap_err();
            assert!(
                message.contains("found no closed form"),
                "{held}: {message}"
            );
        }
    }

    /// Classification and emission of a 6-joint arm take well under the
    /// 10 ms budget (printed; asserted against a loose 100 ms for a loaded
    /// machine and an unoptimized test build).
    #[test]
    fn classification_and_emission_are_fast() {
        let ur5 = urdf_chain("ur5.urdf", "base_link", "tool0");
        let ident: syn::Ident = syn::parse_quote!(Ur5);
        let generics = syn::Generics::default();
        let target = Target {
            ident: &ident,
            generics: &generics,
        };
        let request = RawAnalyticIk {
            key: syn::parse_quote!(analytic_ik),
            free: Vec::new(),
            angle_tolerance: None,
            distance_tolerance: None,
        };
        let runs = 100;
        let start = std::time::Instant::now();
        for _ in 0..runs {
            let tokens = expand(&target, &ur5, &request).unwrap();
            assert!(!tokens.is_empty());
        }
        let each = start.elapsed() / runs;
        println!("classification and emission of the UR5: {each:?} a run");
        assert!(each < std::time::Duration::from_millis(100), "{each:?}");
    }

    #[test]
    fn the_ur5_singular_conditions_are_its_known_ones() {
        let ur5 = urdf_chain("ur5.urdf", "base_link", "tool0");
        let found = classify_chain(&ur5, None, &Tolerance::DEFAULT).unwrap();
        assert!(!found.reversed);
        let conditions = singular_conditions(&found);
        assert!(
            conditions[0].contains("θ5 = 0.000000 or 3.141593"),
            "{}",
            conditions[0]
        );
        assert!(
            conditions[1].contains("θ3 = 0.000000 or 3.141593"),
            "{}",
            conditions[1]
        );
        // The shoulder offset d4 = 0.10915 m (wrist 1 to the base axis).
        assert!(conditions[2].contains("0.109150 m"), "{}", conditions[2]);
    }

    /// The calibrated UR10 (axes 2, 3, 4 about 1e-5 rad off parallel, 5 and
    /// 6 about 1e-6 m off meeting): no class within the default; within the
    /// keys the UR family, with exactly those three relations near; and the
    /// error without the keys names them and suggests the keys.
    #[test]
    fn a_calibrated_ur10_is_in_its_class_within_the_tolerance_only() {
        let chain = urdf_chain("ur10_calibrated.urdf", "base_link", "tool0");
        let message = classify_chain(&chain, None, &Tolerance::DEFAULT).unwrap_err();
        assert!(message.contains("found no closed form"), "{message}");
        let loose = Tolerance {
            angle: 1e-4,
            distance: 1e-5,
        };
        let found = classify_chain(&chain, None, &loose).unwrap();
        assert_eq!(found.class, Class::ThreeParallel);
        let near = near_relations(&found);
        let axes: Vec<Vec<usize>> = near.iter().map(|n| n.axes.clone()).collect();
        assert_eq!(axes, [vec![2, 3], vec![3, 4], vec![5, 6]]);
        assert!(near[0].parallel && near[0].deviation > 5e-6 && near[0].deviation < 5e-5);
        assert!(!near[2].parallel && near[2].deviation > 1e-7 && near[2].deviation < 5e-6);
        let full = no_class_message(&chain, None, &Tolerance::DEFAULT, message);
        assert!(
            full.contains("axes 2 (`shoulder_lift_joint`) and 3 (`elbow_joint`) parallel within"),
            "{full}"
        );
        assert!(
            full.contains("`analytic_ik(angle_tolerance = 1e-4, distance_tolerance = 1e-5)`"),
            "{full}"
        );
        // The exact UR10 has no near relation.
        let exact = urdf_chain("ur10.urdf", "base_link", "tool0");
        let found = classify_chain(&exact, None, &loose).unwrap();
        assert!(near_relations(&found).is_empty());
    }

    #[test]
    fn relations_of_axes() {
        let z = revolute([0.0, 0.0, 1.0], [0.0; 3]);
        assert_eq!(
            relation(
                &z,
                &revolute([0.0, 0.0, -1.0], [1.0, 0.0, 0.0]),
                &Tolerance::DEFAULT
            ),
            Relation::Parallel
        );
        assert_eq!(
            relation(
                &z,
                &revolute([0.0, 1.0, 0.0], [0.0, 0.0, 0.5]),
                &Tolerance::DEFAULT
            ),
            Relation::Intersecting
        );
        assert_eq!(
            relation(
                &z,
                &revolute([0.0, 1.0, 0.0], [0.1, 0.0, 0.5]),
                &Tolerance::DEFAULT
            ),
            Relation::Neither
        );
    }
}
