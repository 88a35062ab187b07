//! Where each field of an inline row was written, so that a derivation error about `joint 3, mass` (the
//! library's [`RowField`]) is reported at that field, not at the module's name.

use crate::ast::{JointRow, RowBody};
use kingen::kinematics::RowField;
use proc_macro2::TokenStream;
use quote::{quote, ToTokens};

/// The tokens of one row: the whole row, and each field by the library's name for it (`a`, `offset`,
/// `com[2]`); an error spanned over tokens underlines them from the first to the last.
pub struct RowSpans {
    row: TokenStream,
    fields: Vec<(String, TokenStream)>,
}

impl RowSpans {
    /// A row that could not be parsed: only its tokens.
    pub fn whole(row: TokenStream) -> RowSpans {
        RowSpans { row, fields: Vec::new() }
    }

    /// The spans of a parsed row. A column row `revolute(a, alpha, d, theta)` names its joint's own column
    /// `offset` too (`theta` of a revolute joint, `d` of a prismatic one).
    pub fn of(tokens: TokenStream, row: &JointRow) -> RowSpans {
        let mut fields = Vec::new();
        match &row.body {
            RowBody::Fields { fields: given, .. } => {
                for f in given {
                    let name = f.name.to_string();
                    if let syn::Expr::Array(list) = &f.value {
                        for (k, e) in list.elems.iter().enumerate() {
                            fields.push((format!("{name}[{}]", k + 1), e.to_token_stream()));
                        }
                    }
                    let (key, value) = (&f.name, &f.value);
                    fields.push((name, quote!(#key: #value)));
                }
            }
            RowBody::Columns { cells, .. } => {
                let own = if row.kind == "prismatic" { "d" } else { "theta" };
                for (name, cell) in ["a", "alpha", "d", "theta"].iter().zip(cells) {
                    fields.push(((*name).to_string(), cell.to_token_stream()));
                    if *name == own {
                        fields.push(("offset".to_string(), cell.to_token_stream()));
                    }
                }
            }
        }
        RowSpans { row: tokens, fields }
    }

    /// The tokens of `field`, else of the list it is an element of (`com` for `com[2]`), else of the offset for the
    /// joint angle or length it sets (`theta` is the variable plus the offset), else the whole row.
    pub fn tokens_of(&self, field: &str) -> &TokenStream {
        let list = field.split('[').next().unwrap_or(field);
        let own = matches!(field, "theta" | "d").then_some("offset");
        [Some(field), Some(list), own]
            .into_iter()
            .flatten()
            .find_map(|name| self.fields.iter().find(|(n, _)| n == name).map(|(_, t)| t))
            .unwrap_or(&self.row)
    }
}

/// The tokens a derivation error about `at` points at, when the arm was written inline.
pub fn tokens_of<'a>(rows: &'a [RowSpans], at: &RowField) -> Option<&'a TokenStream> {
    rows.get(at.joint.checked_sub(1)?).map(|r| r.tokens_of(&at.field))
}
