use criterion::{criterion_group, criterion_main};

mod derive;
mod dynamics;
mod ik;
mod jacobian;
mod scaling;
mod sincos;

criterion_group!(
    benches,
    derive::benches,
    dynamics::benches,
    ik::benches,
    jacobian::benches,
    scaling::benches,
    sincos::benches
);
criterion_main!(benches);
