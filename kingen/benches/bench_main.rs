use criterion::{criterion_group, criterion_main};

mod derive;
mod ik;
mod jacobian;
mod sincos;

criterion_group!(benches, derive::benches, ik::benches, jacobian::benches, sincos::benches);
criterion_main!(benches);
