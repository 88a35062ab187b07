//! Laying out printed LaTeX on a page: estimating how wide a formula is, breaking a long right-hand side across
//! lines at its `+` and `-` signs, and deciding whether a matrix fits or must be given entry by entry.
//!
//! Widths are estimated from the printed LaTeX itself by counting glyphs with the Computer Modern advance widths
//! (in em of the text font), the way TeX would set them: script size for sub- and superscripts, medium spaces
//! around binary operators, thick spaces around relations. The estimate errs on the wide side so that a line
//! judged to fit does fit (checked against `pdflatex` in `tests/tests/notes_latex.rs`).
//!
//! Only amsmath is needed: a long equation becomes several rows of an `align*`, continuation rows starting with
//! `&\qquad {} + ...` so that the sign is still set as a binary operator.

/// The page the notes are set on: the text width and the font size, both in TeX points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Page {
    /// `\textwidth` in pt.
    pub text_width: f64,
    /// The document font size in pt (10, 11 or 12); one em of Computer Modern is about this many points.
    pub font_size: f64,
}

impl Page {
    /// A4 paper, 25 mm margins, 11 pt type: `\textwidth` = 160 mm = 455.24 pt.
    #[must_use]
    pub fn a4() -> Page {
        Page { text_width: 160.0 * 72.27 / 25.4, font_size: 11.0 }
    }

    /// The estimated width in pt of `latex` set in display style.
    #[must_use]
    pub fn width(&self, latex: &str) -> f64 {
        width_em(latex, Style::Display) * self.em()
    }

    /// The estimated width in pt of `latex` set in text style (matrix cells).
    #[must_use]
    pub fn text_style_width(&self, latex: &str) -> f64 {
        width_em(latex, Style::Text) * self.em()
    }

    /// One em of the math fonts at this size, in pt (`\quad` of cmr11 is 10.95 pt; Computer Modern scales its
    /// 10 pt design at 11 pt by 1.095, at 12 pt by 1.2).
    #[must_use]
    pub fn em(&self) -> f64 {
        match self.font_size {
            s if s >= 12.0 => 11.75,
            s if s >= 11.0 => 10.95,
            s => s,
        }
    }

    /// The width left for a formula, kept a little below `\textwidth` because the estimate is an estimate.
    #[must_use]
    pub fn usable(&self) -> f64 {
        self.text_width * 0.97
    }
}

/// How TeX sets a formula: display (full-size fractions) or text style (matrix cells: fractions in script size).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// `\[ .. \]`, `align*`.
    Display,
    /// Inline math and matrix cells.
    Text,
    /// Sub- and superscripts (set at 70 % size, but the script fonts are relatively wider: 80 % is the width).
    Script,
}

impl Style {
    fn scale(self) -> f64 {
        match self {
            Style::Display | Style::Text => 1.0,
            Style::Script => 0.8,
        }
    }
    fn script(self) -> Style {
        Style::Script
    }
    fn fraction_part(self) -> Style {
        match self {
            Style::Display => Style::Text,
            _ => Style::Script,
        }
    }
}

/// Advance widths of cmmi10 (math italic) lower-case letters, in em.
fn italic_width(c: char) -> f64 {
    match c {
        'a' => 0.529,
        'b' => 0.429,
        'c' => 0.433,
        'd' => 0.520,
        'e' => 0.466,
        'f' => 0.550,
        'g' => 0.477,
        'h' => 0.576,
        'i' => 0.345,
        'j' => 0.412,
        'k' => 0.521,
        'l' => 0.298,
        'm' => 0.878,
        'n' => 0.600,
        'o' => 0.485,
        'p' => 0.503,
        'q' => 0.446,
        'r' => 0.451,
        's' => 0.469,
        't' => 0.361,
        'u' => 0.572,
        'v' => 0.485,
        'w' => 0.716,
        'x' => 0.572,
        'y' => 0.490,
        'z' => 0.465,
        c if c.is_ascii_uppercase() => 0.80,
        c if c.is_ascii_digit() => 0.500,
        _ => 0.6,
    }
}

const BIN_SPACE: f64 = 2.0 * 4.0 / 18.0; // \medmuskip on both sides
const REL_SPACE: f64 = 2.0 * 5.0 / 18.0; // \thickmuskip on both sides
const THIN: f64 = 3.0 / 18.0;

