//! `inspect --svg`: the robot at θ in four views, as an SVG.
//!
//! Three orthographic views (front from +x, side from −y, top from +z) and
//! an isometric one from (1, 1, 1), all at one scale s (pixels per metre)
//! fitted to the robot: a base-frame point p is drawn in a view with unit
//! screen directions r (right) and u (up) at
//! (x, y) = (o_x + s p·r, o_y − s p·u).
//!
//! - **Links**: one path per body, from where the body's joint is (the base
//!   origin for the base) to each joint mounted on it and each frame fixed
//!   to it.
//! - **Joints**: at g_parent(θ) q, q where the joint is at θ = 0 (a URDF's
//!   joint origin), an arrow along the axis R_parent(θ) ω; a revolute
//!   joint's ring turns the positive way (right-hand rule), a prismatic
//!   joint's arrow has open heads and its slide θ v is dashed, a helical
//!   joint's arrow is wound with a helix, a mimic joint's is dashed. An
//!   axis along the line of sight is ⊙ (towards the viewer) or ⊗.
//! - **Frames**: an x/y/z triad (red, green, blue) with the frame's name, and
//!   the translational manipulability ellipsoid {ṗ = J_p θ̇ : ‖θ̇‖ ≤ 1} of its
//!   origin p, J_p = J^s_v − [p]× J^s_ω (3 x n; the linear rows of J^s
//!   alone are the velocity of the body point at the base origin, not of
//!   p), projected in each view: the ellipse of P J_p, P the view's 2 x 3
//!   projection.
//! - **Legend**: the symbols, each joint's number (the number drawn at it),
//!   name, kind and θ, each frame's σ_min and σ_max of J_p and, when
//!   σ_min < 0.05 σ_max, the direction lost (drawn red in the views).
//!
//! Labels are placed one by one where they overlap no label and no joint:
//! around their point at growing distances (with a leader line once away
//! from it), else in a column at the side of the view.

use screwgen::nalgebra::{DMatrix, Matrix3, SymmetricEigen, Vector2, Vector3};
use screwgen::{DynTree, JointKind, Se3};

use crate::svg::{attrs, num, Svg};

/// A robot to draw: its tree, the names of all its joints (mimic ones
/// too) and where each joint is at θ = 0.
pub struct Robot {
    /// The file (or catalog entry) it comes from, the drawing's title.
    pub title: String,
    /// The base link's name.
    pub base: String,
    /// The tree: joints parents first, the frames drawn.
    pub tree: DynTree<f64>,
    /// Every joint's name, in [`DynTree::joints`] order.
    pub joint_names: Vec<String>,
    /// Every joint's location at θ = 0 in the base frame (a point on the
    /// axis of a revolute or helical joint).
    pub joint_points: Vec<Vector3<f64>>,
}

/// A view: its name, how it looks and its unit screen directions (right
/// and up) in the base frame.
pub struct View {
    pub id: &'static str,
    pub caption: &'static str,
    pub right: Vector3<f64>,
    pub up: Vector3<f64>,
}

/// The four views, in the order drawn (left to right, top to bottom).
pub fn views() -> [View; 4] {
    [
        View {
            id: "front",
            caption: "front, from +x (→ y, ↑ z)",
            right: Vector3::y(),
            up: Vector3::z(),
        },
        View {
            id: "side",
            caption: "side, from −y (→ x, ↑ z)",
            right: Vector3::x(),
            up: Vector3::z(),
        },
        View {
            id: "top",
            caption: "top, from +z (→ x, ↑ y)",
            right: Vector3::x(),
            up: Vector3::y(),
        },
        View {
            id: "isometric",
            caption: "isometric, from (1, 1, 1)",
            right: Vector3::new(-1.0, 1.0, 0.0) / 2.0_f64.sqrt(),
            up: Vector3::new(-1.0, -1.0, 2.0) / 6.0_f64.sqrt(),
        },
    ]
}

/// A view's width and height in pixels, its title strip, and the margin
/// kept free of the robot (for its symbols and labels).
const CELL: [f64; 2] = [620.0, 560.0];
const CELL_TITLE: f64 = 22.0;
const INSET: f64 = 44.0;
const BOTTOM: f64 = 16.0;
/// The legend's width, right of the views.
const LEGEND: f64 = 480.0;
/// Symbol sizes in pixels (the same at every scale).
const AXIS: f64 = 30.0;
const RING: f64 = 7.0;
const TRIAD: f64 = 20.0;
const BASE_TRIAD: f64 = 30.0;
/// Labels: monospace at 11 px, a character about 0.6 em wide.
const FONT: f64 = 11.0;
const CHAR: f64 = 6.7;
const LINE: f64 = 13.0;
/// σ_min / σ_max below which a frame is drawn near a singularity.
const SINGULAR: f64 = 0.05;

const LINK_COLOR: &str = "#4d4d4d";
const AXIS_COLORS: [&str; 3] = ["#c2185b", "#e65100", "#6a1b9a"];
const TRIAD_COLORS: [&str; 3] = ["#d62728", "#2ca02c", "#1f77b4"];
const ELLIPSE_COLOR: &str = "#1f77b4";
const LOST_COLOR: &str = "#d50000";

/// The kinds drawn, with their colour index.
fn kind_name(kind: JointKind<f64>) -> (&'static str, usize) {
    match kind {
        JointKind::Revolute => ("revolute", 0),
        JointKind::Prismatic => ("prismatic", 1),
        JointKind::Helical { .. } => ("helical", 2),
    }
}

/// What a frame's point Jacobian says: σ_max ≥ σ_mid ≥ σ_min and the
/// direction lost, if one is.
pub struct Manipulability {
    pub sigma: [f64; 3],
    pub lost: Option<Vector3<f64>>,
}

/// The robot at θ, in the base frame.
struct Scene {
    /// Every joint's θ (mimic joints' from their masters).
    angles: Vec<f64>,
    /// Each joint's location g_parent(θ) q.
    markers: Vec<Vector3<f64>>,
    /// Where the body a joint moves starts: g_joint(θ) q (the marker but
    /// for a prismatic or helical joint's travel).
    starts: Vec<Vector3<f64>>,
    /// Each joint's axis R_parent(θ) ω.
    axes: Vec<Vector3<f64>>,
    frames: Vec<Se3<f64>>,
    /// Each frame's J_p, 3 x n.
    point_jacobians: Vec<DMatrix<f64>>,
    manipulability: Vec<Manipulability>,
    /// Per body (the base, then each joint's): its start and ends.
    bodies: Vec<(Vector3<f64>, Vec<Vector3<f64>>)>,
}

impl Scene {
    fn new(robot: &Robot, theta: &[f64]) -> Self {
        let tree = &robot.tree;
        let angles = tree.joint_angles(theta);
        let count = tree.joints().len();
        let mut poses: Vec<Se3<f64>> = Vec::with_capacity(count);
        let (mut markers, mut starts, mut axes) = (Vec::new(), Vec::new(), Vec::new());
        for (index, joint) in tree.joints().iter().enumerate() {
            let before = joint
                .parent
                .map_or_else(Se3::identity, |parent| poses[parent]);
            let after = before * joint.joint.exp(angles[index]);
            let point = &robot.joint_points[index];
            markers.push(before.rotation * point + before.translation);
            starts.push(after.rotation * point + after.translation);
            axes.push(before.rotation * joint.joint.axis);
            poses.push(after);
        }
        let frames = tree.frame_poses(theta);
        let point_jacobians: Vec<DMatrix<f64>> = tree
            .frame_spatial_jacobians(theta)
            .iter()
            .zip(&frames)
            .map(|(spatial, pose)| point_jacobian(spatial, &pose.translation))
            .collect();
        let manipulability = point_jacobians.iter().map(manipulability).collect();
        let mut bodies = vec![(Vector3::zeros(), Vec::new())];
        bodies.extend(starts.iter().map(|start| (*start, Vec::new())));
        for (index, joint) in tree.joints().iter().enumerate() {
            bodies[joint.parent.map_or(0, |parent| parent + 1)]
                .1
                .push(markers[index]);
        }
        for (frame, pose) in tree.frames().iter().zip(&frames) {
            bodies[frame.parent.map_or(0, |parent| parent + 1)]
                .1
                .push(pose.translation);
        }
        Scene {
            angles,
            markers,
            starts,
            axes,
            frames,
            point_jacobians,
            manipulability,
            bodies,
        }
    }

    /// Every point of the skeleton: the base origin, joints, body starts,
    /// frame origins.
    fn points(&self) -> impl Iterator<Item = &Vector3<f64>> {
        std::iter::once(&self.bodies[0].0)
            .chain(&self.markers)
            .chain(&self.starts)
            .chain(self.frames.iter().map(|pose| &pose.translation))
    }
}

