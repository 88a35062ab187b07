//! `kingen ik ROBOT --pose ..` rendered: the joint values that reach one pose, as JSON, whichever method found
//! them (the closed forms, the general 6R method, or damped least squares from several seeds).

/// The answer to one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseSolutions {
    /// How they were found, when not by the closed forms (`"general 6R"`, `"numeric"`), and why.
    pub method: Option<(&'static str, String)>,
    /// Every solution found.
    pub solutions: Vec<PoseSolution>,
}

/// One solution.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseSolution {
    /// The joint values.
    pub q: Vec<f64>,
    /// Whether the pose is reached (a closed-form branch may not reach it).
    pub valid: bool,
    /// The pose error the general 6R method left.
    pub error: Option<f64>,
}

/// The JSON object on one line (and a newline): `{"solutions": [{"q": [..], "valid": true}, ..]}`, with
/// `method` and `note` when the closed forms did not find them and `error` where the method gives one.
#[must_use]
pub fn json(s: &PoseSolutions) -> String {
    let list: Vec<serde_json::Value> = s
        .solutions
        .iter()
        .map(|p| match p.error {
            Some(error) => serde_json::json!({ "q": p.q, "valid": p.valid, "error": error }),
            None => serde_json::json!({ "q": p.q, "valid": p.valid }),
        })
        .collect();
    let value = match &s.method {
        Some((method, note)) => serde_json::json!({ "method": method, "note": note, "solutions": list }),
        None => serde_json::json!({ "solutions": list }),
    };
    format!("{value}\n")
}
