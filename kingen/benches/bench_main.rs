use criterion::{criterion_group, criterion_main};

mod derive;
mod dynamics;

criterion_group!(benches, derive::benches, dynamics::benches);
criterion_main!(benches);