/// Commands whose width is a fixed number of em (spacing included where TeX adds it).
fn command_width(name: &str, style: Style) -> f64 {
    let spaced = |glyph: f64, space: f64| {
        if style == Style::Script {
            glyph
        } else {
            glyph + space
        }
    };
    match name {
        "cdot" => spaced(0.278, BIN_SPACE),
        "times" => spaced(0.778, BIN_SPACE),
        "pm" | "mp" => spaced(0.778, BIN_SPACE),
        "quad" => 1.0,
        "qquad" => 2.0,
        "," => THIN,
        ":" | ">" => 4.0 / 18.0,
        ";" => 5.0 / 18.0,
        " " => 0.333,
        "!" => -THIN,
        "cdots" | "ldots" | "dots" => 1.172 + THIN,
        "cos" => 1.339 + THIN,
        "sin" => 1.172 + THIN,
        "det" => 1.278 + THIN,
        "to" | "rightarrow" | "mapsto" => spaced(1.0, REL_SPACE),
        "le" | "ge" | "leq" | "geq" | "ne" | "neq" | "approx" | "equiv" => spaced(0.778, REL_SPACE),
        "pi" => 0.570,
        "alpha" => 0.640,
        "theta" => 0.469,
        "omega" => 0.622,
        "tau" => 0.437,
        "varphi" | "phi" => 0.596,
        "psi" => 0.651,
        "lambda" => 0.583,
        "mu" => 0.603,
        "sigma" => 0.571,
        "beta" => 0.566,
        "gamma" => 0.518,
        "delta" => 0.444,
        "epsilon" => 0.406,
        "nu" => 0.513,
        "rho" => 0.517,
        "xi" => 0.438,
        "zeta" => 0.438,
        "eta" => 0.497,
        "kappa" => 0.576,
        "chi" => 0.626,
        "upsilon" => 0.540,
        "iota" => 0.345,
        "left" | "right" | "displaystyle" | "textstyle" | "mathrm" | "mathbf" | "operatorname" | "boldsymbol" => 0.0,
        _ => 0.8,
    }
}

/// The width in em of `latex` set in `style`.
#[must_use]
pub fn width_em(latex: &str, style: Style) -> f64 {
    let chars: Vec<char> = latex.chars().collect();
    let mut i = 0;
    measure(&chars, &mut i, style, false)
}

/// Reads one group `{...}` or one token after `_`/`^`/a command taking an argument, and returns its width.
fn argument(chars: &[char], i: &mut usize, style: Style) -> f64 {
    while *i < chars.len() && chars[*i] == ' ' {
        *i += 1;
    }
    if *i >= chars.len() {
        return 0.0;
    }
    if chars[*i] == '{' {
        *i += 1;
        measure(chars, i, style, true)
    } else if chars[*i] == '\\' {
        let start = *i;
        let mut j = *i + 1;
        while j < chars.len() && chars[j].is_ascii_alphabetic() {
            j += 1;
        }
        let name: String = chars[start + 1..j.max(start + 2).min(chars.len())].iter().collect();
        *i = j.max(start + 2);
        command_width(&name, style) * style.scale()
    } else {
        let c = chars[*i];
        *i += 1;
        glyph(c, style)
    }
}

fn glyph(c: char, style: Style) -> f64 {
    let w = match c {
        '+' | '-' | '=' | '<' | '>' => 0.778,
        '(' | ')' => 0.389,
        '[' | ']' => 0.278,
        '|' => 0.278,
        ',' => 0.278,
        '.' => 0.278,
        '/' => 0.5,
        ' ' | '&' | '~' => 0.0,
        '0'..='9' => 0.5,
        c => italic_width(c),
    };
    w * style.scale()
}

