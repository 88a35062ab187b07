//! A picture of an arm at one configuration: the links, the joint axes and the DH frames with their `x` and `z`
//! axes labelled, in an orthographic view (isometric by default), as SVG, as TikZ, or as a plain LaTeX
//! `picture` for the lecture notes.
//!
//! Everything drawn comes from the numeric forward kinematics ([`crate::numeric::fk_all`] and
//! [`crate::numeric::joint_axes`]): the frame origins are the translations of `0T_k`, the links follow the DH
//! construction (along `z_{i-1}` by `d_i`, then along `x_i` by `a_i`; modified DH: along `x_{i-1}` by `a_{i-1}`,
//! then along `z_i` by `d_i`), so the picture shows exactly the frames the table describes.
//!
//! The scene is built once in projected model units ([`Drawing`]) and then placed on a canvas of a given width
//! for each output; the SVG's frame-origin and joint markers carry `data-frame` / `data-joint` attributes so a
//! test can check them against the numeric FK.

use crate::numeric::{fk_all, joint_axes, NumRobot};
use crate::robot::{Convention, JointKind, Robot};
use crate::sym::Name;
use nalgebra::{Matrix4, Vector3};
use std::collections::BTreeMap;
use std::fmt::Write;

/// Parameter symbols with the values they are drawn with.
pub type Values = Vec<(Name, f64)>;

/// The value a length symbol without a given value is drawn with.
pub const DEFAULT_LENGTH: f64 = 1.0;

/// The configuration drawn when none is given: the table's zero, with prismatic joints extended by
/// [`DEFAULT_LENGTH`] so that their links are seen.
#[must_use]
pub fn default_configuration(robot: &Robot) -> Vec<f64> {
    robot.joint_kinds().into_iter().map(|k| if k == JointKind::Prismatic { DEFAULT_LENGTH } else { 0.0 }).collect()
}

/// The kinematic parameters of `robot` (those of the table, base and tool, not the inertial ones) split into
/// those `values` gives and those drawn as [`DEFAULT_LENGTH`], each with the value used.
#[must_use]
pub fn drawn_values(robot: &Robot, values: &BTreeMap<Name, f64>) -> (Values, Values) {
    let mut geometry = robot.clone();
    for j in &mut geometry.joints {
        j.inertial = None;
    }
    geometry.chain_inertial.clear();
    geometry.gravity = Default::default();
    let (mut set, mut unset) = (Vec::new(), Vec::new());
    for p in geometry.parameters() {
        match values.get(&p) {
            Some(v) => set.push((p, *v)),
            None => unset.push((p, DEFAULT_LENGTH)),
        }
    }
    (set, unset)
}

/// Binds `robot` to numbers for drawing (given `values`, [`DEFAULT_LENGTH`] for the rest) and draws it at `q`
/// (default [`default_configuration`]); returns the drawing and the numeric robot it was drawn from.
///
/// # Example
/// ```
/// use kingen::emit::draw::{drawing, View};
/// let robot = kingen::robot::builtin("planar2r").unwrap();
/// let (picture, _) = drawing(&robot, &Default::default(), Some(&[0.3, 0.6]), &View::top()).unwrap();
/// let svg = picture.svg(480.0);
/// assert!(svg.starts_with("<svg") && svg.contains("L1 = L2 = 1 (not given)"));
/// ```
///
/// # Errors
/// A wrong number of joint values.
pub fn drawing(
    robot: &Robot,
    values: &BTreeMap<Name, f64>,
    q: Option<&[f64]>,
    view: &View,
) -> Result<(Drawing, NumRobot), String> {
    let q = q.map_or_else(|| default_configuration(robot), <[f64]>::to_vec);
    if q.len() != robot.dof() {
        return Err(format!("--q: {} has {} joints, but {} values were given", robot.name, robot.dof(), q.len()));
    }
    let all: BTreeMap<Name, f64> =
        robot.parameters().into_iter().map(|p| (p, values.get(&p).copied().unwrap_or(DEFAULT_LENGTH))).collect();
    let num = robot.numeric(&|n| all.get(&n).copied()).map_err(|n| format!("the symbol `{n}` has no value"))?;
    let (set, unset) = drawn_values(robot, values);
    let show = |v: f64| {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    let qs: Vec<String> = q.iter().map(|v| show(*v)).collect();
    let mut caption = format!("{} at q = ({})", robot.name, qs.join(", "));
    if !set.is_empty() {
        let parts: Vec<String> = set.iter().map(|(n, v)| format!("{n} = {}", show(*v))).collect();
        caption.push_str(&format!("; {}", parts.join(", ")));
    }
    if !unset.is_empty() {
        let names: Vec<String> = unset.iter().map(|(n, _)| n.to_string()).collect();
        caption.push_str(&format!("; {} = {} (not given)", names.join(" = "), show(DEFAULT_LENGTH)));
    }
    Ok((Drawing::new(&num, &q, view, caption), num))
}

/// An orthographic view: where the viewer stands, as azimuth (about the base `z` axis, from `x`) and elevation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Azimuth of the viewer in radians.
    pub azimuth: f64,
    /// Elevation of the viewer in radians (`pi/2`: looking straight down).
    pub elevation: f64,
}

