//! Lecture notes: one standalone LaTeX document per robot (article class, amsmath) that writes the derivation
//! out the way a textbook's worked example does — the DH table, each link matrix, their product with the
//! abbreviations explained, the Jacobian column by column — with a picture of the arm and its frames.
//!
//! The document is a list of [`Section`]s, each a function of the robot returning its body, or `None` when that
//! derivation does not exist for the robot; adding a derivation to the notes is adding one entry to
//! [`SECTIONS`]. Every formula is derived here from the table (nothing is typed in), printed by the shared LaTeX
//! printer, and laid out by [`super::latex_layout`] so that no line is wider than the page.

use super::draw::View;
use super::latex;
use super::latex_layout::{align, bmatrix, matrix_fits, Equation, Page};
use crate::kinematics::{forward_kinematics, link_transform, Fk, Transform};
use crate::robot::{Convention, JointKind, Robot};
use crate::sym::{pi_name, present, Expr, Name, TrigPoly};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write;

/// One section of the notes: a title and the function that writes its body.
#[derive(Clone, Copy)]
pub struct Section {
    /// The `\section` title.
    pub title: &'static str,
    /// The body in LaTeX, or `None` when the derivation does not exist for this robot.
    pub body: fn(&Robot) -> Option<String>,
}

/// The sections of the notes, in order. The figure of the arm follows the first.
pub const SECTIONS: &[Section] = &[
    Section { title: "The Denavit--Hartenberg table", body: dh_table },
    Section { title: "The chain of elementary motions", body: chain_section },
    Section { title: "Link transforms", body: link_transforms },
    Section { title: "Forward kinematics", body: forward_kinematics_section },
    Section { title: "The Jacobian, column by column", body: jacobian_section },
    Section { title: "Singular configurations", body: singularities_section },
    Section { title: "Inverse kinematics", body: inverse_kinematics_section },
    Section { title: "Equations of motion", body: dynamics_section },
    Section { title: "Base inertial parameters", body: base_parameters_section },
];

/// How the picture of the arm is included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    /// A LaTeX `picture` drawn with `\pdfliteral`: no package needed, drawn by `pdflatex`.
    Picture,
    /// A TikZ picture (`\usepackage{tikz}`, from the pgf package).
    Tikz,
    /// No picture.
    None,
}

/// What the notes are built with besides the robot: the values and configuration the picture is drawn at.
#[derive(Clone, Debug, PartialEq)]
pub struct NotesOptions {
    /// Values of the robot's parameter symbols for the picture; unset lengths are drawn as 1.
    pub values: BTreeMap<Name, f64>,
    /// The configuration drawn; `None` for the table's zero (prismatic joints drawn extended by 1).
    pub q: Option<Vec<f64>>,
    /// How the picture is included.
    pub figure: Figure,
}

impl Default for NotesOptions {
    fn default() -> NotesOptions {
        NotesOptions { values: BTreeMap::new(), q: None, figure: Figure::Picture }
    }
}

/// The page every section lays its formulas out for (the preamble sets the same geometry).
const PAGE: fn() -> Page = Page::a4;

/// The shares of the text width taken by the DH table and the picture of the arm set beside it.
const TABLE_SHARE: f64 = 0.4;
const FIGURE_SHARE: f64 = 0.56;

/// The whole document.
///
/// # Example
/// ```
/// use kingen::emit::notes::{notes, NotesOptions};
/// let tex = notes(&kingen::robot::builtin("planar2r").unwrap(), &NotesOptions::default()).unwrap();
/// assert!(tex.contains("\\section{Forward kinematics}"));
/// assert!(tex.contains("L_{1} c_{1} + L_{2} c_{12}")); // p_x, derived from the table
/// ```
///
/// # Errors
/// When the forward kinematics cannot be derived (a parameter outside the algebra), or the picture cannot be
/// drawn (a wrong number of joint values).
pub fn notes(robot: &Robot, options: &NotesOptions) -> Result<String, String> {
    document(robot, options, SECTIONS)
}

/// The document made of the given sections (those returning `None` are left out, heading and all).
///
/// # Errors
/// As [`notes`].
pub fn document(robot: &Robot, options: &NotesOptions, sections: &[Section]) -> Result<String, String> {
    forward_kinematics(robot).map_err(|e| format!("{}: {e}", robot.name))?;
    let figure = match options.figure {
        Figure::None => None,
        style => Some(figure(robot, options, style)?),
    };
    let mut out = preamble(robot, options.figure == Figure::Tikz);
    if let Some(f) = &figure {
        // the picture is defined here and placed by the DH-table (or chain) section, beside the table (`\ifdefined`)
        out.push_str(f);
    }
    out.push_str("\\begin{document}\n\\maketitle\n");
    out.push_str(&introduction(robot));
    for section in sections {
        // a section whose derivation outgrows the budget is left out, saying so; the others are still written
        let body = match crate::sym::budget::part(|| (section.body)(robot)) {
            Ok(None) => continue,
            Ok(Some(body)) => body,
            Err(e) => format!(
                "This section is left out: {}. A larger budget (\\texttt{{--budget 4}}: four times the default) \
                 may derive it.\n",
                tex_escape(&e.to_string())
            ),
        };
        let _ = write!(out, "\n\\section{{{}}}\n{}", section.title, body);
    }
    out.push_str("\n\\end{document}\n");
    Ok(out)
}

fn preamble(robot: &Robot, tikz: bool) -> String {
    let page = PAGE();
    let mut out = String::new();
    let source = if robot.chain.is_some() { "chain" } else { "DH table" };
    let _ = writeln!(out, "% @generated by kingen from the {source} of {}", robot.name);
    // the table and figure references resolve on LaTeX's second pass
    out.push_str("% Compile with `latexmk -pdf` (or run pdflatex twice) so that Table 1 and Figure 1 are numbered.\n");
    let _ = writeln!(out, "\\documentclass[{}pt,a4paper]{{article}}", page.font_size);
    out.push_str("\\usepackage[a4paper,margin=25mm]{geometry}\n");
    out.push_str("\\usepackage{amsmath,amssymb}\n\\usepackage{booktabs}\n\\usepackage{xcolor}\n");
    out.push_str("\\usepackage[font=small,labelfont=bf]{caption}\n");
    if tikz {
        out.push_str("\\usepackage{tikz}\n");
    } else {
        // the picture's strokes are pdfTeX literals; LuaTeX spells the primitive differently
        out.push_str(
            "\\ifdefined\\pdfliteral\\else\\ifdefined\\pdfextension\\protected\\def\\pdfliteral{\\pdfextension literal}\\fi\\fi\n",
        );
    }
    // long derivations may continue on the next page
    out.push_str("\\allowdisplaybreaks\n\\setlength{\\parindent}{0pt}\n\\setlength{\\parskip}{0.6ex plus 0.3ex}\n");
    out.push_str("\\newcommand{\\Rot}{\\mathrm{Rot}}\n\\newcommand{\\Trans}{\\mathrm{Trans}}\n");
    let _ = writeln!(out, "\\title{{Kinematics of the \\texttt{{{}}}}}", tex_escape(&robot.name));
    let source = if robot.chain.is_some() { "chain of elementary motions" } else { "Denavit--Hartenberg table" };
    let _ = writeln!(out, "\\author{{Derived by \\texttt{{kingen}} from the {source}}}");
    out.push_str("\\date{}\n");
    out
}

