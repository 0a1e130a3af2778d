//! [`layer_instance!`](crate::layer_instance): the impls that make a layer's
//! instance type a [`Layer`](crate::Layer) over its `core` field.

/// For `#[repr(C)] struct $instance<M> { core: Core<$std, M>, .. }` with the
/// `core` field first: `Layer`, `Deref`/`DerefMut` to the `Core` (so that the
/// shared calls are methods of the layer's instance), `Debug`.
#[macro_export]
macro_rules! layer_instance {
    ($instance:ident, $std:ty) => {
        // SAFETY: the macro's contract: `repr(C)` with the `Core` first.
        unsafe impl<M: ::fmi_core::FmiModel> $crate::Layer for $instance<M> {
            type Std = $std;
            type Model = M;
            fn core(&self) -> &$crate::Core<$std, M> {
                &self.core
            }
            fn core_mut(&mut self) -> &mut $crate::Core<$std, M> {
                &mut self.core
            }
        }

        impl<M: ::fmi_core::FmiModel> ::std::ops::Deref for $instance<M> {
            type Target = $crate::Core<$std, M>;
            fn deref(&self) -> &Self::Target {
                &self.core
            }
        }

        impl<M: ::fmi_core::FmiModel> ::std::ops::DerefMut for $instance<M> {
            fn deref_mut(&mut self) -> &mut Self::Target {
                &mut self.core
            }
        }

        impl<M: ::fmi_core::FmiModel> ::std::fmt::Debug for $instance<M> {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                ::std::fmt::Debug::fmt(&self.core, f)
            }
        }
    };
}