impl View {
    /// The isometric view: the viewer on the diagonal `(1, 1, 1)`, so `x` points to the lower left, `y` to the
    /// lower right and `z` up, all three equally foreshortened.
    #[must_use]
    pub fn isometric() -> View {
        View { azimuth: std::f64::consts::FRAC_PI_4, elevation: (1.0 / 2f64.sqrt()).atan() }
    }
    /// Looking along `+y` at the `x z` plane (`x` right, `z` up).
    #[must_use]
    pub fn front() -> View {
        View { azimuth: -std::f64::consts::FRAC_PI_2, elevation: 0.0 }
    }
    /// Looking along `-x` at the `y z` plane (`y` right, `z` up).
    #[must_use]
    pub fn side() -> View {
        View { azimuth: 0.0, elevation: 0.0 }
    }
    /// Looking down at the `x y` plane (`x` right, `y` up).
    #[must_use]
    pub fn top() -> View {
        View { azimuth: -std::f64::consts::FRAC_PI_2, elevation: std::f64::consts::FRAC_PI_2 }
    }
    /// A view by name (`iso`, `front`, `side`, `top`) or as `AZIMUTH,ELEVATION` in degrees.
    ///
    /// # Errors
    /// A message saying what was expected.
    pub fn parse(s: &str) -> Result<View, String> {
        match s.trim() {
            "iso" | "isometric" => Ok(View::isometric()),
            "front" => Ok(View::front()),
            "side" => Ok(View::side()),
            "top" => Ok(View::top()),
            other => {
                let parts: Vec<Option<f64>> = other.split(',').map(|p| p.trim().parse::<f64>().ok()).collect();
                match parts.as_slice() {
                    [Some(az), Some(el)] if az.is_finite() && el.is_finite() => {
                        Ok(View { azimuth: az.to_radians(), elevation: el.to_radians() })
                    }
                    _ => Err(format!(
                        "--view: expected iso, front, side, top or AZIMUTH,ELEVATION in degrees, found `{other}`"
                    )),
                }
            }
        }
    }
    /// The screen directions: right and up, unit vectors in base coordinates.
    #[must_use]
    pub fn screen_axes(&self) -> (Vector3<f64>, Vector3<f64>) {
        let (sa, ca) = self.azimuth.sin_cos();
        let (se, ce) = self.elevation.sin_cos();
        (Vector3::new(-sa, ca, 0.0), Vector3::new(-se * ca, -se * sa, ce))
    }
    /// A point in base coordinates projected to the screen: `[right, up]`, in model units.
    #[must_use]
    pub fn project(&self, p: &Vector3<f64>) -> [f64; 2] {
        let (r, u) = self.screen_axes();
        [r.dot(p), u.dot(p)]
    }
}

/// Which axis of a frame an arrow shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum AxisName {
    X,
    Z,
}

impl AxisName {
    fn letter(self) -> &'static str {
        match self {
            AxisName::X => "x",
            AxisName::Z => "z",
        }
    }
    /// Red for `x`, blue for `z` (as RGB in 0..1): the colours robotics figures use.
    fn rgb(self) -> [f64; 3] {
        match self {
            AxisName::X => [0.80, 0.10, 0.10],
            AxisName::Z => [0.10, 0.25, 0.80],
        }
    }
}

/// One thing in the picture, in projected model units (`[right, up]`).
#[derive(Clone, Debug, PartialEq)]
enum Item {
    /// The arm's links as one polyline through the DH construction points.
    Links(Vec<[f64; 2]>),
    /// A joint axis: a dashed line through the joint.
    Axis { from: [f64; 2], to: [f64; 2] },
    /// The body of a joint: a short thick bar along its axis, centred on `at`.
    Joint { index: usize, kind: JointKind, at: [f64; 2], half: [f64; 2] },
    /// A frame axis with its label (`x_3`, `z_0`).
    Arrow { from: [f64; 2], to: [f64; 2], axis: AxisName, frame: String },
    /// The origin of frame `frame` (0 is the base).
    Origin { frame: usize, at: [f64; 2] },
    /// The floor under frame 0.
    Ground { at: [f64; 2] },
}