fn introduction(robot: &Robot) -> String {
    let mut out = String::new();
    if !robot.description.is_empty() {
        let _ = writeln!(out, "\\begin{{center}}\\itshape {}\\end{{center}}\n", tex_escape(&robot.description));
    }
    out.push_str(
        "Every formula below is derived from the table by exact symbolic computation (rational coefficients, \
         $\\sin^2 + \\cos^2 = 1$ applied exactly) and then factored for reading. \
         Throughout, $q_i$ is the variable of joint~$i$, and sines and cosines are abbreviated as usual: \
         $c_{i} = \\cos q_i$, $s_{i} = \\sin q_i$, and for sums of joint angles $c_{ij} = \\cos(q_i + q_j)$, \
         $s_{ijk} = \\sin(q_i + q_j + q_k)$.\n",
    );
    out
}

// ---------------------------------------------------------------------------------------------------------------
// The DH table

/// "two revolute joints", "one revolute and one prismatic joint (RP)".
fn joints_phrase(robot: &Robot) -> String {
    let n = robot.dof();
    let kinds: Vec<&str> = robot.joint_kinds().into_iter().map(kind_letter).collect();
    let revolute = robot.joint_kinds().into_iter().filter(|k| *k == JointKind::Revolute).count();
    match (revolute, n - revolute) {
        (r, 0) => format!("{} revolute joint{}", number_word(r), plural(r)),
        (0, p) => format!("{} prismatic joint{}", number_word(p), plural(p)),
        (r, p) => format!(
            "{} revolute and {} prismatic joint{} ({})",
            number_word(r),
            number_word(p),
            plural(p),
            kinds.join("")
        ),
    }
}

/// A chain robot's motions, in place of the DH table: what the chain means, its table, caption and width.
fn chain_table(robot: &Robot, chain: &[crate::robot::Elementary]) -> (String, String, String, f64) {
    use crate::robot::Motion;
    let page = PAGE();
    let intro = format!(
        "The \\texttt{{{}}} is a serial arm with {}, given as a chain of elementary motions instead of a \
         Denavit--Hartenberg table: read from the base, each motion turns about ($\\Rot$) or slides along \
         ($\\Trans$) an axis of the frame reached so far, and the pose of the last frame is their product in \
         order. Table~\\ref{{tab:dh}} lists them; joint~$i$ is the motion that carries $q_i$\\ifdefined\\kingenarm{{}} \
         and Figure~\\ref{{fig:arm}} shows the frame after each joint\\fi.\n",
        tex_escape(&robot.name),
        joints_phrase(robot)
    );
    let mut tabular =
        String::from("\\setlength{\\tabcolsep}{4pt}%\n  \\begin{tabular}{cccc}\n    \\toprule\n    $k$ & motion & amount & joint \\\\\n    \\midrule\n");
    let mut widest = 0.0f64;
    for (k, e) in chain.iter().enumerate() {
        let motion = match e.motion {
            Motion::Rotation => "\\Rot",
            Motion::Translation => "\\Trans",
        };
        let amount = cell(&e.amount);
        widest = widest.max(page.text_style_width(&amount));
        let joint = match e.joint() {
            Some(i) => format!("{i} ({})", kind_letter(e.kind())),
            None => "--".to_string(),
        };
        let _ = writeln!(tabular, "    {} & ${motion}_{{{}}}$ & ${amount}$ & {joint} \\\\", k + 1, e.axis.letter());
    }
    tabular.push_str("    \\bottomrule\n  \\end{tabular}");
    let caption = format!(
        "\\captionof{{table}}{{The chain of elementary motions of the \\texttt{{{}}}.}}\\label{{tab:dh}}",
        tex_escape(&robot.name)
    );
    let width = page.text_style_width("00") * 2.0 + 40.0 + widest.max(30.0) + 8.0 * 4.0;
    (intro, tabular, caption, width)
}

/// A chain robot's motions, with the picture (`None` for a DH robot).
fn chain_section(robot: &Robot) -> Option<String> {
    let chain = robot.chain.as_ref()?;
    let (mut out, tabular, caption, width) = chain_table(robot, chain);
    table_and_figure(&mut out, &tabular, &caption, width <= TABLE_SHARE * PAGE().text_width - 6.0);
    out.push_str(&fixed_transforms(robot));
    out.push_str(&found_dh_table(robot));
    Some(out)
}

/// The standard DH table of a chain found from its joint axes (what `kingen dh` prints), on which the inverse
/// kinematics is derived; or why there is none.
fn found_dh_table(robot: &Robot) -> String {
    let fit = match crate::kinematics::dh_fit(robot, Convention::Standard) {
        Ok(fit) => fit,
        Err(e) => {
            return format!(
                "\\par No Denavit--Hartenberg table was found for this chain: {}.\\par\n",
                tex_escape(&e.to_string())
            )
        }
    };
    let t = &fit.robot;
    let check = if fit.exact { "checked equal exactly" } else { "checked numerically to $10^{-12}$" };
    let mut out = format!(
        "\\par The same arm as a standard Denavit--Hartenberg table, found from the joint axes by their common \
         normals (\\texttt{{kingen dh}}; its forward kinematics {check}){}:\n\\begin{{center}}\n\
         \\begin{{tabular}}{{cccccc}}\n  \\toprule\n  $i$ & joint & $\\theta_i$ & $d_i$ & $a_i$ & $\\alpha_i$ \\\\\n  \\midrule\n",
        match (&t.base, &t.tool) {
            (None, None) => "",
            (Some(_), None) => ", with a fixed base transform",
            (None, Some(_)) => ", with a fixed tool transform",
            (Some(_), Some(_)) => ", with fixed base and tool transforms",
        }
    );
    for (i, j) in t.joints.iter().enumerate() {
        let q = Expr::Sym(Name::joint(i + 1));
        let (theta, d) = match j.kind {
            JointKind::Revolute => (Expr::add(vec![q, j.offset.clone()]), j.d.clone()),
            JointKind::Prismatic => (j.theta.clone(), Expr::add(vec![q, j.offset.clone()])),
        };
        let _ = writeln!(
            out,
            "  {} & {} & ${}$ & ${}$ & ${}$ & ${}$ \\\\",
            i + 1,
            kind_letter(j.kind),
            cell(&theta),
            cell(&d),
            cell(&j.a),
            cell(&j.alpha)
        );
    }
    out.push_str("  \\bottomrule\n\\end{tabular}\n\\end{center}\n");
    out
}

