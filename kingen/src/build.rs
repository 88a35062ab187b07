//! Generation from a build script, the way `prost_build` and `bindgen` are used: [`Generator`] derives one module
//! per robot and writes it into `OUT_DIR`, and tells cargo to run the build script again only when a robot file
//! changes (so the derivation is not repeated on every edit of the crate's sources).
//!
//! ```no_run
//! // build.rs, in its `fn main()`:
//! kingen::build::Generator::new()
//!     .robot("puma560-dyn")
//!     .robot_file("robots/arm.toml")
//!     .functions(&["fk", "jacobian", "inverse_dynamics"])
//!     .generate()
//!     .unwrap_or_else(|e| panic!("kingen: {e}"));
//! ```
//!
//! ```ignore
//! // src/lib.rs: each file holds `pub mod <robot name> { .. }`
//! include!(concat!(env!("OUT_DIR"), "/puma560_dyn.rs"));
//! include!(concat!(env!("OUT_DIR"), "/arm.rs"));
//! ```

use crate::emit::c::c_identifier;
use crate::emit::module::{available_for, bind, kernels, RustOptions, Scalar, Trig};
use crate::robot::{load, Robot};
use crate::sym::{Expr, Q};
use std::path::{Path, PathBuf};

/// Where a robot comes from.
#[derive(Clone, Debug, PartialEq)]
enum Source {
    Builtin(String),
    File(PathBuf),
}

/// Generates Rust modules of robot kernels from a build script (builder style).
#[derive(Clone, Debug, Default)]
pub struct Generator {
    robots: Vec<Source>,
    functions: Option<Vec<String>>,
    values: Vec<(String, f64)>,
    out_dir: Option<PathBuf>,
    options: RustOptions,
}

impl Generator {
    /// No robots yet; every function available by default; `f64`, kingen's fast trig; `OUT_DIR`.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a built-in robot (`kingen robots` lists them).
    pub fn robot(&mut self, name: &str) -> &mut Self {
        self.robots.push(Source::Builtin(name.to_string()));
        self
    }

    /// Adds a robot file (TOML or URDF), relative to the crate's directory: cargo runs the build script again
    /// when it changes.
    pub fn robot_file(&mut self, path: impl AsRef<Path>) -> &mut Self {
        self.robots.push(Source::File(path.as_ref().to_path_buf()));
        self
    }

    /// The functions to generate (`fk`, `jacobian`, ...); by default every one that applies to each arm.
    pub fn functions(&mut self, names: &[&str]) -> &mut Self {
        self.functions = Some(names.iter().map(|n| (*n).to_string()).collect());
        self
    }

    /// A value for a symbolic parameter of the robots that have it (the others take it at run time as `Params`).
    pub fn set(&mut self, parameter: &str, value: f64) -> &mut Self {
        self.values.push((parameter.to_string(), value));
        self
    }

