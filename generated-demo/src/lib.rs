//! Kernels generated at compile time by `kingen-macros` for several arms: the demo, and what the tests compare
//! with kingen's numeric path and the benchmarks time against it.
//!
//! Each module is one `kingen_macros::robot!` call: from a robot file with numeric geometry (`puma560`,
//! `stanford`, `ur5`, `panda` with its `ik` taking the free joint q7), from an inline table (`planar3r` with named constants, `scara` in DH columns), a modified-DH arm
//! with a prismatic joint and its parameters left symbolic (`rrp`, which takes a `Params`), a general chain
//! with some parameters bound and the others symbolic (`sensor_head`), an `f32` build and a build on std's
//! `sin_cos` for comparison. The `no_std` build is the crate in `no-std/`.
#![warn(missing_docs)]

kingen_macros::robot! {
    /// The PUMA 560 with its usual geometry (metres): the lecture's 6R arm.
    pub mod puma560 {
        file: "../kingen/robots/puma560.toml",
        params: { a2: 0.4318, a3: 0.0203, d2: 0.15005, d4: 0.4318, d6: 0.05625 },
        description: "PUMA 560 (standard DH), a2 = 0.4318, a3 = 0.0203, d2 = 0.15005, d4 = 0.4318, d6 = 0.05625",
        source: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// The PUMA 560 with the published inertias, motors and friction (Corke's `mdl_puma560`): kinematics, dynamics
    /// and inverse kinematics, with fused multiply-adds where the target has them.
    pub mod puma560_dyn {
        file: "../kingen/robots/puma560-dyn.toml",
        functions: [
            fk, fk_all, jacobian, jacobian_dot_qd, mass_matrix, mass_matrix_inverse, gravity, coriolis, friction,
            inverse_dynamics, forward_dynamics, inverse_dynamics_derivatives, forward_dynamics_derivatives, ik,
        ],
        batch: true,
        fma: true,
    }
}

kingen_macros::robot! {
    /// `puma560_dyn`'s main kernels without `fma`: what its multiply-adds must equal to the bit where the target
    /// has no fused ones (`tests/fma.rs`).
    pub mod puma560_dyn_plain {
        file: "../kingen/robots/puma560-dyn.toml",
        functions: [fk, jacobian, mass_matrix, inverse_dynamics, ik],
    }
}

kingen_macros::robot! {
    /// The PUMA 560's identification kernels: the regressor over the standard inertial parameters and over the
    /// base parameters (`kingen identify puma560-dyn` names them).
    pub mod puma560_ident {
        file: "../kingen/robots/puma560-dyn.toml",
        functions: [regressor, base_regressor],
        // the regressor's columns are the rigid-body parameters'
        friction: false,
    }
}

kingen_macros::robot! {
    /// The PUMA 560 in `f32`.
    pub mod puma560_f32 {
        file: "../kingen/robots/puma560.toml",
        params: { a2: 0.4318, a3: 0.0203, d2: 0.15005, d4: 0.4318, d6: 0.05625 },
        scalar: f32,
        source: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// The PUMA 560 on std's `sin_cos` and `atan2`, to measure what the fast functions save.
    pub mod puma560_std_trig {
        file: "../kingen/robots/puma560.toml",
        params: { a2: 0.4318, a3: 0.0203, d2: 0.15005, d4: 0.4318, d6: 0.05625 },
        functions: [fk, jacobian, ik],
        trig: std,
        batch: true,
    }
}

kingen_macros::robot! {
    /// The Universal Robots UR5 with the published DH values (metres): axes 2, 3, 4 parallel, so its `ik` is the
    /// three-parallel-axes closed form with 8 branches (shoulder, wrist, elbow).
    pub mod ur5 {
        file: "../kingen/robots/ur5.toml",
        functions: [fk, fk_all, jacobian, ik],
        batch: true,
    }
}

kingen_macros::robot! {
    /// The Franka Emika Panda (modified DH, the flange as the tool): seven joints, so `ik` holds q7 at the value
    /// given, `ik(pose, q7)`; the other six have their axes 1, 2, 3 meeting (a wrist at the base), 8 branches.
    pub mod panda {
        file: "../kingen/robots/panda.toml",
        functions: [fk, ik(free: q7)],
        batch: true,
    }
}

kingen_macros::robot! {
    /// The Stanford arm (RRPRRR).
    pub mod stanford {
        file: "../kingen/robots/stanford.toml",
        params: { d2: 0.154, d6: 0.263 },
        description: "Stanford arm, RRPRRR (standard DH after Spong), d2 = 0.154, d6 = 0.263",
        source: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// A planar three-link arm, its link lengths as named constants.
    pub mod planar3r {
        convention: standard,
        joints: [
            // inertial data is read (for the dynamics, once derived) and does not change the kinematics
            revolute { a: L1, mass: 2.0, com: [-L1 / 2, 0, 0], inertia: [0.001, 0.04, 0.04, 0, 0, 0] },
            revolute { a: L2, mass: 1.5, com: [-L2 / 2, 0, 0], inertia: [0.001, 0.02, 0.02, 0, 0, 0] },
            revolute { a: L3 },
        ],
        params: { L1: 0.5, L2: 0.4, L3: 0.25 },
        source: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// A SCARA (RRPR), written as DH columns.
    pub mod scara {
        convention: standard,
        joints: [
            //         a      alpha  d     theta
            revolute(  0.35,  0,     0.4,  0),
            revolute(  0.3,   pi,    0,    0),
            prismatic( 0,     0,     0,    0),
            revolute(  0,     0,     0.1,  0),
        ],
        source: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// The lecture's RRP arm in the modified convention, lengths `L1 L2 L3` given at run time.
    pub mod rrp {
        file: "../kingen/robots/rrp.toml",
        source: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// A pan-tilt sensor head given as a general chain (no DH table): the mobile base's pose bound here, the
    /// head's lengths `a1`, `l`, `c` given at run time.
    pub mod sensor_head {
        file: "../tests/data/sensor_head.toml",
        params: { x: 1.5, y: -0.25, yaw: 0.5, h: 1.2 },
        batch: true,
    }
}
