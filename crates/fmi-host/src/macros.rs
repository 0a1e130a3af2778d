//! [`fmi_api!`](crate::fmi_api): an API struct from a list of functions.

/// `fmi_api! { /// doc \n pub struct Name { fmi3DoStep: fmi3DoStepTYPE, .. } }`:
/// the struct (one public field per function, named as the C symbol) and its
/// [`Api`](crate::Api) impl, which resolves each field by its name.
#[macro_export]
macro_rules! fmi_api {
    ($(#[$meta:meta])* pub struct $name:ident { $($field:ident: $ty:ty),* $(,)? }) => {
        $(#[$meta])*
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        pub struct $name {
            $(pub $field: $ty,)*
        }

        impl $crate::Api for $name {
            unsafe fn resolve(lib: &::libloading::Library) -> Result<Self, String> {
                Ok(Self {
                    $($field: unsafe {
                        *lib.get::<$ty>(concat!(stringify!($field), "\0").as_bytes())
                            .map_err(|e| format!("the binary has no {}: {e}", stringify!($field)))?
                    },)*
                })
            }
        }
    };
}
