//! Enums spelled as keywords (`--format glb`, `sphere = "ico"`): one macro gives each its
//! names, parsing, display and the [`Keyword`] trait, so that no enum keeps a name table
//! of its own and the command line parses every one the same way.

/// An enum whose values are written as fixed words.
pub trait Keyword: Copy + Sized + 'static {
    /// Every value, in the order of [`Keyword::NAMES`].
    const ALL: &'static [Self];
    /// Every value's spelling.
    const NAMES: &'static [&'static str];
    /// This value's spelling.
    fn keyword(self) -> &'static str;
    /// The value spelled `s`, if any.
    fn from_keyword(s: &str) -> Option<Self> {
        Self::NAMES
            .iter()
            .position(|n| *n == s)
            .map(|i| Self::ALL[i])
    }
    /// What a parse error says is allowed: "one of a, b, c".
    fn allowed() -> String {
        format!("one of {}", Self::NAMES.join(", "))
    }
    /// The value spelled `text`, for the argument `key` of a call (the bindings' `light`,
    /// `format`): a misspelling is the table's message, [`crate::ParamError::invalid`].
    fn parse_arg(key: &str, text: &str) -> Result<Self, crate::ParamError> {
        Self::from_keyword(text)
            .ok_or_else(|| crate::ParamError::invalid(key, text, Self::allowed()))
    }
}

/// `keyword_enum!(Type { Variant = "name", ... })`: [`Keyword`], `FromStr` (the error is
/// [`Keyword::allowed`]), `Display`, and the inherent `NAMES`, `ALL` and `name`. Exported
/// for little-planet's own keyword enums (its formats, shading modes and lights).
#[macro_export]
macro_rules! keyword_enum {
    ($ty:ident { $($variant:ident = $name:literal),* $(,)? }) => {
        impl $crate::keyword::Keyword for $ty {
            const ALL: &'static [Self] = &Self::ALL;
            const NAMES: &'static [&'static str] = Self::NAMES;
            fn keyword(self) -> &'static str {
                match self { $($ty::$variant => $name),* }
            }
        }
        impl $ty {
            /// Every accepted spelling.
            pub const NAMES: &'static [&'static str] = &[$($name),*];
            /// Every value, in the order of `NAMES`.
            pub const ALL: [Self; <[&str]>::len(&[$($name),*])] = [$($ty::$variant),*];
            /// The spelling used in config files and on the command line.
            pub fn name(self) -> &'static str {
                $crate::keyword::Keyword::keyword(self)
            }
        }
        impl std::str::FromStr for $ty {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, String> {
                <$ty as $crate::keyword::Keyword>::from_keyword(s)
                    .ok_or_else(<$ty as $crate::keyword::Keyword>::allowed)
            }
        }
        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}
pub use crate::keyword_enum;