/// The DH convention and table, with the picture (`None` for a chain robot).
fn dh_table(robot: &Robot) -> Option<String> {
    if robot.chain.is_some() {
        return None;
    }
    let kinds: Vec<&str> = robot.joints.iter().map(|j| kind_letter(j.kind)).collect();
    let mut out = String::new();
    let (tabular, caption, table_width) = dh_rows(robot, &kinds, &mut out);
    let page = PAGE();
    table_and_figure(&mut out, &tabular, &caption, table_width <= TABLE_SHARE * page.text_width - 6.0);
    let fixed = fixed_transforms(robot);
    if !fixed.is_empty() {
        out.push_str(&fixed);
    }
    Some(out)
}

/// The DH convention explained and the table of rows: the tabular, its caption and its width.
fn dh_rows(robot: &Robot, kinds: &[&str], out: &mut String) -> (String, String, f64) {
    let joints = joints_phrase(robot);
    let _ = write!(out, "The \\texttt{{{}}} is a serial arm with {joints}, ", tex_escape(&robot.name));
    match robot.convention {
        Convention::Standard => out.push_str(
            "described in the standard Denavit--Hartenberg convention: joint~$i$ turns about (or slides along) the \
             axis $z_{i-1}$, $x_i$ lies along the common normal from $z_{i-1}$ to $z_i$, and the transform from \
             frame $i-1$ to frame $i$ is\n\\[\n  {}^{i-1}A_i = \\Rot_{z,\\theta_i}\\,\\Trans_{z,d_i}\\,\\Trans_{x,a_i}\\,\\Rot_{x,\\alpha_i}.\n\\]\n",
        ),
        Convention::Modified => out.push_str(
            "described in the modified (Craig) Denavit--Hartenberg convention: joint~$i$ turns about (or slides \
             along) the axis $z_i$, $x_{i-1}$ lies along the common normal from $z_{i-1}$ to $z_i$, and the \
             transform from frame $i-1$ to frame $i$ is\n\\[\n  {}^{i-1}A_i = \\Trans_{x,a_{i-1}}\\,\\Rot_{x,\\alpha_{i-1}}\\,\\Trans_{z,d_i}\\,\\Rot_{z,\\theta_i}.\n\\]\n",
        ),
    }
    out.push_str(
        "Table~\\ref{tab:dh} lists the parameters\\ifdefined\\kingenarm{} and Figure~\\ref{fig:arm} shows the frames \
         they describe\\fi. The joint variable $q_i$ stands in $\\theta_i$ for a revolute joint (R) and in $d_i$ for \
         a prismatic one (P).\n",
    );
    let header = match robot.convention {
        Convention::Standard => "$i$ & joint & $\\theta_i$ & $d_i$ & $a_i$ & $\\alpha_i$",
        Convention::Modified => "$i$ & joint & $a_{i-1}$ & $\\alpha_{i-1}$ & $d_i$ & $\\theta_i$",
    };
    let mut tabular = String::from("\\setlength{\\tabcolsep}{4pt}%\n  \\begin{tabular}{cccccc}\n    \\toprule\n");
    let _ = writeln!(tabular, "    {header} \\\\\n    \\midrule");
    let mut widest = [0.0f64; 4];
    let page = PAGE();
    for (i, j) in robot.joints.iter().enumerate() {
        let q = Expr::Sym(Name::joint(i + 1));
        let (theta, d) = match j.kind {
            JointKind::Revolute => (Expr::add(vec![q, j.offset.clone()]), j.d.clone()),
            JointKind::Prismatic => (j.theta.clone(), Expr::add(vec![q, j.offset.clone()])),
        };
        let cells = match robot.convention {
            Convention::Standard => [cell(&theta), cell(&d), cell(&j.a), cell(&j.alpha)],
            Convention::Modified => [cell(&j.a), cell(&j.alpha), cell(&d), cell(&theta)],
        };
        for (w, c) in widest.iter_mut().zip(&cells) {
            *w = w.max(page.text_style_width(c));
        }
        let _ = writeln!(tabular, "    {} & {} & ${}$ \\\\", i + 1, kinds[i], cells.join("$ & $"));
    }
    tabular.push_str("    \\bottomrule\n  \\end{tabular}");
    // columns: i, joint, four parameters (at least as wide as their headings), 4pt \tabcolsep each side
    let headings = match robot.convention {
        Convention::Standard => ["\\theta_i", "d_i", "a_i", "\\alpha_i"],
        Convention::Modified => ["a_{i-1}", "\\alpha_{i-1}", "d_i", "\\theta_i"],
    };
    let params: f64 = widest.iter().zip(headings).map(|(w, h)| w.max(page.text_style_width(h))).sum();
    let table_width = page.text_style_width("00") + 26.0 + params + 8.0 * 6.0;
    let caption = format!(
        "\\captionof{{table}}{{Denavit--Hartenberg parameters of the \\texttt{{{}}} ({} convention).}}\\label{{tab:dh}}",
        tex_escape(&robot.name),
        match robot.convention {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        }
    );
    (tabular, caption, table_width)
}

/// The table beside the picture of the arm when both fit on the line, else the table and the picture as a float.
fn table_and_figure(out: &mut String, tabular: &str, caption: &str, beside: bool) {
    if beside {
        let _ = writeln!(
            out,
            "\\begin{{center}}\n\\ifdefined\\kingenarm\n\
             \\begin{{minipage}}[c]{{{TABLE_SHARE}\\textwidth}}\n  \\centering\n  {tabular}\n  {caption}\n\\end{{minipage}}\\hfill\n\
             \\begin{{minipage}}[c]{{{FIGURE_SHARE}\\textwidth}}\n  \\centering\n  \\kingenarm\n  \\captionof{{figure}}{{\\kingenarmcaption}}\\label{{fig:arm}}\n\\end{{minipage}}\n\
             \\else\n  {tabular}\n  {caption}\n\\fi\n\\end{{center}}"
        );
    } else {
        // too wide to share the line: the table in place, the picture a float (so that no gap is left)
        let _ = writeln!(
            out,
            "\\begin{{center}}\n  {tabular}\n  {caption}\n\\end{{center}}\n\
             \\ifdefined\\kingenarm\n\\begin{{figure}}[htbp]\n  \\centering\n  \\begin{{minipage}}{{{FIGURE_SHARE}\\textwidth}}\n  \\centering\n  \\kingenarm\n  \\caption{{\\kingenarmcaption}}\\label{{fig:arm}}\n  \\end{{minipage}}\n\\end{{figure}}\n\\fi"
        );
    }
}

