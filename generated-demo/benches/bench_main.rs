use criterion::{criterion_group, criterion_main};

mod groups;
mod inputs;

criterion_group!(benches, groups::fk, groups::fk_all, groups::jacobian);
criterion_main!(benches);
