//! Compile-time kernels from a DH table (see the `kingen` crate for the derivations).
