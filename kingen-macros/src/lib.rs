//! Compile-time robot kernels from a Denavit–Hartenberg table.
//!
//! [`robot!`] takes a DH table written in Rust tokens (or a robot file) and expands, at compile time, to a module
//! of allocation-free, branch-free functions for that one arm: `fk`, `fk_all`, `jacobian`, and where the arm allows
//! them `mass_matrix`, `gravity`, `coriolis`, `inverse_dynamics` (inertial data) and `ik` (a closed-form class).
//! The derivation is `kingen`'s; the module it
//! generates depends on nothing (with `no_std: true`, on `libm` only where it needs square roots or arctangents,
//! or `trig: libm`). `kingen rust ROBOT` prints the same module as a file.
//!
//! # Example
//!
//! ```
//! kingen_macros::robot! {
//!     /// The PUMA 560 (standard DH, metres).
//!     pub mod puma {
//!         convention: standard,
//!         joints: [
//!             //          a        alpha     d        theta
//!             revolute(  0,       -pi/2,    0,       0),
//!             revolute(  a2,      0,        0.15005, 0),
//!             revolute(  0.0203,  pi/2,     0,       0),
//!             revolute { alpha: -pi/2, d: 0.4318 },
//!             revolute { alpha: pi/2 },
//!             revolute { d: 0.05625 },
//!         ],
//!         params: { a2: 0.4318 },
//!         functions: [fk, jacobian],
//!         scalar: f64,
//!     }
//! }
//!
//! let t = puma::fk(&[0.0; puma::DOF]);
//! assert!((t[0][3] - (0.4318 + 0.0203)).abs() < 1e-12); // reach along x at the zero pose
//! let j = puma::jacobian(&[0.1, -0.4, 0.3, 0.2, 0.5, -0.1]);
//! assert_eq!(j[5][0], 1.0); // joint 1 turns about the base z axis
//! ```
//!
//! # Syntax
//!
//! `robot! { #[attrs] VIS mod NAME { OPTION: VALUE, ... } }` with the options:
//!
//! | option | value | default |
//! | --- | --- | --- |
//! | `joints` | `[row, ...]`, base to tip (or `file`) | |
//! | `file` | `"robots/arm.toml"`, a kingen robot file or a URDF (`"arm.urdf"`), relative to the using crate's `Cargo.toml` | |
//! | `tip` | `"panda_link8"`: a URDF's tip link, the chain runs from the root link to it | where the moving joints end |
//! | `convention` | `standard` or `modified` (Craig) | `standard` |
//! | `params` | `{ name: value, ... }`: values of the table's names | none |
//! | `functions` | `[fk, fk_all, jacobian, mass_matrix, gravity, coriolis, friction, inverse_dynamics, ik]`; for a seven-joint arm `ik(free: q7)`: `ik(pose, q7)` with that joint held at the value given | every function that can be derived for the arm |
//! | `scalar` | `f64` or `f32` | `f64` |
//! | `trig` | `fast` (kingen's branch-free sincos and atan2, copied in), `std` or `libm` | `fast` |
//! | `no_std` | `true`: only `core`, plus `libm` for roots and arctangents | `false` |
//! | `tool`, `base` | a 4x4 matrix `[[..], [..], [..], [..]]` after the last / before the first joint | identity |
//! | `gravity` | `[x, y, z]` in the base frame | `[0, 0, -9.81]` |
//! | `description` | `"..."`, shown in the module's documentation | |
//! | `source` | `true`: also emit `SOURCE` (the module as `kingen rust` writes it) and `LATEX` | `false` |
//! | `friction` | `false`: the rigid-body model, the robot file's motors and friction (`motor_inertia`, `gear_ratio`, `viscous_friction`, `coulomb_friction`, a URDF's `<dynamics>`) left out of `mass_matrix`, `inverse_dynamics`, `forward_dynamics` and their derivatives | `true` |
//! | `batch` | `true`: also `f_batch::<L>` over `L` configurations at once (structure of arrays) and `f_many` over slices | `false` |
//! | `fma` | `true`: sums with products as `mul_add(a, b, c)`, fused where the target has FMA and `std` is there, the same value to the bit elsewhere | `false` |
//! | `budget` | how large the derivation may grow, a multiple of the default (`kingen::sym::budget`); past it the arm is a compile error, not a compiler eating the machine | `1` |
//!
//! A row is `revolute` or `prismatic`, written either with named fields, `revolute { a: .., alpha: .., d: ..,
//! offset: .., mass: .., com: [x, y, z], inertia: [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] }` (missing fields are zero;
//! the joint's own variable, `theta` of a revolute joint or `d` of a prismatic one, is not a field: give an
//! `offset`), or as the four DH columns `revolute(a, alpha, d, theta)`, whose variable column holds the offset.
//! With the modified convention, `a` and `alpha` of row `i` are `a_{i-1}` and `alpha_{i-1}`.
//!
//! A cell is a number (taken exactly as written), `pi`, a name, or `+ - * /` of them with parentheses
//! (`-pi/2`, `a2 + 0.01`). A name given a value in `params` is replaced by it before the derivation, so the
//! generated code folds it; a name without a value stays a parameter: the module then has a `Params` struct and
//! every function takes `p: &Params` after its arrays.
//!
//! A `file` may hold a general `chain` of elementary motions instead of DH rows; its `[[body]]` tables (the
//! inertial data of each joint's link, see kingen's robot file) give it the dynamics functions, as for a table.
//!
//! # Generated items
//!
//! `DOF`, `CONVENTION`, `DH` (the table as a const; `dh(p)` when parameters are left), the types `DhRow`,
//! `JointKind`, `Convention`, and the functions over fixed-size arrays: `fk(q: &[T; N]) -> [[T; 4]; 4]`
//! (row-major), `fk_all(q) -> [[[T; 4]; 4]; N]`, `jacobian(q) -> [[T; N]; 6]` (rows `[v; omega]`, base frame).
//! Each function's documentation shows its closed forms and operation count.
//!
//! # Errors
//!
//! Every problem is reported at its token, all in one build: an unknown option, convention, joint type, field
//! or function, a wrong number of columns, a parameter the arm does not have, a missing or malformed file, a
//! function whose derivation is not available.
#![warn(missing_docs)]

mod ast;
mod expand;
mod row_spans;
mod stub;
mod validate;

use proc_macro::TokenStream;

/// Generates a module of kinematics kernels for one arm; see the [crate documentation](crate).
#[proc_macro]
pub fn robot(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as ast::RobotInput);
    expand::robot(&input).into()
}
