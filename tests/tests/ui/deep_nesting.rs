// A robot file nested 100,000 parentheses deep (compile_fail.rs writes it) is a clear error at the file's
// token, not a compiler that overflows its stack (the parser stops at a nesting depth of 200).
kingen_macros::robot! {
    mod deep {
        file: "../../../../tests/tests/ui/deep_nesting.toml",
    }
}

fn main() {}
