use criterion::{criterion_group, criterion_main};

mod derive;
mod ik;

criterion_group!(benches, derive::benches, ik::benches);
criterion_main!(benches);
