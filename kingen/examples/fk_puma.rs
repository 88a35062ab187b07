//! The PUMA 560's forward kinematics, derived and printed in the seed notation: the same twelve lines as
//! `kingen fk puma560` (`cargo run -p kingen --example fk_puma`).

fn main() {
    let puma = kingen::robot::builtin("puma560").expect("a built-in robot");
    let fk = kingen::kinematics::forward_kinematics(&puma).expect("the derivation");
    for (name, entry) in fk.tool.named_entries() {
        println!("{name} = {}", kingen::emit::text(&kingen::sym::present(&entry)));
    }
}
