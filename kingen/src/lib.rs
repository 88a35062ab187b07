//! kingen derives the closed forms of robot-arm kinematics and dynamics symbolically from a Denavit–Hartenberg
//! table, prints them as text and LaTeX, and generates branch-free kernels from them (Rust, C, NumPy, MATLAB).
//!
//! Data flows one way: [`robot`] (a DH table) → derivations ([`kinematics`], [`ik`], [`dynamics`]) on the exact
//! algebra of [`sym`] → presentation (compaction, factoring, common subexpressions) into one straight-line
//! [`sym::Program`] → emitters ([`emit`]: text, LaTeX, Rust, C, NumPy, MATLAB, SymPy) and the evaluator.
//! [`numeric`] is the independent reference path (nalgebra).
//!
//! # Common tasks
//!
//! ## Load a robot: built in, a robot file (TOML), a URDF
//!
//! ```
//! use kingen::robot::{builtin, load, parse_robot, parse_urdf, LoadOptions};
//!
//! let puma = builtin("puma560").unwrap(); // `kingen robots` lists the names
//! assert_eq!(puma.dof(), 6);
//! let same = load("puma560").unwrap(); // a name, or a path to a .toml or .urdf file
//! assert_eq!(same.name, puma.name);
//!
//! // a robot file: one [[joint]] row per DH row; values are numbers or symbols
//! let arm = parse_robot(
//!     r#"
//! name = "two-link"
//! convention = "standard"
//! [[joint]]
//! type = "revolute"
//! a = "L1"
//! [[joint]]
//! type = "revolute"
//! a = "L2"
//! "#,
//!     "two-link.toml",
//! )
//! .unwrap();
//! assert_eq!(arm.parameters().len(), 2); // L1, L2 stay symbolic
//!
//! // a URDF: the chain from the root link to the last moving joint
//! let urdf = r#"<robot name="arm">
//!   <link name="base"/><link name="upper"/><link name="fore"/>
//!   <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
//!     <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
//!   <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
//!     <origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
//! </robot>"#;
//! let from_urdf = parse_urdf(urdf, "arm.urdf", &LoadOptions::default()).unwrap();
//! assert_eq!(from_urdf.dof(), 2);
//! ```
//!
//! ## Derive forward kinematics and the Jacobian, print them as text or LaTeX
//!
//! ```
//! use kingen::emit::{latex, text};
//! use kingen::kinematics::{forward_kinematics, jacobian, JacobianFrame};
//! use kingen::sym::present;
//!
//! let puma = kingen::robot::builtin("puma560").unwrap();
//! let fk = forward_kinematics(&puma).unwrap();
//! let a_z = present(&fk.tool.entry(2, 2)); // row 3, column 3 of 0T6: compacted (c23) and factored
//! assert_eq!(text(&a_z), "c23*c5 - s23*c4*s5");
//! assert_eq!(latex(&a_z), "c_{23} c_{5} - s_{23} c_{4} s_{5}");
//!
//! let j = jacobian(&fk, JacobianFrame::Base); // rows vx vy vz wx wy wz
//! for (name, entry) in j.named_entries().into_iter().take(2) {
//!     println!("{name} = {}", text(&present(&entry)));
//! }
//! ```
//!
//! ## Derive the closed-form inverse kinematics
//!
//! ```
//! let planar = kingen::robot::builtin("planar2r").unwrap();
//! let ik = kingen::ik::derive(&planar).unwrap();
//! assert_eq!(ik.branches, 2); // elbow up and elbow down
//! println!("{}", kingen::emit::ik_derivation::text(&ik)); // the derivation, step by step (`latex` for LaTeX)
//!
//! // every branch at a pose (the top three rows of 0T2), with values for L1 and L2
//! let (c, s) = (0.3f64.cos(), 0.3f64.sin());
//! let pose = [c, -s, 0.0, 1.1 * c, s, c, 0.0, 1.1 * s, 0.0, 0.0, 1.0, 0.0];
//! let length = |n: kingen::sym::Name| Some(if n.as_str() == "L1" { 0.7 } else { 0.4 });
//! let branches = ik.solve(&pose, &length).unwrap();
//! assert!(branches.iter().any(|b| b.valid && b.q[1].abs() < 1e-9)); // q = (0.3, 0): stretched out
//! ```
//!
//! ## Derive the equations of motion
//!
//! ```
//! use kingen::dynamics::lagrange;
//! use kingen::emit::text;
//! use kingen::sym::present;
//!
//! let arm = kingen::robot::builtin("planar2r-dyn").unwrap(); // a DH table with masses and inertias
//! let eom = lagrange(&arm).unwrap(); // tau = M(q) qdd + C(q, qd) qd + G(q)
//! println!("M11 = {}", text(&present(&eom.mass[0][0])));
//! println!("G1 = {}", text(&present(&eom.gravity[0])));
//! ```
//!
//! ## Generate a module of kernels
//!
//! ```
//! use kingen::emit::module::{kernels, RustOptions};
//!
//! let puma = kingen::robot::builtin("puma560-dyn").unwrap();
//! let ks = kernels(&puma, &["fk", "jacobian", "inverse_dynamics"]).unwrap();
//! let rust = kingen::emit::rust::module_file(&puma, &ks, &RustOptions::default()).unwrap(); // as `kingen rust`
//! assert!(rust.contains("pub fn inverse_dynamics("));
//! let c = kingen::emit::c::header(&puma, &ks, &Default::default()).unwrap(); // as `kingen c`
//! assert!(c.contains("static inline void puma560_dyn_fk("));
//! let numpy = kingen::emit::python::module(&puma, &ks).unwrap(); // as `kingen python`
//! assert!(numpy.contains("def jacobian(q):"));
//! let matlab = kingen::emit::matlab::files(&puma, &ks, &Default::default()).unwrap(); // as `kingen matlab`
//! assert_eq!(matlab[0].0, "puma560_dyn_fk.m");
//! ```
//!
//! From a build script, [`build::Generator`] writes such modules into `OUT_DIR`; at compile time, the
//! `kingen_macros::robot!` macro expands to one. `kingen/examples/` holds these tasks as programs
//! (`cargo run -p kingen --example fk_puma`).
#![warn(missing_docs)]

pub mod build;
// the command line's plumbing (each command as a function returning its text), public for the `kingen` binary and
// the workspace's tests, and only with the `cli` feature (the proc-macro builds without it); users reach the same
// tasks through the modules below
#[cfg(feature = "cli")]
#[doc(hidden)]
pub mod cli;
#[cfg(feature = "cli")]
#[doc(hidden)]
pub mod cli_emit;
pub mod dynamics;
pub mod emit;
pub mod fastmath;
pub mod identify;
pub mod ik;
pub mod kinematics;
pub mod numeric;
pub mod robot;
pub mod sym;