/// J_p = J^s_v − [p]× J^s_ω: column i is v_i + ω_i × p, the velocity of
/// the point p moving with the frame.
pub fn point_jacobian(spatial: &DMatrix<f64>, point: &Vector3<f64>) -> DMatrix<f64> {
    let mut jacobian = DMatrix::zeros(3, spatial.ncols());
    for column in 0..spatial.ncols() {
        let twist = spatial.column(column);
        let linear = Vector3::new(twist[0], twist[1], twist[2]);
        let angular = Vector3::new(twist[3], twist[4], twist[5]);
        jacobian
            .column_mut(column)
            .copy_from(&(linear + angular.cross(point)));
    }
    jacobian
}

/// The singular values of J_p (from the eigenvalues of J_p J_pᵀ) and the
/// direction lost when exactly one is below [`SINGULAR`] σ_max, its largest
/// component made positive.
pub fn manipulability(jacobian: &DMatrix<f64>) -> Manipulability {
    let gram: Matrix3<f64> =
        Matrix3::from_iterator((jacobian * jacobian.transpose()).iter().copied());
    let eigen = SymmetricEigen::new(gram);
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    let sigma = order.map(|i| eigen.eigenvalues[i].max(0.0).sqrt());
    let lost = (sigma[0] > 0.0
        && sigma[2] < SINGULAR * sigma[0]
        && sigma[1] >= SINGULAR * sigma[0])
        .then(|| {
            let direction: Vector3<f64> = eigen.eigenvectors.column(order[2]).into();
            let largest = direction.iamax();
            direction * direction[largest].signum()
        });
    Manipulability { sigma, lost }
}

/// 1, 2 or 5 times a power of ten, the largest not above `value` (> 0).
fn round_down(value: f64) -> f64 {
    let power = 10f64.powf(value.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|step| step * power)
        .find(|&rounded| rounded <= value * (1.0 + 1e-12))
        .unwrap_or(power)
}

/// An axis-aligned box in pixels.
#[derive(Clone, Copy)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn overlaps(&self, other: &Rect) -> bool {
        self.x0 < other.x1 && other.x0 < self.x1 && self.y0 < other.y1 && other.y0 < self.y1
    }
    fn contains(&self, other: &Rect) -> bool {
        self.x0 <= other.x0 && other.x1 <= self.x1 && self.y0 <= other.y0 && other.y1 <= self.y1
    }
    fn holds(&self, x: f64, y: f64) -> bool {
        self.x0 <= x && x <= self.x1 && self.y0 <= y && y <= self.y1
    }
}

/// A view placed on the page: its projection at scale s.
struct Placed<'a> {
    view: &'a View,
    cell: Rect,
    origin: Vector2<f64>,
    scale: f64,
}

impl Placed<'_> {
    /// Pixel coordinates of the base-frame point p.
    fn at(&self, p: &Vector3<f64>) -> Vector2<f64> {
        Vector2::new(
            self.origin.x + self.scale * p.dot(&self.view.right),
            self.origin.y - self.scale * p.dot(&self.view.up),
        )
    }
    /// The unit vector towards the viewer.
    fn towards_viewer(&self) -> Vector3<f64> {
        self.view.right.cross(&self.view.up)
    }
}

/// The projected ellipse of J (3 x n) in a view, in metres of the view's
/// (right, up) plane: semi-axes a ≥ b and the angle of a from right
/// (radians, counter-clockwise).
fn projected_ellipse(view: &View, jacobian: &DMatrix<f64>) -> (f64, f64, f64) {
    let rows: Vec<Vec<f64>> = [view.right, view.up]
        .iter()
        .map(|axis| {
            (0..jacobian.ncols())
                .map(|c| {
                    axis.dot(&Vector3::new(
                        jacobian[(0, c)],
                        jacobian[(1, c)],
                        jacobian[(2, c)],
                    ))
                })
                .collect()
        })
        .collect();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let (a, b, c) = (
        dot(&rows[0], &rows[0]),
        dot(&rows[0], &rows[1]),
        dot(&rows[1], &rows[1]),
    );
    let mean = 0.5 * (a + c);
    let radius = (0.25 * (a - c) * (a - c) + b * b).sqrt();
    let angle = 0.5 * (2.0 * b).atan2(a - c);
    (
        (mean + radius).max(0.0).sqrt(),
        (mean - radius).max(0.0).sqrt(),
        angle,
    )
}

/// The bounding box [x_min, y_min, x_max, y_max] of `points`.
fn bounds(points: impl Iterator<Item = Vector2<f64>>) -> [f64; 4] {
    points.fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, p| [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)],
    )
}