/// Measures until the end of the text or, inside a group, its closing brace.
fn measure(chars: &[char], i: &mut usize, style: Style, in_group: bool) -> f64 {
    let mut w = 0.0;
    // Whether the previous item can be the left operand of a binary operator (TeX's rule for unary minus).
    let mut operand_before = false;
    while *i < chars.len() {
        let c = chars[*i];
        match c {
            '}' if in_group => {
                *i += 1;
                return w;
            }
            '{' => {
                *i += 1;
                w += measure(chars, i, style, true);
                // a group, even the empty `{}`, is an ordinary atom: a sign after it is binary
                operand_before = true;
            }
            '_' | '^' => {
                *i += 1;
                let mut script = argument(chars, i, style.script());
                // a subscript and a superscript on the same base share their horizontal space
                if *i < chars.len() && (chars[*i] == '_' || chars[*i] == '^') {
                    *i += 1;
                    script = script.max(argument(chars, i, style.script()));
                }
                w += script + 0.05 * style.scale();
            }
            '\\' => {
                let start = *i;
                let mut j = *i + 1;
                while j < chars.len() && chars[j].is_ascii_alphabetic() {
                    j += 1;
                }
                if j == start + 1 {
                    // a control symbol: \, \; \\ \{ \|
                    j = (start + 2).min(chars.len());
                }
                let name: String = chars[start + 1..j].iter().collect();
                *i = j;
                match name.as_str() {
                    "frac" | "dfrac" | "tfrac" => {
                        let part = match name.as_str() {
                            "dfrac" => Style::Text,
                            "tfrac" => Style::Script,
                            _ => style.fraction_part(),
                        };
                        let num = argument(chars, i, part);
                        let den = argument(chars, i, part);
                        w += num.max(den) + 0.26 * style.scale();
                        operand_before = true;
                    }
                    "sqrt" => {
                        w += argument(chars, i, style) + 0.833 * style.scale();
                        operand_before = true;
                    }
                    "dot" | "ddot" | "hat" | "bar" | "vec" | "tilde" | "mathbf" | "mathit" | "boldsymbol" => {
                        w += argument(chars, i, style);
                        operand_before = true;
                    }
                    "mathrm" | "operatorname" | "text" | "textrm" => {
                        // upright letters are about as wide as italic ones; operator names get a thin space
                        w += argument(chars, i, style) + if name == "operatorname" { THIN } else { 0.0 };
                        operand_before = true;
                    }
                    "left" | "right" | "bigl" | "bigr" | "Bigl" | "Bigr" | "big" | "Big" => {
                        // the delimiter that follows is measured as an ordinary glyph, a little larger
                        if *i < chars.len() && chars[*i] == '.' {
                            *i += 1;
                            w += 0.12 * style.scale();
                        } else if *i < chars.len() {
                            let d = argument(chars, i, style);
                            w += d * 1.15;
                        }
                        operand_before = name.starts_with("right") || name.ends_with('r');
                    }
                    "\\" => {}
                    other => {
                        w += command_width(other, style) * style.scale();
                        operand_before = !matches!(other, "cdot" | "times" | "quad" | "qquad" | "," | ";" | " ");
                    }
                }
            }
            '+' | '-' => {
                *i += 1;
                let binary = operand_before && style != Style::Script;
                w += glyph(c, style) + if binary { BIN_SPACE } else { 0.0 };
                operand_before = false;
            }
            '=' | '<' | '>' => {
                *i += 1;
                w += glyph(c, style) + if style == Style::Script { 0.0 } else { REL_SPACE };
                operand_before = false;
            }
            ',' => {
                *i += 1;
                w += glyph(c, style) + if style == Style::Script { 0.0 } else { THIN };
                operand_before = false;
            }
            '&' => {
                *i += 1;
                operand_before = false;
            }
            ' ' => *i += 1,
            '(' | '[' => {
                *i += 1;
                w += glyph(c, style);
                operand_before = false;
            }
            _ => {
                *i += 1;
                w += glyph(c, style);
                operand_before = true;
            }
        }
    }
    w
}

/// A place where a printed sum may be broken: the byte offset of the space before its ` + ` or ` - `, and how
/// deep in parentheses it sits (0: a top-level term).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BreakPoint {
    /// Byte offset of the space before the sign.
    pub at: usize,
    /// Parenthesis depth.
    pub depth: usize,
}

