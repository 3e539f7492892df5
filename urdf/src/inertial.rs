//! The bodies the moving joints move: every link's `<inertial>` read in
//! the base frame at θ = 0 and merged into the body of the nearest moving
//! joint of the chain or tree above it.
//!
//! **Which mass counts**: a link counts when its pose depends on one of the
//! chain's (or tree's) joints, that is when it is below one. It belongs to
//! the body of the nearest such joint above it: links behind fixed joints,
//! and behind moving joints that are not on the chain or tree (held at
//! θ = 0, so a gripper's fingers are rigid mass at their zero position and
//! an arm cut out of a humanoid carries its hand but not the other arm),
//! ride on that joint. The base, what is fixed to it and branches hanging
//! off it do not move and do not count. A link without `<inertial>` is
//! massless.
//!
//! Each link is visited once (it has one parent joint), so the work is
//! linear in the size of the file.

use std::collections::HashMap;

use roxmltree::Node;

use crate::document::{child, Reader, Robot, Transform};
use crate::model::UrdfInertial;

/// A body: the merged inertial and the `<inertial>`s merged into it.
pub(crate) type Body = (UrdfInertial, Vec<UrdfInertial>);

/// The body of each moving joint of `moving` (a URDF joint index and its
/// child link's pose at θ = 0), in that order; problems go to `reader`.
pub(crate) fn bodies<'a, 'input>(
    reader: &mut Reader<'a, 'input>,
    robot: &Robot<'a, 'input>,
    moving: &[(usize, Transform)],
) -> Vec<Body> {
    let root = reader.document.root_element();
    let link_nodes: HashMap<&str, Node<'a, 'input>> = root
        .children()
        .filter(|c| c.is_element() && c.has_tag_name("link"))
        .filter_map(|link| Some((link.attribute("name")?, link)))
        .collect();
    let mut children: HashMap<&str, Vec<usize>> = HashMap::new();
    for (index, joint) in robot.joints.iter().enumerate() {
        children.entry(joint.parent).or_default().push(index);
    }
    let mut is_moving = vec![false; robot.joints.len()];
    for &(index, _) in moving {
        is_moving[index] = true;
    }
    let mut result = Vec::with_capacity(moving.len());
    for &(index, pose) in moving {
        let first = robot.joints[index].child;
        let mut merged = UrdfInertial::massless(first);
        let mut parts = Vec::new();
        let mut stack = vec![(first, pose)];
        while let Some((link, pose)) = stack.pop() {
            if let Some(&node) = link_nodes.get(link) {
                if let Some(inertial) = link_inertial(reader, link, node, &pose) {
                    merged = merged.merged(&inertial);
                    parts.push(inertial);
                }
            }
            // Children in file order: pushed in reverse.
            for &below in children.get(link).into_iter().flatten().rev() {
                if is_moving[below] {
                    continue;
                }
                let joint = &robot.joints[below];
                let what = format!("joint `{}`", joint.name);
                if let Some(origin) = reader.origin(joint.node, &what) {
                    stack.push((joint.child, pose.then(&origin)));
                }
            }
        }
        merged.link = first.to_string();
        result.push((merged, parts));
    }
    result
}

/// The `<inertial>` of `link` (named `name`, at `pose` in the base frame),
/// in the base frame; `None` without one, or with the problems in `reader`.
fn link_inertial<'a, 'input>(
    reader: &mut Reader<'a, 'input>,
    name: &str,
    link: Node<'a, 'input>,
    pose: &Transform,
) -> Option<UrdfInertial> {
    let node = child(link, "inertial")?;
    let what = format!("link `{name}`: inertial");
    let origin = reader.origin(node, &what);
    let mass = match child(node, "mass") {
        Some(mass) => reader
            .required(mass, "value", &format!("{what}: `<mass>`"))
            .and_then(|_| reader.numbers::<1>(mass, "value", &format!("{what}: mass"))),
        None => {
            reader.error(node.range(), format!("{what} needs a `<mass>`"));
            None
        }
    };
    let moments = match child(node, "inertia") {
        Some(inertia) => {
            let what = format!("{what}: inertia");
            let keys = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
            let values = keys.map(|key| {
                reader
                    .required(inertia, key, &format!("{what}: `<inertia>`"))
                    .and_then(|_| reader.numbers::<1>(inertia, key, &what))
                    .map(|[x]| x)
            });
            values
                .iter()
                .all(Option::is_some)
                .then(|| values.map(Option::unwrap))
        }
        None => {
            reader.error(node.range(), format!("{what} needs an `<inertia>`"));
            None
        }
    };
    let ([mass], [xx, xy, xz, yy, yz, zz], origin) = (mass?, moments?, origin?);
    let local = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]];
    let frame = pose.then(&origin);
    let r = &frame.rotation;
    // R I Rᵀ.
    let mut inertia = [[0.0; 3]; 3];
    for (i, row) in inertia.iter_mut().enumerate() {
        for (j, entry) in row.iter_mut().enumerate() {
            *entry = (0..3)
                .flat_map(|k| (0..3).map(move |l| (k, l)))
                .map(|(k, l)| r[i][k] * local[k][l] * r[j][l])
                .sum();
        }
    }
    Some(UrdfInertial {
        link: name.to_string(),
        mass,
        center_of_mass: frame.translation,
        inertia,
        position: Some(reader.at(node.range())),
    })
}

