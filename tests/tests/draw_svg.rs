//! `kingen draw`: the SVG is a valid XML document whose frame origins and joints sit exactly where the numeric
//! forward kinematics puts them, projected with the same view (up to the one scale and offset that fit the
//! picture on the canvas).

use kingen::emit::draw::{drawing, View};
use kingen::numeric::{fk_all, joint_axes};
use kingen::robot::{builtin, builtin_names};
use kingen::sym::Name;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// The drawn points: `(index, [x, y])` of every element of `class` carrying `index_attr`.
fn points(svg: &roxmltree::Document, class: &str, index_attr: &str, x: &str, y: &str) -> Vec<(usize, [f64; 2])> {
    svg.descendants()
        .filter(|n| n.attribute("class") == Some(class))
        .map(|n| {
            let num = |a: &str| n.attribute(a).unwrap_or_else(|| panic!("{class} has {a}")).parse::<f64>().unwrap();
            (n.attribute(index_attr).unwrap().parse().unwrap(), [num(x), num(y)])
        })
        .collect()
}

/// The scale `s` and offset `t` of `pixel = (s u + t_x, -s v + t_y)` that best fit the projected points, and
/// the largest distance of a drawn point from where that map puts it.
fn fit(projected: &[[f64; 2]], drawn: &[[f64; 2]]) -> (f64, [f64; 2], f64) {
    let n = projected.len() as f64;
    let mean = |ps: &[[f64; 2]], k: usize| ps.iter().map(|p| p[k]).sum::<f64>() / n;
    let (mu, mv, mx, my) = (mean(projected, 0), mean(projected, 1), mean(drawn, 0), mean(drawn, 1));
    let (mut num, mut den) = (0.0, 0.0);
    for (p, d) in projected.iter().zip(drawn) {
        let (u, v, x, y) = (p[0] - mu, p[1] - mv, d[0] - mx, d[1] - my);
        num += u * x - v * y;
        den += u * u + v * v;
    }
    let s = num / den;
    let t = [mx - s * mu, my + s * mv];
    let worst = projected
        .iter()
        .zip(drawn)
        .map(|(p, d)| (s * p[0] + t[0] - d[0]).hypot(-s * p[1] + t[1] - d[1]))
        .fold(0.0, f64::max);
    (s, t, worst)
}

#[test]
fn drawn_frames_and_joints_are_the_numeric_fk_projected() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for name in builtin_names() {
        let robot = builtin(name).unwrap();
        for view in [View::isometric(), View::parse("30,20").unwrap()] {
            let values: BTreeMap<Name, f64> =
                robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.3..1.2))).collect();
            let q: Vec<f64> = (0..robot.dof()).map(|_| rng.gen_range(-2.0..2.0)).collect();
            let (picture, num) = drawing(&robot, &values, Some(&q), &view).unwrap();
            let svg = picture.svg(640.0);
            let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: not XML: {e}"));
            let root = doc.root_element();
            assert_eq!(root.tag_name().name(), "svg");
            assert_eq!(root.tag_name().namespace(), Some("http://www.w3.org/2000/svg"));

            // the reference: frame origins 0..n and joint axis points from the numeric path, projected
            let frames = fk_all(&num, &q);
            let mut origins = vec![num.base.fixed_view::<3, 1>(0, 3).into_owned()];
            origins.extend(frames.iter().map(|f| f.fixed_view::<3, 1>(0, 3).into_owned()));
            let axes = joint_axes(&num, &frames);

            let drawn_frames = points(&doc, "frame-origin", "data-frame", "cx", "cy");
            let drawn_joints = points(&doc, "joint", "data-joint", "data-x", "data-y");
            assert_eq!(drawn_frames.len(), robot.dof() + 1, "{name}: one origin per frame");
            assert_eq!(drawn_joints.len(), robot.dof(), "{name}: one body per joint");
            let mut projected = Vec::new();
            let mut drawn = Vec::new();
            for (k, at) in &drawn_frames {
                projected.push(view.project(&origins[*k]));
                drawn.push(*at);
            }
            for (j, at) in &drawn_joints {
                projected.push(view.project(&axes[*j - 1].origin));
                drawn.push(*at);
            }
            let (s, _, worst) = fit(&projected, &drawn);
            assert!(s > 0.0, "{name}: the picture is not mirrored");
            assert!(worst < 0.01, "{name}: a drawn point is {worst:.4} px off the projected FK");

            // and the canvas holds them all
            let view_box: Vec<f64> =
                root.attribute("viewBox").unwrap().split(' ').map(|v| v.parse().unwrap()).collect();
            for p in &drawn {
                assert!(p[0] >= 0.0 && p[0] <= view_box[2] && p[1] >= 0.0 && p[1] <= view_box[3], "{name}: {p:?}");
            }
        }
    }
}

#[test]
fn a_mirrored_or_moved_point_is_caught() {
    // the check above can fail: one wrong point among right ones shows in the fit
    let projected = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
    let good: Vec<[f64; 2]> = projected.iter().map(|p| [10.0 + 50.0 * p[0], 80.0 - 50.0 * p[1]]).collect();
    assert!(fit(&projected, &good).2 < 1e-9);
    let mut bad = good.clone();
    bad[2][0] += 3.0;
    assert!(fit(&projected, &bad).2 > 0.5);
    let mirrored: Vec<[f64; 2]> = projected.iter().map(|p| [10.0 + 50.0 * p[0], 80.0 + 50.0 * p[1]]).collect();
    assert!(fit(&projected, &mirrored).2 > 1.0);
}

#[test]
fn the_command_writes_svg_or_tikz_and_rejects_bad_input() {
    let dir = std::env::temp_dir().join(format!("kingen-draw-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("arm.svg");
    let tex = dir.join("arm.tex");
    let out = kingen::cli::draw("puma560", Some("0,0.3,-0.2,0,0.5,0"), Some("a2=0.43"), None, svg.to_str()).unwrap();
    assert_eq!(out, "", "nothing printed when writing a file");
    let text = std::fs::read_to_string(&svg).unwrap();
    roxmltree::Document::parse(&text).unwrap();
    assert!(text.contains("a2 = 0.43") && text.contains("not given"), "the title says which values were used");
    kingen::cli::draw("scara", None, None, Some("top"), tex.to_str()).unwrap();
    assert!(std::fs::read_to_string(&tex).unwrap().starts_with("\\begin{tikzpicture}"));

    let err = kingen::cli::draw("puma560", Some("0,0"), None, None, None).unwrap_err();
    assert!(err.contains("6 joints") && err.contains("2 values"), "{err}");
    let err = kingen::cli::draw("puma560", None, None, Some("oblique"), None).unwrap_err();
    assert!(err.starts_with("--view:"), "{err}");
    let err = kingen::cli::draw("puma560", None, Some("a2=x"), None, None).unwrap_err();
    assert!(err.contains("not a number"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