/// A drawn arm in projected model units, ready to be placed on a canvas.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    items: Vec<Item>,
    /// A one-line description (robot, configuration, the values used), for captions and the SVG title.
    pub caption: String,
}

fn origin(m: &Matrix4<f64>) -> Vector3<f64> {
    m.fixed_view::<3, 1>(0, 3).into_owned()
}
fn column(m: &Matrix4<f64>, c: usize) -> Vector3<f64> {
    m.fixed_view::<3, 1>(0, c).into_owned()
}

/// The world positions of the frame origins `0T_0 .. 0T_n` (frame 0 is the base transform): what the picture
/// marks with `data-frame`.
#[must_use]
pub fn frame_origins(robot: &NumRobot, q: &[f64]) -> Vec<Vector3<f64>> {
    let frames = fk_all(robot, q);
    let mut out = vec![origin(&robot.base)];
    out.extend(frames.iter().map(origin));
    out
}

impl Drawing {
    /// Draws `robot` at `q` as seen from `view`; `caption` says which robot and values it is.
    ///
    /// # Panics
    /// If `q` does not have one value per joint.
    #[must_use]
    pub fn new(robot: &NumRobot, q: &[f64], view: &View, caption: String) -> Drawing {
        let frames = fk_all(robot, q);
        let mut poses = vec![robot.base];
        poses.extend(frames.iter().copied());
        let has_tool = robot.tool != Matrix4::identity();
        if has_tool {
            poses.push(frames.last().copied().unwrap_or(robot.base) * robot.tool);
        }
        let pr = |p: &Vector3<f64>| view.project(p);

        // the size of the arm sets the length of the frame arrows
        let points: Vec<Vector3<f64>> = poses.iter().map(origin).collect();
        let mut extent: f64 = 0.0;
        for a in &points {
            for b in &points {
                extent = extent.max((a - b).norm());
            }
        }
        let arrow = if extent > 1e-9 { 0.2 * extent } else { 1.0 };

        let mut items = Vec::new();
        // the floor, under the base where the first joint's axis line ends
        items.push(Item::Ground { at: pr(&(points[0] - column(&poses[0], 2) * (0.9 * arrow))) });

        // links along the DH construction: the common normal of consecutive axes
        let mut path = vec![pr(&points[0])];
        for (i, j) in robot.joints.iter().enumerate() {
            let (before, after) = (&poses[i], &poses[i + 1]);
            let corner = match robot.convention {
                Convention::Standard => origin(after) - column(after, 0) * j.a,
                Convention::Modified => origin(before) + column(before, 0) * j.a,
            };
            path.push(pr(&corner));
            path.push(pr(&origin(after)));
        }
        if has_tool {
            path.push(pr(&points[points.len() - 1]));
        }
        path.dedup_by(|a, b| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-12);
        items.push(Item::Links(path));

        // joint axes and joint bodies
        for (i, (axis, j)) in joint_axes(robot, &frames).iter().zip(&robot.joints).enumerate() {
            let reach = axis.z * (0.9 * arrow);
            items.push(Item::Axis { from: pr(&(axis.origin - reach)), to: pr(&(axis.origin + reach)) });
            let half = view.project(&(axis.z * (0.18 * arrow)));
            items.push(Item::Joint { index: i + 1, kind: j.kind, at: pr(&axis.origin), half });
        }

        // frames: x and z of each; shorter near a neighbouring origin (a wrist), and shorter again where several
        // frames share one origin, so that arrows and labels separate
        let same = |a: &Vector3<f64>, b: &Vector3<f64>| (a - b).norm() < 1e-6 * extent.max(1.0);
        let mut seen: Vec<Vector3<f64>> = Vec::new();
        for (k, pose) in poses.iter().enumerate() {
            let o = origin(pose);
            let repeats = seen.iter().filter(|p| same(p, &o)).count();
            seen.push(o);
            let nearest = points.iter().filter(|p| !same(p, &o)).map(|p| (p - o).norm()).fold(f64::INFINITY, f64::min);
            let len = arrow.min((0.8 * nearest).max(0.45 * arrow)) * 0.62f64.powi(repeats as i32);
            let name = if has_tool && k == poses.len() - 1 { "t".to_string() } else { k.to_string() };
            for (axis, c) in [(AxisName::X, 0), (AxisName::Z, 2)] {
                items.push(Item::Arrow {
                    from: pr(&o),
                    to: pr(&(o + column(pose, c) * len)),
                    axis,
                    frame: name.clone(),
                });
            }
            if k < robot.dof() + 1 {
                items.push(Item::Origin { frame: k, at: pr(&o) });
            }
        }
        Drawing { items, caption }
    }