/// The base and tool transforms, when the robot has them.
fn fixed_transforms(robot: &Robot) -> String {
    let mut shown = Vec::new();
    let mut words = Vec::new();
    for (m, lhs, word) in [
        (&robot.base, "B", "a fixed base transform~$B$ before joint~1"),
        (&robot.tool, "E", "a fixed tool transform~$E$ after the last joint"),
    ] {
        if let Some(m) = m {
            let cells: Vec<Vec<String>> = m.iter().map(|row| row.iter().map(cell).collect()).collect();
            shown.push(Shown::matrix(lhs.to_string(), cells));
            words.push(word);
        }
    }
    if shown.is_empty() {
        return String::new();
    }
    format!("The arm also has {}:\n{}", words.join(" and "), display(&PAGE(), &shown))
}

/// A parameter of the table: `\pi/2` rather than `\frac{1}{2} \pi`, `q_{2} + \pi/2` rather than
/// `\frac{1}{2} (\pi + 2 q_{2})`.
fn cell(e: &Expr) -> String {
    let Ok(p) = e.to_trig() else { return latex(e) };
    if let Some(text) = pi_multiple(&p) {
        return text;
    }
    // a constant multiple of pi added to the rest is written after it
    if let Some(k) = p.diff(pi_name()).as_constant().filter(|k| !k.is_zero()) {
        let turn = TrigPoly::sym(pi_name()).scale(&k);
        let rest = &p - &turn;
        if let (false, Some(pi_text)) = (rest.names().contains(&pi_name()), pi_multiple(&turn)) {
            let rest = latex(&present(&rest));
            return match pi_text.strip_prefix('-') {
                Some(magnitude) => format!("{rest} - {magnitude}"),
                None => format!("{rest} + {pi_text}"),
            };
        }
    }
    latex(&present(&p))
}

/// `k pi / m` printed as a textbook writes it, when `p` is a rational multiple of pi.
fn pi_multiple(p: &TrigPoly) -> Option<String> {
    if p.names() != BTreeSet::from([pi_name()]) {
        return None;
    }
    let k = p.diff(pi_name()).as_constant()?;
    if p != &TrigPoly::sym(pi_name()).scale(&k) {
        return None;
    }
    let (num, den) = k.parts();
    let sign = if k.is_negative() { "-" } else { "" };
    let num = num.magnitude().to_string();
    let coeff = if num == "1" { String::new() } else { num };
    Some(if den == 1.into() { format!("{sign}{coeff}\\pi") } else { format!("{sign}{coeff}\\pi/{den}") })
}

fn kind_letter(k: JointKind) -> &'static str {
    match k {
        JointKind::Revolute => "R",
        JointKind::Prismatic => "P",
    }
}

fn number_word(n: usize) -> String {
    const WORDS: [&str; 11] = ["no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"];
    WORDS.get(n).map_or_else(|| n.to_string(), |w| (*w).to_string())
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Link transforms

fn link_transforms(robot: &Robot) -> Option<String> {
    let mut shown = Vec::new();
    for i in 0..robot.dof() {
        let a = link_transform(robot, i).ok()?;
        shown.push(Shown::transform(format!("{{}}^{{{}}}A_{{{}}}", i, i + 1), &a));
    }
    let mut out = String::from(
        "Substituting each row of Table~\\ref{tab:dh} into ${}^{i-1}A_i$ gives the link transforms, each a \
         function of its own joint variable only:\n",
    );
    out.push_str(&display(&PAGE(), &shown));
    Some(out)
}

// ---------------------------------------------------------------------------------------------------------------
// Forward kinematics

fn forward_kinematics_section(robot: &Robot) -> Option<String> {
    let fk = forward_kinematics(robot).ok()?;
    let n = robot.dof();
    let page = PAGE();
    let product: Vec<String> = (1..=n).map(|i| format!("{{}}^{{{}}}A_{{{}}}", i - 1, i)).collect();
    let product =
        if n > 4 { format!("{}\\,{}\\cdots{}", product[0], product[1], product[n - 1]) } else { product.join("\\,") };
    let (lhs, product) = match (&robot.base, &robot.tool) {
        (None, None) => (format!("{{}}^{{0}}T_{{{n}}}"), product),
        (Some(_), None) => (format!("{{}}^{{0}}T_{{{n}}}"), format!("B\\,{product}")),
        (None, Some(_)) => ("{}^{0}T_{\\mathrm{t}}".to_string(), format!("{product}\\,E")),
        (Some(_), Some(_)) => ("{}^{0}T_{\\mathrm{t}}".to_string(), format!("B\\,{product}\\,E")),
    };
    let entries: Vec<(String, Expr)> =
        fk.tool.named_entries().into_iter().map(|(name, p)| (name, present(&p))).collect();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Chaining the link transforms from the base to the {} gives the pose of the last frame in base coordinates, \
         the columns being the axes $n$, $s$, $a$ of the frame and its origin $p$:",
        if robot.tool.is_some() { "tool" } else { "last link" }
    );
    let cells: Vec<Vec<String>> = (0..3)
        .map(|i| (0..4).map(|j| latex(&entries[j * 3 + i].1)).collect())
        .chain([vec!["0".into(), "0".into(), "0".into(), "1".into()]])
        .collect();
    let full = format!("{lhs} = {product}");
    if matrix_fits(&page, &full, &cells) {
        let _ = writeln!(out, "\\[\n  {full} = {}\n\\]", bmatrix(&cells));
    } else {
        let symbolic: Vec<Vec<String>> = (0..3)
            .map(|i| ["n", "s", "a", "p"].iter().map(|c| format!("{c}_{}", ["x", "y", "z"][i])).collect())
            .chain([vec!["0".into(), "0".into(), "0".into(), "1".into()]])
            .collect();
        let _ = writeln!(out, "\\[\n  {full} = {}\n\\]\nwhere", bmatrix(&symbolic));
        let equations: Vec<Equation> = entries
            .iter()
            .map(|(name, e)| {
                let (col, axis) = name.split_once('_').expect("entry names are col_axis");
                Equation::new(format!("{col}_{axis}"), latex(e))
            })
            .collect();
        out.push_str(&align(&page, &equations));
    }
    let abbreviations = abbreviations(entries.iter().map(|(_, e)| e));
    if !abbreviations.is_empty() {
        let _ = writeln!(out, "Here {}.", join_words(&abbreviations));
    }
    Some(out)
}

/// `c_{23} = \cos(q_2 + q_3)` for every compound angle the expressions use, in reading order.
fn abbreviations<'a>(exprs: impl Iterator<Item = &'a Expr>) -> Vec<String> {
    let mut angles: Vec<(String, bool)> = Vec::new();
    for e in exprs {
        e.visit(&mut |x| {
            let (a, cos) = match x {
                Expr::Cos(a) => (a, true),
                Expr::Sin(a) => (a, false),
                _ => return,
            };
            if let Some(d) = a.joint_digits() {
                if d.len() > 1 && !angles.contains(&(d.clone(), cos)) {
                    angles.push((d, cos));
                }
            }
        });
    }
    angles.sort_by(|a, b| (a.0.len(), &a.0, !a.1).cmp(&(b.0.len(), &b.0, !b.1)));
    angles
        .iter()
        .map(|(d, cos)| {
            let sum: Vec<String> = d.chars().map(|c| format!("q_{c}")).collect();
            let (short, long) = if *cos { ("c", "\\cos") } else { ("s", "\\sin") };
            format!("${short}_{{{d}}} = {long}({})$", sum.join(" + "))
        })
        .collect()
}

