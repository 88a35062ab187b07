use criterion::{criterion_group, criterion_main};

mod derive;
mod sincos;

criterion_group!(benches, derive::benches, sincos::benches);
criterion_main!(benches);
