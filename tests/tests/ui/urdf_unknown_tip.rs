// A URDF tip that is not a link of the file: reported at the `tip:` value, naming the file's links.
kingen_macros::robot! {
    mod arm {
        file: "../../../../tests/data/ur5.urdf",
        tip: "tool9",
        functions: [fk],
    }
}

fn main() {}