fn join_words(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The Jacobian

/// The geometric Jacobian's columns `[v; omega]` in base coordinates, for the tool point: `z × (p_t - o); z` for
/// a revolute joint, `z; 0` for a prismatic one, with `z`, `o` the joint's axis and a point on it (the
/// kinematics module's Jacobian).
fn jacobian_columns(fk: &Fk) -> Vec<[TrigPoly; 6]> {
    crate::kinematics::jacobian(fk, crate::numeric::JacobianFrame::Base).columns
}

fn jacobian_section(robot: &Robot) -> Option<String> {
    let fk = forward_kinematics(robot).ok()?;
    let page = PAGE();
    let n = robot.dof();
    let columns = jacobian_columns(&fk);
    // which frame's z axis and origin joint i uses
    let frame_of = |i: usize| match robot.convention {
        Convention::Standard => i - 1,
        Convention::Modified => i,
    };
    let (k, tip) = match robot.convention {
        Convention::Standard => {
            ("i-1", if robot.tool.is_some() { "p_{\\mathrm{t}}".to_string() } else { format!("p_{{{n}}}") })
        }
        Convention::Modified => {
            ("i", if robot.tool.is_some() { "p_{\\mathrm{t}}".to_string() } else { format!("p_{{{n}}}") })
        }
    };
    let mut out = String::new();
    let _ = writeln!(
        out,
        "The geometric Jacobian $J$ maps the joint rates to the velocity of the {}:\n\
         \\[\n  \\begin{{bmatrix}} v \\\\ \\omega \\end{{bmatrix}} = J \\dot q,\n\\]\n\
         $v$ being the linear velocity of the point ${tip}$, the position column of ${}$ above, and $\\omega$ the \
         angular velocity, both in base coordinates. Joint~$i$ moves about (or along) the axis $z_{{{k}}}$, the third \
         column of ${{}}^0T_{{{k}}}${}, whose origin is $p_{{{k}}}$; so column~$i$ of $J$ is\n\
         \\[\n  J_i = \\begin{{bmatrix}} z_{{{k}}} \\times ({tip} - p_{{{k}}}) \\\\ z_{{{k}}} \\end{{bmatrix}} \
         \\ \\text{{(revolute)}}, \\qquad J_i = \\begin{{bmatrix}} z_{{{k}}} \\\\ 0 \\end{{bmatrix}} \\ \\text{{(prismatic)}}.\n\\]",
        if robot.tool.is_some() { "tool" } else { "end effector" },
        if robot.tool.is_some() { "{}^{0}T_{\\mathrm{t}}".to_string() } else { format!("{{}}^{{0}}T_{{{n}}}") },
        match (robot.convention, robot.base.is_some()) {
            (Convention::Modified, _) => "",
            (Convention::Standard, true) => " (${}^0T_0 = B$)",
            (Convention::Standard, false) => " (${}^0T_0 = I$)",
        },
    );
    for (i, (col, j)) in columns.iter().zip(&fk.joints).enumerate() {
        let f = frame_of(i + 1);
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        let _ = writeln!(out, "\n\\paragraph{{Joint {} ({kind}).}}", i + 1);
        let z = Shown::row_vector(format!("z_{{{f}}}"), &j.axis);
        let mut shown = vec![z];
        if j.kind == JointKind::Revolute {
            let _ = writeln!(out, "The axis $z_{{{f}}}$ and the origin $p_{{{f}}}$ of frame~{f} are");
            shown.push(Shown::row_vector(format!("p_{{{f}}}"), &j.origin));
        } else {
            let _ = writeln!(out, "The joint slides along the axis $z_{{{f}}}$ of frame~{f},");
        }
        out.push_str(&display(&page, &shown));
        let _ = writeln!(out, "so that");
        let cells: Vec<Vec<String>> = col.iter().map(|e| vec![latex(&present(e))]).collect();
        let column = Shown {
            lhs: format!("J_{{{}}}", i + 1),
            cells,
            entry: Box::new(move |r, _| format!("J_{{{},{}}}", r + 1, i + 1)),
            transpose: false,
        };
        out.push_str(&display(&page, &[column]));
    }
    // the whole matrix, when it fits on the page
    let cells: Vec<Vec<String>> = (0..6).map(|r| columns.iter().map(|c| latex(&present(&c[r]))).collect()).collect();
    if matrix_fits(&page, "J", &cells) {
        let _ = writeln!(out, "\nSide by side,\n\\[\n  J = {}.\n\\]", bmatrix(&cells));
    } else {
        let names: Vec<String> = (1..=n).map(|i| format!("J_{{{i}}}")).collect();
        let _ = writeln!(out, "\nSide by side, $J = \\begin{{bmatrix}} {} \\end{{bmatrix}}$.", names.join(" & "));
    }
    Some(out)
}

// ---------------------------------------------------------------------------------------------------------------
// Displaying matrices: side by side when they fit, one per line, or entry by entry

/// A named matrix or vector to display.
struct Shown {
    lhs: String,
    cells: Vec<Vec<String>>,
    /// The name of entry `(row, column)` when the matrix is too wide and given entry by entry.
    entry: Box<dyn Fn(usize, usize) -> String>,
    /// Shown as a row with `^T` (a column vector written compactly).
    transpose: bool,
}

impl Shown {
    fn matrix(lhs: String, cells: Vec<Vec<String>>) -> Shown {
        let name = lhs.clone();
        Shown { lhs, cells, entry: Box::new(move |r, c| format!("({name})_{{{}{}}}", r + 1, c + 1)), transpose: false }
    }
    fn transform(lhs: String, t: &Transform) -> Shown {
        let cells = (0..4).map(|i| (0..4).map(|j| latex(&present(&t.entry(i, j)))).collect()).collect();
        Shown::matrix(lhs, cells)
    }
    fn row_vector(lhs: String, v: &[TrigPoly; 3]) -> Shown {
        let name = lhs.clone();
        let axes = ["x", "y", "z"];
        Shown {
            lhs,
            cells: vec![v.iter().map(|e| latex(&present(e))).collect()],
            entry: Box::new(move |_, c| format!("({name})_{{{}}}", axes[c])),
            transpose: true,
        }
    }
    fn suffix(&self) -> &'static str {
        if self.transpose {
            "^{T}"
        } else {
            ""
        }
    }
    fn width(&self, page: &Page) -> Option<f64> {
        let lhs = format!("{} = ", self.lhs);
        if !matrix_fits(page, &lhs, &self.cells) {
            return None;
        }
        Some(page.width(&lhs) + super::latex_layout::bmatrix_width(page, &self.cells) + page.width(self.suffix()) + 2.0)
    }
    fn latex(&self) -> String {
        format!("{} = {}{}", self.lhs, bmatrix(&self.cells), self.suffix())
    }
    fn entries(&self) -> Vec<Equation> {
        let mut out = Vec::new();
        for (r, row) in self.cells.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                out.push(Equation::new((self.entry)(r, c), v.clone()));
            }
        }
        out
    }
}