    fn bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        let mut add = |p: &[f64; 2]| {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        };
        for item in &self.items {
            match item {
                Item::Links(ps) => ps.iter().for_each(&mut add),
                Item::Axis { from, to } | Item::Arrow { from, to, .. } => {
                    add(from);
                    add(to);
                }
                Item::Joint { at, .. } | Item::Origin { at, .. } | Item::Ground { at } => add(at),
            }
        }
        if hi[0] - lo[0] < 1e-9 {
            lo[0] -= 0.5;
            hi[0] += 0.5;
        }
        if hi[1] - lo[1] < 1e-9 {
            lo[1] -= 0.5;
            hi[1] += 0.5;
        }
        (lo, hi)
    }

    /// Places the drawing on a canvas `width` units wide (pixels, points), `y` pointing down, with room for the
    /// labels around it.
    fn place(&self, width: f64, max_height: f64) -> Canvas {
        let (lo, hi) = self.bounds();
        let margin = 0.07 * width;
        let scale = (width - 2.0 * margin) / (hi[0] - lo[0]);
        let height = ((hi[1] - lo[1]) * scale + 2.0 * margin).min(max_height);
        let scale = scale.min((height - 2.0 * margin) / (hi[1] - lo[1]));
        // centre the drawing when the height limit made it narrower than the canvas
        let dx = (width - 2.0 * margin - (hi[0] - lo[0]) * scale) / 2.0;
        Canvas {
            width,
            height,
            origin: [margin + dx - lo[0] * scale, margin + hi[1] * scale],
            scale,
            unit: width / 480.0,
        }
    }

    /// The picture as a standalone SVG document `width` pixels wide (and at most 1.4 times as high).
    #[must_use]
    pub fn svg(&self, width: f64) -> String {
        let c = self.place(width, 1.4 * width);
        let u = c.unit;
        let caption_height = 22.0 * u;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.3} {h:.3}\" \
             font-family=\"'CMU Serif', 'Latin Modern Roman', 'Times New Roman', 'DejaVu Serif', serif\">",
            w = c.width,
            h = c.height + caption_height
        );
        let _ = writeln!(out, "  <title>{}</title>", xml_escape(&self.caption));
        let _ = writeln!(
            out,
            "  <defs>\n{}{}  </defs>",
            marker("head-x", AxisName::X.rgb()),
            marker("head-z", AxisName::Z.rgb())
        );
        let _ = writeln!(out, "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
        for item in &self.items {
            svg_item(&mut out, item, &c);
        }
        let _ = writeln!(
            out,
            "  <text x=\"{:.3}\" y=\"{:.3}\" font-size=\"{:.1}\" text-anchor=\"middle\" fill=\"#333\">{}</text>",
            c.width / 2.0,
            c.height + 0.6 * caption_height,
            11.0 * u,
            xml_escape(&self.caption)
        );
        out.push_str("</svg>\n");
        out
    }

    /// The picture as a TikZ `tikzpicture` (needs `\usepackage{tikz}`), `width` by at most `max_height` bp.
    #[must_use]
    pub fn tikz(&self, width: f64, max_height: f64) -> String {
        let c = self.place(width, max_height);
        let u = c.unit;
        let y = |p: [f64; 2]| [p[0], c.height - p[1]];
        let pt = |p: [f64; 2]| format!("({:.2},{:.2})", p[0], p[1]);
        let mut out = String::from("\\begin{tikzpicture}[x=1bp,y=1bp]\n");
        let _ = writeln!(out, "  \\useasboundingbox (0,0) rectangle ({:.2},{:.2});", c.width, c.height);
        for item in &self.items {
            match item {
                Item::Ground { at } => {
                    let p = y(c.at(at));
                    let w = 26.0 * u;
                    let _ = writeln!(
                        out,
                        "  \\draw[gray,line width={:.2}bp] ({:.2},{:.2}) -- ++({:.2},0);",
                        1.2 * u,
                        p[0] - w / 2.0,
                        p[1],
                        w
                    );
                }
                Item::Links(ps) => {
                    let pts: Vec<String> = ps.iter().map(|p| pt(y(c.at(p)))).collect();
                    let _ = writeln!(
                        out,
                        "  \\draw[line width={:.2}bp,line join=round,line cap=round,black!80] {};",
                        3.2 * u,
                        pts.join(" -- ")
                    );
                }
                Item::Axis { from, to } => {
                    let _ = writeln!(
                        out,
                        "  \\draw[gray,dashed,line width={:.2}bp] {} -- {};",
                        0.9 * u,
                        pt(y(c.at(from))),
                        pt(y(c.at(to)))
                    );
                }
                Item::Joint { kind, at, half, .. } => {
                    let p = c.at(at);
                    let h = c.vector(half);
                    let (a, b) = (y([p[0] - h[0], p[1] - h[1]]), y([p[0] + h[0], p[1] + h[1]]));
                    let colour = if *kind == JointKind::Revolute { "gray!60" } else { "brown!40" };
                    let _ = writeln!(
                        out,
                        "  \\draw[line width={:.2}bp,black!60] {} -- {}; \\draw[line width={:.2}bp,{colour}] {} -- {};",
                        11.0 * u,
                        pt(a),
                        pt(b),
                        8.0 * u,
                        pt(a),
                        pt(b)
                    );
                }
                Item::Arrow { from, to, axis, frame } => {
                    let [r, g, b] = axis.rgb();
                    let l = y(c.label_at(from, to));
                    let _ = writeln!(
                        out,
                        "  \\draw[-latex,line width={:.2}bp,color={{rgb,1:red,{r};green,{g};blue,{b}}}] {} -- {}; \
                         \\node[fill=white,inner sep=0.6pt,text={{rgb,1:red,{r};green,{g};blue,{b}}}] at {} {{${}_{{{}}}$}};",
                        1.6 * u,
                        pt(y(c.at(from))),
                        pt(y(c.at(to))),
                        pt(l),
                        axis.letter(),
                        latex_frame(frame)
                    );
                }
                Item::Origin { at, .. } => {
                    let _ = writeln!(
                        out,
                        "  \\filldraw[fill=white,draw=black,line width={:.2}bp] {} circle ({:.2}bp);",
                        1.1 * u,
                        pt(y(c.at(at))),
                        2.6 * u
                    );
                }
            }
        }
        out.push_str("\\end{tikzpicture}\n");
        out
    }

    /// The picture as a LaTeX `picture` that needs no package: strokes are PDF path operators in `\pdfliteral`
    /// (pdfTeX; drawn by `pdflatex`), labels are ordinary `\put` math, coloured with `xcolor`; `width` by at
    /// most `max_height` bp.
    #[must_use]
    pub fn latex_picture(&self, width: f64, max_height: f64) -> String {
        let c = self.place(width, max_height);
        let u = c.unit;
        let y = |p: [f64; 2]| [p[0], c.height - p[1]];
        let mut pdf = String::new();
        let mut labels = String::new();
        let rg = |rgb: [f64; 3]| format!("{:.2} {:.2} {:.2}", rgb[0], rgb[1], rgb[2]);
        for item in &self.items {
            match item {
                Item::Ground { at } => {
                    let p = y(c.at(at));
                    let w = 26.0 * u;
                    let (x0, yy) = (p[0] - w / 2.0, p[1]);
                    let _ =
                        write!(pdf, "0.33 0.33 0.33 RG {:.2} w {x0:.2} {yy:.2} m {:.2} {yy:.2} l S ", 1.2 * u, x0 + w);
                    for k in 0..6 {
                        let x = x0 + (k as f64 + 0.5) * w / 6.0;
                        let _ = write!(pdf, "{x:.2} {yy:.2} m {:.2} {:.2} l S ", x - 4.0 * u, yy - 5.0 * u);
                    }
                }
                Item::Links(ps) => {
                    let _ = write!(pdf, "0.2 0.2 0.2 RG {:.2} w 1 J 1 j ", 3.2 * u);
                    for (k, p) in ps.iter().enumerate() {
                        let p = y(c.at(p));
                        let _ = write!(pdf, "{:.2} {:.2} {} ", p[0], p[1], if k == 0 { "m" } else { "l" });
                    }
                    pdf.push_str("S 0 J 0 j ");
                }
                Item::Axis { from, to } => {
                    let (a, b) = (y(c.at(from)), y(c.at(to)));
                    let _ = write!(
                        pdf,
                        "0.53 0.53 0.53 RG {:.2} w [{:.1} {:.1}] 0 d {:.2} {:.2} m {:.2} {:.2} l S [] 0 d ",
                        0.9 * u,
                        5.0 * u,
                        3.0 * u,
                        a[0],
                        a[1],
                        b[0],
                        b[1]
                    );
                }
                Item::Joint { kind, at, half, .. } => {
                    let p = c.at(at);
                    let h = c.vector(half);
                    let (a, b) = (y([p[0] - h[0], p[1] - h[1]]), y([p[0] + h[0], p[1] + h[1]]));
                    let (outer, inner) = match kind {
                        JointKind::Revolute => ("0.29 0.32 0.38", "0.60 0.64 0.69"),
                        JointKind::Prismatic => ("0.48 0.40 0.20", "0.85 0.76 0.56"),
                    };
                    for (colour, w) in [(outer, 11.0 * u), (inner, 8.0 * u)] {
                        let _ =
                            write!(pdf, "{colour} RG {w:.2} w {:.2} {:.2} m {:.2} {:.2} l S ", a[0], a[1], b[0], b[1]);
                    }
                }
                Item::Arrow { from, to, axis, frame } => {
                    let (a, b) = (y(c.at(from)), y(c.at(to)));
                    let colour = rg(axis.rgb());
                    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                    let len = dx.hypot(dy);
                    if len > 1e-9 {
                        let (ux, uy) = (dx / len, dy / len);
                        let head = (7.0 * u).min(0.6 * len);
                        let base = [b[0] - ux * head, b[1] - uy * head];
                        let side = [-uy * head * 0.38, ux * head * 0.38];
                        let _ = write!(
                            pdf,
                            "{colour} RG {colour} rg {:.2} w {:.2} {:.2} m {:.2} {:.2} l S \
                             {:.2} {:.2} m {:.2} {:.2} l {:.2} {:.2} l f ",
                            1.6 * u,
                            a[0],
                            a[1],
                            base[0],
                            base[1],
                            b[0],
                            b[1],
                            base[0] + side[0],
                            base[1] + side[1],
                            base[0] - side[0],
                            base[1] - side[1]
                        );
                    }
                    let l = y(c.label_at(from, to));
                    let [r, g, bl] = axis.rgb();
                    let _ = writeln!(
                        labels,
                        "\\put({:.2},{:.2}){{\\makebox(0,0){{\\colorbox{{white}}{{\\textcolor[rgb]{{{r:.2},{g:.2},{bl:.2}}}{{${}_{{{}}}$}}}}}}}}",
                        l[0],
                        l[1],
                        axis.letter(),
                        latex_frame(frame)
                    );
                }
                Item::Origin { at, .. } => {
                    let p = y(c.at(at));
                    let _ = write!(pdf, "1 1 1 rg 0.13 0.13 0.13 RG {:.2} w {} b ", 1.1 * u, circle_path(p, 2.6 * u));
                }
            }
        }
        format!(
            "\\setlength{{\\unitlength}}{{1bp}}\\setlength{{\\fboxsep}}{{0.4pt}}%\n\\begin{{picture}}({:.2},{:.2})\n\\put(0,0){{\\pdfliteral{{q {}Q}}}}\n{}\\end{{picture}}",
            c.width,
            c.height,
            pdf,
            labels
        )
    }
}

