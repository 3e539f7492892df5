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
//! Two axes are parallel when their directions agree within [`TOLERANCE`]
//! (the norm of the cross product of the unit directions), intersecting when
//! not parallel and their common perpendicular is shorter than [`TOLERANCE`]
//! metres, and neither otherwise. A chain whose points depend on struct
//! fields is classified at two sets of field values and must come out the
//! same at both.

mod classify;
mod constants;
mod emit;

use proc_macro2::TokenStream;

use crate::attr;
use crate::expand::Target;
use crate::model::Chain;
use crate::parse::RawAnalyticIk;

use classify::classify_chain;

/// How far from parallel (radians) or from meeting (metres) two axes may be
/// and still count as parallel or intersecting.
pub const TOLERANCE: f64 = 1e-8;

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
    let found = classify_chain(chain, held.first().copied())
        .map_err(|message| syn::Error::new(request.key.span(), message))?;
    Ok(emit::emit(target, chain, &found, held.first().copied()))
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
            classify_chain(&ur5, None).unwrap().class,
            Class::ThreeParallel
        );
        let iiwa = urdf_chain("iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee");
        assert_eq!(
            classify_chain(&iiwa, Some(2)).unwrap().class,
            Class::SphericalWristIntersecting
        );
        // Holding joint 1 leaves 2-3 meeting and the spherical wrist 5-6-7.
        assert_eq!(
            classify_chain(&iiwa, Some(0)).unwrap().class,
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
        let found = classify_chain(&panda, Some(6)).unwrap();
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
            let message = classify_chain(&panda, Some(held)).unwrap_err();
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
        let found = classify_chain(&ur5, None).unwrap();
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

    #[test]
    fn relations_of_axes() {
        let z = revolute([0.0, 0.0, 1.0], [0.0; 3]);
        assert_eq!(
            relation(&z, &revolute([0.0, 0.0, -1.0], [1.0, 0.0, 0.0])),
            Relation::Parallel
        );
        assert_eq!(
            relation(&z, &revolute([0.0, 1.0, 0.0], [0.0, 0.0, 0.5])),
            Relation::Intersecting
        );
        assert_eq!(
            relation(&z, &revolute([0.0, 1.0, 0.0], [0.1, 0.0, 0.5])),
            Relation::Neither
        );
    }
}