/// The places where the printed formula may be broken: binary `+` and `-` outside braces (so never inside a
/// subscript or a fraction) and outside `\left .. \right` pairs (which TeX cannot split across lines).
#[must_use]
pub fn break_points(latex: &str) -> Vec<BreakPoint> {
    let bytes = latex.as_bytes();
    let (mut braces, mut lefts, mut parens) = (0usize, 0usize, 0usize);
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let rest = &latex[i..];
        if rest.starts_with("\\left") {
            lefts += 1;
            i += 6; // the command and its delimiter
            continue;
        }
        if rest.starts_with("\\right") {
            lefts = lefts.saturating_sub(1);
            i += 7;
            continue;
        }
        match bytes[i] {
            b'\\' => {
                i += 2; // skip a control symbol such as \{ so that it is not counted as a brace
                continue;
            }
            b'{' => braces += 1,
            b'}' => braces = braces.saturating_sub(1),
            b'(' if braces == 0 && lefts == 0 => parens += 1,
            b')' if braces == 0 && lefts == 0 => parens = parens.saturating_sub(1),
            b' ' if braces == 0 && lefts == 0 && (rest.starts_with(" + ") || rest.starts_with(" - ")) && i > 0 => {
                out.push(BreakPoint { at: i, depth: parens });
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// Breaks the printed right-hand side `latex` into lines: the first at most `first` pt wide, the others at most
/// `rest` pt. Breaks go at the shallowest depth that makes every piece fit, lines are filled greedily, and each
/// continuation line starts with its sign (`+ ...`, `- ...`). A piece that fits nowhere is left whole (TeX will
/// report it; the notes test looks for that).
///
/// # Example
/// ```
/// use kingen::emit::latex_layout::{break_lines, Page};
/// let page = Page::a4();
/// let rhs = ["a_{2} c_{1} c_{2}"; 12].join(" + ");
/// let lines = break_lines(&page, &rhs, 300.0, 280.0);
/// assert!(lines.len() > 1 && lines[1].starts_with("+ "));
/// ```
#[must_use]
pub fn break_lines(page: &Page, latex: &str, first: f64, rest: f64) -> Vec<String> {
    if page.width(latex) <= first {
        return vec![latex.to_string()];
    }
    let points = break_points(latex);
    let max_depth = points.iter().map(|p| p.depth).max().unwrap_or(0);
    let mut chosen = Vec::new();
    for depth in 0..=max_depth {
        let cuts: Vec<usize> = points.iter().filter(|p| p.depth <= depth).map(|p| p.at).collect();
        let pieces = split_at(latex, &cuts);
        let fits = pieces.iter().enumerate().all(|(k, p)| piece_width(page, p) <= if k == 0 { first } else { rest });
        chosen = pieces;
        if fits {
            break;
        }
    }
    if chosen.len() <= 1 {
        return vec![latex.to_string()];
    }
    let mut lines: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut current_width = 0.0;
    for piece in chosen {
        let w = piece_width(page, &piece);
        let limit = if lines.is_empty() { first } else { rest };
        if !current.is_empty() && current_width + w > limit {
            lines.push(std::mem::take(&mut current));
            current_width = 0.0;
        }
        let piece = if current.is_empty() && !lines.is_empty() { piece.trim_start().to_string() } else { piece };
        current_width += w;
        current.push_str(&piece);
    }
    if !current.is_empty() {
        lines.push(current);
    }
    lines
}

/// The width of a piece of a sum as it is set: a leading sign stays a binary operator (the continuation row
/// starts with `{}`, and within a row the piece follows an operand).
fn piece_width(page: &Page, piece: &str) -> f64 {
    if piece.starts_with(' ') {
        page.width(&format!("{{}}{piece}"))
    } else {
        page.width(piece)
    }
}

fn split_at(latex: &str, cuts: &[usize]) -> Vec<String> {
    let mut out = Vec::with_capacity(cuts.len() + 1);
    let mut start = 0;
    for &c in cuts {
        out.push(latex[start..c].to_string());
        start = c;
    }
    out.push(latex[start..].to_string());
    out
}

/// One equation `lhs = rhs` of a display, both already printed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Equation {
    /// The left-hand side, such as `n_{x}`.
    pub lhs: String,
    /// The right-hand side.
    pub rhs: String,
}

impl Equation {
    /// `lhs = rhs`.
    #[must_use]
    pub fn new(lhs: impl Into<String>, rhs: impl Into<String>) -> Equation {
        Equation { lhs: lhs.into(), rhs: rhs.into() }
    }
}

/// The indentation of a continuation row (`\qquad`), in em.
const CONTINUATION_EM: f64 = 2.0;

/// Equations aligned at their `=` in one `align*`, each right-hand side broken across rows when it would not fit
/// in the text width.
#[must_use]
pub fn align(page: &Page, equations: &[Equation]) -> String {
    let lhs_width = equations.iter().map(|e| page.width(&e.lhs)).fold(0.0, f64::max);
    let equals = (0.778 + REL_SPACE) * page.em();
    let first = page.usable() - lhs_width - equals;
    let rest = first - CONTINUATION_EM * page.em();
    let mut rows = Vec::new();
    for e in equations {
        let lines = break_lines(page, &e.rhs, first, rest);
        for (k, line) in lines.iter().enumerate() {
            if k == 0 {
                rows.push(format!("  {} &= {}", e.lhs, line));
            } else {
                rows.push(format!("  &\\qquad {{}}{}", line));
            }
        }
    }
    format!("\\begin{{align*}}\n{}\n\\end{{align*}}\n", rows.join(" \\\\\n"))
}

/// A matrix as an amsmath `bmatrix` (rows of printed cells).
#[must_use]
pub fn bmatrix(cells: &[Vec<String>]) -> String {
    let rows: Vec<String> = cells.iter().map(|r| format!("    {}", r.join(" & "))).collect();
    format!("\\begin{{bmatrix}}\n{}\n  \\end{{bmatrix}}", rows.join(" \\\\\n"))
}

/// The estimated width in pt of a `bmatrix` of these cells: the widest cell of each column, `2\arraycolsep`
/// between columns, and the brackets.
#[must_use]
pub fn bmatrix_width(page: &Page, cells: &[Vec<String>]) -> f64 {
    let cols = cells.iter().map(Vec::len).max().unwrap_or(0);
    let mut total = 0.0;
    for c in 0..cols {
        total += cells.iter().filter_map(|r| r.get(c)).map(|s| page.text_style_width(s)).fold(0.0, f64::max);
    }
    let arraycolsep = 5.0;
    total + 2.0 * arraycolsep * cols.saturating_sub(1) as f64 + 2.0 * (0.5 * page.em() + 1.2)
}

/// True when `lhs = [matrix]` fits on one line of the page.
#[must_use]
pub fn matrix_fits(page: &Page, lhs: &str, cells: &[Vec<String>]) -> bool {
    page.width(lhs) + (0.778 + REL_SPACE) * page.em() + bmatrix_width(page, cells) <= page.usable()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_count_glyphs_and_spacing() {
        let w = |s: &str| width_em(s, Style::Display);
        // c_{1}: one italic c plus a script-size digit
        assert!((w("c_{1}") - (0.433 + 0.4 + 0.05)).abs() < 1e-9);
        // a binary minus is wider than a unary one
        assert!(w("a - b") > w("-a b") + 0.4);
        // a fraction is as wide as its wider part
        assert!((w("\\frac{\\pi}{2}") - w("\\frac{\\pi}{22}")).abs() > 0.1);
        assert!(w("x_{23}") < w("x23"));
    }

    #[test]
    fn break_points_skip_subscripts_and_trig_arguments() {
        let s = "c_{1} (a + b) - \\cos\\left(q_{2} - q_{3}\\right) + x_{a - b}";
        let p = break_points(s);
        let at: Vec<(&str, usize)> = p.iter().map(|b| (&s[b.at..b.at + 3], b.depth)).collect();
        assert_eq!(at, vec![(" + ", 1), (" - ", 0), (" + ", 0)]);
    }

    #[test]
    fn long_sums_break_at_the_top_level_first() {
        let page = Page::a4();
        let term = "c_{1} (c_{23} (c_{4} c_{5} c_{6} - s_{4} s_{6}) - s_{23} s_{5} c_{6})";
        let rhs = [term; 6].join(" + ");
        let lines = break_lines(&page, &rhs, 300.0, 280.0);
        assert!(lines.len() > 1);
        assert_eq!(lines.concat().replace(' ', ""), rhs.replace(' ', ""), "nothing lost or added");
        for (k, l) in lines.iter().enumerate() {
            assert!(page.width(l) <= if k == 0 { 300.0 } else { 280.0 }, "line {k} fits: {l}");
            if k > 0 {
                assert!(l.starts_with("+ "), "continuation starts with its sign: {l}");
            }
        }
    }

    #[test]
    fn a_long_single_term_breaks_inside_its_parentheses() {
        let page = Page::a4();
        let inner = ["a_{2} c_{2} c_{3} c_{4} c_{5} c_{6}"; 8].join(" - ");
        let rhs = format!("s_{{1}} ({inner})");
        let lines = break_lines(&page, &rhs, 250.0, 250.0);
        assert!(lines.len() > 1);
        assert!(lines.iter().all(|l| page.width(l) <= 250.0));
    }

    #[test]
    fn short_formulas_stay_whole() {
        let page = Page::a4();
        assert_eq!(break_lines(&page, "a + b", 100.0, 100.0), vec!["a + b".to_string()]);
        let out = align(&page, &[Equation::new("x", "a + b")]);
        assert_eq!(out, "\\begin{align*}\n  x &= a + b\n\\end{align*}\n");
    }
}