    /// The directory the modules are written to (default: `OUT_DIR`).
    pub fn out_dir(&mut self, dir: impl AsRef<Path>) -> &mut Self {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// `f64` (default) or `f32`.
    pub fn scalar(&mut self, scalar: Scalar) -> &mut Self {
        self.options.scalar = scalar;
        self
    }

    /// The sine and cosine backend (default: kingen's fast functions, copied in).
    pub fn trig(&mut self, trig: Trig) -> &mut Self {
        self.options.trig = trig;
        self
    }

    /// The robot with the values given by [`Generator::set`] bound.
    fn bound(&self, r: &Robot) -> Result<Robot, String> {
        let params = r.parameters();
        let mut values = Vec::new();
        for (k, v) in &self.values {
            if let Some(n) = params.iter().find(|p| p.as_str() == k) {
                let q = Q::from_f64(*v).ok_or_else(|| format!("set({k}, {v}): not a finite number"))?;
                values.push((*n, Expr::Num(q)));
            }
        }
        Ok(bind(r, &values))
    }

    /// Derives and writes one module per robot, `<name>.rs` (the robot's name as an identifier), each holding
    /// `pub mod <name> { .. }`; a file is rewritten only when its text changes. Prints
    /// `cargo:rerun-if-changed=` for every robot file (for `build.rs` when there are none), so that cargo reruns
    /// the derivation only when a robot changes. Returns the paths written.
    ///
    /// # Errors
    /// No robots, no `OUT_DIR`, an unknown robot or function, a malformed file, a parameter no robot has, a
    /// failed derivation, an unwritable directory.
    pub fn generate(&self) -> Result<Vec<PathBuf>, String> {
        if self.robots.is_empty() {
            return Err("no robots: add one with .robot(name) or .robot_file(path)".into());
        }
        let dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => PathBuf::from(
                std::env::var_os("OUT_DIR")
                    .ok_or("OUT_DIR is not set: call generate() from a build script, or give .out_dir(..)")?,
            ),
        };
        let mut loaded = Vec::new();
        for source in &self.robots {
            loaded.push(match source {
                Source::Builtin(name) => crate::robot::builtin(name)
                    .ok_or_else(|| format!("no built-in robot `{name}` (`kingen robots` lists them)"))?,
                Source::File(path) => {
                    println!("cargo:rerun-if-changed={}", path.display());
                    load(&path.to_string_lossy()).map_err(|e| e.to_string())?
                }
            });
        }
        if !self.robots.iter().any(|s| matches!(s, Source::File(_))) {
            // without a rerun-if-changed line cargo would rerun the script on any change in the package
            println!("cargo:rerun-if-changed=build.rs");
        }
        for (k, _) in &self.values {
            if !loaded.iter().any(|r| r.parameters().iter().any(|p| p.as_str() == k)) {
                return Err(format!("set({k}, ..): no robot has a parameter `{k}`"));
            }
        }
        let robots: Vec<Robot> = loaded.iter().map(|r| self.bound(r)).collect::<Result<_, _>>()?;
        let mut written = Vec::new();
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for r in &robots {
            let names: Vec<&str> = match &self.functions {
                Some(f) => f.iter().map(String::as_str).collect(),
                None => available_for(r),
            };
            let ks = kernels(r, &names).map_err(|e| format!("{}: {e}", r.name))?;
            let module = module_item(r, &ks, &self.options)?;
            let path = dir.join(format!("{}.rs", c_identifier(&r.name)));
            if std::fs::read_to_string(&path).ok().as_deref() != Some(module.as_str()) {
                std::fs::write(&path, &module).map_err(|e| format!("{}: {e}", path.display()))?;
            }
            written.push(path);
        }
        Ok(written)
    }
}

/// `pub mod <name> { .. }`: the module `kingen rust` writes, as one item (an `include!`d file may not start
/// with inner attributes), formatted.
fn module_item(r: &Robot, ks: &[crate::emit::module::Kernel], opts: &RustOptions) -> Result<String, String> {
    use crate::emit::rust::{format_tokens, module_body, module_doc, GENERATED_HEADER};
    let docs: Vec<String> = module_doc(r, ks, opts).lines().map(|l| format!(" {l}")).collect();
    let body = module_body(r, ks, opts)?;
    let name = quote::format_ident!("{}", c_identifier(&r.name));
    // inner docs: the links to the module's functions resolve inside it
    let tokens = quote::quote! { pub mod #name { #(#![doc = #docs])* #body } };
    Ok(format!("{GENERATED_HEADER}\n{}", format_tokens(&tokens)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_one_module_per_robot_and_refuses_bad_input() {
        let dir = std::env::temp_dir().join(format!("kingen-build-{}", std::process::id()));
        let files =
            Generator::new().robot("planar2r").set("L1", 0.5).functions(&["fk"]).out_dir(&dir).generate().unwrap();
        let text = std::fs::read_to_string(&files[0]).unwrap();
        assert!(text.contains("pub mod planar2r {") && text.contains("pub fn fk(q: &[f64; 2], p: &Params)"), "{text}");
        assert!(Generator::new().out_dir(&dir).generate().unwrap_err().contains("no robots"));
        assert!(Generator::new().robot("nope").out_dir(&dir).generate().unwrap_err().contains("no built-in robot"));
        let e = Generator::new().robot("planar2r").set("zz", 1.0).out_dir(&dir).generate().unwrap_err();
        assert!(e.contains("no robot has a parameter `zz`"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
