//! The built-in library of arms. Each is an ordinary robot file under `kingen/robots/`, read by the same parser
//! as a user's file, so a built-in can be copied out and edited.

use super::{parse_robot, parse_robot_with, Robot, RobotFileError};

/// `(name, file text)` of every built-in robot, in the order `kingen robots` lists them.
pub const BUILTIN: &[(&str, &str)] = &[
    ("puma560", include_str!("../../robots/puma560.toml")),
    ("planar2r", include_str!("../../robots/planar2r.toml")),
    ("planar3r", include_str!("../../robots/planar3r.toml")),
    ("rrp", include_str!("../../robots/rrp.toml")),
    ("stanford", include_str!("../../robots/stanford.toml")),
    ("scara", include_str!("../../robots/scara.toml")),
    ("planar2r-dyn", include_str!("../../robots/planar2r-dyn.toml")),
    ("puma560-dyn", include_str!("../../robots/puma560-dyn.toml")),
    ("ur5", include_str!("../../robots/ur5.toml")),
    ("panda", include_str!("../../robots/panda.toml")),
    ("iiwa14", include_str!("../../robots/iiwa14.toml")),
];

/// The names of the built-in robots.
#[must_use]
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(n, _)| *n).collect()
}

/// A built-in robot by name.
#[must_use]
pub fn builtin(name: &str) -> Option<Robot> {
    let (_, text) = BUILTIN.iter().find(|(n, _)| *n == name)?;
    Some(parse_robot(text, &format!("<built-in {name}>")).expect("built-in robot files are valid (tested)"))
}

/// How a robot description is read, beyond its own text: the command line's `--tip` and `--angles-as-written`,
/// the macro's `tip:`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// A URDF's tip link: the chain runs from the root link to it.
    pub tip: Option<String>,
    /// Keep decimal angles as written (no snapping to multiples of pi).
    pub angles_as_written: bool,
    /// Leave the joints' motors and friction out: the rigid-body model (`--rigid`).
    pub rigid: bool,
}

/// A built-in robot by name, or a robot file by path.
///
/// # Errors
/// An unknown name, an unreadable file, or a malformed one.
pub fn load(name_or_path: &str) -> Result<Robot, RobotFileError> {
    load_with(name_or_path, &LoadOptions::default())
}

/// [`load`] with [`LoadOptions`].
///
/// # Errors
/// An unknown name, an unreadable file, or a malformed one.
pub fn load_with(name_or_path: &str, options: &LoadOptions) -> Result<Robot, RobotFileError> {
    let robot = read(name_or_path, options)?;
    Ok(if options.rigid { robot.rigid() } else { robot })
}

fn read(name_or_path: &str, options: &LoadOptions) -> Result<Robot, RobotFileError> {
    if let Some(r) = builtin(name_or_path) {
        return Ok(r);
    }
    let path = std::path::Path::new(name_or_path);
    let looks_like_path = name_or_path.contains(['/', '\\', '.']);
    match std::fs::read_to_string(path) {
        Ok(text) => parse_robot_with(&text, name_or_path, options),
        Err(e) => Err(RobotFileError {
            file: name_or_path.to_string(),
            line: None,
            column: None,
            message: if looks_like_path {
                format!("cannot read the robot file: {e}")
            } else {
                format!(
                    "unknown robot; the built-in robots are {}, or give a path to a robot file",
                    builtin_names().join(", ")
                )
            },
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_parses() {
        for (name, text) in BUILTIN {
            let r = parse_robot(text, name).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(r.name, *name);
            assert!(!r.description.is_empty(), "{name} has a description");
        }
    }
}
