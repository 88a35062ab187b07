// A robot file with an error is reported with its file, line, column and field. (trybuild compiles this in
// target/tests/trybuild/kingen-tests, so the path climbs back to the workspace.)
kingen_macros::robot! {
    mod arm {
        file: "../../../../tests/tests/ui/malformed_robot.toml",
    }
}

fn main() {}