#[cfg(test)]
mod tests {
    use crate::{read_chain, read_tree, Rules, UrdfInertial};

    /// A two-joint arm on a torso: `j1` then a fixed flange and a hand with
    /// two moving fingers off the chain, and a second arm on the torso.
    const ROBOT: &str = r#"<robot name="r">
  <link name="pelvis"><inertial><mass value="10"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="torso"><inertial><mass value="5"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.7"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.003" izz="0.04"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0 0 0.2"/><mass value="1.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial></link>
  <link name="flange"/>
  <link name="hand"><inertial><origin xyz="0.05 0 0"/><mass value="0.7"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial></link>
  <link name="finger"><inertial><origin xyz="0 0.02 0" rpy="0 0 1.5707963267948966"/>
    <mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial></link>
  <link name="other"><inertial><mass value="3"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="waist" type="fixed"><parent link="pelvis"/><child link="torso"/>
    <origin xyz="0 0 1"/></joint>
  <joint name="j1" type="revolute"><parent link="torso"/><child link="upper"/>
    <origin xyz="0 0.2 0" rpy="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint>
  <joint name="j2" type="continuous"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.3 0 0" rpy="0 0.4 0"/><axis xyz="0 1 0"/></joint>
  <joint name="to_flange" type="fixed"><parent link="fore"/><child link="flange"/>
    <origin xyz="0 0 0.4" rpy="0.1 0.2 0.3"/></joint>
  <joint name="to_hand" type="fixed"><parent link="flange"/><child link="hand"/>
    <origin xyz="0.01 0 0"/></joint>
  <joint name="grip" type="prismatic"><parent link="hand"/><child link="finger"/>
    <origin xyz="0.08 0 0" rpy="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04"/></joint>
  <joint name="other_arm" type="revolute"><parent link="torso"/><child link="other"/>
    <origin xyz="0 -0.2 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1"/></joint>
</robot>"#;

    type M3 = [[f64; 3]; 3];