/// The SVG of `robot` at θ (its n independent values).
pub fn draw(robot: &Robot, theta: &[f64]) -> String {
    let scene = Scene::new(robot, theta);
    let views = views();
    let project = |view: &View, p: &Vector3<f64>| Vector2::new(p.dot(&view.right), p.dot(&view.up));

    // The robot's size, for the ellipses' scale k (metres drawn per m/s).
    let size = views
        .iter()
        .map(|view| {
            let b = bounds(scene.points().map(|p| project(view, p)));
            (b[2] - b[0]).max(b[3] - b[1])
        })
        .fold(0.0, f64::max)
        .max(1e-3);
    let largest_sigma = scene
        .manipulability
        .iter()
        .map(|m| m.sigma[0])
        .fold(0.0, f64::max);
    let ellipse_scale = if largest_sigma > 0.0 {
        round_down(0.2 * size / largest_sigma)
    } else {
        1.0
    };

    // One scale for all views: the largest at which each fits its cell.
    let fitted: Vec<[f64; 4]> = views
        .iter()
        .map(|view| {
            let mut points: Vec<Vector2<f64>> = scene.points().map(|p| project(view, p)).collect();
            for (pose, jacobian) in scene.frames.iter().zip(&scene.point_jacobians) {
                let (a, b, angle) = projected_ellipse(view, jacobian);
                let center = project(view, &pose.translation);
                let (cos, sin) = (angle.cos(), angle.sin());
                let half = ellipse_scale
                    * Vector2::new(
                        ((a * cos).powi(2) + (b * sin).powi(2)).sqrt(),
                        ((a * sin).powi(2) + (b * cos).powi(2)).sqrt(),
                    );
                points.push(center + half);
                points.push(center - half);
            }
            bounds(points.into_iter())
        })
        .collect();
    // The bottom strip keeps the scale bar and the directions clear.
    let area = [
        CELL[0] - 2.0 * INSET,
        CELL[1] - CELL_TITLE - 2.0 * INSET - BOTTOM,
    ];
    let floor = 0.05 * size;
    let scale = fitted
        .iter()
        .map(|b| (area[0] / (b[2] - b[0]).max(floor)).min(area[1] / (b[3] - b[1]).max(floor)))
        .fold(f64::INFINITY, f64::min);

    // The page: the header, the views 2 x 2, the legend at the right.
    let header = Header::new(robot, theta);
    let top = header.height;
    let placed: Vec<Placed> = views
        .iter()
        .zip(&fitted)
        .enumerate()
        .map(|(index, (view, b))| {
            let x0 = (index % 2) as f64 * CELL[0];
            let y0 = top + (index / 2) as f64 * CELL[1];
            let middle = Vector2::new(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
            let center = Vector2::new(
                x0 + 0.5 * CELL[0],
                y0 + CELL_TITLE + 0.5 * (CELL[1] - CELL_TITLE - BOTTOM),
            );
            Placed {
                view,
                cell: Rect {
                    x0,
                    y0,
                    x1: x0 + CELL[0],
                    y1: y0 + CELL[1],
                },
                origin: Vector2::new(center.x - scale * middle.x, center.y + scale * middle.y),
                scale,
            }
        })
        .collect();
    let mut svg = Svg::new();
    header.write(&mut svg, robot);
    for view in &placed {
        draw_view(&mut svg, robot, &scene, view, ellipse_scale);
    }
    let bottom = legend(
        &mut svg,
        robot,
        &scene,
        2.0 * CELL[0] + 14.0,
        top,
        ellipse_scale,
    );
    svg.finish(
        2.0 * CELL[0] + LEGEND,
        (top + 2.0 * CELL[1]).max(bottom) + 10.0,
    )
}

/// The title, the base and θ, at the top of the page.
struct Header {
    lines: Vec<String>,
    height: f64,
}

impl Header {
    fn new(robot: &Robot, theta: &[f64]) -> Self {
        let tree = &robot.tree;
        let joints = tree.joints().len();
        let mimics = joints - tree.dof();
        let frames = tree.frames().len();
        let mut lines = vec![format!(
            "from base `{}`: {joints} joint{} ({} in θ{}), {frames} frame{}; lengths in metres, angles in radians",
            robot.base,
            if joints == 1 { "" } else { "s" },
            tree.dof(),
            if mimics > 0 {
                format!(", {mimics} mimic")
            } else {
                String::new()
            },
            if frames == 1 { "" } else { "s" },
        )];
        let mut line = String::from("θ =");
        for value in theta {
            let value = format!("{value:.4}");
            if line.chars().count() + value.len() > 190 {
                lines.push(std::mem::replace(&mut line, String::from("   ")));
            }
            line.push(' ');
            line.push_str(&value);
        }
        lines.push(line);
        let height = 40.0 + 16.0 * lines.len() as f64;
        Header { lines, height }
    }

    fn write(&self, svg: &mut Svg, robot: &Robot) {
        svg.open("g", attrs!["class" => "header"]);
        svg.text(
            attrs!["class" => "title", "x" => 12, "y" => 26, "font-size" => 18, "font-weight" => "bold"],
            &robot.title,
        );
        for (index, line) in self.lines.iter().enumerate() {
            let class = if index == 0 { "summary" } else { "theta" };
            svg.text(
                attrs!["class" => class, "x" => 12, "y" => num(46.0 + 16.0 * index as f64), "font-size" => 13],
                line,
            );
        }
        svg.close();
    }
}

const ROW: f64 = 16.0;

/// The legend at (x, top): the symbols, a row per joint, two or three per
/// frame; where it ends.
fn legend(
    svg: &mut Svg,
    robot: &Robot,
    scene: &Scene,
    x: f64,
    top: f64,
    ellipse_scale: f64,
) -> f64 {
    let heading = |svg: &mut Svg, y: f64, text: &str| {
        svg.text(
            attrs!["x" => num(x), "y" => num(y), "font-size" => 14, "font-weight" => "bold"],
            text,
        );
    };
    let plain = |svg: &mut Svg, x: f64, y: f64, class: &str, text: &str| {
        svg.text(
            attrs!["class" => class, "x" => num(x), "y" => num(y), "font-size" => 12],
            text,
        );
    };
    svg.open("g", attrs!["class" => "legend"]);
    let mut y = top + 24.0;
    heading(svg, y, "Key");
    y += ROW + 4.0;
    let symbol = x + 16.0;
    let text_x = x + 48.0;
    let row_line = |svg: &mut Svg, y: f64, color: &str, width: f64, dash: &str| {
        svg.leaf(
            "line",
            attrs![
                "x1" => num(symbol - 12.0), "y1" => num(y - 4.0),
                "x2" => num(symbol + 16.0), "y2" => num(y - 4.0),
                "stroke" => color, "stroke-width" => num(width),
                "stroke-dasharray" => dash, "stroke-linecap" => "round",
            ],
        );
    };
    row_line(svg, y, LINK_COLOR, 3.0, "none");
    plain(
        svg,
        text_x,
        y,
        "key",
        "link, joint to joint (the base's from the base origin)",
    );
    y += ROW;
    let kinds = [
        (
            JointKind::Revolute,
            "revolute joint at its number: axis ω, ring turning +θ",
        ),
        (
            JointKind::Prismatic,
            "prismatic joint: direction v, its travel θ v dashed",
        ),
        (
            JointKind::Helical { pitch: 0.0 },
            "helical joint: axis ω, turning and advancing",
        ),
    ];
    for (kind, text) in kinds {
        key_axis(svg, symbol - 10.0, y - 4.0, kind, false);
        plain(svg, text_x, y, "key", text);
        y += ROW;
    }
    key_axis(svg, symbol - 10.0, y - 4.0, JointKind::Revolute, true);
    plain(
        svg,
        text_x,
        y,
        "key",
        "mimic joint, dashed; ⊙ / ⊗: axis towards / away from the eye",
    );
    y += ROW;
    for (index, color) in TRIAD_COLORS.iter().enumerate() {
        let x0 = symbol - 12.0 + 10.0 * index as f64;
        svg.leaf(
            "line",
            attrs![
                "x1" => num(x0), "y1" => num(y - 4.0), "x2" => num(x0 + 8.0), "y2" => num(y - 4.0),
                "stroke" => color, "stroke-width" => 2.5,
            ],
        );
    }
    plain(
        svg,
        text_x,
        y,
        "key",
        "frame x, y, z (red, green, blue), named; the base frame larger",
    );
    y += ROW;
    svg.leaf(
        "ellipse",
        attrs![
            "cx" => num(symbol + 2.0), "cy" => num(y - 4.0), "rx" => 14, "ry" => 5,
            "fill" => ELLIPSE_COLOR, "fill-opacity" => 0.15, "stroke" => ELLIPSE_COLOR,
        ],
    );
    plain(
        svg,
        text_x,
        y,
        "key",
        &format!(
            "frame origin's velocities ṗ = J_p θ̇, ‖θ̇‖ ≤ 1, 1 m/s drawn as {} m",
            trimmed(ellipse_scale)
        ),
    );
    y += ROW;
    row_line(svg, y, LOST_COLOR, 2.0, "5 3");
    plain(
        svg,
        text_x,
        y,
        "key",
        &format!("direction lost, σ_min < {SINGULAR} σ_max (near a singularity)"),
    );
    y += ROW;
    let scale_bar = "each view: the same scale, its bar; J_p = J^s_v − [p]× J^s_ω";
    plain(svg, text_x, y, "key", scale_bar);
    y += ROW + 16.0;

    heading(svg, y, "Joints (numbered as drawn)");
    y += ROW + 2.0;
    let columns = [x, x + 28.0, x + 268.0, x + 340.0];
    for (column, text) in columns.iter().zip(["#", "name", "kind", "θ"]) {
        plain(svg, *column, y, "column", text);
    }
    y += ROW;
    let tree = &robot.tree;
    for (index, joint) in tree.joints().iter().enumerate() {
        let (kind, color) = kind_name(joint.joint.kind);
        let kind = match joint.joint.kind {
            JointKind::Helical { pitch } => format!("{kind} h {}", trimmed(pitch)),
            _ => kind.to_string(),
        };
        let value = match joint.mimic {
            Some(mimic) => format!(
                "{:.4} = {}·θ{}{}",
                scene.angles[index],
                trimmed(mimic.multiplier),
                subscript(mimic.master + 1),
                if mimic.offset != 0.0 {
                    format!(" + {}", trimmed(mimic.offset))
                } else {
                    String::new()
                }
            ),
            None => format!("{:.4}", scene.angles[index]),
        };
        svg.open(
            "g",
            attrs!["class" => "joint-row", "data-joint" => robot.joint_names[index]],
        );
        svg.text(
            attrs![
                "x" => num(columns[0]), "y" => num(y), "font-size" => 12,
                "fill" => AXIS_COLORS[color], "font-weight" => "bold",
            ],
            &format!("{}", index + 1),
        );
        plain(
            svg,
            columns[1],
            y,
            "name",
            &shortened(&robot.joint_names[index], 38),
        );
        plain(svg, columns[2], y, "kind", &kind);
        plain(svg, columns[3], y, "value", &value);
        svg.close();
        y += ROW;
    }
    y += 16.0;
    heading(svg, y, "Frames: σ of J_p (m/s per unit θ̇)");
    y += ROW + 2.0;
    for (index, name) in tree.frame_names().iter().enumerate() {
        let m = &scene.manipulability[index];
        let p = scene.frames[index].translation;
        svg.open("g", attrs!["class" => "caption", "data-frame" => name]);
        svg.text(
            attrs!["x" => num(x), "y" => num(y), "font-size" => 12, "font-weight" => "bold"],
            &format!("{}  at {}", shortened(name, 40), triple(&p)),
        );
        y += ROW;
        let moving = (0..tree.dof())
            .filter(|&c| scene.point_jacobians[index].column(c).amax() > 0.0)
            .count();
        let text = if m.sigma[0] == 0.0 {
            "its origin does not move (ṗ = 0)".to_string()
        } else {
            format!(
                "σ_min {:.4}   σ_mid {:.4}   σ_max {:.4}   ({moving} joint{} of θ move{} it)",
                m.sigma[2],
                m.sigma[1],
                m.sigma[0],
                if moving == 1 { "" } else { "s" },
                if moving == 1 { "s" } else { "" },
            )
        };
        plain(svg, x + 14.0, y, "sigma", &text);
        y += ROW;
        if let Some(lost) = m.lost {
            let why = if moving < 3 {
                format!("σ_min = 0 with {moving} joints: it cannot move along")
            } else {
                "near a singularity: lost direction".to_string()
            };
            svg.text(
                attrs![
                    "class" => "lost", "x" => num(x + 14.0), "y" => num(y),
                    "font-size" => 12, "fill" => LOST_COLOR,
                ],
                &format!("{why} {}", triple(&lost)),
            );
            y += ROW;
        }
        svg.close();
    }
    svg.close();
    y
}

/// A joint symbol in the legend: an arrow to the right from (x, y).
fn key_axis(svg: &mut Svg, x: f64, y: f64, kind: JointKind<f64>, mimic: bool) {
    let color = AXIS_COLORS[kind_name(kind).1];
    let from = Vector2::new(x, y);
    let to = Vector2::new(x + 28.0, y);
    shaft(svg, from, to, color, kind, mimic);
    let path = match kind {
        JointKind::Revolute => polyline((0..=20).map(|i| {
            let t = 0.3 + 5.4 * i as f64 / 20.0;
            Vector2::new(x + 16.0 + 2.0 * t.sin(), y - RING * t.cos())
        })),
        JointKind::Helical { .. } => polyline((0..=32).map(|i| {
            let t = 4.0 * std::f64::consts::PI * i as f64 / 32.0;
            Vector2::new(
                x + 6.0 + 14.0 * i as f64 / 32.0 + 1.5 * t.sin(),
                y - RING * t.cos(),
            )
        })),
        JointKind::Prismatic => String::new(),
    };
    if !path.is_empty() {
        svg.leaf(
            "path",
            attrs!["d" => path, "fill" => "none", "stroke" => color, "stroke-width" => 1.3],
        );
    }
    marker(svg, from, color, kind);
}

/// The joint's dot (revolute, helical) or square (prismatic) at `at`.
fn marker(svg: &mut Svg, at: Vector2<f64>, color: &str, kind: JointKind<f64>) {
    match kind {
        JointKind::Prismatic => svg.leaf(
            "rect",
            attrs![
                "class" => "joint", "x" => num(at.x - 3.5), "y" => num(at.y - 3.5),
                "width" => 7, "height" => 7, "fill" => "white", "stroke" => color, "stroke-width" => 1.5,
            ],
        ),
        _ => svg.leaf(
            "circle",
            attrs![
                "class" => "joint", "cx" => num(at.x), "cy" => num(at.y), "r" => 3.5,
                "fill" => "white", "stroke" => color, "stroke-width" => 1.5,
            ],
        ),
    }
}

/// An axis's shaft from `from` to `to` with its head: filled (revolute,
/// helical) or two open chevrons (prismatic); dashed for a mimic joint.
fn shaft(
    svg: &mut Svg,
    from: Vector2<f64>,
    to: Vector2<f64>,
    color: &str,
    kind: JointKind<f64>,
    mimic: bool,
) {
    let dash = if mimic { "4 2.5" } else { "none" };
    svg.leaf(
        "line",
        attrs![
            "class" => "shaft", "x1" => num(from.x), "y1" => num(from.y), "x2" => num(to.x), "y2" => num(to.y),
            "stroke" => color, "stroke-width" => 1.8, "stroke-dasharray" => dash,
        ],
    );
    let direction = to - from;
    let length = direction.norm();
    if length < 4.0 {
        return;
    }
    let along = direction / length;
    let across = Vector2::new(-along.y, along.x);
    let head = |tip: Vector2<f64>| {
        let left = tip - 7.0 * along + 3.5 * across;
        let right = tip - 7.0 * along - 3.5 * across;
        format!(
            "M{} {} L{} {} L{} {}",
            num(left.x),
            num(left.y),
            num(tip.x),
            num(tip.y),
            num(right.x),
            num(right.y)
        )
    };
    match kind {
        JointKind::Prismatic => {
            let path = format!("{} {}", head(to), head(to - 5.0 * along));
            svg.leaf(
                "path",
                attrs!["d" => path, "fill" => "none", "stroke" => color, "stroke-width" => 1.5],
            );
        }
        _ => svg.leaf(
            "path",
            attrs!["d" => format!("{} Z", head(to)), "fill" => color, "stroke" => "none"],
        ),
    }
}

/// A polyline through `points` as path data.
fn polyline(points: impl Iterator<Item = Vector2<f64>>) -> String {
    points
        .enumerate()
        .map(|(i, p)| {
            format!(
                "{}{} {}",
                if i == 0 { "M" } else { "L" },
                num(p.x),
                num(p.y)
            )
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Two unit vectors u, w with (u, w, axis) right-handed.
fn perpendiculars(axis: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let other = if axis.x.abs() < 0.6 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = axis.cross(&other).normalize();
    (u, axis.cross(&u))
}

/// One view: its frame, the links, slides, ellipses, axes, frames and
/// labels.
fn draw_view(svg: &mut Svg, robot: &Robot, scene: &Scene, view: &Placed, ellipse_scale: f64) {
    let cell = view.cell;
    let s = view.scale;
    svg.open(
        "g",
        attrs![
            "class" => "view", "id" => format!("view-{}", view.view.id),
            "data-scale" => format!("{:.6}", s),
            "data-origin" => format!("{:.6} {:.6}", view.origin.x, view.origin.y),
        ],
    );
    svg.leaf(
        "rect",
        attrs![
            "x" => num(cell.x0 + 4.0), "y" => num(cell.y0 + 4.0),
            "width" => num(CELL[0] - 8.0), "height" => num(CELL[1] - 8.0),
            "fill" => "#fbfbfb", "stroke" => "#c8c8c8",
        ],
    );
    svg.text(
        attrs!["class" => "view-title", "x" => num(cell.x0 + 12.0), "y" => num(cell.y0 + 20.0), "font-size" => 13, "font-weight" => "bold"],
        view.view.caption,
    );
    // The base axes' directions, bottom right, and a scale bar, bottom left.
    let gizmo = Vector2::new(cell.x1 - 34.0, cell.y1 - 30.0);
    svg.open("g", attrs!["class" => "directions"]);
    for (index, (axis, name)) in [Vector3::x(), Vector3::y(), Vector3::z()]
        .iter()
        .zip(["x", "y", "z"])
        .enumerate()
    {
        let d = Vector2::new(axis.dot(&view.view.right), -axis.dot(&view.view.up));
        let tip = gizmo + 16.0 * d;
        svg.leaf(
            "line",
            attrs![
                "x1" => num(gizmo.x), "y1" => num(gizmo.y), "x2" => num(tip.x), "y2" => num(tip.y),
                "stroke" => TRIAD_COLORS[index], "stroke-width" => 1.5,
            ],
        );
        if d.norm() > 0.2 {
            let at = gizmo + 24.0 * d;
            svg.text(
                attrs![
                    "x" => num(at.x - 3.0), "y" => num(at.y + 4.0), "font-size" => 10, "fill" => TRIAD_COLORS[index],
                ],
                name,
            );
        } else {
            svg.leaf("circle", attrs!["cx" => num(gizmo.x), "cy" => num(gizmo.y), "r" => 2, "fill" => TRIAD_COLORS[index]]);
        }
    }
    svg.close();
    let bar = round_down(0.25 * (CELL[0] - 2.0 * INSET) / s);
    let left = Vector2::new(cell.x0 + 14.0, cell.y1 - 16.0);
    svg.open(
        "g",
        attrs!["class" => "scale-bar", "data-metres" => trimmed(bar)],
    );
    svg.leaf(
        "path",
        attrs![
            "d" => format!("M{} {} L{} {} L{} {} L{} {}", num(left.x), num(left.y - 4.0), num(left.x), num(left.y),
                num(left.x + bar * s), num(left.y), num(left.x + bar * s), num(left.y - 4.0)),
            "fill" => "none", "stroke" => "#333", "stroke-width" => 1.2,
        ],
    );
    svg.text(
        attrs!["x" => num(left.x + bar * s + 6.0), "y" => num(left.y + 1.0), "font-size" => 11],
        &format!("{} m", trimmed(bar)),
    );
    svg.close();

    // Links.
    svg.open("g", attrs!["class" => "links"]);
    for (index, (start, ends)) in scene.bodies.iter().enumerate() {
        let from = view.at(start);
        let mut path = String::new();
        for end in ends {
            let to = view.at(end);
            path.push_str(&format!(
                "M{} {} L{} {} ",
                num(from.x),
                num(from.y),
                num(to.x),
                num(to.y)
            ));
        }
        if path.is_empty() {
            path = format!(
                "M{} {} L{} {}",
                num(from.x),
                num(from.y),
                num(from.x),
                num(from.y)
            );
        }
        let body = if index == 0 {
            robot.base.clone()
        } else {
            robot.joint_names[index - 1].clone()
        };
        svg.leaf(
            "path",
            attrs![
                "class" => "link", "data-body" => body, "d" => path.trim_end(),
                "fill" => "none", "stroke" => LINK_COLOR, "stroke-width" => 3, "stroke-linecap" => "round",
                "stroke-opacity" => 0.85,
            ],
        );
    }
    // Prismatic and helical travel.
    for (index, (marker, start)) in scene.markers.iter().zip(&scene.starts).enumerate() {
        if (marker - start).norm() * s > 0.5 {
            let (a, b) = (view.at(marker), view.at(start));
            let color = AXIS_COLORS[kind_name(robot.tree.joints()[index].joint.kind).1];
            svg.leaf(
                "line",
                attrs![
                    "class" => "travel", "data-joint" => robot.joint_names[index], "x1" => num(a.x), "y1" => num(a.y), "x2" => num(b.x), "y2" => num(b.y),
                    "stroke" => color, "stroke-width" => 2, "stroke-dasharray" => "3 2",
                ],
            );
        }
    }
    svg.close();

    // Manipulability ellipses and lost directions.
    svg.open(
        "g",
        attrs!["class" => "ellipses", "data-metres-per-speed" => ellipse_scale],
    );
    for (index, name) in robot.tree.frame_names().iter().enumerate() {
        let m = &scene.manipulability[index];
        if m.sigma[0] == 0.0 {
            continue;
        }
        let center = view.at(&scene.frames[index].translation);
        let (a, b, angle) = projected_ellipse(view.view, &scene.point_jacobians[index]);
        svg.leaf(
            "ellipse",
            attrs![
                "class" => "manipulability", "data-frame" => name,
                "cx" => num(center.x), "cy" => num(center.y),
                // A flat ellipse (a frame moved by one joint) kept visible.
                "rx" => format!("{:.3}", (ellipse_scale * a * s).max(0.6)),
                "ry" => format!("{:.3}", (ellipse_scale * b * s).max(0.6)),
                "transform" => format!("rotate({:.4} {} {})", -angle.to_degrees(), num(center.x), num(center.y)),
                "fill" => ELLIPSE_COLOR, "fill-opacity" => 0.12, "stroke" => ELLIPSE_COLOR, "stroke-width" => 1,
            ],
        );
        if let Some(lost) = m.lost {
            let half = 0.5 * m.sigma[0] * ellipse_scale * s;
            let d = Vector2::new(lost.dot(&view.view.right), -lost.dot(&view.view.up)) * half;
            svg.leaf(
                "line",
                attrs![
                    "class" => "lost", "data-frame" => name,
                    "x1" => num(center.x - d.x), "y1" => num(center.y - d.y), "x2" => num(center.x + d.x), "y2" => num(center.y + d.y),
                    "stroke" => LOST_COLOR, "stroke-width" => 2, "stroke-dasharray" => "5 3",
                ],
            );
        }
    }
    svg.close();

    // Joint axes.
    let eye = view.towards_viewer();
    svg.open("g", attrs!["class" => "axes"]);
    for (index, joint) in robot.tree.joints().iter().enumerate() {
        let kind = joint.joint.kind;
        let (kind_text, color_index) = kind_name(kind);
        let color = AXIS_COLORS[color_index];
        let mimic = joint.mimic.is_some();
        let point = scene.markers[index];
        let axis = scene.axes[index];
        let length = AXIS / s;
        let from = view.at(&point);
        let to = view.at(&(point + length * axis));
        svg.open(
            "g",
            attrs![
                "class" => "axis", "data-joint" => robot.joint_names[index], "data-number" => index + 1,
                "data-kind" => kind_text, "data-mimic" => mimic,
            ],
        );
        shaft(svg, from, to, color, kind, mimic);
        let dash = if mimic { "3 2" } else { "none" };
        let (u, w) = perpendiculars(&axis);
        let radius = RING / s;
        match kind {
            JointKind::Revolute => {
                let center = point + 0.55 * length * axis;
                let around = |t: f64| center + radius * (u * t.cos() + w * t.sin());
                let ring =
                    polyline((0..=24).map(|i| view.at(&around(0.2 + 5.4 * i as f64 / 24.0))));
                svg.leaf(
                    "path",
                    attrs!["class" => "ring", "d" => ring, "fill" => "none", "stroke" => color, "stroke-width" => 1.3, "stroke-dasharray" => dash],
                );
                // The head of the ring at its end, along +θ's tangent.
                let end = 5.6;
                let tip = view.at(&around(end));
                let tangent =
                    view.at(&(around(end) + radius * (-u * end.sin() + w * end.cos()))) - tip;
                if tangent.norm() > 1.0 {
                    let along = tangent.normalize();
                    let across = Vector2::new(-along.y, along.x);
                    let tip = tip + 2.0 * along;
                    let (l, r) = (
                        tip - 5.0 * along + 2.8 * across,
                        tip - 5.0 * along - 2.8 * across,
                    );
                    svg.leaf(
                        "path",
                        attrs![
                            "d" => format!("M{} {} L{} {} L{} {} Z", num(l.x), num(l.y), num(tip.x), num(tip.y), num(r.x), num(r.y)),
                            "fill" => color,
                        ],
                    );
                }
            }
            JointKind::Helical { .. } => {
                let helix = polyline((0..=40).map(|i| {
                    let t = 4.0 * std::f64::consts::PI * i as f64 / 40.0;
                    let at = point
                        + (0.2 + 0.6 * i as f64 / 40.0) * length * axis
                        + radius * (u * t.cos() + w * t.sin());
                    view.at(&at)
                }));
                svg.leaf(
                    "path",
                    attrs!["class" => "helix", "d" => helix, "fill" => "none", "stroke" => color, "stroke-width" => 1.2, "stroke-dasharray" => dash],
                );
            }
            JointKind::Prismatic => {}
        }
        // Along the line of sight: ⊙ towards the viewer, ⊗ away.
        if (to - from).norm() < 0.3 * AXIS {
            let toward = axis.dot(&eye) > 0.0;
            svg.leaf(
                "circle",
                attrs!["cx" => num(from.x), "cy" => num(from.y), "r" => 6.5, "fill" => "none", "stroke" => color, "stroke-width" => 1.2],
            );
            if toward {
                svg.leaf("circle", attrs!["class" => "towards", "cx" => num(from.x), "cy" => num(from.y), "r" => 1.8, "fill" => color]);
            } else {
                let d = 4.5;
                svg.leaf(
                    "path",
                    attrs![
                        "class" => "away",
                        "d" => format!("M{} {} L{} {} M{} {} L{} {}", num(from.x - d), num(from.y - d), num(from.x + d), num(from.y + d),
                            num(from.x - d), num(from.y + d), num(from.x + d), num(from.y - d)),
                        "stroke" => color, "stroke-width" => 1.2,
                    ],
                );
            }
        }
        marker(svg, from, color, kind);
        svg.close();
    }
    svg.close();

    // Frames: the base's, then those listed.
    svg.open("g", attrs!["class" => "frames"]);
    triad(svg, view, &Se3::identity(), BASE_TRIAD, "base", &robot.base);
    for (index, name) in robot.tree.frame_names().iter().enumerate() {
        triad(svg, view, &scene.frames[index], TRIAD, "frame", name);
    }
    svg.close();

    // Labels: the frames' names first, then the joints' numbers.
    let mut placer = Placer::new(
        Rect {
            x0: cell.x0 + 8.0,
            y0: cell.y0 + CELL_TITLE + 6.0,
            x1: cell.x1 - 8.0,
            y1: cell.y1 - 40.0,
        },
        std::iter::once(view.at(&Vector3::zeros()))
            .chain(scene.markers.iter().map(|p| view.at(p)))
            .chain(scene.frames.iter().map(|pose| view.at(&pose.translation)))
            .collect(),
        view.at(&(scene.points().sum::<Vector3<f64>>() / scene.points().count() as f64)),
    );
    // The labels' font, and a white halo that keeps them legible over lines.
    svg.open(
        "g",
        attrs![
            "class" => "labels",
            "font-family" => "DejaVu Sans Mono, Menlo, Consolas, monospace", "font-size" => FONT,
            "stroke" => "white", "stroke-width" => 3, "stroke-opacity" => 0.85, "paint-order" => "stroke",
        ],
    );
    let mut labels: Vec<(Vector2<f64>, String, &str, &str, String)> = vec![(
        view.at(&Vector3::zeros()),
        robot.base.clone(),
        "#000",
        "base",
        robot.base.clone(),
    )];
    for (index, name) in robot.tree.frame_names().iter().enumerate() {
        labels.push((
            view.at(&scene.frames[index].translation),
            name.clone(),
            "#000",
            "frame",
            name.clone(),
        ));
    }
    for (index, joint) in robot.tree.joints().iter().enumerate() {
        let color = AXIS_COLORS[kind_name(joint.joint.kind).1];
        labels.push((
            view.at(&scene.markers[index]),
            format!("{}", index + 1),
            color,
            "joint",
            robot.joint_names[index].clone(),
        ));
    }
    for (anchor, text, color, class, subject) in labels {
        let placed = placer.place(anchor, &text);
        if let Some(leader) = placed.leader {
            svg.leaf(
                "line",
                attrs![
                    "class" => "leader", "x1" => num(anchor.x), "y1" => num(anchor.y), "x2" => num(leader.x), "y2" => num(leader.y),
                    "stroke" => "#9e9e9e", "stroke-width" => 0.8,
                ],
            );
        }
        svg.text(
            attrs![
                "class" => "label", "data-kind" => class, "data-for" => subject,
                "x" => num(placed.rect.x0 + 1.0), "y" => num(placed.rect.y1 - 3.0),
                "fill" => color, "font-weight" => if class == "joint" { "bold" } else { "normal" },
            ],
            &text,
        );
    }
    svg.close();
    svg.close();
}

/// A frame's triad: x, y, z of `pose` as lines `length` pixels long (in
/// 3-D, foreshortened by the view), its origin a dot.
fn triad(svg: &mut Svg, view: &Placed, pose: &Se3<f64>, length: f64, class: &str, name: &str) {
    let origin = view.at(&pose.translation);
    svg.open("g", attrs!["class" => class, "data-frame" => name]);
    for (index, axis) in ["x", "y", "z"].iter().enumerate() {
        let tip =
            view.at(&(pose.translation + pose.rotation.column(index) * (length / view.scale)));
        svg.leaf(
            "line",
            attrs![
                "class" => axis, "x1" => num(origin.x), "y1" => num(origin.y), "x2" => num(tip.x), "y2" => num(tip.y),
                "stroke" => TRIAD_COLORS[index], "stroke-width" => if class == "base" { 2.5 } else { 2.0 },
                "stroke-linecap" => "round",
            ],
        );
    }
    svg.leaf(
        "circle",
        attrs!["class" => "origin", "cx" => num(origin.x), "cy" => num(origin.y), "r" => 2.5, "fill" => "#000"],
    );
    svg.close();
}

/// Where a label went: its box, and the end of its leader line if it is
/// away from its point.
struct Label {
    rect: Rect,
    leader: Option<Vector2<f64>>,
}

/// Places labels one by one, each where it overlaps no label placed
/// before, no point of the robot other than its own, and stays in the view.
struct Placer {
    area: Rect,
    points: Vec<Vector2<f64>>,
    center: Vector2<f64>,
    placed: Vec<Rect>,
}

impl Placer {
    fn new(area: Rect, points: Vec<Vector2<f64>>, center: Vector2<f64>) -> Self {
        Placer {
            area,
            points,
            center,
            placed: Vec::new(),
        }
    }

    fn free(&self, rect: &Rect, anchor: Vector2<f64>) -> bool {
        let grown = Rect {
            x0: rect.x0 - 2.0,
            y0: rect.y0 - 2.0,
            x1: rect.x1 + 2.0,
            y1: rect.y1 + 2.0,
        };
        self.area.contains(rect)
            && !self.placed.iter().any(|other| other.overlaps(&grown))
            && !self
                .points
                .iter()
                .any(|p| (p - anchor).norm() > 0.5 && grown.holds(p.x, p.y))
    }

    /// The box of `text` with its nearest point to `anchor` at distance
    /// `radius` in direction `angle`.
    fn candidate(anchor: Vector2<f64>, width: f64, radius: f64, angle: f64) -> Rect {
        let (sin, cos) = angle.sin_cos();
        let at = anchor + radius * Vector2::new(cos, sin);
        let x0 = if cos > 0.35 {
            at.x
        } else if cos < -0.35 {
            at.x - width
        } else {
            at.x - 0.5 * width
        };
        let y0 = if sin > 0.35 {
            at.y
        } else if sin < -0.35 {
            at.y - LINE
        } else {
            at.y - 0.5 * LINE
        };
        Rect {
            x0,
            y0,
            x1: x0 + width,
            y1: y0 + LINE,
        }
    }

    fn place(&mut self, anchor: Vector2<f64>, text: &str) -> Label {
        let width = CHAR * text.chars().count() as f64 + 2.0;
        let outward = anchor - self.center;
        let start = if outward.norm() > 1.0 {
            outward.y.atan2(outward.x)
        } else {
            -0.8
        };
        let step = std::f64::consts::PI / 8.0;
        for (ring, radius) in [5.0, 12.0, 20.0, 30.0, 42.0, 56.0, 72.0, 92.0, 116.0]
            .into_iter()
            .enumerate()
        {
            for k in 0..16usize {
                // Outward first, then alternately either side of it.
                let turn = if k % 2 == 0 {
                    (k / 2) as f64
                } else {
                    -(k.div_ceil(2) as f64)
                };
                let rect = Self::candidate(anchor, width, radius, start + turn * step);
                if self.free(&rect, anchor) {
                    self.placed.push(rect);
                    let leader = (ring > 1).then(|| nearest(&rect, anchor));
                    return Label { rect, leader };
                }
            }
        }
        // A column at the side of the view nearer the point, the free row
        // nearest its height.
        let left = anchor.x < 0.5 * (self.area.x0 + self.area.x1);
        let x0 = if left {
            self.area.x0
        } else {
            self.area.x1 - width
        };
        let rows = ((self.area.y1 - self.area.y0) / LINE).floor() as usize;
        let mut order: Vec<usize> = (0..rows).collect();
        let row_of = |row: usize| self.area.y0 + row as f64 * LINE;
        order.sort_by(|&a, &b| {
            (row_of(a) - anchor.y)
                .abs()
                .total_cmp(&(row_of(b) - anchor.y).abs())
        });
        let rect = order
            .into_iter()
            .map(|row| Rect {
                x0,
                y0: row_of(row),
                x1: x0 + width,
                y1: row_of(row) + LINE,
            })
            .find(|rect| !self.placed.iter().any(|other| other.overlaps(rect)))
            .unwrap_or_else(|| Self::candidate(anchor, width, 5.0, -0.8));
        self.placed.push(rect);
        Label {
            rect,
            leader: Some(nearest(&rect, anchor)),
        }
    }
}

/// The point of `rect` nearest to `point`.
fn nearest(rect: &Rect, point: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(
        point.x.clamp(rect.x0, rect.x1),
        point.y.clamp(rect.y0, rect.y1),
    )
}

/// A vector as `(x, y, z)` to a millimetre (or a thousandth), never `-0.000`.
fn triple(v: &Vector3<f64>) -> String {
    let one = |value: f64| {
        let text = format!("{value:.3}");
        if text == "-0.000" {
            "0.000".to_string()
        } else {
            text
        }
    };
    format!("({}, {}, {})", one(v.x), one(v.y), one(v.z))
}

/// A joint's number as a subscript (θ₁₂: joint 12's θ).
fn subscript(number: usize) -> String {
    number
        .to_string()
        .chars()
        .map(|digit| char::from_u32(0x2080 + digit.to_digit(10).unwrap_or(0)).unwrap_or(digit))
        .collect()
}

/// A number without trailing zeros (0.5, 2, 0.02).
fn trimmed(value: f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}

/// `name` cut to `limit` characters, an ellipsis at the end if cut.
fn shortened(name: &str, limit: usize) -> String {
    if name.chars().count() <= limit {
        name.to_string()
    } else {
        let mut cut: String = name.chars().take(limit - 1).collect();
        cut.push('…');
        cut
    }
}

#[cfg(test)]
mod tests {
    //! The drawing read back as XML: its structure, and its coordinates
    //! against the poses (projected here by formulas of the test's own)
    //! and against finite differences of them (the ellipses).

    use std::collections::BTreeSet;

    use roxmltree::{Document, Node};
    use screwgen::nalgebra::{DMatrix, Vector2, Vector3};
    use screwgen::{Chain, DynTree, Joint, Se3, TreeFrame, TreeJoint};
    use screwgen_robots::Ur5;

    use super::{draw, Robot, CHAR, LINE};

    /// The views' screen directions, written out again: (right, up) of a
    /// point for each view id.
    fn projected(view: &str, p: &Vector3<f64>) -> Vector2<f64> {
        let (x, y, z) = (p.x, p.y, p.z);
        match view {
            "front" => Vector2::new(y, z),
            "side" => Vector2::new(x, z),
            "top" => Vector2::new(x, y),
            "isometric" => Vector2::new((y - x) / 2f64.sqrt(), (2.0 * z - x - y) / 6f64.sqrt()),
            other => panic!("unknown view {other}"),
        }
    }

    fn number(node: Node, name: &str) -> f64 {
        node.attribute(name)
            .unwrap_or_else(|| panic!("no `{name}` on {node:?}"))
            .parse()
            .unwrap()
    }

    fn has_class(node: &Node, class: &str) -> bool {
        node.attribute("class")
            .is_some_and(|classes| classes.split(' ').any(|c| c == class))
    }

    fn with_class<'a, 'input>(
        node: Node<'a, 'input>,
        class: &'a str,
    ) -> impl Iterator<Item = Node<'a, 'input>> + 'a {
        node.descendants().filter(move |n| has_class(n, class))
    }

    /// A view's pixel coordinates of p, from its scale and origin.
    fn pixel(view: Node, p: &Vector3<f64>) -> Vector2<f64> {
        let scale = number(view, "data-scale");
        let origin: Vec<f64> = view
            .attribute("data-origin")
            .unwrap()
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        let q = projected(view.attribute("id").unwrap().trim_start_matches("view-"), p);
        Vector2::new(origin[0] + scale * q.x, origin[1] - scale * q.y)
    }

    fn close(a: Vector2<f64>, b: Vector2<f64>, what: &str) {
        assert!(
            (a - b).norm() < 0.02,
            "{what}: drawn at {a:?}, expected {b:?}"
        );
    }

    /// Every check of a drawing of `robot` at θ; returns the document's
    /// text.
    fn check(robot: &Robot, theta: &[f64]) -> String {
        let text = draw(robot, theta);
        assert_eq!(text, draw(robot, theta), "the drawing is deterministic");
        let document = Document::parse(&text).expect("the SVG is XML");
        let root = document.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        let tree = &robot.tree;
        let views: Vec<Node> = with_class(root, "view").collect();
        let ids: Vec<&str> = views.iter().map(|v| v.attribute("id").unwrap()).collect();
        assert_eq!(
            ids,
            ["view-front", "view-side", "view-top", "view-isometric"]
        );

        // One scale: the same attribute, and scale bars of one length.
        let scale = number(views[0], "data-scale");
        for view in &views {
            assert_eq!(number(*view, "data-scale"), scale);
            let bar = with_class(*view, "scale-bar").next().unwrap();
            let metres = number(bar, "data-metres");
            let path = bar.first_element_child().unwrap().attribute("d").unwrap();
            let xs: Vec<f64> = path
                .split(['M', 'L', ' '])
                .filter(|t| !t.is_empty())
                .map(|t| t.parse().unwrap())
                .collect();
            assert!((xs[4] - xs[0] - metres * scale).abs() < 0.02, "{path}");
        }

        let poses = tree.frame_poses(theta);
        let jacobians = finite_difference_point_jacobians(tree, theta);
        let angles = tree.joint_angles(theta);
        for view in &views {
            // One link path per body (the base's and each joint's), one
            // axis per joint, in order, each of its kind.
            let links: Vec<&str> = with_class(*view, "link")
                .map(|l| l.attribute("data-body").unwrap())
                .collect();
            let mut bodies = vec![robot.base.as_str()];
            bodies.extend(robot.joint_names.iter().map(String::as_str));
            assert_eq!(links, bodies);
            let axes: Vec<Node> = with_class(*view, "axis").collect();
            assert_eq!(axes.len(), tree.joints().len());
            for ((axis, name), joint) in axes.iter().zip(&robot.joint_names).zip(tree.joints()) {
                assert_eq!(axis.attribute("data-joint"), Some(name.as_str()));
                assert_eq!(
                    axis.attribute("data-mimic"),
                    Some(if joint.mimic.is_some() {
                        "true"
                    } else {
                        "false"
                    })
                );
                let kind = axis.attribute("data-kind").unwrap();
                let expected = match joint.joint.kind {
                    screwgen::JointKind::Revolute => "revolute",
                    screwgen::JointKind::Prismatic => "prismatic",
                    screwgen::JointKind::Helical { .. } => "helical",
                };
                assert_eq!(kind, expected);
                let shape = match expected {
                    "revolute" => "ring",
                    "helical" => "helix",
                    _ => "shaft",
                };
                assert_eq!(with_class(*axis, shape).count(), 1, "{name}");
            }

            // Every frame named, at its pose: origin and axes' tips.
            let frames: Vec<Node> = with_class(*view, "frame").collect();
            let names: Vec<&str> = frames
                .iter()
                .map(|f| f.attribute("data-frame").unwrap())
                .collect();
            assert_eq!(names, tree.frame_names());
            let labels: BTreeSet<&str> = with_class(*view, "label")
                .map(|l| l.attribute("data-for").unwrap())
                .collect();
            for name in tree
                .frame_names()
                .iter()
                .chain(&robot.joint_names)
                .chain([&robot.base])
            {
                assert!(labels.contains(name.as_str()), "no label for {name}");
            }
            for ((frame, pose), name) in frames.iter().zip(&poses).zip(tree.frame_names()) {
                let origin = with_class(*frame, "origin").next().unwrap();
                close(
                    Vector2::new(number(origin, "cx"), number(origin, "cy")),
                    pixel(*view, &pose.translation),
                    name,
                );
                for (index, axis) in ["x", "y", "z"].into_iter().enumerate() {
                    let line = with_class(*frame, axis).next().unwrap();
                    let tip =
                        pose.translation + pose.rotation.column(index) * (super::TRIAD / scale);
                    close(
                        Vector2::new(number(line, "x2"), number(line, "y2")),
                        pixel(*view, &tip),
                        name,
                    );
                }
            }
            let base = with_class(*view, "base").next().unwrap();
            let origin = with_class(base, "origin").next().unwrap();
            close(
                Vector2::new(number(origin, "cx"), number(origin, "cy")),
                pixel(*view, &Vector3::zeros()),
                "base",
            );

            // The ellipses: support h(u) = k s |(P J_p)ᵀ u| in every
            // direction u, J_p from finite differences of the poses.
            let group = with_class(*view, "ellipses").next().unwrap();
            let k = number(group, "data-metres-per-speed");
            let id = view.attribute("id").unwrap().trim_start_matches("view-");
            for ellipse in with_class(*view, "manipulability") {
                let name = ellipse.attribute("data-frame").unwrap();
                let index = tree.frame_names().iter().position(|f| f == name).unwrap();
                let (rx, ry) = (number(ellipse, "rx"), number(ellipse, "ry"));
                let transform = ellipse.attribute("transform").unwrap();
                let angle: f64 = transform["rotate(".len()..]
                    .split(' ')
                    .next()
                    .unwrap()
                    .parse()
                    .unwrap();
                close(
                    Vector2::new(number(ellipse, "cx"), number(ellipse, "cy")),
                    pixel(*view, &poses[index].translation),
                    name,
                );
                let jacobian = &jacobians[index];
                for step in 0..12 {
                    let phi = step as f64 * std::f64::consts::PI / 6.0;
                    // u in screen pixels (y down) and in the view's (right, up).
                    let (c, s) = (phi.cos(), phi.sin());
                    let (ca, sa) = (angle.to_radians().cos(), angle.to_radians().sin());
                    let (along, across) = (c * ca + s * sa, -c * sa + s * ca);
                    let drawn = ((rx * along).powi(2) + (ry * across).powi(2)).sqrt();
                    let mut expected: f64 = 0.0;
                    for column in 0..jacobian.ncols() {
                        let v = Vector3::new(
                            jacobian[(0, column)],
                            jacobian[(1, column)],
                            jacobian[(2, column)],
                        );
                        let q = projected(id, &v);
                        expected += (q.x * c - q.y * s).powi(2);
                    }
                    let expected = k * scale * expected.sqrt();
                    assert!(
                        (drawn - expected).abs() < 0.01 + 1e-5 * expected.max(1.0) + 0.61,
                        "{id} {name} φ = {phi}: {drawn} against {expected}"
                    );
                }
            }

            // Labels overlap nothing: no two boxes meet.
            let boxes: Vec<[f64; 4]> = with_class(*view, "label")
                .map(|label| {
                    let (x, y) = (number(label, "x") - 1.0, number(label, "y") + 3.0);
                    let width = CHAR * label.text().unwrap().chars().count() as f64 + 2.0;
                    [x, y - LINE, x + width, y]
                })
                .collect();
            for (i, a) in boxes.iter().enumerate() {
                for b in &boxes[..i] {
                    let apart = a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1];
                    assert!(apart, "{id}: labels at {a:?} and {b:?} overlap");
                }
            }
        }

        // The legend: a row per joint with its θ, a caption per frame.
        let rows: Vec<Node> = with_class(root, "joint-row").collect();
        assert_eq!(rows.len(), tree.joints().len());
        for (row, value) in rows.iter().zip(&angles) {
            let shown = with_class(*row, "value").next().unwrap().text().unwrap();
            let shown: f64 = shown.split(' ').next().unwrap().parse().unwrap();
            assert!((shown - value).abs() <= 5e-5, "{shown} against {value}");
        }
        assert_eq!(with_class(root, "caption").count(), tree.frames().len());
        assert!(with_class(root, "title").next().unwrap().text() == Some(robot.title.as_str()));
        text
    }

    /// J_p of each frame by central differences of its origin.
    fn finite_difference_point_jacobians(tree: &DynTree<f64>, theta: &[f64]) -> Vec<DMatrix<f64>> {
        const H: f64 = 1e-6;
        let mut jacobians = vec![DMatrix::zeros(3, theta.len()); tree.frames().len()];
        let mut shifted = theta.to_vec();
        for joint in 0..theta.len() {
            shifted[joint] = theta[joint] + H;
            let ahead = tree.frame_poses(&shifted);
            shifted[joint] = theta[joint] - H;
            let behind = tree.frame_poses(&shifted);
            shifted[joint] = theta[joint];
            for (frame, jacobian) in jacobians.iter_mut().enumerate() {
                let column = (ahead[frame].translation - behind[frame].translation) / (2.0 * H);
                jacobian.column_mut(joint).copy_from(&column);
            }
        }
        jacobians
    }

    fn urdf(name: &str) -> String {
        std::fs::read_to_string(format!("{}/urdf/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
    }

    fn urdf_robot(text: &str, base: &str, frames: &[&str]) -> Robot {
        let tree = DynTree::from_urdf(text, base, frames).unwrap();
        crate::urdf_robot("some/dir/robot.urdf", text, base, frames, tree).unwrap()
    }

    /// The child link of each moving joint of a URDF, by joint name.
    fn child_links(text: &str) -> Vec<(String, String)> {
        let document = Document::parse(text).unwrap();
        document
            .descendants()
            .filter(|n| {
                n.has_tag_name("joint")
                    && n.attribute("type") != Some("fixed")
                    && n.parent_element().is_some_and(|p| p.has_tag_name("robot"))
            })
            .map(|joint| {
                let child = joint.children().find(|c| c.has_tag_name("child")).unwrap();
                (
                    joint.attribute("name").unwrap().to_string(),
                    child.attribute("link").unwrap().to_string(),
                )
            })
            .collect()
    }

    /// Each revolute joint drawn where its child link's frame is: a URDF
    /// child link's origin is its joint's, which the joint's own turn does
    /// not move.
    fn joints_at_child_links(text: &str, base: &str, theta: &[f64]) {
        let children = child_links(text);
        let links: Vec<&str> = children.iter().map(|(_, child)| child.as_str()).collect();
        let robot = urdf_robot(text, base, &links);
        let svg = check(robot_ref(&robot), theta);
        let document = Document::parse(&svg).unwrap();
        let poses = robot.tree.frame_poses(theta);
        for view in with_class(document.root_element(), "view") {
            for axis in with_class(view, "axis") {
                let name = axis.attribute("data-joint").unwrap();
                let link = &children.iter().find(|(joint, _)| joint == name).unwrap().1;
                let index = robot
                    .tree
                    .frame_names()
                    .iter()
                    .position(|f| f == link)
                    .unwrap();
                let marker = with_class(axis, "joint").last().unwrap();
                let expected = pixel(view, &poses[index].translation);
                if marker.has_tag_name("rect") {
                    // A prismatic joint: its square at the parent's end of
                    // its travel, the child link at the other.
                    let at = Vector2::new(number(marker, "x") + 3.5, number(marker, "y") + 3.5);
                    let travel = with_class(view, "travel")
                        .find(|t| t.attribute("data-joint") == Some(name))
                        .unwrap();
                    close(
                        Vector2::new(number(travel, "x1"), number(travel, "y1")),
                        at,
                        name,
                    );
                    close(
                        Vector2::new(number(travel, "x2"), number(travel, "y2")),
                        expected,
                        name,
                    );
                } else {
                    close(
                        Vector2::new(number(marker, "cx"), number(marker, "cy")),
                        expected,
                        name,
                    );
                }
            }
        }
    }

    fn robot_ref(robot: &Robot) -> &Robot {
        robot
    }

    #[test]
    fn ur5_from_the_catalog() {
        let theta = [0.1, -0.5, 0.9, 0.2, 1.1, -0.3];
        let robot =
            crate::catalog_robot("UR5", &Ur5::JOINT_NAMES, &Ur5.to_poe_chain().unwrap()).unwrap();
        // The tool frame drawn is the generated code's pose.
        let pose = Ur5.forward_kinematics(&theta);
        let drawn = robot.tree.frame_poses(&theta)[0];
        assert!((pose.translation - drawn.translation).norm() < 1e-12);
        let svg = check(&robot, &theta);
        let document = Document::parse(&svg).unwrap();
        let views: Vec<Node> = with_class(document.root_element(), "view").collect();
        // Each joint's marker on its axis at θ, the line g_{i-1}(θ) (q_i + t ω_i)
        // of the catalog's q_i and ω_i: on its projection in every view.
        let chain = Ur5.to_poe_chain().unwrap();
        let mut before = Se3::identity();
        for (index, joint) in chain.joints().iter().enumerate() {
            let on_axis = |t: f64| {
                let point = joint.point + joint.axis * t;
                before.rotation * point + before.translation
            };
            for view in &views {
                let axis = with_class(*view, "axis").nth(index).unwrap();
                let marker = with_class(axis, "joint").last().unwrap();
                let drawn = Vector2::new(number(marker, "cx"), number(marker, "cy"));
                let (a, b) = (pixel(*view, &on_axis(0.0)), pixel(*view, &on_axis(1.0)));
                let line = b - a;
                let off = if line.norm() < 1e-6 {
                    (drawn - a).norm()
                } else {
                    ((drawn - a).perp(&line) / line.norm()).abs()
                };
                assert!(off < 0.02, "joint {} is {off} px off its axis", index + 1);
            }
            before = before * joint.exp(theta[index]);
        }
        assert_eq!(with_class(document.root_element(), "caption").count(), 1);
    }

    #[test]
    fn g1_tree() {
        let text = urdf("g1_29dof.urdf");
        let mut theta = vec![0.0; 29];
        for (index, value) in [
            (0, -0.3),
            (3, 0.6),
            (6, -0.3),
            (9, 0.6),
            (15, -0.5),
            (16, 0.3),
            (18, 0.8),
            (25, 1.0),
        ] {
            theta[index] = value;
        }
        let leaves = screwgen_urdf::leaf_links(&text).unwrap();
        let leaves: Vec<&str> = leaves.iter().map(String::as_str).collect();
        check(&urdf_robot(&text, "pelvis", &leaves), &theta);
        joints_at_child_links(&text, "pelvis", &theta);
    }

    #[test]
    fn mimic_gripper() {
        let text = urdf("robotiq_2f_85.urdf");
        let leaves = screwgen_urdf::leaf_links(&text).unwrap();
        let leaves: Vec<&str> = leaves.iter().map(String::as_str).collect();
        let robot = urdf_robot(&text, "base_link", &leaves);
        assert_eq!((robot.tree.joints().len(), robot.tree.dof()), (6, 1));
        let svg = check(&robot, &[0.5]);
        let document = Document::parse(&svg).unwrap();
        let front = with_class(document.root_element(), "view").next().unwrap();
        let mimics = with_class(front, "axis")
            .filter(|a| a.attribute("data-mimic") == Some("true"))
            .count();
        assert_eq!(mimics, 5);
        joints_at_child_links(&text, "base_link", &[0.5]);
    }

    /// A chain of `count` joints 0.1 m apart, turning about z and y in
    /// turn, one of them sliding.
    fn long_chain(count: usize) -> String {
        let mut text = String::from("<robot name=\"snake\"><link name=\"l0\"/>");
        for i in 1..=count {
            let axis = if i % 2 == 1 { "0 0 1" } else { "0 1 0" };
            let kind = if i == 5 { "prismatic" } else { "revolute" };
            text.push_str(&format!(
                "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{}\"/>\
                 <child link=\"l{i}\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"{axis}\"/>\
                 <limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>",
                i - 1
            ));
        }
        text.push_str("</robot>");
        text
    }

    #[test]
    fn long_chain_of_forty() {
        let text = long_chain(40);
        let theta: Vec<f64> = (0..40)
            .map(|i| if i == 4 { 0.05 } else { 0.25 - 0.01 * i as f64 })
            .collect();
        check(&urdf_robot(&text, "l0", &["l40", "l20"]), &theta);
        joints_at_child_links(&text, "l0", &theta);
    }

    #[test]
    fn helical_and_prismatic_joints() {
        let screw = Joint::helical(Vector3::z(), Vector3::new(0.2, 0.0, 0.0), 0.05);
        let slide = Joint::prismatic(Vector3::x());
        let tree = DynTree::new(
            vec![TreeJoint::new(screw, None), TreeJoint::new(slide, Some(0))],
            vec![TreeFrame::new(
                Some(1),
                Se3::from_parts(
                    screwgen::nalgebra::Matrix3::identity(),
                    Vector3::new(0.5, 0.0, 0.3),
                ),
            )],
        )
        .unwrap();
        let robot = Robot {
            title: "screw & slide".into(),
            base: "ground".into(),
            tree,
            joint_names: vec!["screw".into(), "slide".into()],
            joint_points: vec![Vector3::new(0.2, 0.0, 0.0), Vector3::new(0.3, 0.0, 0.1)],
        };
        let svg = check(&robot, &[0.7, 0.1]);
        // The slide's travel θ v is drawn.
        assert!(svg.contains("class=\"travel\""));
    }
}
