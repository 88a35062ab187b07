//! The generated code in a `#![no_std]` crate: `no_std: true` uses only `core`, plus `libm` where it needs it.
#![no_std]
#![warn(missing_docs)]

kingen_macros::robot! {
    /// The PUMA 560, `no_std`, kingen's fast sincos and atan2 (square roots from `libm`).
    pub mod puma560 {
        file: "../../kingen/robots/puma560.toml",
        params: { a2: 0.4318, a3: 0.0203, d2: 0.15005, d4: 0.4318, d6: 0.05625 },
        no_std: true,
        batch: true,
    }
}

kingen_macros::robot! {
    /// The PUMA 560, `no_std`, in `f32` with `libm::sincosf`.
    pub mod puma560_libm_f32 {
        file: "../../kingen/robots/puma560.toml",
        params: { a2: 0.4318, a3: 0.0203, d2: 0.15005, d4: 0.4318, d6: 0.05625 },
        no_std: true,
        trig: libm,
        scalar: f32,
        batch: true,
    }
}