    fn mul(a: &M3, b: &M3) -> M3 {
        let mut c = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    fn transpose(a: &M3) -> M3 {
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]))
    }

    /// R as the product of elementary rotations about the fixed axes.
    fn rpy(roll: f64, pitch: f64, yaw: f64) -> M3 {
        let (sr, cr) = roll.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        let (sy, cy) = yaw.sin_cos();
        let x = [[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]];
        let y = [[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]];
        let z = [[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]];
        mul(&z, &mul(&y, &x))
    }

    /// A 4 × 4 homogeneous transform, to place links independently of the
    /// reader's `Transform`.
    fn pose(xyz: [f64; 3], r: M3) -> [[f64; 4]; 4] {
        let mut g = [[0.0; 4]; 4];
        for i in 0..3 {
            for j in 0..3 {
                g[i][j] = r[i][j];
            }
            g[i][3] = xyz[i];
        }
        g[3][3] = 1.0;
        g
    }

    fn compose(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
        let mut c = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    /// The second moment of a body about the base origin:
    /// Σ I_k + m_k (‖c_k‖² 1 − c_k c_kᵀ), with the first moment Σ m_k c_k
    /// and the mass: what merging must keep.
    fn moments(bodies: &[(f64, [f64; 3], M3)]) -> (f64, [f64; 3], M3) {
        let mut mass = 0.0;
        let mut first = [0.0; 3];
        let mut second = [[0.0; 3]; 3];
        for (m, c, inertia) in bodies {
            mass += m;
            let squared: f64 = c.iter().map(|x| x * x).sum();
            for i in 0..3 {
                first[i] += m * c[i];
                for j in 0..3 {
                    let delta = if i == j { 1.0 } else { 0.0 };
                    second[i][j] += inertia[i][j] + m * (squared * delta - c[i] * c[j]);
                }
            }
        }
        (mass, first, second)
    }

    /// A link's inertial in the base frame, from its pose and its
    /// `<inertial>`'s origin and principal-axes inertia.
    fn body(
        link: &[[f64; 4]; 4],
        xyz: [f64; 3],
        r: M3,
        mass: f64,
        local: M3,
    ) -> (f64, [f64; 3], M3) {
        let g = compose(link, &pose(xyz, r));
        let rotation = [0, 1, 2].map(|i| [g[i][0], g[i][1], g[i][2]]);
        let inertia = mul(&rotation, &mul(&local, &transpose(&rotation)));
        (mass, [g[0][3], g[1][3], g[2][3]], inertia)
    }

    fn close(a: &M3, b: &M3, tolerance: f64) -> bool {
        (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() <= tolerance))
    }

    fn check_moments(merged: &UrdfInertial, expected: &[(f64, [f64; 3], M3)]) {
        let (mass, first, second) = moments(expected);
        let (m, f, s) = moments(&[(merged.mass, merged.center_of_mass, merged.inertia)]);
        assert!((m - mass).abs() < 1e-14, "{m} {mass}");
        assert!(
            (0..3).all(|i| (f[i] - first[i]).abs() < 1e-14),
            "{f:?} {first:?}"
        );
        assert!(close(&s, &second, 1e-14), "{s:?}\n{second:?}");
    }

    #[test]
    fn bodies_merge_what_rides_on_each_joint() {
        let chain = read_chain(ROBOT, "torso", "flange").unwrap();
        let chain = chain.checked(Rules::default()).unwrap();
        // Link poses at θ = 0 in the torso frame, written out by hand.
        let upper = pose([0.0, 0.2, 0.0], rpy(0.5, 0.0, 0.0));
        let fore = compose(&upper, &pose([0.3, 0.0, 0.0], rpy(0.0, 0.4, 0.0)));
        let flange = compose(&fore, &pose([0.0, 0.0, 0.4], rpy(0.1, 0.2, 0.3)));
        let hand = compose(&flange, &pose([0.01, 0.0, 0.0], rpy(0.0, 0.0, 0.0)));
        let finger = compose(&hand, &pose([0.08, 0.0, 0.0], rpy(0.0, 0.0, 0.2)));
        let diag = |a: f64, b: f64, c: f64| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
        let upper_inertia = [
            [0.02, 0.001, -0.002],
            [0.001, 0.03, 0.003],
            [-0.002, 0.003, 0.04],
        ];
        let j1 = [body(
            &upper,
            [0.1, 0.2, 0.3],
            rpy(0.3, -0.2, 0.7),
            2.0,
            upper_inertia,
        )];
        let j2 = [
            body(
                &fore,
                [0.0, 0.0, 0.2],
                rpy(0.0, 0.0, 0.0),
                1.5,
                diag(0.01, 0.01, 0.005),
            ),
            body(
                &hand,
                [0.05, 0.0, 0.0],
                rpy(0.0, 0.0, 0.0),
                0.7,
                diag(0.001, 0.002, 0.002),
            ),
            body(
                &finger,
                [0.0, 0.02, 0.0],
                rpy(0.0, 0.0, std::f64::consts::FRAC_PI_2),
                0.1,
                diag(0.0001, 0.0002, 0.0002),
            ),
        ];
        check_moments(&chain.joints[0].inertial, &j1);
        check_moments(&chain.joints[1].inertial, &j2);
        // The pelvis, the torso and the other arm do not count.
        let links: Vec<&str> = (chain.joints.iter())
            .flat_map(|j| j.link_inertials.iter().map(|i| i.link.as_str()))
            .collect();
        assert_eq!(links, ["upper", "fore", "hand", "finger"]);
        assert_eq!(chain.joints[1].inertial.link, "fore");
        let at = chain.joints[1].inertial.position.as_ref().unwrap();
        assert!(ROBOT[at.range.clone()].starts_with("<inertial><origin xyz=\"0 0 0.2\""));
        // The merged inertia about its own centre of mass is physical.
        let merged = &chain.joints[1].inertial;
        assert_eq!(
            crate::rules::inertia_problem("j2", merged.mass, &merged.inertia),
            None
        );
    }

    #[test]
    fn a_tree_gives_each_branch_its_own_body_and_the_finger_its_own_when_listed() {
        let tree = read_tree(ROBOT, "torso", &["flange", "other", "finger"]).unwrap();
        let names: Vec<(&str, f64)> = (tree.joints.iter())
            .map(|j| (j.joint.name.as_str(), j.joint.inertial.mass))
            .collect();
        // The finger is on the tree now: its mass is its own joint's.
        assert_eq!(
            names,
            [
                ("j1", 2.0),
                ("j2", 1.5 + 0.7),
                ("grip", 0.1),
                ("other_arm", 3.0)
            ]
        );
        // From the pelvis, the waist is fixed: the same bodies.
        let chain = read_chain(ROBOT, "pelvis", "flange").unwrap();
        assert_eq!(chain.joints[1].inertial.mass, 1.5 + 0.7 + 0.1);
    }

    #[test]
    fn massless_links_and_bodies() {
        let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
        let chain = read_chain(urdf, "a", "b").unwrap();
        assert_eq!(chain.joints[0].inertial, UrdfInertial::massless("b"));
        assert!(chain.joints[0].link_inertials.is_empty());
    }

    #[test]
    fn each_bad_inertial_is_one_error_at_its_element() {
        let bad = ROBOT
            .replace("<mass value=\"1.5\"/>", "<mass value=\"-1.5\"/>")
            .replace(
                "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" izz=\"0.002\"",
                "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.003\"",
            )
            .replace(
                "<mass value=\"0.1\"/><inertia ixx=\"0.0001\" ixy=\"0\"",
                "<mass value=\"0\"/><inertia ixx=\"0.0001\" ixy=\"0\"",
            )
            .replace("ixx=\"0.02\" ixy=\"0.001\"", "ixx=\"0.02\" ixy=\"0.1\"")
            // Off the chain: not looked at.
            .replace("<mass value=\"3\"/>", "<mass value=\"-3\"/>");
        let error = read_chain(&bad, "torso", "flange")
            .unwrap()
            .checked(Rules::default())
            .unwrap_err()
            .with_file("r.urdf");
        assert_eq!(
            error.to_string(),
            "r.urdf:6:22: link `upper`: inertial: inertia must be positive semi-definite, found \
             the principal moments [-0.0752323, 0.0400999, 0.125132]\n\
             r.urdf:8:21: link `fore`: inertial: mass must be ≥ 0 kg, found -1.5\n\
             r.urdf:11:21: link `hand`: inertial: inertia breaks the triangle inequality: its \
             principal moments 0.001 + 0.001 < 0.003 (no rigid body has them; is a moment \
             mistyped?)\n\
             r.urdf:13:23: link `finger`: inertial: a massless body (mass 0) has no inertia, \
             found one with principal moments [0.0001, 0.0002, 0.0002]"
        );
        for diagnostic in error.diagnostics() {
            let at = diagnostic.position.as_ref().unwrap();
            assert!(bad[at.range.clone()].starts_with("<inertial>"));
        }
    }

    #[test]
    fn malformed_inertials_are_reading_errors() {
        let no_mass = ROBOT.replace("<mass value=\"1.5\"/>", "");
        let error = read_chain(&no_mass, "torso", "flange").unwrap_err();
        assert_eq!(
            error.to_string(),
            "8:21: link `fore`: inertial needs a `<mass>`"
        );
        let word = ROBOT.replace("iyy=\"0.03\"", "iyy=\"heavy\"");
        let error = read_chain(&word, "torso", "flange").unwrap_err();
        assert_eq!(
            error.to_string(),
            "7:55: link `upper`: inertial: inertia: `iyy` must be a number, found \"heavy\""
        );
        let missing = ROBOT.replace("iyz=\"0.003\" ", "");
        let error = read_chain(&missing, "torso", "flange").unwrap_err();
        assert!(
            error.message().contains("needs the attribute `iyz`"),
            "{error}"
        );
        // Off the chain, nothing is read.
        let off = ROBOT.replace("<mass value=\"3\"/>", "");
        assert!(read_chain(&off, "torso", "flange").is_ok());
    }
}
