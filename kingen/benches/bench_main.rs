use criterion::{criterion_group, criterion_main};

mod derive;
mod jacobian;

criterion_group!(benches, derive::benches, jacobian::benches);
criterion_main!(benches);
