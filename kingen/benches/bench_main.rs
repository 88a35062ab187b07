use criterion::{criterion_group, criterion_main};

mod derive;

criterion_group!(benches, derive::benches);
criterion_main!(benches);