/// Displays the items in order: side by side (`\qquad` apart) on as few lines as greedy filling needs, spread
/// evenly over those lines (2 + 2 + 2 rather than 3 + 2 + 1 when that fits too); an item too wide for a line of
/// its own is given entry by entry, broken across lines where needed.
fn display(page: &Page, items: &[Shown]) -> String {
    let mut out = String::new();
    let mut run: Vec<(f64, String)> = Vec::new();
    for item in items {
        match item.width(page) {
            Some(w) => run.push((w, item.latex())),
            None => {
                out.push_str(&side_by_side(page, &std::mem::take(&mut run)));
                out.push_str(&align(page, &item.entries()));
            }
        }
    }
    out.push_str(&side_by_side(page, &run));
    out
}

/// Lines of displayed items, each item `(width, latex)` known to fit a line on its own.
fn side_by_side(page: &Page, items: &[(f64, String)]) -> String {
    if items.is_empty() {
        return String::new();
    }
    let gap = 2.0 * page.em() + 3.0;
    let fits = |line: &[(f64, String)]| {
        line.iter().map(|(w, _)| *w).sum::<f64>() + gap * line.len().saturating_sub(1) as f64 <= page.usable()
    };
    // greedy filling gives the fewest lines ...
    let mut greedy: Vec<usize> = vec![0];
    for k in 1..items.len() {
        let start = *greedy.last().expect("one line at least");
        if !fits(&items[start..=k]) {
            greedy.push(k);
        }
    }
    // ... and the same number of lines with the items spread evenly reads better, when it fits
    let lines = greedy.len();
    let per = items.len().div_ceil(lines);
    let even: Vec<usize> = (0..items.len()).step_by(per).collect();
    let starts = if even.len() == lines
        && even.iter().enumerate().all(|(i, &s)| {
            let end = even.get(i + 1).copied().unwrap_or(items.len());
            fits(&items[s..end])
        }) {
        even
    } else {
        greedy
    };
    let mut out = String::new();
    for (i, &s) in starts.iter().enumerate() {
        let end = starts.get(i + 1).copied().unwrap_or(items.len());
        let parts: Vec<&str> = items[s..end].iter().map(|(_, l)| l.as_str()).collect();
        let _ = writeln!(out, "\\[\n  {}\n\\]", parts.join(",\\qquad\n  "));
    }
    out
}

// ---------------------------------------------------------------------------------------------------------------
// The figure

/// The picture and its caption as the macros `\kingenarm` and `\kingenarmcaption`, for the preamble.
fn figure(robot: &Robot, options: &NotesOptions, style: Figure) -> Result<String, String> {
    let (drawing, _) = super::draw::drawing(robot, &options.values, options.q.as_deref(), &View::isometric())?;
    let width = FIGURE_SHARE * PAGE().text_width * 72.0 / 72.27;
    let body = match style {
        Figure::Tikz => drawing.tikz(width, 0.95 * width),
        _ => drawing.latex_picture(width, 0.95 * width),
    };
    Ok(format!(
        "\\newcommand{{\\kingenarm}}{{%\n{body}}}\n\\newcommand{{\\kingenarmcaption}}{{{}}}\n",
        figure_caption(robot, options)
    ))
}

fn figure_caption(robot: &Robot, options: &NotesOptions) -> String {
    let q = options.q.clone().unwrap_or_else(|| super::draw::default_configuration(robot));
    let qs: Vec<String> = q.iter().map(|v| number(*v)).collect();
    let mut text = format!(
        "The \\texttt{{{}}} at $q = ({})$, in isometric view, with the frames of Table~\\ref{{tab:dh}}: \
         \\textcolor[rgb]{{0.8,0.1,0.1}}{{$x_i$}} and \\textcolor[rgb]{{0.1,0.25,0.8}}{{$z_i$}} of each frame~$i$, \
         the joint axes dashed.",
        tex_escape(&robot.name),
        qs.join(", ")
    );
    let (set, unset) = super::draw::drawn_values(robot, &options.values);
    let show = |items: &[(Name, f64)]| -> String {
        let parts: Vec<String> =
            items.iter().map(|(n, v)| format!("${} = {}$", super::latex_name(n.as_str()), number(*v))).collect();
        join_words(&parts)
    };
    if !set.is_empty() {
        let _ = write!(text, " Drawn with {}.", show(&set));
    }
    if !unset.is_empty() {
        let names: Vec<String> = unset.iter().map(|(n, _)| super::latex_name(n.as_str())).collect();
        let _ = write!(text, " Parameters not given are drawn as 1: ${} = 1$.", names.join(" = "));
    }
    text
}

fn number(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

fn tex_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            '–' => out.push_str("--"),
            '—' => out.push_str("---"),
            c => out.push(c),
        }
    }
    out
}

