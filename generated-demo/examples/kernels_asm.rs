//! The PUMA 560's generated scalar kernels behind `#[no_mangle]`, `#[inline(never)]` wrappers, so that their
//! release machine code can be found by name and disassembled: `tests/branch_free.rs` counts its conditional
//! jumps (`objdump -d`). Running it only calls each kernel once.

use generated_demo::{puma560, puma560_dyn};
use std::hint::black_box;

/// `puma560::fk`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_fk(q: &[f64; 6], out: &mut [[f64; 4]; 4]) {
    *out = puma560::fk(q);
}

/// `puma560::jacobian`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_jacobian(q: &[f64; 6], out: &mut [[f64; 6]; 6]) {
    *out = puma560::jacobian(q);
}

/// `puma560::ik`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_ik(pose: &[[f64; 4]; 4], out: &mut ([[f64; 6]; 8], [bool; 8])) {
    *out = puma560::ik(pose);
}

/// `puma560_dyn::mass_matrix`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_mass_matrix(q: &[f64; 6], out: &mut [[f64; 6]; 6]) {
    *out = puma560_dyn::mass_matrix(q);
}

/// `puma560_dyn::inverse_dynamics`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_inverse_dynamics(q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6], out: &mut [f64; 6]) {
    *out = puma560_dyn::inverse_dynamics(q, qd, qdd);
}

/// `puma560_dyn::ik`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_dyn_ik(pose: &[[f64; 4]; 4], out: &mut ([[f64; 6]; 8], [bool; 8])) {
    *out = puma560_dyn::ik(pose);
}

/// `puma560::fk_batch::<8>`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_fk_batch8(q: &[[f64; 8]; 6], out: &mut [[[f64; 8]; 4]; 4]) {
    *out = puma560::fk_batch(q);
}

/// `puma560_dyn::inverse_dynamics_batch::<8>`.
#[no_mangle]
#[inline(never)]
pub extern "C" fn kingen_asm_inverse_dynamics_batch8(
    q: &[[f64; 8]; 6],
    qd: &[[f64; 8]; 6],
    qdd: &[[f64; 8]; 6],
    out: &mut [[f64; 8]; 6],
) {
    *out = puma560_dyn::inverse_dynamics_batch(q, qd, qdd);
}

fn main() {
    let qs = black_box([[0.3; 8]; 6]);
    let mut t8 = [[[0.0; 8]; 4]; 4];
    kingen_asm_fk_batch8(&qs, &mut t8);
    let mut tau8 = [[0.0; 8]; 6];
    kingen_asm_inverse_dynamics_batch8(&qs, &qs, &qs, &mut tau8);
    println!("{:?} {:?}", black_box(t8)[0][3][0], black_box(tau8)[0][0]);
    let q = black_box([0.1, -0.4, 0.7, 0.2, -1.1, 0.5]);
    let mut t = [[0.0; 4]; 4];
    kingen_asm_fk(&q, &mut t);
    let mut j = [[0.0; 6]; 6];
    kingen_asm_jacobian(&q, &mut j);
    let j0 = black_box(j)[0][0];
    kingen_asm_mass_matrix(&q, &mut j);
    let mut tau = [0.0; 6];
    kingen_asm_inverse_dynamics(&q, &q, &q, &mut tau);
    let mut sols = ([[0.0; 6]; 8], [false; 8]);
    kingen_asm_ik(&t, &mut sols);
    kingen_asm_dyn_ik(&puma560_dyn::fk(&q), &mut sols);
    println!("{:?} {j0} {:?} {:?} {:?}", black_box(t)[0][3], black_box(j)[0][0], black_box(tau)[0], black_box(sols).1);
}