/// A frame's name as a LaTeX subscript: `3`, or `t` for the tool.
fn latex_frame(frame: &str) -> String {
    if frame == "t" {
        "\\mathrm{t}".into()
    } else {
        frame.to_string()
    }
}

/// A circle as four Bézier arcs, in PDF path operators.
fn circle_path(c: [f64; 2], r: f64) -> String {
    let k = 0.5523 * r;
    let [x, y] = c;
    format!(
        "{:.2} {:.2} m {:.2} {:.2} {:.2} {:.2} {:.2} {:.2} c {:.2} {:.2} {:.2} {:.2} {:.2} {:.2} c \
         {:.2} {:.2} {:.2} {:.2} {:.2} {:.2} c {:.2} {:.2} {:.2} {:.2} {:.2} {:.2} c",
        x + r,
        y,
        x + r,
        y + k,
        x + k,
        y + r,
        x,
        y + r,
        x - k,
        y + r,
        x - r,
        y + k,
        x - r,
        y,
        x - r,
        y - k,
        x - k,
        y - r,
        x,
        y - r,
        x + k,
        y - r,
        x + r,
        y - k,
        x + r,
        y
    )
}

/// A placed drawing: the canvas size and the map from model units to canvas units (`y` down):
/// `[origin_x + scale u, origin_y - scale v]`.
struct Canvas {
    width: f64,
    height: f64,
    /// Where the model point `[0, 0]` lands.
    origin: [f64; 2],
    /// Canvas units per model unit.
    scale: f64,
    /// Canvas units per nominal pixel of a 480-unit-wide picture: line widths and fonts scale with it.
    unit: f64,
}