/// `det J` factored, each factor that involves a joint a singular configuration.
fn singularities_section(robot: &Robot) -> Option<String> {
    use crate::kinematics::{singularities, Measure};
    let fk = forward_kinematics(robot).ok()?;
    let s = singularities(&fk);
    if s.det.is_zero() {
        return None;
    }
    let page = PAGE();
    if let Some(rank) = &s.rank {
        return Some(rank_section(&page, rank, &|p: &TrigPoly| crate::kinematics::meaning(&fk, p)));
    }
    let which = match &s.measure {
        Measure::Det => "the determinant of the Jacobian".to_string(),
        m => format!("the determinant of {}", m.describe()),
    };
    let mut out = String::new();
    let _ = writeln!(out, "The arm loses a degree of freedom where the Jacobian is singular. Factoring {which} gives");
    let det = latex(&s.present());
    let conditions: Vec<Expr> = s.conditions().map(|f| f.present()).collect();
    // a product does not break across lines: when it is too wide, name the factors and break each one
    let fits = page.width(&det) + 3.0 * page.em() <= page.usable()
        && conditions.iter().all(|c| page.width(&latex(c)) + 3.0 * page.em() <= page.usable());
    if conditions.is_empty() {
        out.push_str(&align(&page, &[Equation::new("\\det J", det)]));
        out.push_str("\nNo factor depends on the joint variables: the arm has no singular configuration.\n");
        return Some(out);
    }
    if fits {
        out.push_str(&align(&page, &[Equation::new("\\det J", det)]));
        let _ = writeln!(out, "\nso the singular configurations are those where one of these factors vanishes:");
        let equations: Vec<Equation> = conditions
            .iter()
            .zip(s.conditions())
            .map(|(c, f)| {
                let why = crate::kinematics::meaning(&fk, &f.poly)
                    .map_or_else(String::new, |m| format!(" \\quad \\text{{({m})}}"));
                Equation::new(latex(c), format!("0{why}"))
            })
            .collect();
        out.push_str(&align(&page, &equations));
        return Some(out);
    }
    let mut product = vec![Expr::Num(s.constant.clone())];
    let mut equations = Vec::new();
    let mut k = 0;
    for f in &s.factors {
        let e = if f.is_condition() {
            k += 1;
            equations.push(Equation::new(format!("F_{{{k}}}"), latex(&f.present())));
            Expr::Sym(Name::new(&format!("F{k}")).expect("a valid name"))
        } else {
            f.present()
        };
        product.push(Expr::pow(e, f.exponent as i32));
    }
    let _ = writeln!(out, "\n$\\det J = {}$, with", latex(&Expr::mul(product)));
    out.push_str(&align(&page, &equations));
    let names: Vec<String> = (1..=k).map(|i| format!("$F_{{{i}}} = 0$")).collect();
    let _ = writeln!(out, "\nso the singular configurations are those where {}.", names.join(" or "));
    Some(out)
}

/// A redundant arm's singularities: its maximal minors factored and where they vanish together.
fn rank_section(
    page: &Page,
    rank: &crate::kinematics::RankConditions,
    meaning: crate::emit::rank::Meaning<'_>,
) -> String {
    let (rows, conditions) = crate::emit::rank::latex_rows(rank, meaning);
    let equations = |rows: Vec<(String, String)>| -> Vec<Equation> {
        rows.into_iter().map(|(lhs, rhs)| Equation::new(lhs, rhs)).collect()
    };
    let (n, count) = (rank.joints(), rank.minors.len());
    let which = if rank.left_out() == 1 { "the column of joint $k$" } else { "the columns of the joints $k$" };
    let mut out = String::new();
    let _ = writeln!(
        out,
        "The arm has {n} joints, so its Jacobian $J$ is $6 \\times {n}$ and has no determinant. By the \
         Cauchy--Binet formula $\\det(J J^T)$ is the sum of the squares of the {count} minors $\\det J_{{(k)}}$, \
         $J$ without {which}, so $J$ loses rank exactly where every minor vanishes. Factored, they are"
    );
    out.push_str(&align(page, &equations(rows)));
    if conditions.is_empty() {
        out.push_str("\nNo factor vanishes in every minor together: the arm has no singular configuration.\n");
        return out;
    }
    out.push_str("\nso the singular configurations are those where one of these holds:\n");
    out.push_str(&align(page, &equations(conditions)));
    out
}

/// The closed-form IK derivation, step by step, where the arm is in a solvable class (under the section's
/// heading, long rows broken to the page).
fn inverse_kinematics_section(robot: &Robot) -> Option<String> {
    let ik = crate::ik::derive(robot).ok()?;
    let page = PAGE();
    Some(super::ik_derivation::latex_body(&ik, &|rows| align(&page, rows)))
}

/// `M(q)`, `C(q, qd) qd` and `G(q)` entry by entry, from Lagrange's equations, where the arm has inertial data.
fn dynamics_section(robot: &Robot) -> Option<String> {
    use crate::dynamics::{has_inertia, lagrange, present_by_rates, Quantity};
    if !has_inertia(robot) {
        return None;
    }
    let eom = lagrange(robot).ok()?;
    let n = robot.dof();
    let page = PAGE();
    let mut out = String::new();
    out.push_str(concat!(
        "With the inertial data of the links, Lagrange's equations give \\(\\tau = M(q)\\,\\ddot q + C(q, \\dot q)\\,\\dot q + G(q)\\): ",
        "the mass matrix from the link Jacobians, \\(C\\) from the Christoffel symbols, \\(G\\) from the potential energy.\n"
    ));
    for (quantity, what) in [
        (Quantity::Mass, "The mass matrix (symmetric: the entries below the diagonal are omitted)"),
        (Quantity::Coriolis, "The centrifugal and Coriolis terms, the vector \\(C(q, \\dot q)\\,\\dot q\\)"),
        (Quantity::Gravity, "The gravity terms"),
    ] {
        let equations: Vec<Equation> = eom
            .keyed_entries(&[quantity])
            .iter()
            .filter(|(entry, _)| entry.upper())
            .map(|(entry, p)| Equation::new(entry.latex(n), latex(&present_by_rates(p))))
            .collect();
        let _ = writeln!(out, "\n{what}:");
        out.push_str(&align(&page, &equations));
    }
    if robot.has_drives() {
        // viscous plus Coulomb, the latter a step in the rate's sign (Iverson brackets)
        let equations: Vec<Equation> = eom
            .keyed_entries(&[Quantity::Friction])
            .iter()
            .map(|(entry, p)| {
                let form = present_by_rates(p);
                let coulomb = eom.coulomb_in(Quantity::Friction, entry.row);
                let form = coulomb.map_or(form.clone(), |c| Expr::add(vec![form, c.clone()]));
                Equation::new(entry.latex(n), latex(&form))
            })
            .collect();
        out.push_str(concat!(
            "\nThe joints' motors and friction (the Robotics Toolbox's conventions, motor side): the rotor inertia ",
            "\\(G^2 J_m\\) is in \\(M\\)'s diagonal, and \\(\\tau\\) gains the friction \\(F(\\dot q)\\):\n"
        ));
        out.push_str(&align(&page, &equations));
    }
    Some(out)
}

