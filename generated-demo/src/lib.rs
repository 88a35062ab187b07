//! Kernels generated at compile time by `kingen-macros`.
