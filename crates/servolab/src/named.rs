//! Kinds that are named: an enum with `as_str` gets `Display`, `== "name"` and serialization
//! as that name from [`named_by_as_str!`], so JSON and text show the same word.

/// `Display`, `PartialEq<&str>` and `serde::Serialize`, all through the type's `as_str`.
macro_rules! named_by_as_str {
    ($t:ty) => {
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl PartialEq<&str> for $t {
            fn eq(&self, other: &&str) -> bool {
                self.as_str() == *other
            }
        }

        impl serde::Serialize for $t {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.as_str())
            }
        }
    };
}

pub(crate) use named_by_as_str;