/// The base parameters: the combinations of the standard inertial (and drive) parameters that the torques
/// determine, each with the parameters folded into it, and the parameters that have no effect.
fn base_parameters_section(robot: &Robot) -> Option<String> {
    use super::base_parameters::{latex_combination, latex_parameter};
    if !crate::dynamics::has_inertia(robot) {
        return None;
    }
    let id = crate::identify::identify(robot).ok()?;
    let base = &id.base;
    let inline = |k: &usize| format!("\\({}\\)", latex_parameter(base.parameters[*k].as_str()));
    let mut out = String::new();
    out.push_str(concat!(
        "The torques are linear in the inertial parameters, \\(\\tau = Y(q, \\dot q, \\ddot q)\\,\\pi\\): ",
        "for each link its mass \\(\\mathrm{M}_j\\), its first moments \\(\\mathrm{MX}_j, \\mathrm{MY}_j, ",
        "\\mathrm{MZ}_j\\) and its inertia \\(\\mathrm{XX}_j, \\mathrm{XY}_j, \\dots, \\mathrm{ZZ}_j\\) about ",
        "the origin of its frame (the convention of Khalil and Dombre)"
    ));
    if robot.has_drives() {
        out.push_str(concat!(
            ", and for each driven joint the rotor inertia \\(\\mathrm{Ia}_j = G^2 J_m\\), the viscous ",
            "friction \\(\\mathrm{Fv}_j\\) and the Coulomb friction \\(\\mathrm{Fcp}_j, \\mathrm{Fcn}_j\\) ",
            "of either direction"
        ));
    }
    let _ = writeln!(
        out,
        ". Of these {} standard parameters the torques determine {} combinations, the base parameters; \
         the others fold into them (the grouping of parallel and intersecting axes) or have no effect.",
        base.parameters.len(),
        base.base.len()
    );
    let grouped: Vec<Equation> = (0..base.base.len())
        .filter(|i| !base.base[*i].folded.is_empty())
        .map(|i| Equation::new(latex_parameter(&base.base[i].name), latex_combination(base, i)))
        .collect();
    if !grouped.is_empty() {
        out.push_str("\nThe grouped parameters:\n");
        out.push_str(&align(&PAGE(), &grouped));
    }
    let unchanged: Vec<String> = base.base.iter().filter(|b| b.folded.is_empty()).map(|b| inline(&b.leader)).collect();
    if !unchanged.is_empty() {
        let _ = writeln!(out, "\nIdentifiable as they are: {}.", unchanged.join(", "));
    }
    if !base.unidentifiable.is_empty() {
        let none: Vec<String> = base.unidentifiable.iter().map(inline).collect();
        let _ = writeln!(out, "\nNo effect on the torques: {}.", none.join(", "));
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric;
    use crate::robot::{builtin, builtin_names};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn jacobian_columns_equal_the_numeric_jacobian() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for name in builtin_names() {
            let robot = builtin(name).unwrap();
            let columns = jacobian_columns(&forward_kinematics(&robot).unwrap());
            let values: BTreeMap<Name, f64> =
                robot.parameters().into_iter().map(|p| (p, rng.gen_range(0.2..1.0))).collect();
            let num = robot.numeric(&|n| values.get(&n).copied()).unwrap();
            for _ in 0..20 {
                let q: Vec<f64> = (0..robot.dof()).map(|_| rng.gen_range(-3.0..3.0)).collect();
                let reference = numeric::jacobian(&num, &q, numeric::JacobianFrame::Base);
                let mut v = values.clone();
                v.extend(q.iter().enumerate().map(|(i, x)| (Name::joint(i + 1), *x)));
                for (c, col) in columns.iter().enumerate() {
                    for (r, e) in col.iter().enumerate() {
                        let got = e.eval(&|n| v.get(&n).copied()).unwrap();
                        assert!(
                            (got - reference[(r, c)]).abs() < 1e-10,
                            "{name} J[{r}][{c}]: {got} vs {}",
                            reference[(r, c)]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn table_cells_print_multiples_of_pi_as_fractions() {
        let p = |s: &str| cell(&crate::sym::parse(s).unwrap());
        assert_eq!(p("-pi/2"), "-\\pi/2");
        assert_eq!(p("pi"), "\\pi");
        assert_eq!(p("3*pi/4"), "3\\pi/4");
        assert_eq!(p("a2"), "a_{2}");
        assert_eq!(p("0"), "0");
        assert_eq!(p("q2 + pi/2"), "q_{2} + \\pi/2");
        assert_eq!(p("q2 - pi/2"), "q_{2} - \\pi/2");
    }

    #[test]
    fn abbreviations_explain_exactly_the_compound_angles_used() {
        let e = crate::sym::parse("c1*s23 + c23*c4 - s2").unwrap();
        assert_eq!(
            abbreviations([e].iter()),
            vec!["$c_{23} = \\cos(q_2 + q_3)$".to_string(), "$s_{23} = \\sin(q_2 + q_3)$".to_string()]
        );
    }

    #[test]
    fn a_section_without_its_derivation_is_left_out() {
        let robot = builtin("planar2r").unwrap();
        let missing = Section { title: "A derivation that does not exist", body: |_| None };
        let sections = [SECTIONS[0], missing, SECTIONS[2]];
        let options = NotesOptions { figure: Figure::None, ..NotesOptions::default() };
        let doc = document(&robot, &options, &sections).unwrap();
        let headings: Vec<&str> =
            doc.lines().filter_map(|l| l.strip_prefix("\\section{")).map(|l| l.trim_end_matches('}')).collect();
        assert_eq!(headings, vec![SECTIONS[0].title, SECTIONS[2].title]);
    }

    #[test]
    fn a_section_that_outgrows_the_budget_is_left_out_and_the_rest_is_written() {
        use crate::sym::budget::{within, Budget};
        fn big(_: &Robot) -> Option<String> {
            let sum = (1..=12).fold(TrigPoly::zero(), |acc, i| &acc + &TrigPoly::sym(Name::joint(i)));
            Some(format!("{} terms\n", (&sum * &sum).poly().len()))
        }
        fn small(_: &Robot) -> Option<String> {
            Some("small\n".into())
        }
        let robot = builtin("planar2r").unwrap();
        let sections = [Section { title: "Big", body: big }, Section { title: "Small", body: small }];
        let options = NotesOptions { figure: Figure::None, ..NotesOptions::default() };
        let tight = Budget { max_terms: 50, max_work: 1_000_000 };
        let tex = within(tight, || document(&robot, &options, &sections)).unwrap().unwrap();
        assert!(tex.contains("\\section{Big}\nThis section is left out: the derivation outgrew its budget"), "{tex}");
        assert!(tex.contains("\\section{Small}\nsmall"), "{tex}");
        // with room, the section is there
        let tex = document(&robot, &options, &sections).unwrap();
        assert!(tex.contains("\\section{Big}\n78 terms"), "{tex}");
    }

    #[test]
    fn the_base_parameter_section_accounts_for_every_standard_parameter() {
        use super::super::base_parameters::latex_parameter;
        let robot = builtin("puma560-dyn").unwrap();
        let body = base_parameters_section(&robot).unwrap();
        let base = crate::identify::identify(&robot).unwrap().base;
        // each base parameter is either a grouped equation's left side or in the list of those left as they are
        let grouped = base.base.iter().filter(|b| body.contains(&format!("{} &=", latex_parameter(&b.name))));
        let unchanged = base.base.iter().filter(|b| body.contains(&format!("\\({}\\)", latex_parameter(&b.name))));
        assert_eq!(grouped.count() + unchanged.count(), base.base.len());
        // and nothing the user gave is dropped: every standard parameter appears somewhere
        for name in &base.parameters {
            assert!(body.contains(&latex_parameter(name.as_str())), "{name} is missing");
        }
        assert!(base_parameters_section(&builtin("puma560").unwrap()).is_none(), "no inertia, no section");
    }
}
