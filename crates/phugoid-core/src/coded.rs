//! [`coded_enum!`]: a fieldless `#[repr(u8)]` enum whose discriminant is a code stored per point in a byte
//! column (the batch's status and fallback columns), with its names.
//!
//! The enum's code table, its inverse and its names are written once here, so that a code read back from a
//! column and the name printed for it cannot drift from the enum's definition.

/// Defines the enum as written (attributes, docs, discriminants) and, from the `=> "name"` of each variant:
/// `ALL` (every variant in definition order), `code` (the discriminant), `from_code` (its inverse, `None`
/// for a code no variant has), `name` and `Display` (the name).
macro_rules! coded_enum {
    (
        $(#[$meta:meta])*
        pub enum $name:ident {
            $(
                $(#[$vmeta:meta])*
                $variant:ident = $code:literal => $text:literal,
            )+
        }
    ) => {
        $(#[$meta])*
        #[repr(u8)]
        pub enum $name {
            $(
                $(#[$vmeta])*
                $variant = $code,
            )+
        }

        // `ALL` is in code order only if the codes are written in increasing order.
        const _: () = {
            let codes = [$($code),+];
            let mut k = 1;
            while k < codes.len() {
                assert!(codes[k - 1] < codes[k], "codes must increase in definition order");
                k += 1;
            }
        };

        impl $name {
            /// Every variant, in code order.
            pub const ALL: [$name; [$($code),+].len()] = [$($name::$variant),+];

            /// The code (the discriminant).
            pub const fn code(self) -> u8 {
                self as u8
            }

            /// The variant of `code`; `None` for a code no variant has.
            pub const fn from_code(code: u8) -> Option<Self> {
                match code {
                    $($code => Some($name::$variant),)+
                    _ => None,
                }
            }

            /// The name printed in reports and tables.
            pub const fn name(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)+
                }
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

pub(crate) use coded_enum;