impl Canvas {
    /// A model point on the canvas.
    fn at(&self, p: &[f64; 2]) -> [f64; 2] {
        [self.origin[0] + self.scale * p[0], self.origin[1] - self.scale * p[1]]
    }
    /// A direction in model units as a canvas vector.
    fn vector(&self, v: &[f64; 2]) -> [f64; 2] {
        let a = self.at(&[0.0, 0.0]);
        let b = self.at(v);
        [b[0] - a[0], b[1] - a[1]]
    }
    /// Where the label of an arrow goes: a little beyond its tip.
    fn label_at(&self, from: &[f64; 2], to: &[f64; 2]) -> [f64; 2] {
        let (a, b) = (self.at(from), self.at(to));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        let gap = 9.0 * self.unit;
        if len < 1e-9 {
            // an arrow pointing at the viewer: put its label beside the origin
            return [b[0] + gap, b[1] - gap];
        }
        [b[0] + dx / len * gap, b[1] + dy / len * gap]
    }
}

fn marker(id: &str, rgb: [f64; 3]) -> String {
    let [r, g, b] = rgb.map(|v| (v * 255.0).round() as u8);
    format!(
        "    <marker id=\"{id}\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"5\" markerHeight=\"5\" \
         orient=\"auto-start-reverse\"><path d=\"M 0 1 L 10 5 L 0 9 z\" fill=\"#{r:02x}{g:02x}{b:02x}\"/></marker>\n"
    )
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// One item of the picture as SVG elements.
fn svg_item(out: &mut String, item: &Item, c: &Canvas) {
    match item {
        Item::Ground { at } => svg_ground(out, c, at),
        Item::Links(ps) => svg_links(out, c, ps),
        Item::Axis { from, to } => svg_joint_axis(out, c, from, to),
        Item::Joint { index, kind, at, half } => svg_joint(out, c, *index, *kind, at, half),
        Item::Arrow { from, to, axis, frame } => svg_frame_axis(out, c, from, to, *axis, frame),
        Item::Origin { frame, at } => svg_origin(out, c, *frame, at),
    }
}

/// The ground under the base: a line with hatching.
fn svg_ground(out: &mut String, c: &Canvas, at: &[f64; 2]) {
    let u = c.unit;
    let p = c.at(at);
    let w = 26.0 * u;
    let _ = writeln!(
        out,
        "  <g class=\"ground\" stroke=\"#555\" stroke-width=\"{:.2}\">\
             <line x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\"/>{}</g>",
        1.2 * u,
        p[0] - w / 2.0,
        p[1],
        p[0] + w / 2.0,
        p[1],
        (0..6)
            .map(|k| {
                let x = p[0] - w / 2.0 + (k as f64 + 0.5) * w / 6.0;
                format!(
                    "<line x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\"/>",
                    x,
                    p[1],
                    x - 4.0 * u,
                    p[1] + 5.0 * u
                )
            })
            .collect::<String>()
    );
}

/// The links, one polyline through the joints.
fn svg_links(out: &mut String, c: &Canvas, ps: &[[f64; 2]]) {
    let u = c.unit;
    let pts: Vec<String> = ps.iter().map(|p| c.at(p)).map(|p| format!("{:.3},{:.3}", p[0], p[1])).collect();
    let _ = writeln!(
        out,
        "  <polyline class=\"links\" points=\"{}\" fill=\"none\" stroke=\"#333\" stroke-width=\"{:.2}\" \
             stroke-linejoin=\"round\" stroke-linecap=\"round\"/>",
        pts.join(" "),
        3.2 * u
    );
}

/// A joint's axis, dashed.
fn svg_joint_axis(out: &mut String, c: &Canvas, from: &[f64; 2], to: &[f64; 2]) {
    let u = c.unit;
    let (a, b) = (c.at(from), c.at(to));
    let _ = writeln!(
        out,
        "  <line class=\"joint-axis\" x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\" stroke=\"#888\" \
             stroke-width=\"{:.2}\" stroke-dasharray=\"{:.1} {:.1}\"/>",
        a[0],
        a[1],
        b[0],
        b[1],
        0.9 * u,
        5.0 * u,
        3.0 * u
    );
}

/// A joint: a bar across its axis, coloured by kind.
fn svg_joint(out: &mut String, c: &Canvas, index: usize, kind: JointKind, at: &[f64; 2], half: &[f64; 2]) {
    let u = c.unit;
    let p = c.at(at);
    let h = c.vector(half);
    let (fill, stroke) = match kind {
        JointKind::Revolute => ("#9aa4b1", "#4a5260"),
        JointKind::Prismatic => ("#d9c28f", "#7a6634"),
    };
    let _ = writeln!(
        out,
        "  <g class=\"joint\" data-joint=\"{index}\" data-x=\"{:.3}\" data-y=\"{:.3}\">\
             <line x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\" stroke=\"{stroke}\" stroke-width=\"{:.2}\" \
             stroke-linecap=\"butt\"/><line x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\" stroke=\"{fill}\" \
             stroke-width=\"{:.2}\" stroke-linecap=\"butt\"/></g>",
        p[0],
        p[1],
        p[0] - h[0],
        p[1] - h[1],
        p[0] + h[0],
        p[1] + h[1],
        11.0 * u,
        p[0] - h[0],
        p[1] - h[1],
        p[0] + h[0],
        p[1] + h[1],
        8.0 * u,
    );
}

/// A frame's axis: an arrow and its label.
fn svg_frame_axis(out: &mut String, c: &Canvas, from: &[f64; 2], to: &[f64; 2], axis: AxisName, frame: &str) {
    let u = c.unit;
    let (a, b) = (c.at(from), c.at(to));
    let [r, g, bl] = axis.rgb().map(|v| (v * 255.0).round() as u8);
    let colour = format!("#{r:02x}{g:02x}{bl:02x}");
    let _ = writeln!(
        out,
        "  <line class=\"frame-axis\" x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\" stroke=\"{colour}\" \
             stroke-width=\"{:.2}\" marker-end=\"url(#head-{})\"/>",
        a[0],
        a[1],
        b[0],
        b[1],
        1.6 * u,
        axis.letter()
    );
    let l = c.label_at(from, to);
    let _ = writeln!(
        out,
        "  <text x=\"{:.3}\" y=\"{:.3}\" fill=\"{colour}\" font-size=\"{:.1}\" text-anchor=\"middle\" \
             dominant-baseline=\"central\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\" \
             stroke-linejoin=\"round\"><tspan font-style=\"italic\">{}</tspan><tspan font-size=\"{:.1}\" \
             dy=\"{:.1}\">{}</tspan></text>",
        l[0],
        l[1],
        15.0 * u,
        axis.letter(),
        10.5 * u,
        4.0 * u,
        xml_escape(frame)
    );
}

/// A frame's origin, a small circle.
fn svg_origin(out: &mut String, c: &Canvas, frame: usize, at: &[f64; 2]) {
    let u = c.unit;
    let p = c.at(at);
    let _ = writeln!(
        out,
        "  <circle class=\"frame-origin\" data-frame=\"{frame}\" cx=\"{:.3}\" cy=\"{:.3}\" r=\"{:.2}\" \
             fill=\"white\" stroke=\"#222\" stroke-width=\"{:.2}\"/>",
        p[0],
        p[1],
        2.6 * u,
        1.1 * u
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn views_are_orthonormal_and_named_views_point_the_right_way() {
        for v in [View::isometric(), View::front(), View::side(), View::top(), View::parse("30,20").unwrap()] {
            let (r, u) = v.screen_axes();
            assert_relative_eq!(r.norm(), 1.0, epsilon = 1e-12);
            assert_relative_eq!(u.norm(), 1.0, epsilon = 1e-12);
            assert_relative_eq!(r.dot(&u), 0.0, epsilon = 1e-12);
        }
        assert_relative_eq!(View::front().project(&Vector3::new(1.0, 5.0, 2.0))[0], 1.0, epsilon = 1e-12);
        assert_relative_eq!(View::front().project(&Vector3::new(1.0, 5.0, 2.0))[1], 2.0, epsilon = 1e-12);
        assert_relative_eq!(View::top().project(&Vector3::new(1.0, 5.0, 2.0))[1], 5.0, epsilon = 1e-12);
        // isometric: the three base axes are equally long on the screen, z straight up
        let iso = View::isometric();
        let len = |v: Vector3<f64>| {
            let p = iso.project(&v);
            p[0].hypot(p[1])
        };
        assert_relative_eq!(len(Vector3::x()), len(Vector3::y()), epsilon = 1e-12);
        assert_relative_eq!(len(Vector3::x()), len(Vector3::z()), epsilon = 1e-12);
        assert_relative_eq!(iso.project(&Vector3::z())[0], 0.0, epsilon = 1e-12);
        assert!(View::parse("sideways").is_err());
    }
}
