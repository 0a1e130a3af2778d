//! `fmi_host`: an FMU binary loaded with dlopen, as an importer loads it, and
//! its functions resolved by name with the header's types: [`fmi2::Api`] (the
//! 44 functions of `fmi2Functions.h`) and [`fmi3::Api`] (the 75 of
//! `fmi3Functions.h`), each a struct of function pointers built by
//! [`fmi_api!`] from one list of (symbol, type). [`Fmu`] keeps the library
//! loaded as long as its API is used. Used by the tests, examples, benches and
//! packaging's reference runs that load the binaries.

pub mod fmi2;
pub mod fmi3;
mod macros;

use std::path::Path;

/// A struct of function pointers resolved from a library (see [`fmi_api!`]).
pub trait Api: Sized + Copy {
    /// Every function by name; an error names the first one missing.
    ///
    /// # Safety
    /// The library's symbols of these names have these types (the standard's).
    unsafe fn resolve(lib: &libloading::Library) -> Result<Self, String>;
}

/// A loaded binary and its API: the library is unloaded on drop, so the
/// function pointers are valid as long as the `Fmu` lives.
pub struct Fmu<A: Api> {
    pub api: A,
    lib: libloading::Library,
}

impl<A: Api> Fmu<A> {
    /// Loads `binary` and resolves every function of the API.
    ///
    /// # Safety
    /// Loading runs the library's initialisers; its symbols must have the
    /// standard's types.
    pub unsafe fn load(binary: &Path) -> Result<Self, String> {
        let lib = unsafe { libloading::Library::new(binary) }
            .map_err(|e| format!("cannot load {}: {e}", binary.display()))?;
        let api = unsafe { A::resolve(&lib) }?;
        Ok(Self { api, lib })
    }

    /// The library itself (for symbols beyond the standard's).
    #[must_use]
    pub fn library(&self) -> &libloading::Library {
        &self.lib
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_library_or_function_is_an_error_naming_it() {
        let e = unsafe { fmi3::Fmu::load(Path::new("/nonexistent/libnothing.so")) }.err();
        assert!(e
            .unwrap()
            .contains("cannot load /nonexistent/libnothing.so"));
        // The C runtime of this process is a library without a single FMI function.
        let system = if cfg!(windows) {
            "kernel32.dll"
        } else {
            "libc.so.6"
        };
        let lib = unsafe { libloading::Library::new(system) }.unwrap();
        let e = unsafe { fmi2::Api::resolve(&lib) }.err().unwrap();
        assert!(
            e.starts_with("the binary has no fmi2GetTypesPlatform"),
            "{e}"
        );
        let e = unsafe { fmi3::Api::resolve(&lib) }.err().unwrap();
        assert!(e.starts_with("the binary has no fmi3GetVersion"), "{e}");
    }
}
