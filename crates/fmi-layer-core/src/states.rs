//! [`calling_states!`](crate::calling_states): a standard's calling-sequence
//! states from their list.

/// `calling_states! { /// doc \n pub enum ModelState { /// doc \n A, B, .. } }`:
/// the enum (serde for FMU states), `ModelState::ALL` in the listed order,
/// `name()` (the variant's name, as in "illegal call sequence" messages),
/// `Display`, and `StateSet`, a set of states as a bit set for the const
/// tables of legal calls.
#[macro_export]
macro_rules! calling_states {
    ($(#[$meta:meta])* pub enum $name:ident { $($(#[$vmeta:meta])* $v:ident),* $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, ::serde::Serialize, ::serde::Deserialize)]
        pub enum $name {
            $($(#[$vmeta])* $v,)*
        }

        impl $name {
            /// Every state, in the listed order.
            pub const ALL: [$name; <[&str]>::len(&[$(stringify!($v)),*])] = [$(Self::$v),*];

            /// The state's name, as used in "illegal call sequence" messages.
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self {
                    $(Self::$v => stringify!($v),)*
                }
            }

            const fn bit(self) -> u16 {
                1 << (self as u16)
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.name())
            }
        }

        /// A set of states (bit set).
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct StateSet(u16);

        #[allow(dead_code)]
        impl StateSet {
            pub const EMPTY: Self = Self(0);

            /// The set of the given states.
            #[must_use]
            pub const fn of(states: &[$name]) -> Self {
                let mut bits = 0;
                let mut i = 0;
                while i < states.len() {
                    bits |= states[i].bit();
                    i += 1;
                }
                Self(bits)
            }

            #[must_use]
            pub const fn contains(self, s: $name) -> bool {
                self.0 & s.bit() != 0
            }

            #[must_use]
            pub const fn union(self, other: Self) -> Self {
                Self(self.0 | other.0)
            }
        }
    };
}
